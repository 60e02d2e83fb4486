"""`navplan bench train|translate`: training speed (examples/s, seconds per epoch, GFLOP/s beside
the machine's matmul peak) and translation latency / throughput, on the real data.

    navplan bench train [--arch baseline|multihead|both] [--steps N] [--threads K] [--json FILE]
                        [--profile] [Config flags]
    navplan bench translate [--model CKPT] [--threads K] [--json FILE]

Each prints the machine (cores, torch threads, torch version, load average), the config and the
figures. Timings taken while other processes load the CPUs are flagged as disturbed.
"""
from __future__ import annotations

import argparse
import json

from .cmd_train import add_config_args, config_from_args
from .common import add_data_arg, add_graphs_override_args, positive_int, threads_int, writable_file
from ...core.config import MODELS
from ...core.files import write_atomic
from ...core.provenance import command_line, git_commit, machine_info, utc_now


def register(sub) -> None:
    p = sub.add_parser("bench", help="measure training and translation speed",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    bsub = p.add_subparsers(dest="bench_command", metavar="WHAT")
    bsub.required = True

    t = bsub.add_parser("train", help="examples/s, s/epoch, GFLOP/s of training steps")
    t.add_argument("--arch", choices=(*MODELS, "both"), default="both",
                   help="architecture(s) to time (default both)")
    t.add_argument("--steps", type=positive_int, default=5, help="timed steps per model (default 5)")
    t.add_argument("--no-flops", action="store_true", help="skip the FLOP count (faster)")
    t.add_argument("--profile", action="store_true",
                   help="instead: where a step's time goes, part by part (encoders, fusion, "
                        "decoder, loss, backward of each, optimizer, batching, Python)")
    _common(t)
    add_config_args(t, exclude=("model",))   # the models timed are of this config
    t.set_defaults(func=run_train)

    r = bsub.add_parser("translate", help="single-instruction latency, batched throughput")
    r.add_argument("--model", metavar="CKPT",
                   help="trained checkpoint (default: an untrained model of the paper's config; "
                        "timings do not depend on the weights)")
    r.add_argument("--arch", choices=MODELS, default="multihead",
                   help="architecture of the untrained model when no --model is given")
    r.add_argument("--against", metavar="CKPT",
                   help="a second checkpoint timed in the same run, interleaved with the first, "
                        "and the ratios of their times (a fair comparison on a busy machine)")
    r.add_argument("--n", type=positive_int, default=200, help="single instructions timed (default 200)")
    r.add_argument("--split", default="test", help="examples to translate (default test)")
    add_graphs_override_args(r)
    r.add_argument("--threads", type=threads_int, help="torch threads (default: torch's choice)")
    r.add_argument("--glove", help="'kumo' (default) or a GloVe .txt, of the untrained model")
    _common(r)
    r.set_defaults(func=run_translate)


def _common(p) -> None:
    p.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    add_data_arg(p)


def _start(args):
    if args.json:   # before the minutes of timing, not after them
        writable_file(args.json, "--json")
    from ...experiments.bench import load_warning
    from ...core.devices import set_threads
    set_threads(args.threads)
    info = machine_info()
    print(f"machine: {info['cpu']}, {info['cores']} cores ({info['usable_cores']} usable), "
          f"torch {info['torch']} with {info['torch_threads']} threads, python {info['python']}, "
          f"load average {info['load_avg_1min']}")
    warning = load_warning(info)
    if warning:
        print(warning)
    return info, warning


def _write_json(path, result) -> None:
    if path:
        write_atomic(path, json.dumps(result, indent=2) + "\n")
        print(f"results: {path}")


def run_train(args) -> int:
    from ...experiments.bench import bench_train, matmul_peak
    from ...data.dataset import dataset_for
    from ...core.errors import NavplanError
    if args.steps < 1:
        raise NavplanError("--steps must be at least 1")
    configs = [config_from_args(args, model=name) for name in
               (MODELS if args.arch == "both" else (args.arch,))]
    info, warning = _start(args)
    dataset = dataset_for(configs[0], args.data)
    print(f"data: {dataset.root} ({dataset.graph_label}), "
          f"{len(dataset.examples['train'])} training examples")
    peak = matmul_peak()
    print(f"float32 matmul peak (1024x1024, {info['torch_threads']} threads): {peak:.1f} GFLOP/s")
    if args.profile:
        return _run_profile(args, dataset, configs, info, warning)
    results = []
    for config in configs:
        name = config.model
        print(f"\n{name}: hidden {config.hidden}, heads {config.heads if name == 'multihead' else '-'}"
              f", batch {config.batch_size}, dropout {config.dropout}, glove {config.glove}"
              f"{', bf16' if config.bf16 else ''}"
              f"{f', max {config.max_words} words' if config.max_words else ''}; "
              f"{args.steps} timed steps after 1 warm-up")
        r = bench_train(dataset, config, args.steps, count_flops=not args.no_flops)
        r["config"] = config.to_dict()
        results.append(r)
        print(f"  {r['examples_per_s']:.1f} examples/s, {r['seconds_per_step_mean']:.2f} s/step "
              f"(median {r['seconds_per_step_median']:.2f}), batching "
              f"{100 * r['make_batch_share']:.1f}% of it")
        print(f"  => {r['seconds_per_epoch']:.1f} s/epoch ({r['train_examples']} examples, "
              f"{r['batches_per_epoch']} batches), "
              f"{r['seconds_per_epoch'] * config.epochs / 3600:.1f} h for {config.epochs} epochs")
        if "achieved_gflops" in r:
            print(f"  {r['gflop_per_step_fwd_bwd']:.1f} GFLOP per step (fwd+bwd matmuls) -> "
                  f"{r['achieved_gflops']:.2f} GFLOP/s achieved = "
                  f"{100 * r['achieved_gflops'] / peak:.1f}% of the {peak:.1f} GFLOP/s matmul peak")
        print(f"  {r['params']:,} trained parameters")
    _write_json(args.json, {"bench": "train", "machine": info, "disturbed": warning,
                            "matmul_peak_gflops": peak, "data": str(dataset.root),
                            "graphs": dataset.graph_source, "results": results})
    return 0


def _run_profile(args, dataset, configs, info, warning) -> int:
    from ...experiments.bench import profile_train
    results = []
    for config in configs:
        name = config.model
        r = profile_train(dataset, config, args.steps)
        r["config"] = config.to_dict()
        results.append(r)
        wall = r["seconds_per_step"]
        print(f"\n{name}: batch {config.batch_size}, hidden {config.hidden}; mean of "
              f"{r['steps']} steps after 1 warm-up: "
              f"{wall:.3f} s/step => {r['seconds_per_epoch']:.1f} s/epoch")
        print(f"  {'part':<44} {'ms/step':>8} {'share':>6}")
        for part, sec in r["parts_seconds"].items():
            print(f"  {part:<44} {1e3 * sec:8.1f} {100 * sec / wall:5.1f}%")
        if r["kernel_share"] is not None:
            print(f"  one more step under torch.profiler: {r['ops_per_step']:,} ATen operators "
                  f"dispatched; {100 * r['kernel_share']:.0f}% of its wall time inside them, the "
                  f"other {100 * (1 - r['kernel_share']):.0f}% Python, autograd and dispatch "
                  f"overhead (the profiler adds some of it)")
    _write_json(args.json, {"bench": "train-profile", "machine": info, "disturbed": warning,
                            "data": str(dataset.root), "results": results})
    return 0


def run_translate(args) -> int:
    from ...experiments.bench import bench_translate
    from ...core.config import Config
    from ...data.dataset import dataset_for
    from ...core.errors import NavplanError
    from ...model.factory import build_vocabs, new_model
    info, warning = _start(args)
    ckpt = None
    if args.model:
        from ...translate.checkpoint import load_checkpoint
        model, ckpt = load_checkpoint(args.model)
        config = model.config
    else:
        config = Config(model=args.arch).replace(glove=args.glove)
    # a checkpoint is timed on the graphs it was trained for (translation time grows with them)
    dataset = dataset_for(config, args.data, graphs=args.graphs, protocol=args.protocol,
                          force=args.force_graphs)
    if args.split not in dataset.examples:
        raise NavplanError(f"split {args.split!r} is not in {dataset.root}")
    if args.model:
        source = f"checkpoint {args.model}"
    else:
        model = new_model(config, build_vocabs(dataset, config), quiet=True)
        source = ("UNTRAINED model of the paper's config (no --model given; latency does not "
                  "depend on the weights, but an untrained model's plans may run to the length "
                  "limit more often than a trained one's)")
    c = model.config
    print(f"model: {source}\n  {c.model}, hidden {c.hidden}, heads "
          f"{c.heads if c.model == 'multihead' else '-'}, max decode length {c.max_decode_len}")
    print(f"data: {dataset.root} ({dataset.graph_label}), split {args.split}")
    against = against_ckpt = None
    if args.against:
        from ...translate.checkpoint import load_checkpoint
        against, against_ckpt = load_checkpoint(args.against)
    r = bench_translate(dataset, model, split=args.split, n_single=args.n, against=against,
                        ckpt=ckpt, against_ckpt=against_ckpt)
    for name, figures in [(args.model or "model", r)] + \
            ([(args.against, r["against"])] if against is not None else []):
        if against is not None:
            print(f"{name}:")
        print(f"  single instruction ({figures['single_n']} examples, masked greedy, "
              f"inference_mode): p50 {figures['latency_ms_p50']:.1f} ms "
              f"({figures['cpu_ms_p50']:.1f} ms CPU), p99 {figures['latency_ms_p99']:.1f} ms, "
              f"mean {figures['latency_ms_mean']:.1f} ms")
        print(f"  the answer a user gets ({figures['answer_decoder']}, with alternatives and "
              f"confidence), the same instructions interleaved: p50 "
              f"{figures['answer_latency_ms_p50']:.1f} ms "
              f"({figures['answer_cpu_ms_p50']:.1f} ms CPU), p99 "
              f"{figures['answer_latency_ms_p99']:.1f} ms; by the separate passes it replaced "
              f"(Navigator.one_pass off), interleaved: p50 "
              f"{figures['answer_separate_passes_latency_ms_p50']:.1f} ms, p99 "
              f"{figures['answer_separate_passes_latency_ms_p99']:.1f} ms")
        print(f"  batched (batch {figures['batch_size']}, {figures['batched_n']} instructions): "
              f"{figures['batched_instructions_per_s']:.0f} instructions/s "
              f"({figures['batched_seconds']:.2f} s, {figures['batched_cpu_seconds']:.2f} s "
              f"CPU); mean plan length {figures['mean_plan_length']:.1f} behaviors")
    if against is not None:
        q = r["ratio"]
        print(f"time of {args.model} over {args.against}: single p50 "
              f"{q['latency_ms_p50']:.2f} (CPU {q['cpu_ms_p50']:.2f}), batched "
              f"{q['batched_seconds']:.2f} (CPU {q['batched_cpu_seconds']:.2f})")
    _write_json(args.json, {"bench": "translate", "command": command_line("navplan"),
                            "commit": git_commit(), "date": utc_now(),
                            "machine": info, "disturbed": warning,
                            "model": source, "against": args.against,
                            "config": c.to_dict(), "data": str(dataset.root),
                            "graphs": dataset.graph_source, "results": r})
    return 0
