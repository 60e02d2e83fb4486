"""How map checking and translation grow with a map's size: `navplan map check` (and, with
--translate, `navplan translate`) on big layout maps (navplan.maps.big.big_layout: offices
two a slot on a chain of corridors), each in a process of its own, printing its seconds and
peak memory (the process's maximum RSS).

    python scripts/big_maps.py [--rooms 1000 5000 20000 100000] [--translate]
        [--json results/big-maps.json]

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

from navplan.files import write_atomic
from navplan.maps.big import big_layout_yaml
from navplan.provenance import command_line, git_commit, machine_info

ROOT = Path(__file__).resolve().parents[1]
INSTRUCTION = "go out of the office, turn left and enter the second door on your right"


def timed(cmd: list[str], limit: float) -> dict:
    """Seconds and peak RSS of one command in a process of its own (os.wait4: its own rusage,
    not the largest child's so far as RUSAGE_CHILDREN would say)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "OMP_NUM_THREADS": "1"}
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=out, stderr=err, env=env)
        timer = threading.Timer(limit, p.kill)
        timer.start()
        _, status, ru = os.wait4(p.pid, 0)
        seconds = time.perf_counter() - t0
        timer.cancel()
        out.seek(0)
        err.seek(0)
        text = out.read().decode(errors="replace").strip() or \
            err.read().decode(errors="replace").strip()
    return {"seconds": round(seconds, 2), "peak_rss_mb": round(ru.ru_maxrss / 1024),
            "rc": os.waitstatus_to_exitcode(status), "timed_out": seconds >= limit,
            "last_line": text.splitlines()[-1] if text else ""}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rooms", type=int, nargs="+", default=[1000, 5000, 20000, 100000])
    ap.add_argument("--translate", action="store_true", help="also time `navplan translate`")
    ap.add_argument("--limit", type=float, default=1200, help="seconds a command may run")
    ap.add_argument("--json", metavar="FILE", help="write the figures (default: print only)")
    args = ap.parse_args()
    py = [sys.executable, "-m", "navplan.apps.cli"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.rooms:
            f = Path(tmp) / f"big-{n}.yaml"
            f.write_text(big_layout_yaml(n))
            row = {"rooms": n, "bytes": f.stat().st_size}
            row["check"] = timed(py + ["map", "check", str(f)], args.limit)
            if args.translate:
                row["translate"] = timed(py + ["translate", "--map", str(f), "--start", "O-1",
                                               INSTRUCTION], args.limit)
            rows.append(row)
            for what in ("check", "translate"):
                if what in row:
                    r = row[what]
                    print(f"{n:>7} rooms  {what:<9} {r.get('seconds')!s:>8} s  "
                          f"{r.get('peak_rss_mb')!s:>7} MB  {r.get('last_line')}", flush=True)
    if args.json:
        write_atomic(args.json, json.dumps({
            "command": command_line(), "commit": git_commit(),
            "date": dt.datetime.now().isoformat(timespec="seconds"),
            "machine": machine_info(), "instruction": INSTRUCTION, "rows": rows},
            indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
