"""Where a translation's time and memory go, stage by stage: one instruction on one map, in
this process, with the RSS sampled every 5 ms. Each stage's line gives its wall and CPU
seconds and the RSS before it, its peak during it and after it (MB).

    python scripts/translate_memory.py MAP [--start O-1] [--instruction TEXT]

Run it under a memory cap on a shared machine (``prlimit --as=6000000000 python ...``). A
profile, not a benchmark: the sampling thread and the wrappers cost a little.
"""
from __future__ import annotations

import argparse
import functools
import resource
import threading
import time

import torch

from navplan import api
from navplan.data import batch as batch_module
from navplan.maps.mapfile import load_map
from navplan.model import decoder, encoders, translator
from navplan import decode

INSTRUCTION = "go out of the office, turn left and enter the second door on your right"


def rss_mb() -> float:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS"):
                return int(line.split()[1]) / 1024
    return 0.0


class Sampler:
    """The largest RSS since the last ``reset``, sampled on a thread of its own."""

    def __init__(self):
        self.peak = rss_mb()
        threading.Thread(target=self._run, daemon=True).start()

    def _run(self):
        while True:
            self.peak = max(self.peak, rss_mb())
            time.sleep(0.005)


def watch(sampler: Sampler, owner, name: str, label: str, depth: list) -> None:
    """Wrap ``owner.name`` to print one line per call: its seconds and memory."""
    inner = getattr(owner, name)

    @functools.wraps(inner)
    def wrapped(*args, **kwargs):
        before, outer_peak = rss_mb(), sampler.peak
        sampler.peak = before
        t0, c0 = time.perf_counter(), time.process_time()
        depth.append(label)
        try:
            return inner(*args, **kwargs)
        finally:
            depth.pop()
            peak = sampler.peak
            print(f"{'  ' * len(depth)}{label}: {time.perf_counter() - t0:.2f} s, "
                  f"{time.process_time() - c0:.2f} s CPU; RSS {before:.0f} MB before, "
                  f"{peak:.0f} peak, {rss_mb():.0f} after", flush=True)
            sampler.peak = max(outer_peak, peak)
    setattr(owner, name, wrapped)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("map")
    ap.add_argument("--start", default="O-1")
    ap.add_argument("--instruction", default=INSTRUCTION)
    args = ap.parse_args()
    torch.set_num_threads(1)
    sampler, depth = Sampler(), []
    for owner, name, label in (
            (api.Navigator, "prepare", "prepare (the request checked)"),
            (batch_module, "make_batch", "make_batch (the map's index tensors)"),
            (translator.Translator, "encode", "encode"),
            (encoders.GraphEncoder, "forward", "graph encoder"),
            (encoders.GraphEncoder, "run_long", "graph encoder, a chunk at a time"),
            (translator.Translator, "_context", "fusion"),
            (decoder.Decoder, "prepare", "decoder.prepare (C transposed)"),
            (decode, "decode", "decode"),
            (api.Navigator, "_run_batch", "the whole translation")):
        watch(sampler, owner, name, label, depth)
    nav = api.Navigator.load(threads=1)
    t0, c0, before = time.perf_counter(), time.process_time(), rss_mb()
    m = load_map(args.map)
    print(f"load_map: {time.perf_counter() - t0:.2f} s, {time.process_time() - c0:.2f} s CPU; "
          f"RSS {before:.0f} MB before, {rss_mb():.0f} after", flush=True)
    # the fusion runs once a chunk on a big map: one line each would flood the output
    translator.Translator._context = translator.Translator._context.__wrapped__ \
        if len(m.triplets) > translator.CONTEXT_CHUNK else translator.Translator._context
    r = nav.translate(args.instruction, m, args.start)
    print(f"plan: {' '.join(r.behaviors)} (confidence {r.confidence:.6f}); peak RSS "
          f"{resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
