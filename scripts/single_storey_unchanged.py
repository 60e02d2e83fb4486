"""Maps of one storey answer as before buildings were added: every floors dev instruction
translated (every other one by its map file's path, the rest by the loaded map) and a route
per floor, by this checkout's code and by another's, compared byte for byte.

    python scripts/single_storey_unchanged.py --against-src OLD/src [--floors data/floors]

OLD/src: the code to compare with (e.g. `git archive BASE src | tar -x -C OLD`). Writes
results/storeys/single-storey-unchanged.json (the counts, the command, commit and date).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def answers(floors: str) -> list[str]:
    """Every answer of the floors as one JSON line (or the error), in order."""
    from navplan.api import Navigator, plan_json, route
    from navplan.core.errors import NavplanError
    from navplan.experiments.floors.devset import load_floors
    nav = Navigator.load(threads=1)
    out = []
    for f in load_floors(floors):
        for k, it in enumerate(f.items):
            try:
                r = nav.translate(it.instruction, str(f.map_file) if k % 2 else f.map, it.start)
                out.append(json.dumps(plan_json("map", r), sort_keys=True))
            except NavplanError as e:
                out.append(f"error: {e}")
        r = route(str(f.map_file), f.items[-1].start, f.items[0].start)
        out.append(json.dumps(plan_json("map", r), sort_keys=True))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--against-src", required=True, metavar="DIR")
    ap.add_argument("--floors", default="data/floors")
    ap.add_argument("--dump", metavar="FILE", help=argparse.SUPPRESS)   # one side's answers
    args = ap.parse_args()
    if args.dump:
        Path(args.dump).write_text("\n".join(answers(args.floors)) + "\n")
        return 0
    from navplan.core.files import write_atomic
    from navplan.core.provenance import command_line, git_commit, repo_path, utc_now
    sides = {}
    for name, src in (("old", args.against_src), ("new", str(HERE.parent / "src"))):
        dump = Path(f"/tmp/single-storey-{os.getpid()}-{name}.jsonl")
        env = dict(os.environ, PYTHONPATH=src, OMP_NUM_THREADS="1")
        subprocess.run([sys.executable, __file__, "--against-src", src, "--floors",
                        args.floors, "--dump", str(dump)], env=env, check=True)
        sides[name] = dump.read_text().splitlines()
        dump.unlink()
    differ = [i for i, (a, b) in enumerate(zip(sides["old"], sides["new"])) if a != b]
    record = {"command": command_line("python scripts/single_storey_unchanged.py",
                                      sys.argv[1:]),
              "commit": git_commit(), "date": utc_now(), "floors": repo_path(args.floors),
              "answers": len(sides["new"]), "old_answers": len(sides["old"]),
              "differ": len(differ) + abs(len(sides["old"]) - len(sides["new"])),
              "first_differences": differ[:10]}
    write_atomic(Path("results/storeys/single-storey-unchanged.json"),
                 json.dumps(record, indent=1) + "\n")
    print(f"{record['differ']} of {record['answers']} answers differ")
    return 0 if record["differ"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
