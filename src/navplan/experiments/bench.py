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
  over the whole split; and, interleaved with it, the answer a user gets (the Navigator's
  default decoder with its alternatives and confidence).

FlopCounterMode counts matrix products only (mm/addmm/bmm/baddbmm, and what GRUs and linear
layers decompose into): element-wise work (GRU gates, softmax, dropout, Adam) is not counted, so
the achieved GFLOP/s is the matmul work the step does divided by its wall time.

Timings on a loaded machine are not clean: every report carries the load average seen before
the run, and warns when other processes were busy.
"""
from __future__ import annotations

import statistics
import time

import numpy as np
import torch
from torch.profiler import ProfilerActivity, profile
from torch.utils.flop_counter import FlopCounterMode

from .evaluate import predict
from .train import DistInfo, batch_items, bucketed_batches, train_step
from ..core.cache import IdentityCache
from ..core.config import DEFAULT_DECODER, MASKED, Config
from ..data.batch import example_items, make_batch
from ..data.dataset import Dataset
from ..decode import DecodeSpec, decode, encode
from ..model.factory import build_vocabs, new_model


# ------------------------------------------------------------------------------ machine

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

def _training_setup(dataset: Dataset, config: Config):
    """What a timed training step needs, as training makes it: the threads set, the train
    split and its maps, the vocabularies, a new model, its optimizer and epoch 1's batches."""
    _set_threads(config.threads)
    train_ex, maps = dataset.examples["train"], dataset.maps
    vocabs = build_vocabs(dataset, config)
    model = new_model(config, vocabs, quiet=True)
    optimizer = torch.optim.Adam(model.parameters(), lr=config.lr)
    batches = bucketed_batches(train_ex, maps, config.batch_size, config.seed, epoch=1)
    return train_ex, maps, vocabs, model, optimizer, batches


def bench_train(dataset: Dataset, config: Config, steps: int = 5, *, count_flops: bool = True,
                warmup: int = 1) -> dict:
    """Time ``steps`` training steps of ``config.model`` on the real bucketed batches."""
    train_ex, maps, vocabs, model, optimizer, all_batches = _training_setup(dataset, config)
    chosen = all_batches[:warmup + steps]
    if len(chosen) <= warmup:
        raise ValueError(f"only {len(all_batches)} batches; need more than {warmup}")
    cache = IdentityCache()
    single = DistInfo()
    step_s: list[float] = []
    batch_s: list[float] = []
    n_examples: list[int] = []
    flops: list[int] = []
    for i, idx in enumerate(chosen):
        t0 = time.perf_counter()
        batch = make_batch(batch_items(train_ex, maps, idx), vocabs, cache)
        t1 = time.perf_counter()
        tokens = sum(len(train_ex[j].behaviors) + 1 for j in idx)
        train_step(model, model, optimizer, batch, config, single, tokens)
        if i < warmup:
            continue
        step_s.append(time.perf_counter() - t0)     # batching included, as training pays it
        batch_s.append(t1 - t0)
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
        "examples_per_s": ex_per_s, "seconds_per_epoch": len(train_ex) / ex_per_s,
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
    """Linear-interpolated percentile (numpy's default), q in [0, 100]."""
    if len(xs) == 0:
        raise ValueError("a percentile of no timings: nothing was measured")
    return float(np.percentile(xs, q))


