"""How map checking and translation grow with a map's size: `navplan map check` (and, with
--translate, `navplan translate`) on big layout maps (navplan.maps.big.big_layout: offices
two a slot on a chain of corridors), each in a process of its own, printing its seconds (wall
and CPU) and peak memory (the process's maximum RSS), and the machine's load average before
and after.

    python scripts/big_maps.py [--rooms 1000 5000 20000 100000] [--translate]
        [--max-mb 3000] [--json results/big-maps.json]

Figures only: the tests prove the outputs, never the times.
"""
from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, machine_info
from navplan.maps.big import big_layout_yaml

ROOT = Path(__file__).resolve().parents[1]
INSTRUCTION = "go out of the office, turn left and enter the second door on your right"


def rss_mb(pid: int) -> float:
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    return 0.0


def timed(cmd: list[str], limit: float, max_mb: float | None = None) -> dict:
    """Seconds and peak RSS of one command in a process of its own (os.wait4: its own rusage,
    not the largest child's so far as RUSAGE_CHILDREN would say); killed past ``limit``
    seconds or ``max_mb`` of RSS (a shared machine: a measurement must not take it over)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "OMP_NUM_THREADS": "1"}
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=out, stderr=err, env=env)
        over = threading.Event()

        def watch():        # the time limit, and the memory cap polled 5 times a second
            while p.returncode is None and not over.is_set():
                if time.perf_counter() - t0 > limit or (max_mb and rss_mb(p.pid) > max_mb):
                    over.set()
                    p.kill()
                    return
                time.sleep(0.2)
        watcher = threading.Thread(target=watch, daemon=True)
        watcher.start()
        _, status, ru = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
        seconds = time.perf_counter() - t0
        out.seek(0)
        err.seek(0)
        text = out.read().decode(errors="replace").strip() or \
            err.read().decode(errors="replace").strip()
    # CPU seconds beside the wall's: on a shared machine the wall counts the others' load too
    res = {"seconds": round(seconds, 2), "cpu_seconds": round(ru.ru_utime + ru.ru_stime, 2),
           "peak_rss_mb": round(ru.ru_maxrss / 1024),
           "rc": p.returncode, "last_line": text.splitlines()[-1] if text else ""}
    if over.is_set():
        res["stopped"] = (f"past {limit:g} s" if seconds > limit else
                          f"past {max_mb:g} MB of RSS")
    return res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rooms", type=int, nargs="+", default=[1000, 5000, 20000, 100000])
    ap.add_argument("--translate", action="store_true", help="also time `navplan translate`")
    ap.add_argument("--limit", type=float, default=1200, help="seconds a command may run")
    ap.add_argument("--max-mb", type=float, default=3000,
                    help="stop a command past this much RSS, MB (default 3000)")
    ap.add_argument("--json", metavar="FILE", help="write the figures (default: print only)")
    args = ap.parse_args()
    py = [sys.executable, "-m", "navplan.apps.cli"]
    load_before = round(os.getloadavg()[0], 2)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.rooms:
            f = Path(tmp) / f"big-{n}.yaml"
            f.write_text(big_layout_yaml(n))
            row = {"rooms": n, "bytes": f.stat().st_size}
            row["check"] = timed(py + ["map", "check", str(f)], args.limit, args.max_mb)
            if args.translate:
                row["translate"] = timed(py + ["translate", "--map", str(f), "--start", "O-1",
                                               INSTRUCTION], args.limit, args.max_mb)
            rows.append(row)
            for what in ("check", "translate"):
                if what in row:
                    r = row[what]
                    print(f"{n:>7} rooms  {what:<9} {r.get('seconds')!s:>8} s  "
                          f"({r.get('cpu_seconds')!s:>7} s CPU)  "
                          f"{r.get('peak_rss_mb')!s:>7} MB  "
                          f"{r.get('stopped') or r.get('last_line')}", flush=True)
    if args.json:
        write_atomic(args.json, json.dumps({
            "command": command_line("python scripts/big_maps.py"), "commit": git_commit(),
            "date": dt.datetime.now().isoformat(timespec="seconds"),
            "machine": machine_info(), "load_avg_1min_before": load_before,
            "load_avg_1min_after": round(os.getloadavg()[0], 2),
            "instruction": INSTRUCTION, "max_mb": args.max_mb,
            "rows": rows},
            indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
