"""`navplan evaluate`: score plans with the papers' metrics.

Mode A, files: ``--gold FILE.answer --pred FILE`` scores a predictions file (one plan a line,
``node behavior ... node`` or behaviors only) against a gold ``.answer`` file. Prediction lines
that do not parse are reported (``file:line: problem (token ...)``) and scored as empty
predictions, so a broken line lowers the score instead of vanishing from the denominator.
Exit code: 0 if every line parsed, 1 if some did not (metrics are still printed), 2 on errors.

Mode B, a model: ``--model CKPT --split NAME`` decodes a split and scores it, writing the
plans and the scores to ``--out`` (default ``predictions/``). It scores on the graphs the
checkpoint was trained on (its graphs, protocol and start_first), and beam search decodes with
the settings the checkpoint records as chosen on dev, so a training log's or a model card's
figures are what it prints.

Mode C, hand-written floors: ``--floors [DIR]`` translates every instruction of a set of
buildings (default: the repository's data/floors, a dev set: for choosing levers, never for
final claims) with ``--model`` (default: the bundled model) and prints exact match (M@0) and
goal reached overall, per building and per instruction kind; ``--json FILE`` writes them, each
item's plan and the command, commit, date and model to FILE.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .common import (add_beam_args, add_data_arg, add_device_arg, add_graphs_override_args,
                     beam_settings, writable_dir)
from ...core.config import DECODERS, DEFAULT_DECODER, MASKED
from ...core.errors import NavplanError
from ...core.files import write_atomic
from ...core.provenance import git_commit, repo_path, utc_now
from ...data.dataset import SPLITS, parse_answer, read_lines

MAX_REPORTED = 50  # problems printed one a line; the rest are counted, so a bad file stays readable


def register(sub) -> None:
    p = sub.add_parser("evaluate", help="score plans: F1, M@0/1/2, ED (and goal reached)",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    files = p.add_argument_group("mode A: score a predictions file")
    files.add_argument("--gold", metavar="FILE", help="gold plans, a .answer file")
    files.add_argument("--pred", metavar="FILE",
                       help="predicted plans, one a line (node behavior ... node, or behaviors only)")
    model = p.add_argument_group("mode B: decode a split with a model and score it")
    model.add_argument("--model", metavar="CKPT", help="model checkpoint")
    model.add_argument("--split", choices=SPLITS, help="split to decode")
    add_data_arg(model)
    model.add_argument("--decoder", choices=DECODERS, default=None,
                       help=f"decoding strategy (default: {MASKED}, the checkpoint's own; with "
                            f"--floors and the bundled model, {DEFAULT_DECODER}, the default "
                            "answer: its reranker's weights are fitted for that model)")
    add_beam_args(model)
    add_graphs_override_args(model)
    model.add_argument("--out", metavar="DIR", help="directory for predictions and scores")
    add_device_arg(model)
    floors = p.add_argument_group("mode C: score a model on hand-written floors")
    floors.add_argument("--floors", metavar="DIR", nargs="?", const="",
                        help="a directory of NAME.instructions.yaml files and their maps "
                             "(default: the repository's data/floors); --model defaults to "
                             "the bundled model")
    p.add_argument("--json", metavar="FILE", nargs="?", const="-",
                   help="print the scores as JSON; with --floors, FILE gets the results")
    p.set_defaults(func=run)


def run(args) -> int:
    if args.decoder is None:
        bundled = args.floors is not None and args.model is None
        args.decoder = DEFAULT_DECODER if bundled else MASKED
    if args.floors is not None:
        if args.gold is not None or args.pred is not None or args.split is not None:
            raise NavplanError("give --floors without --gold/--pred or --split")
        return evaluate_floors(args.floors or None, args.model, decoder=args.decoder,
                               settings=beam_settings(args), results=args.json,
                               device=args.device)
    if args.json not in (None, "-"):
        raise NavplanError("--json FILE is for --floors; with --gold/--pred or --model/--split "
                           "--json prints the scores", token=args.json)
    args.json = args.json is not None
    file_mode = args.gold is not None or args.pred is not None
    model_mode = args.model is not None or args.split is not None
    if file_mode and model_mode:
        raise NavplanError("give either --gold/--pred or --model/--split, not both")
    if model_mode:
        if args.model is None or args.split is None:
            raise NavplanError("mode B needs both --model CKPT and --split NAME")
        return evaluate_model(args.model, args.split, data=args.data, decoder=args.decoder,
                              out=args.out, as_json=args.json, settings=beam_settings(args),
                              graphs=args.graphs, protocol=args.protocol,
                              force_graphs=args.force_graphs, device=args.device)
    if args.gold is None or args.pred is None:
        raise NavplanError("give --gold FILE --pred FILE (score a file) or --model CKPT "
                           "--split NAME (score a model)")
    return evaluate_files(args.gold, args.pred, as_json=args.json)


def evaluate_model(model_path: str, split: str, *, data=None, decoder: str = DEFAULT_DECODER,
                   out: str | None = None, as_json: bool = False, settings: dict | None = None,
                   graphs: str | None = None, protocol: str | None = None,
                   force_graphs: bool = False, device: str | None = None) -> int:
    """Mode B: decode ``split`` with the checkpoint on its own graphs (``graphs`` /
    ``protocol`` that contradict them need ``force_graphs``), beam ``settings`` not given being
    the checkpoint's; write ``<out>/<model>-<decoder>-<split>`` .txt (the plans) and .json
    (the scores), print the scores."""
    from ...translate.checkpoint import decode_settings, load_checkpoint
    from ...data.dataset import dataset_for
    from ...decode import DecodeSpec
    from ...core.devices import resolve_device
    from ...experiments.evaluate import evaluate_examples, write_predictions

    if split not in SPLITS:
        raise NavplanError(f"unknown split {split!r} (one of {', '.join(SPLITS)})")
    out_dir = writable_dir(out or "predictions", "--out")   # before minutes of decoding
    target = resolve_device(device)
    model, ckpt = load_checkpoint(model_path)
    model.to(target)
    spec = DecodeSpec.resolve(decoder, decode_settings(ckpt), **(settings or {}))
    dataset = dataset_for(model.config, data, graphs=graphs, protocol=protocol,
                          force=force_graphs)
    if split not in dataset.examples:
        raise NavplanError(f"split {split!r} is not in {dataset.root}")
    metrics, plans = evaluate_examples(model, dataset.examples[split], dataset.maps, spec,
                                       progress=f"{split} {spec.name}")
    name = f"{ckpt['config']['model']}-{decoder}-{split}"
    write_predictions(out_dir / f"{name}.txt", plans)
    result = {"model": str(model_path), "split": split, "decoder": decoder,
              "decoder_settings": spec.settings(), "graphs": dataset.graph_label,
              "metrics": metrics}
    write_atomic(out_dir / f"{name}.json", json.dumps(result, indent=2) + "\n")
    if as_json:
        print(json.dumps(result, indent=2))
    else:
        shown = ", ".join(f"{k} {v}" for k, v in spec.settings().items())
        print(f"{split} ({dataset.graph_label}), decoder {decoder}"
              f"{f' ({shown})' if shown else ''}: " +
              "  ".join(f"{k} {v:.2f}" for k, v in metrics.items() if k != "n") +
              f"  (n={metrics['n']})")
        print(f"predictions: {out_dir / (name + '.txt')}")
    return 0


def evaluate_floors(floors_dir: str | None, model_path: str | None, *,
                    decoder: str = DEFAULT_DECODER, settings: dict | None = None,
                    results: str | None = None, device: str | None = None) -> int:
    """Mode C: every instruction of the floors under ``floors_dir`` translated by the model;
    prints the table, and with ``results`` (a file, '-' for standard output) the JSON."""
    import hashlib

    from ...api import Navigator
    from ...experiments.floors import DEFAULT_FLOORS, evaluate_floors as run_floors, format_scores, load_floors
    from .common import writable_file

    where = Path(floors_dir) if floors_dir else DEFAULT_FLOORS
    floors = load_floors(where)              # every gold plan checked before the model loads
    if results not in (None, "-"):
        writable_file(results, "--json")
    nav = Navigator.load(model_path, device=device)
    spec = nav.decode_spec(decoder, **(settings or {}))
    result = run_floors(nav, floors, spec)
    given = {"--beam": (settings or {}).get("beam"), "--alpha": (settings or {}).get("alpha")}
    command = (["navplan", "evaluate", "--floors"] + ([floors_dir] if floors_dir else [])
               + (["--model", model_path] if model_path else []) + ["--decoder", decoder]
               + [f"{k} {v}" for k, v in given.items() if v is not None]
               + {True: ["--require-room"], False: ["--no-require-room"], None: []}[
                   (settings or {}).get("require_room")]
               + (["--device", device] if device not in (None, "cpu") else [])
               + (["--json", results] if results else []))
    out = {"command": " ".join(command), "commit": git_commit(),
           "date": utc_now(),
           "model": repo_path(nav.path),
           "model_sha256": hashlib.sha256(Path(nav.path).read_bytes()).hexdigest()
           if nav.path else None,
           "model_epoch": nav.ckpt.get("epoch"), "decoder": decoder,
           "decoder_settings": spec.settings(), "floors": repo_path(where),
           "buildings": [{"name": f.name, "map": repo_path(f.map_file),
                          "instructions": repo_path(f.file),
                          "items": len(f.items)} for f in floors],
           **result}
    if results == "-":
        print(json.dumps(out, indent=2))
        return 0
    shown = ", ".join(f"{k} {v}" for k, v in spec.settings().items())
    print(f"hand-written floors {where}: {len(floors)} buildings, {result['all']['n']} "
          f"instructions; model {nav.path}, decoder {decoder}{f' ({shown})' if shown else ''}")
    print(format_scores(result))
    if results:
        write_atomic(results, json.dumps(out, indent=2) + "\n")   # navplan.core.files: atomic
        print(f"results: {results}")
    return 0


def evaluate_files(gold_path: str, pred_path: str, *, as_json: bool = False) -> int:
    from ...experiments.metrics import plan_behaviors, score

    # Gold is ground truth: a bad gold line is fatal, not a scoring failure.
    gold = [parse_answer(l, file=gold_path, lineno=i) for i, l in
            enumerate(read_lines(Path(gold_path)), 1)]
    pred_lines = read_lines(Path(pred_path))
    if len(pred_lines) != len(gold):
        raise NavplanError(f"{pred_path} has {len(pred_lines)} lines but {gold_path} has "
                           f"{len(gold)} plans; they must be line-aligned")

    preds, nodes, problems = [], [], []
    formats = set()  # "nodes" / "behaviors" among lines that parsed and are not empty
    for i, line in enumerate(pred_lines, 1):
        try:
            b, n = plan_behaviors(line, file=pred_path, line=i)
        except NavplanError as e:
            problems.append(e)
            b, n = [], None  # scored as an empty prediction (and as not reaching the goal)
        else:
            if line.strip():
                formats.add("behaviors" if n is None else "nodes")
        preds.append(b)
        nodes.append(n)

    # Goal reached needs predicted nodes on every line; with behaviors-only lines mixed in,
    # a rate would silently count them as failures, so we report it as not computable.
    goal = None
    if formats == {"nodes"}:
        goal = [n is not None and n[-1] == g[-1] for n, g in zip(nodes, gold)]
    scores = score(preds, [g[1::2] for g in gold], goal)

    for problem in problems[:MAX_REPORTED]:
        print(f"{problem}", file=sys.stderr)
    if len(problems) > MAX_REPORTED:
        print(f"... and {len(problems) - MAX_REPORTED} more unparsable lines", file=sys.stderr)

    if as_json:
        out = {**scores, "goal": scores.get("goal"), "gold": gold_path, "pred": pred_path,
               "failed": len(problems),
               "failures": [{"line": e.line, "message": e.message, "token": e.token}
                            for e in problems]}
        print(json.dumps(out, indent=2))
    else:
        bad = (f"{len(problems)} unparsable line(s), scored as empty predictions" if problems
               else "all lines parsed")
        print(f"gold {gold_path}: {scores['n']} plans; pred {pred_path}: {bad}")
        for k in ("F1", "M@0", "M@1", "M@2"):
            print(f"{k:<5} {scores[k]:6.2f}")
        print(f"{'ED':<5} {scores['ED']:6.2f}")
        if goal is None:
            print("goal reached: not computable (predictions carry no nodes; "
                  "write plans as node behavior ... node)")
        else:
            print(f"goal reached: {scores['goal']:.2f}% (last predicted node == gold goal)")
    return 1 if problems else 0