class _Translating:
    """What :func:`bench_translate` times, per model: its plan (masked greedy, with its own
    batch and graph-encoding caches, as the service keeps them), the answer a user gets (a
    :class:`~navplan.api.Navigator`) and the same answer by the separate passes the one
    decode loop replaced (greedy, beam, then the teacher-forced read-back:
    ``Navigator.one_pass`` off)."""

    def __init__(self, models: list, ckpts: tuple, maps):
        from ..api import Navigator      # the serving layer: only where its answer is timed
        self.models, self.maps, self.spec = models, maps, DecodeSpec(MASKED)
        self.navs = [Navigator(m, c) for m, c in zip(models, ckpts)]
        self.separate = [nav.fork() for nav in self.navs]
        for nav in self.separate:
            nav.one_pass = False
        for m in models:
            m.eval()
        self.caches = [IdentityCache() for _ in models]
        # per-map graph encodings, as the Navigator and the service keep them
        self.graph_caches = [IdentityCache() for _ in models]

    def plan(self, k: int, ex) -> None:
        m = self.models[k]
        batch = make_batch(example_items([ex], self.maps), m.vocabs, self.caches[k])
        decode(m, batch, self.spec, memory=encode(m, batch, self.graph_caches[k]))

    def answer(self, k: int, ex, separate: bool = False) -> None:
        (item,) = example_items([ex], self.maps)
        nav = (self.separate if separate else self.navs)[k]
        nav.run([nav.prepare(" ".join(item.tokens), item.map, item.start)])

    def warm_up(self, examples) -> None:
        with torch.inference_mode():
            for ex in examples:
                for k in range(len(self.models)):
                    self.plan(k, ex)
                    self.answer(k, ex)
                    self.answer(k, ex, separate=True)

    def time_singles(self, examples) -> list[dict[str, list[float]]]:
        """Per model, the seconds of each instruction's plan (wall and CPU), answer (wall and
        CPU) and separate-passes answer (wall), the models taking turns instruction by
        instruction."""
        times: list[dict[str, list[float]]] = [
            {"wall": [], "cpu": [], "answer_wall": [], "answer_cpu": [], "separate_wall": []}
            for _ in self.models]
        for ex in examples:
            for k, t in enumerate(times):
                t0, c0 = time.perf_counter(), time.process_time()
                with torch.inference_mode():
                    self.plan(k, ex)
                t["wall"].append(time.perf_counter() - t0)
                t["cpu"].append(time.process_time() - c0)
                t0, c0 = time.perf_counter(), time.process_time()
                self.answer(k, ex)
                t["answer_wall"].append(time.perf_counter() - t0)
                t["answer_cpu"].append(time.process_time() - c0)
                t0 = time.perf_counter()
                self.answer(k, ex, separate=True)
                t["separate_wall"].append(time.perf_counter() - t0)
        return times

    def time_batched(self, examples, batch_size: int, rounds: int) -> tuple[list, list]:
        """Per model, the best (wall, CPU) seconds of ``rounds`` predictions of every example
        in batches, the models taking turns round by round; and each model's last plans."""
        batched: list[list[tuple[float, float]]] = [[] for _ in self.models]
        plans: list = [None] * len(self.models)
        for _ in range(rounds):
            for k, m in enumerate(self.models):
                t0, c0 = time.perf_counter(), time.process_time()
                plans[k] = predict(m, examples, self.maps, self.spec, batch_size=batch_size,
                                   cache=self.caches[k])
                batched[k].append((time.perf_counter() - t0, time.process_time() - c0))
        return [min(b) for b in batched], plans


def _translate_figures(split: str, t: dict[str, list[float]], best: tuple[float, float],
                       plans, n_batched: int, batch_size: int) -> dict:
    """One model's figures of :func:`bench_translate` from its timings ``t``
    (:meth:`_Translating.time_singles`) and its best batched (wall, CPU) seconds."""
    wall = t["wall"]
    batched_s, batched_cpu = best
    return {
        "split": split, "decoder": "masked greedy", "single_n": len(wall),
        "graph_cache": "per-map graph encodings cached across single requests (as the "
                       "service)",
        "latency_ms_p50": percentile(wall, 50) * 1e3,
        "latency_ms_p99": percentile(wall, 99) * 1e3,
        "latency_ms_mean": statistics.fmean(wall) * 1e3,
        "cpu_ms_p50": percentile(t["cpu"], 50) * 1e3,
        "single_instructions_per_s": len(wall) / sum(wall),
        # the answer every interface returns: the default decoder, alternatives,
        # confidence, the plan in words and its poses
        "answer_decoder": DEFAULT_DECODER,
        "answer_latency_ms_p50": percentile(t["answer_wall"], 50) * 1e3,
        "answer_latency_ms_p99": percentile(t["answer_wall"], 99) * 1e3,
        "answer_cpu_ms_p50": percentile(t["answer_cpu"], 50) * 1e3,
        # the same answer by the separate passes it replaced, interleaved with it
        "answer_separate_passes_latency_ms_p50": percentile(t["separate_wall"], 50) * 1e3,
        "answer_separate_passes_latency_ms_p99": percentile(t["separate_wall"], 99) * 1e3,
        "batched_n": n_batched, "batch_size": batch_size, "batched_seconds": batched_s,
        "batched_cpu_seconds": batched_cpu,
        "batched_instructions_per_s": n_batched / batched_s,
        # decoding time grows with plan length: an untrained model's plans may be longer
        "mean_plan_length": statistics.fmean(len(p.behaviors) for p in plans),
    }


# the figures whose ratio (this model's over the other's) bench_translate reports with --against
RATIO_FIGURES = ("latency_ms_p50", "cpu_ms_p50", "batched_seconds", "batched_cpu_seconds",
                 "answer_latency_ms_p50", "answer_cpu_ms_p50")


