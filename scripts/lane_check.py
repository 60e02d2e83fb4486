#!/usr/bin/env python
"""The big-map lane of `navplan serve`, measured: the latency of small requests (the example
floor, registered) alone, then while big inline maps are being checked and decoded.

    python scripts/lane_check.py                       # the bundled model, its own server
    python scripts/lane_check.py --model tiny.pt --big 10 --rooms 2000 --small 150

Prints each phase's median and p90 and their ratio (the service's promise: within 2x).
Only a server it starts itself, on loopback.
"""
from __future__ import annotations

import argparse
import asyncio
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "scripts"))
from conftest import big_layout  # noqa: E402
from load_check import EXAMPLES, free_port, load_examples, wait_ready  # noqa: E402


async def small_phase(client, url, examples, n: int, clients: int) -> list[float]:
    latencies: list[float] = []
    todo = list(range(n))

    async def worker():
        while todo:
            k = todo.pop()
            start, text = examples[k % len(examples)]
            t = time.monotonic()
            r = await client.post(url + "/translate", json={"instruction": text, "start": start,
                                                             "map": "floor"})
            assert r.status_code == 200, r.text
            latencies.append(time.monotonic() - t)
    await asyncio.gather(*(worker() for _ in range(clients)))
    return latencies


def summary(xs: list[float]) -> str:
    q = statistics.quantiles(xs, n=10)
    return f"median {statistics.median(xs):.3f} s, p90 {q[8]:.3f} s ({len(xs)} requests)"


async def run(args) -> int:
    import httpx
    port = free_port()
    cmd = [sys.executable, "-m", "navplan.apps.cli", "serve", "--port", str(port), "--host",
           "127.0.0.1", "--threads", str(args.threads), "--map", f"floor={EXAMPLES / 'floor.json'}"]
    if args.model:
        cmd += ["--model", args.model]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    url = f"http://127.0.0.1:{port}"
    examples = load_examples()
    big = big_layout(args.rooms)
    try:
        async with httpx.AsyncClient(timeout=600) as client:
            await wait_ready(client, url, proc, timeout=300)
            await asyncio.sleep(args.settle)   # the large lane's process loads its model
            await small_phase(client, url, examples, 20, args.clients)      # warm up
            alone = await small_phase(client, url, examples, args.small, args.clients)
            t0 = time.monotonic()
            bigs = [asyncio.ensure_future(client.post(url + "/translate", json={
                "instruction": "go out of the office and turn left", "start": "O-1",
                "map": big})) for _ in range(args.big)]
            await asyncio.sleep(0.5)          # the big ones have arrived and are being worked on
            beside = await small_phase(client, url, examples, args.small, args.clients)
            small_done = time.monotonic() - t0
            codes = [r.status_code for r in await asyncio.gather(*bigs)]
            big_done = time.monotonic() - t0
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
    ratio = statistics.median(beside) / statistics.median(alone)
    print(f"small requests alone:  {summary(alone)}")
    print(f"beside {args.big} inline {args.rooms}-room maps: {summary(beside)} "
          f"(all done {small_done:.1f} s in; the big ones {big_done:.1f} s, HTTP {set(codes)})")
    print(json.dumps({"alone_median_s": round(statistics.median(alone), 4),
                      "beside_median_s": round(statistics.median(beside), 4),
                      "ratio": round(ratio, 2), "big_s": round(big_done, 1)}))
    return 0 if ratio <= 2 else 1


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--model", help="checkpoint (default: the bundled model)")
    p.add_argument("--big", type=int, default=10, help="inline big-map requests")
    p.add_argument("--rooms", type=int, default=2000, help="rooms of each big map")
    p.add_argument("--small", type=int, default=150, help="small requests in each phase")
    p.add_argument("--clients", type=int, default=10, help="small requests in flight at once")
    p.add_argument("--threads", type=int, default=1, help="torch threads of the server")
    p.add_argument("--settle", type=float, default=15,
                   help="seconds to wait once the server answers, before measuring")
    sys.exit(asyncio.run(run(p.parse_args())))


if __name__ == "__main__":
    main()
