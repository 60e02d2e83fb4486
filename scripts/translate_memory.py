"""Where a translation's time and memory go, stage by stage: one instruction on one map, in
this process, with the RSS sampled every 5 ms. Each stage's line gives its wall and CPU
seconds and the RSS before it, its peak during it and after it (MB).

    python scripts/translate_memory.py MAP [--start O-1] [--instruction TEXT] [--json FILE]
    python scripts/translate_memory.py --big-rooms 100000 ...   # scripts/big_maps.py's map

Run it under a memory cap on a shared machine (``prlimit --as=6000000000 python ...``). A
profile, not a benchmark: the sampling thread and the wrappers cost a little.
"""
from __future__ import annotations

import argparse
import datetime as dt
import functools
import json
import os
import resource
import tempfile
import threading
import time

import torch

from navplan import api
from navplan import decode
from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, machine_info
from navplan.data import batch as batch_module
from navplan.maps.big import big_layout_yaml
from navplan.maps.mapfile import load_map
from navplan.model import decoder, encoders, translator

INSTRUCTION = "go out of the office, turn left and enter the second door on your right"
LINES: list[str] = []


def say(line: str) -> None:
    print(line, flush=True)
    LINES.append(line)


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
            say(f"{'  ' * len(depth)}{label}: {time.perf_counter() - t0:.2f} s, "
                f"{time.process_time() - c0:.2f} s CPU; RSS {before:.0f} MB before, "
                f"{peak:.0f} peak, {rss_mb():.0f} after")
            sampler.peak = max(outer_peak, peak)
    setattr(owner, name, wrapped)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("map", nargs="?", help="a map file (or --big-rooms)")
    ap.add_argument("--big-rooms", type=int, metavar="N",
                    help="navplan.maps.big's layout map of N rooms, as scripts/big_maps.py")
    ap.add_argument("--start", default="O-1")
    ap.add_argument("--instruction", default=INSTRUCTION)
    ap.add_argument("--json", metavar="FILE", help="also write the lines, with how they were "
                                                   "made, to FILE")
    args = ap.parse_args()
    if (args.map is None) == (args.big_rooms is None):
        ap.error("give a map file or --big-rooms N")
    if args.big_rooms is not None:
        args.map = os.path.join(tempfile.mkdtemp(), f"big-{args.big_rooms}.yaml")
        with open(args.map, "w") as f:
            f.write(big_layout_yaml(args.big_rooms))
    load_before = round(os.getloadavg()[0], 2)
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
    say(f"load_map: {time.perf_counter() - t0:.2f} s, {time.process_time() - c0:.2f} s CPU; "
        f"RSS {before:.0f} MB before, {rss_mb():.0f} after")
    # the fusion runs once a chunk on a big map: one line each would flood the output
    translator.Translator._context = translator.Translator._context.__wrapped__ \
        if len(m.triplets) > translator.CONTEXT_CHUNK else translator.Translator._context
    r = nav.translate(args.instruction, m, args.start)
    say(f"plan: {' '.join(r.behaviors)} (confidence {r.confidence:.6f}); peak RSS "
        f"{resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")
    if args.json:
        write_atomic(args.json, json.dumps({
            "command": command_line(), "commit": git_commit(),
            "date": dt.datetime.now().isoformat(timespec="seconds"), "machine": machine_info(),
            "load_avg_1min_before": load_before,
            "map": f"big_layout_yaml({args.big_rooms})" if args.big_rooms else args.map,
            "triplets": len(m.triplets),
            "instruction": args.instruction, "start": args.start, "lines": LINES},
            indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
