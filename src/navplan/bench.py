"""Speed and scale: how fast training and translation run on this machine, and how far the
training step is from the machine's matmul peak.

- :func:`bench_train` times N optimizer steps on the real bucketed batches of epoch 1 (batch
  256 by default: the first N batches of the shuffled order, so a mix of map sizes), after one
  untimed warm-up step, and extrapolates seconds per epoch from examples/s. It also counts the
  floating-point work of those steps (forward + backward) with
  ``torch.utils.flop_counter.FlopCounterMode`` in a separate, untimed pass, and reports the
  achieved GFLOP/s beside a measured float32 matmul peak.
- :func:`bench_translate` times single-instruction translation (tokens -> batch -> masked greedy
  plan, under ``torch.inference_mode``) on real test examples, p50/p99, and batched throughput
  over the whole split.

FlopCounterMode counts matrix products only (mm/addmm/bmm/baddbmm, and what GRUs and linear
layers decompose into): element-wise work (GRU gates, softmax, dropout, Adam) is not counted, so
the achieved GFLOP/s is the matmul work the step does divided by its wall time.

Timings on a loaded machine are not clean: every report carries the load average seen before
the run, and warns when other processes were busy.
"""
from __future__ import annotations

import os
import platform
import statistics
import time

import torch

from .config import Config
from .data.batch import make_batch
from .data.dataset import Dataset, example_graph
from .train import DistInfo, batch_items, bucketed_batches, build_vocabs, new_model, train_step


# ------------------------------------------------------------------------------ machine

def machine_info() -> dict:
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        usable = os.cpu_count()
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    return {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(),
            "usable_cores": usable, "torch_threads": torch.get_num_threads(),
            "torch": torch.__version__, "python": platform.python_version(),
            "load_avg_1min": round(load[0], 2)}


def load_warning(info: dict) -> str | None:
    """A line to print when other processes were using the CPUs as the benchmark started."""
    load, cores = info["load_avg_1min"], info["usable_cores"] or 1
    if load == load and load >= 0.25 * cores:   # (load == load: not NaN)
        return (f"WARNING: load average {load} on {cores} cores before the run: other processes "
                "are using the CPUs, so these timings are disturbed (slower, noisier)")
    return None


def matmul_peak(n: int = 1024, seconds: float = 1.0) -> float:
    """Measured float32 matmul GFLOP/s of this machine at torch's current thread count (the
    best of several timed rounds of an n x n product: 2 n^3 floating-point operations each)."""
    a, b = torch.randn(n, n), torch.randn(n, n)
    out = torch.empty(n, n)
    torch.mm(a, b, out=out)                      # warm-up
    best, deadline = 0.0, time.perf_counter() + seconds
    while True:
        reps = 4
        t0 = time.perf_counter()
        for _ in range(reps):
            torch.mm(a, b, out=out)
        dt = time.perf_counter() - t0
        best = max(best, 2 * n ** 3 * reps / dt / 1e9)
        if time.perf_counter() > deadline:
            return best


def count_step_flops(model, batch) -> int:
    """Floating-point operations of one training step's forward + backward on ``batch``."""
    from torch.utils.flop_counter import FlopCounterMode
    model.train()
    model.zero_grad(set_to_none=True)
    with FlopCounterMode(display=False) as counter:
        logits = model(batch)
        loss = torch.nn.functional.cross_entropy(logits.reshape(-1, logits.shape[-1]),
                                                 batch.targets.reshape(-1), ignore_index=0,
                                                 reduction="sum")
        loss.backward()
    model.zero_grad(set_to_none=True)
    return int(counter.get_total_flops())


def _set_threads(threads: int | None) -> None:
    if threads:
        torch.set_num_threads(threads)


# -------------------------------------------------------------------------------- train

