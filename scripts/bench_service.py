#!/usr/bin/env python
"""`navplan serve` timed as a client sees it: POST /translate over one kept-open connection
(what a robot's stack holds) and over a fresh connection a request, the example floor's
instructions in turn, after a warm-up. Prints p50/p90/p99 per mode; writes
results/bench-service.json (command, commit, date, machine). A server it starts itself, on
loopback, one torch thread; the figures are the service's (HTTP, JSON, batching) on top of
one answer's time (`navplan bench translate`).

    python scripts/bench_service.py                    # 200 requests a mode
    python scripts/bench_service.py --against-src OLD/src    # and an older src's server beside it
    python scripts/bench_service.py --requests 50 --out /tmp/service.json
"""
from __future__ import annotations

import argparse
import http.client
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from local_server import free_port, stop

from navplan.core.files import write_atomic
from navplan.core.paths import EXAMPLES
from navplan.core.provenance import command_line, git_commit, machine_info, utc_now

ROOT = Path(__file__).resolve().parent.parent


def requests_of_the_example() -> list[dict]:
    out = []
    for line in (EXAMPLES / "instructions.txt").read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            start, text = line.split("\t", 1)
            out.append({"instruction": text, "map": "example-floor", "start": start})
    return out


def post(conn: http.client.HTTPConnection, body: dict) -> float:
    t0 = time.perf_counter()
    conn.request("POST", "/translate", json.dumps(body), {"content-type": "application/json"})
    r = conn.getresponse()
    data = r.read()
    if r.status != 200:
        raise SystemExit(f"POST /translate answered {r.status}: {data[:300]!r}")
    return time.perf_counter() - t0


def summary(seconds: list[float]) -> dict:
    ms = sorted(1000 * s for s in seconds)
    q = statistics.quantiles(ms, n=100)
    return {"n": len(ms), "p50_ms": round(statistics.median(ms), 2), "p90_ms": round(q[89], 2),
            "p99_ms": round(q[98], 2), "mean_ms": round(statistics.fmean(ms), 2)}


def start_server(src: str | None, model: str | None) -> tuple[subprocess.Popen, int, str]:
    """`navplan serve` on a free loopback port, one torch thread, from the package in ``src``
    (None: the one this interpreter imports); (process, port, its log's path)."""
    port = free_port()
    cmd = [sys.executable, "-m", "navplan.apps.cli", "serve", "--port", str(port),
           "--threads", "1", *(["--model", model] if model else [])]
    env = {**os.environ, **({"PYTHONPATH": src} if src else {})}
    log = tempfile.NamedTemporaryFile(prefix="bench-service-", suffix=".log", delete=False)
    return subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=log, env=env), port, log.name


def wait_ready(proc: subprocess.Popen, port: int, log: str) -> None:
    deadline = time.monotonic() + 300
    while True:       # until the server answers
        try:
            c = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
            c.request("GET", "/healthz")
            if c.getresponse().status == 200:
                c.close()
                return
        except OSError:
            pass
        if proc.poll() is not None or time.monotonic() > deadline:
            raise SystemExit("the server did not start: " + Path(log).read_text()[-2000:])
        time.sleep(0.2)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--requests", type=int, default=200, help="requests a mode (200)")
    ap.add_argument("--model", help="checkpoint (default: the bundled model)")
    ap.add_argument("--against-src", default=None,
                    help="another copy of the package's src: a second server from it, the two "
                         "taking turns request by request")
    ap.add_argument("--out", default=str(ROOT / "results" / "bench-service.json"))
    args = ap.parse_args(argv)
    srcs = {"this checkout": str(ROOT / "src")}
    if args.against_src:
        srcs["against"] = str(Path(args.against_src).resolve())
    servers = {name: start_server(src if args.against_src else None, args.model)
               for name, src in srcs.items()}
    bodies = requests_of_the_example()
    times = {name: {"kept_open": [], "fresh_connection": []} for name in servers}
    try:
        for proc, port, log in servers.values():
            wait_ready(proc, port, log)
        kept = {name: http.client.HTTPConnection("127.0.0.1", port, timeout=60)
                for name, (_, port, _) in servers.items()}
        for name in servers:
            for b in bodies * 4:                               # warm-up
                post(kept[name], b)
        for i in range(args.requests):      # the two modes, and the two servers, interleaved
            b = bodies[i % len(bodies)]
            names = list(servers) if i % 2 == 0 else list(servers)[::-1]
            for name in names:
                times[name]["kept_open"].append(post(kept[name], b))
                fresh = http.client.HTTPConnection("127.0.0.1", servers[name][1], timeout=60)
                times[name]["fresh_connection"].append(post(fresh, b))
                fresh.close()
        for c in kept.values():
            c.close()
    finally:
        for proc, _, _ in servers.values():
            stop(proc)
    res = {"command": command_line("python scripts/bench_service.py", argv),
           "commit": git_commit(), "date": utc_now(), "machine": machine_info(),
           "server": "navplan serve --threads 1 (the bundled model, the example floor)",
           "requests": "src/navplan/examples/instructions.txt, in turn, default decoder",
           **{mode: summary(ts) for mode, ts in times["this checkout"].items()}}
    if args.against_src:
        res["against_src"] = args.against_src
        res["against"] = {mode: summary(ts) for mode, ts in times["against"].items()}
    res["machine_after"] = {"load_avg_1min": machine_info()["load_avg_1min"]}
    print(json.dumps({k: res[k] for k in ("kept_open", "fresh_connection", "against")
                      if k in res}, indent=1))
    write_atomic(args.out, json.dumps(res, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
