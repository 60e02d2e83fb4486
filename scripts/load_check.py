#!/usr/bin/env python
"""Load check for `navplan serve`: many concurrent clients on loopback, bounded in requests and
time; prints errors, latency p50/p99 and requests/s.

    python scripts/load_check.py --model /tmp/tiny/best.pt            # starts its own server
    python scripts/load_check.py --url http://127.0.0.1:8000 --map-name floor

Only loopback addresses are accepted: this is a check of our own server, not a load tool.
"""
from __future__ import annotations

import argparse
import asyncio
import json
import random
import statistics
import subprocess
import sys
import time
from pathlib import Path
from urllib.parse import urlparse

from local_server import free_port

from navplan.apps.instructions import read_examples

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "src" / "navplan" / "examples"


def load_examples() -> list[tuple[str, str]]:
    """(start, instruction) of the bundled examples, read as `navplan demo` reads them."""
    return [(start, text) for _, start, text in read_examples()]


def start_server(model: str, port: int, threads: int):
    cmd = [sys.executable, "-m", "navplan.apps.cli", "serve", "--model", model, "--port",
           str(port), "--host", "127.0.0.1", "--threads", str(threads),
           "--map", f"floor={EXAMPLES / 'floor.json'}"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    return proc


async def wait_ready(client, url, proc, timeout=60):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if proc is not None and proc.poll() is not None:
            raise SystemExit("server exited: " + proc.stderr.read().decode()[-2000:])
        try:
            r = await client.get(url + "/healthz")
            if r.status_code == 200:
                return
        except Exception:
            pass
        await asyncio.sleep(0.2)
    raise SystemExit("server did not become ready")


async def run(args):
    import httpx
    proc = None
    if args.url:
        host = urlparse(args.url).hostname
        if host not in ("127.0.0.1", "localhost", "::1"):
            raise SystemExit("load_check only talks to a server on loopback")
        url = args.url.rstrip("/")
    else:
        port = free_port()
        proc = start_server(args.model, port, args.threads)
        url = f"http://127.0.0.1:{port}"
    examples = load_examples()
    inline = json.loads((EXAMPLES / "floor.json").read_text())
    latencies: list[float] = []
    errors: dict[str, int] = {}
    sent = 0
    limits = httpx.Limits(max_connections=args.clients, max_keepalive_connections=args.clients)
    try:
        async with httpx.AsyncClient(limits=limits, timeout=args.timeout) as client:
            await wait_ready(client, url, proc)
            deadline = time.monotonic() + args.seconds
            rng = random.Random(0)
            t0 = time.monotonic()

            async def worker():
                nonlocal sent
                while sent < args.requests and time.monotonic() < deadline:
                    sent += 1
                    start, text = rng.choice(examples)
                    body = {"instruction": text, "start": start,
                            "map": inline if rng.random() < args.inline else args.map_name}
                    t = time.monotonic()
                    try:
                        r = await client.post(url + "/translate", json=body)
                        key = None if r.status_code == 200 else f"HTTP {r.status_code}"
                    except Exception as e:
                        key = type(e).__name__
                    latencies.append(time.monotonic() - t)
                    if key:
                        errors[key] = errors.get(key, 0) + 1

            await asyncio.gather(*(worker() for _ in range(args.clients)))
            elapsed = time.monotonic() - t0
            health = (await client.get(url + "/healthz")).json()
    finally:
        if proc is not None:
            proc.terminate()
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                proc.kill()
    n = len(latencies)
    q = statistics.quantiles(latencies, n=100) if n >= 2 else latencies * 99
    print(f"clients {args.clients}, requests {n} in {elapsed:.1f} s "
          f"(limits: {args.requests} requests, {args.seconds} s)")
    print(f"errors: {sum(errors.values())}" + (f" {errors}" if errors else ""))
    print(f"latency p50 {q[49] * 1000:.0f} ms, p99 {q[98] * 1000:.0f} ms, "
          f"max {max(latencies) * 1000:.0f} ms")
    print(f"throughput {n / elapsed:.1f} requests/s; server decoded {health.get('translated')} "
          f"in {health.get('batches')} batches")
    return 1 if errors else 0


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--model", help="checkpoint for the server this script starts")
    p.add_argument("--url", help="an already running server on loopback")
    p.add_argument("--map-name", default="floor", help="registered map name to use")
    p.add_argument("--inline", type=float, default=0.25, help="share of requests with an inline map")
    p.add_argument("--clients", type=int, default=200)
    p.add_argument("--requests", type=int, default=2000)
    p.add_argument("--seconds", type=float, default=60)
    p.add_argument("--timeout", type=float, default=30)
    p.add_argument("--threads", type=int, default=1, help="torch threads of the started server")
    args = p.parse_args()
    if not args.url and not args.model:
        p.error("give --model (to start a server) or --url")
    sys.exit(asyncio.run(run(args)))


if __name__ == "__main__":
    main()