def bench_train(dataset: Dataset, config: Config, steps: int = 5, *, count_flops: bool = True,
                warmup: int = 1) -> dict:
    """Time ``steps`` training steps of ``config.model`` on the real bucketed batches."""
    _set_threads(config.threads)
    train_ex = dataset.examples["train"]
    maps = dataset.maps
    vocabs = build_vocabs(dataset)
    model = new_model(config, vocabs, quiet=True)
    optimizer = torch.optim.Adam(model.parameters(), lr=config.lr)
    all_batches = bucketed_batches(train_ex, maps, config.batch_size, config.seed, epoch=1)
    chosen = all_batches[:warmup + steps]
    if len(chosen) <= warmup:
        raise ValueError(f"only {len(all_batches)} batches; need more than {warmup}")
    cache: dict = {}
    single = DistInfo()
    step_s, batch_s, n_examples, flops = [], [], [], []
    for i, idx in enumerate(chosen):
        t0 = time.perf_counter()
        batch = make_batch(batch_items(train_ex, maps, idx), vocabs, cache)
        t1 = time.perf_counter()
        tokens = sum(len(train_ex[j].behaviors) + 1 for j in idx)
        train_step(model, model, optimizer, batch, config, single, tokens)
        t2 = time.perf_counter()
        if i < warmup:
            continue
        batch_s.append(t1 - t0)
        step_s.append(t2 - t0)
        n_examples.append(len(idx))
        if count_flops:  # untimed: the counter's bookkeeping would distort the step's time
            flops.append(count_step_flops(model, batch))
    total = sum(step_s)
    ex_per_s = sum(n_examples) / total
    result = {
        "model": config.model, "steps": len(step_s), "batch_size": config.batch_size,
        "examples": sum(n_examples), "batches_per_epoch": len(all_batches),
        "train_examples": len(train_ex),
        "seconds_per_step_mean": total / len(step_s),
        "seconds_per_step_median": statistics.median(step_s),
        "make_batch_share": sum(batch_s) / total,
        "examples_per_s": ex_per_s,
        "seconds_per_epoch": len(train_ex) / ex_per_s,
        "params": sum(p.numel() for p in model.parameters() if p.requires_grad),
    }
    if flops:
        result["gflop_per_step_fwd_bwd"] = sum(flops) / len(flops) / 1e9
        # achieved: counted fwd+bwd work over the whole step's wall time (batching and the
        # optimizer included, as training pays for them)
        result["achieved_gflops"] = sum(flops) / total / 1e9
    return result


# ---------------------------------------------------------------------------- translate

def percentile(xs: list[float], q: float) -> float:
    """Linear-interpolated percentile, q in [0, 100]."""
    s = sorted(xs)
    if len(s) == 1:
        return s[0]
    pos = (len(s) - 1) * q / 100
    lo = int(pos)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (pos - lo)


def bench_translate(dataset: Dataset, model, *, split: str = "test", n_single: int = 200,
                    batch_size: int = 256, warmup: int = 5) -> dict:
    """Single-instruction latency (p50/p99) and batched throughput of masked greedy decoding."""
    from .decode.greedy import greedy_decode
    from .evaluate import predict
    model.eval()
    examples = dataset.examples[split]
    maps = dataset.maps
    cache: dict = {}
    graph_cache: dict = {}  # per-map graph encodings, as the Navigator and the service keep them
    singles = examples[:n_single]

    def translate_one(ex):
        batch = make_batch([(ex.tokens, example_graph(ex, maps), ex.start, None)], model.vocabs,
                           cache)
        greedy_decode(model, batch, masked=True,
                      memory=model.encode(batch, graph_cache=graph_cache))

    with torch.inference_mode():
        for ex in singles[:warmup]:
            translate_one(ex)
    latencies = []
    for ex in singles:
        t0 = time.perf_counter()
        with torch.inference_mode():
            translate_one(ex)
        latencies.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    plans = predict(model, examples, maps, "masked", batch_size=batch_size, cache=cache)
    batched_s = time.perf_counter() - t0
    return {
        "split": split, "decoder": "masked greedy", "single_n": len(latencies),
        "graph_cache": "per-map graph encodings cached across single requests (as the service)",
        "latency_ms_p50": percentile(latencies, 50) * 1e3,
        "latency_ms_p99": percentile(latencies, 99) * 1e3,
        "latency_ms_mean": statistics.fmean(latencies) * 1e3,
        "single_instructions_per_s": len(latencies) / sum(latencies),
        "batched_n": len(examples), "batch_size": batch_size, "batched_seconds": batched_s,
        "batched_instructions_per_s": len(examples) / batched_s,
        # decoding time grows with plan length: an untrained model's plans may be longer
        "mean_plan_length": statistics.fmean(len(p.behaviors) for p in plans),
    }
