#!/usr/bin/env python
"""`navplan serve` timed as a client sees it: POST /translate over one kept-open connection
(what a robot's stack holds) and over a fresh connection a request, the example floor's
instructions in turn, after a warm-up. Prints p50/p90/p99 per mode; writes
results/bench-service.json (command, commit, date, machine). A server it starts itself, on
loopback, one torch thread; the figures are the service's (HTTP, JSON, batching) on top of
one answer's time (`navplan bench translate`).

    python scripts/bench_service.py                    # 200 requests a mode
    python scripts/bench_service.py --requests 50 --out /tmp/service.json
"""
from __future__ import annotations

import argparse
import http.client
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from local_server import free_port, stop

from navplan.files import write_atomic
from navplan.paths import EXAMPLES
from navplan.provenance import command_line, git_commit, machine_info, utc_now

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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--requests", type=int, default=200, help="requests a mode (200)")
    ap.add_argument("--model", help="checkpoint (default: the bundled model)")
    ap.add_argument("--out", default=str(ROOT / "results" / "bench-service.json"))
    args = ap.parse_args(argv)
    port = free_port()
    cmd = [sys.executable, "-m", "navplan.apps.cli", "serve", "--port", str(port),
           "--threads", "1", *(["--model", args.model] if args.model else [])]
    log = tempfile.NamedTemporaryFile(prefix="bench-service-", suffix=".log", delete=False)
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=log)
    bodies = requests_of_the_example()
    try:
        deadline = time.monotonic() + 300
        while True:       # until the server answers
            try:
                c = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
                c.request("GET", "/healthz")
                if c.getresponse().status == 200:
                    c.close()
                    break
            except OSError:
                pass
            if proc.poll() is not None or time.monotonic() > deadline:
                raise SystemExit("the server did not start: "
                                 + Path(log.name).read_text()[-2000:])
            time.sleep(0.2)
        kept = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        for b in bodies * 4:                                   # warm-up
            post(kept, b)
        times = {"kept_open": [], "fresh_connection": []}
        for i in range(args.requests):                         # the two modes interleaved
            b = bodies[i % len(bodies)]
            times["kept_open"].append(post(kept, b))
            fresh = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
            times["fresh_connection"].append(post(fresh, b))
            fresh.close()
        kept.close()
    finally:
        stop(proc)
    res = {"command": command_line("python scripts/bench_service.py", argv),
           "commit": git_commit(), "date": utc_now(), "machine": machine_info(),
           "server": "navplan serve --threads 1 (the bundled model, the example floor)",
           "requests": "src/navplan/examples/instructions.txt, in turn, default decoder",
           **{mode: summary(ts) for mode, ts in times.items()}}
    print(json.dumps({k: res[k] for k in ("kept_open", "fresh_connection")}, indent=1))
    write_atomic(args.out, json.dumps(res, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