def bench_translate(dataset: Dataset, model, *, split: str = "test", n_single: int = 200,
                    batch_size: int = 256, warmup: int = 5, against=None,
                    rounds: int = 2, ckpt: dict | None = None,
                    against_ckpt: dict | None = None) -> dict:
    """Single-instruction latency (p50/p99) and batched throughput of the model's plan (masked
    greedy), and beside it, interleaved instruction by instruction, the latency of the answer a
    user gets (:class:`~navplan.api.Navigator`'s default decoder, with its alternatives and
    confidence; ``ckpt``: the checkpoint's record, for its calibration and beam settings), in
    wall time and in the process's CPU time (which a busy machine disturbs less).
    ``against``: a second model timed in the same run, interleaved with the first instruction
    by instruction and batch by batch, so both meet the same machine; the result then has its
    figures under ``against`` and their ratios under ``ratio`` (this model's time over the
    other's). Batched figures are the best of ``rounds``."""
    models = [model] if against is None else [model, against]
    run = _Translating(models, (ckpt, against_ckpt), dataset.maps)
    examples = dataset.examples[split]
    singles = examples[:n_single]
    run.warm_up(singles[:warmup])
    times = run.time_singles(singles)
    best, plans = run.time_batched(examples, batch_size, rounds)
    results = [_translate_figures(split, times[k], best[k], plans[k], len(examples), batch_size)
               for k in range(len(models))]
    out = results[0]
    if against is not None:
        other = results[1]
        out["against"] = other
        out["ratio"] = {key: out[key] / other[key] for key in RATIO_FIGURES}
    return out


# ------------------------------------------------------------------------------ profile

class _Timeline:
    """Named timestamps of one training step, from perf_counter; the time between a mark and the
    one before it is charged to the part the mark names."""

    def __init__(self):
        self.t0 = time.perf_counter()
        self.marks: list[tuple[str, float]] = []

    def __call__(self, name: str) -> None:
        self.marks.append((name, time.perf_counter()))

    def intervals(self) -> dict[str, float]:
        out: dict[str, float] = {}
        prev = self.t0
        for name, t in self.marks:
            out[name] = out.get(name, 0.0) + t - prev
            prev = t
        return out


def _install_probes(model, timeline: _Timeline) -> list:
    """Forward hooks that mark where each part of the forward pass ends, and tensor hooks that
    mark when the backward pass has delivered the gradient of a part's output and input.

    The autograd engine runs a CPU graph on the calling thread, newest node first, so the time
    between the gradient reaching a part's output and reaching its input is that part's
    backward. Every mark charges the time since the previous one; the decoder and fusion
    boundaries come from tensor hooks on the context C and the encoders' outputs."""
    handles = []

    def grad_mark(tensor, name):
        if tensor.requires_grad:
            tensor.register_hook(lambda g: timeline(name))

    def around(module, before, after, out_grad=None, in_grad=None):
        def pre(mod, args):
            timeline(before)
            if in_grad:
                grad_mark(args[0], in_grad)

        def post(mod, args, output):
            timeline(after)
            if out_grad:
                grad_mark(output[0] if isinstance(output, tuple) else output, out_grad)
        handles.append(module.register_forward_pre_hook(pre))
        handles.append(module.register_forward_hook(post))

    around(model.instruction_encoder, "fwd: batch to model, masks", "fwd: instruction embedding, dropout")
    around(model.instruction_encoder.gru, "fwd: instruction embedding, dropout",
           "fwd: instruction Bi-GRU", out_grad="bwd: fusion, FC, dropout (to U)",
           in_grad="bwd: instruction Bi-GRU")
    around(model.graph_encoder, "fwd: masks, dropout", "fwd: graph embedding, dropout")
    around(model.graph_encoder.gru, "fwd: graph embedding, dropout", "fwd: graph Bi-GRU",
           out_grad="bwd: fusion, FC, dropout (to G)", in_grad="bwd: graph Bi-GRU")
    around(model.fusion, "fwd: masks, dropout", "fwd: fusion (attention)")
    real_encode = model.encode

    def encode(batch, graph_cache=None):
        memory = real_encode(batch, graph_cache)
        timeline("fwd: FC, initial state")
        grad_mark(memory.context, "bwd: decoder")
        return memory
    model.encode = encode
    real_forward = model.forward

    def forward(batch):
        logits = real_forward(batch)
        timeline("fwd: decoder")
        grad_mark(logits, "bwd: loss")
        return logits
    model.forward = forward

    def remove():
        for h in handles:
            h.remove()
        del model.encode, model.forward
    return [remove]


