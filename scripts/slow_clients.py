#!/usr/bin/env python
"""`navplan serve` under slow clients, measured: GET /healthz timed while this process holds
2,000 half-open connections to it (half send nothing, half half a request head; those the
server closes are opened again every --top-up-every seconds, as slowloris does every 15 s,
or at once with --top-up-every 0: a flood of new connections).

    python scripts/slow_clients.py                           # the bundled model, its own server
    python scripts/slow_clients.py --connections 5000 --polls 30 --out /tmp/sc.json
    python scripts/slow_clients.py --top-up-every 0 --out /tmp/flood.json
    python scripts/slow_clients.py --serve-args="--max-connections 200"

Prints /healthz's times alone and under the held connections, how many connections the
server closed, and how big its log got; writes results/slow-clients.json (command, commit,
date, machine). The goal: every /healthz within 1 s. Only a server it starts itself, on
loopback.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import selectors
import shlex
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from local_server import free_port, stop

from navplan.core.provenance import command_line, git_commit, machine_info, utc_now

ROOT = Path(__file__).resolve().parent.parent
GOAL_S = 1.0
HALF_HEAD = b"GET /healthz HTTP/1.1\r\nHost: localhost\r\nX-Slow: "


def healthz_once(port: int, timeout: float) -> float | None:
    """Seconds from connect to the whole answer of a fresh GET /healthz; None if none came
    within ``timeout`` (or the connection failed)."""
    t0 = time.monotonic()
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
            s.sendall(b"GET /healthz HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n")
            data = b""
            while chunk := s.recv(65536):
                data += chunk
    except OSError:
        return None
    return time.monotonic() - t0 if data.startswith(b"HTTP/1.1 200") else None


class Holder:
    """Keeps ``n`` half-open connections open: every ``top_up_s`` seconds (0: at once) it
    opens a new one for each the server closed."""

    def __init__(self, port: int, n: int, top_up_s: float):
        self.port, self.n, self.top_up_s = port, n, top_up_s
        self.sel = selectors.DefaultSelector()
        self.opened = self.closed_by_server = self.failed = 0
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self.run, daemon=True)

    def open_one(self) -> None:
        try:
            s = socket.create_connection(("127.0.0.1", self.port), timeout=5)
            if self.opened % 2:
                s.sendall(HALF_HEAD)
            s.setblocking(False)
        except OSError:
            self.failed += 1
            time.sleep(0.01)
            return
        self.opened += 1
        self.sel.register(s, selectors.EVENT_READ)

    def held(self) -> int:
        return len(self.sel.get_map())

    def run(self) -> None:
        next_top_up = 0.0
        while not self.stop.is_set():
            if time.monotonic() >= next_top_up:
                while self.held() < self.n and not self.stop.is_set():
                    self.open_one()
                next_top_up = time.monotonic() + self.top_up_s
            for key, _ in self.sel.select(timeout=0.1):
                s = key.fileobj
                try:
                    data = s.recv(4096)
                except (BlockingIOError, InterruptedError):
                    continue
                except OSError:
                    data = b""
                if not data or data.startswith(b"HTTP/"):   # closed, or a 408 then closed
                    self.sel.unregister(s)
                    s.close()
                    self.closed_by_server += 1

    def close(self) -> None:
        self.stop.set()
        self.thread.join(10)
        for key in list(self.sel.get_map().values()):
            key.fileobj.close()


def figures(xs: list[float | None]) -> dict:
    got = [x for x in xs if x is not None]
    return {"times_s": [round(x, 4) if x is not None else None for x in xs],
            "answered": len(got), "asked": len(xs),
            "median_s": round(statistics.median(got), 4) if got else None,
            "max_s": round(max(got), 4) if got else None}


def machine() -> dict:
    """navplan.core.provenance's machine record, with the open-file limit the connections meet."""
    return {**machine_info(), "platform": platform.platform(),
            "open_file_limit": resource.getrlimit(resource.RLIMIT_NOFILE)[0]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--connections", type=int, default=2000, help="half-open ones held (2000)")
    ap.add_argument("--polls", type=int, default=15, help="GET /healthz under them (15)")
    ap.add_argument("--every", type=float, default=1.0, help="seconds between polls (1)")
    ap.add_argument("--timeout", type=float, default=10.0, help="a poll's limit in seconds")
    ap.add_argument("--top-up-every", type=float, default=1.0, metavar="S",
                    help="seconds between re-opening the connections the server closed "
                         "(1; 0: at once)")
    ap.add_argument("--model", help="checkpoint (default: the bundled model)")
    ap.add_argument("--serve-args", default="", help="more `navplan serve` arguments")
    ap.add_argument("--out", default=str(ROOT / "results" / "slow-clients.json"))
    args = ap.parse_args(argv)
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if soft < args.connections + 100:   # this process holds them all
        resource.setrlimit(resource.RLIMIT_NOFILE, (min(hard, args.connections + 100), hard))

    port = free_port()
    cmd = [sys.executable, "-m", "navplan.apps.cli", "serve", "--port", str(port),
           *(["--model", args.model] if args.model else []), *shlex.split(args.serve_args)]
    log = tempfile.NamedTemporaryFile(prefix="slow-clients-", suffix=".log", delete=False)
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=log)
    holder = None
    try:
        deadline = time.monotonic() + 300
        while healthz_once(port, 1.0) is None:
            if proc.poll() is not None:
                sys.exit("server exited: " + Path(log.name).read_text()[-2000:])
            if time.monotonic() > deadline:
                sys.exit("server did not start within 300 s")
            time.sleep(0.2)
        alone = [healthz_once(port, args.timeout) for _ in range(5)]
        holder = Holder(port, args.connections, args.top_up_every)
        holder.thread.start()
        t0 = time.monotonic()
        while holder.opened < args.connections and time.monotonic() - t0 < 120:
            time.sleep(0.1)
        opened_in = time.monotonic() - t0
        held = []
        for _ in range(args.polls):
            time.sleep(args.every)
            held.append(healthz_once(port, args.timeout))
        holding = {"opened": holder.opened, "open_now": holder.held(),
                   "closed_by_server": holder.closed_by_server,
                   "failed_to_open": holder.failed, "first_n_opened_in_s": round(opened_in, 2)}
    finally:
        if holder is not None:
            holder.close()
        stop(proc)
    log_bytes = Path(log.name).stat().st_size
    log_tail = Path(log.name).read_text(errors="replace").splitlines()[-5:]
    os.unlink(log.name)

    under = figures(held)
    result = {
        "command": command_line("python scripts/slow_clients.py", argv),
        "commit": git_commit(), "date": utc_now(),
        "machine": machine(), "server": "navplan " + " ".join(cmd[3:]),
        "connections": args.connections, "top_up_every_s": args.top_up_every,
        "healthz_alone": figures(alone),
        "healthz_while_held": under, "holding": holding,
        "server_log_bytes": log_bytes, "server_log_tail": log_tail,
        "goal": f"every /healthz within {GOAL_S:g} s while {args.connections} half-open "
                "connections are held",
        "met": under["answered"] == under["asked"] and (under["max_s"] or 1e9) < GOAL_S,
    }
    print(f"/healthz alone: median {result['healthz_alone']['median_s']} s, max "
          f"{result['healthz_alone']['max_s']} s")
    print(f"/healthz while {args.connections} half-open connections are held: "
          f"{under['answered']}/{under['asked']} answered, median {under['median_s']} s, "
          f"max {under['max_s']} s")
    print(f"connections: {holding['opened']} opened, {holding['closed_by_server']} closed by "
          f"the server, {holding['open_now']} open at the end; server log "
          f"{log_bytes:,} bytes")
    print(f"goal (every /healthz within {GOAL_S:g} s): {'met' if result['met'] else 'NOT met'}")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {out}")
    return 0 if result["met"] else 1


if __name__ == "__main__":
    sys.exit(main())
