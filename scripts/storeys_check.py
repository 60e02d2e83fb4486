"""The default answer and `navplan route` on instructions across storeys written by hand.

    python scripts/storeys_check.py [data/buildings/clinic.instructions.yaml]

Translates every instruction of the file with the bundled model's default answer (one thread)
and counts the plans exactly right (behaviors and link steps); runs `route` on the file's
routes and compares each with the shortest plan worked out by hand. Writes
results/storeys/NAME.json and .md (the figures, every miss, the command, commit and date).
"""
import json
import sys
from pathlib import Path

from navplan.api import Navigator
from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, repo_path, utc_now
from navplan.experiments.floors.buildings import load_building_set, measure

path = Path(sys.argv[1] if len(sys.argv) > 1 else "data/buildings/clinic.instructions.yaml")
bset = load_building_set(path)
nav = Navigator.load(threads=1)
result = measure(nav, bset)
name = path.name.split(".")[0]
out = Path("results/storeys")
record = {"command": command_line("python scripts/storeys_check.py", sys.argv[1:]),
          "commit": git_commit(), "date": utc_now(), "file": repo_path(path),
          "model": repo_path(nav.path), "decoder": "default (routes)", **result}
write_atomic(out / f"{name}.json", json.dumps(record, indent=1) + "\n")
lines = [f"# {name}: instructions across storeys", "",
         f"`{record['command']}` at {record['commit']}, {record['date']}", "",
         f"- default answer exactly right: **{result['exact']} of {result['instructions']}**",
         f"- `route` equal to the shortest plan by hand: **{result['routes_right']} of "
         f"{result['routes']}**", "", "| id | right | plan | gold |", "|---|---|---|---|"]
lines += [f"| {a['id']} | {'yes' if a['right'] else 'NO'} | {a['plan']} | {a['gold']} |"
          for a in result["answers"]]
lines += ["", "| route | closed | right | plan | gold |", "|---|---|---|---|---|"]
lines += [f"| {r['start']} -> {r['to']} | {', '.join(r['closed']) or '-'} | "
          f"{'yes' if r['right'] else 'NO'} | {r['plan']} | {r['gold']} |"
          for r in result["route_checks"]]
misses = [a for a in result["answers"] if not a["right"]]
if misses:
    lines += ["", "Misses, with the answer's warnings:", ""]
    lines += [f"- {a['id']}: {'; '.join(a['warnings']) or 'no warning'}" for a in misses]
write_atomic(out / f"{name}.md", "\n".join(lines) + "\n")
print("\n".join(lines))