# The rows of the printed profile, in step order: the timeline's marks fold into these parts.
PROFILE_PARTS = [
    ("batching (make_batch)", ("batching",)),
    ("instruction embedding + dropout, fwd", ("fwd: instruction embedding, dropout",)),
    ("instruction Bi-GRU, fwd", ("fwd: instruction Bi-GRU",)),
    ("graph embedding + dropout, fwd", ("fwd: graph embedding, dropout",)),
    ("graph Bi-GRU, fwd", ("fwd: graph Bi-GRU",)),
    ("fusion (attention), fwd", ("fwd: fusion (attention)",)),
    ("FC, masks, initial state, fwd", ("fwd: FC, initial state", "fwd: masks, dropout",
                                       "fwd: batch to model, masks")),
    ("decoder (teacher-forced), fwd", ("fwd: decoder", "forward")),
    ("loss + zero_grad", ("loss",)),
    ("loss + output layer, bwd", ("bwd: loss",)),
    ("decoder, bwd", ("bwd: decoder",)),
    ("fusion + FC + dropout, bwd", ("bwd: fusion, FC, dropout (to G)",
                                    "bwd: fusion, FC, dropout (to U)")),
    ("graph Bi-GRU, bwd", ("bwd: graph Bi-GRU",)),
    ("instruction Bi-GRU, bwd", ("bwd: instruction Bi-GRU",)),
    ("embeddings, bwd (and the rest of backward)", ("backward",)),
    ("gradient clipping", ("clip",)),
    ("optimizer (Adam)", ("optimizer",)),
]


def profile_train(dataset: Dataset, config: Config, steps: int = 5, *, warmup: int = 1,
                  ops: bool = True) -> dict:
    """Where a training step's time goes: mean seconds per step of each part of
    :data:`PROFILE_PARTS`, timed with perf_counter marks on the real batches of epoch 1 (the
    same batches as :func:`bench_train`), plus, from one extra step under ``torch.profiler``,
    how much of the step ran inside ATen kernels and how many operators it dispatched (the
    rest is Python and autograd bookkeeping)."""
    train_ex, maps, vocabs, model, optimizer, chosen = _training_setup(dataset, config)
    chosen = chosen[:warmup + steps + (1 if ops else 0)]
    cache = IdentityCache()
    totals: dict[str, float] = {}
    walls, n_examples = [], []
    unclaimed = 0.0
    kernel_share = n_ops = None
    for i, idx in enumerate(chosen):
        timeline = _Timeline()
        batch = make_batch(batch_items(train_ex, maps, idx), vocabs, cache)
        timeline("batching")
        tokens = sum(len(train_ex[j].behaviors) + 1 for j in idx)
        if i < warmup:
            train_step(model, model, optimizer, batch, config, DistInfo(), tokens)
            continue
        if i == len(chosen) - 1 and ops:
            kernel_share, n_ops = _kernel_share(model, optimizer, batch, config, tokens)
            continue
        remove = _install_probes(model, timeline)
        try:
            train_step(model, model, optimizer, batch, config, DistInfo(), tokens, mark=timeline)
        finally:
            for r in remove:
                r()
        walls.append(timeline.marks[-1][1] - timeline.t0)
        n_examples.append(len(idx))
        for name, dt in timeline.intervals().items():
            part = next((p for p, names in PROFILE_PARTS if name in names), None)
            if part is None:
                unclaimed += dt
            else:
                totals[part] = totals.get(part, 0.0) + dt
    n = len(walls)
    parts = {p: totals.get(p, 0.0) / n for p, _ in PROFILE_PARTS}
    if unclaimed:
        parts["other"] = unclaimed / n
    wall = sum(walls) / n
    return {"model": config.model, "steps": n, "batch_size": config.batch_size,
            "seconds_per_step": wall, "parts_seconds": parts,
            "examples_per_s": sum(n_examples) / sum(walls),
            "seconds_per_epoch": len(train_ex) * sum(walls) / sum(n_examples),
            "kernel_share": kernel_share, "ops_per_step": n_ops}


def _kernel_share(model, optimizer, batch, config, tokens) -> tuple[float, int]:
    """(share of one step's wall time spent inside ATen operators, operators dispatched), from
    ``torch.profiler``: the outermost ATen operators only (wherever they sit: under Python,
    under an autograd node, inside a custom Function), so nested calls count once."""
    t0 = time.perf_counter()
    with profile(activities=[ProfilerActivity.CPU]) as prof:
        train_step(model, model, optimizer, batch, config, DistInfo(), tokens)
    wall_us = (time.perf_counter() - t0) * 1e6
    inside, n_ops = 0.0, 0
    for e in prof.events():
        if not e.name.startswith("aten::"):
            continue
        n_ops += 1
        parent = e.cpu_parent
        while parent is not None and not parent.name.startswith("aten::"):
            parent = parent.cpu_parent
        if parent is None:
            inside += e.time_range.elapsed_us()
    return min(1.0, inside / wall_us), n_ops
