"""Replay a held-out floors set's one measurement with the system of its time, and keep what
each answer knew about itself: the answers a user on a new building gets.

A blind set (results/floors-check*/README.md) was measured once, at a commit, on floors that
nobody had tuned the route reader or the reranker on; afterwards it joined the dev set and the
reader learnt its words. Its answers at that commit are the only record of how the translator
behaves on a building it has not seen, so they are what the confidence of drawn maps is
calibrated against (scripts/fit_rerank.py --blind). This script checks out that commit in a
temporary worktree, collects each instruction's candidates and reranker features there (that
commit's scripts/fit_rerank.py ``collect``) and its answer with that commit's bundled weights,
and writes them. The replay is checked against the measurement: every answer the measurement
gave must be given again, or nothing is written.

    python scripts/replay_blind.py results/floors-check3
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, utc_now

ROOT = Path(__file__).resolve().parents[1]

# Runs inside the old worktree, on its own code: the candidates, their features and the
# answer with the weights bundled then.
DRIVER = r"""
import json, sys
sys.path.insert(0, "scripts")
from fit_rerank import collect, answer
from navplan.api import Navigator
from navplan.decode.rerank import FEATURES, RerankWeights
from navplan.experiments.floors.devset import load_floors
from navplan.translate.request import instruction_tokens
floors = sys.argv[1]
nav = Navigator.load(None, threads=1)
items = [{"id": it.id, "tokens": instruction_tokens(it.instruction), "map": fl.map,
          "start": it.start, "gold": it.behaviors, "group": fl.name, "set": "floors"}
         for fl in load_floors(floors) for it in fl.items]
rows = collect(nav, items, "replayed answers")
rw = RerankWeights.load()
for r in rows:
    r["chosen"], r["probs"] = answer(r, rw.vector(), rw.destination_confidence)
json.dump({"features_names": list(FEATURES), "rows": rows}, sys.stdout)
"""


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", help="a held-out set's results directory, with its routes.json "
                                    "(the measurement: its commit and floors directory)")
    ap.add_argument("--out", help="default: RESULTS/answers.json")
    args = ap.parse_args(argv)
    measured = json.loads((Path(args.results) / "routes.json").read_text())
    commit, floors = measured["commit"], measured["floors"]
    with tempfile.TemporaryDirectory() as tmp:
        wt = Path(tmp) / "then"
        subprocess.run(["git", "worktree", "add", "--detach", str(wt), commit], cwd=ROOT,
                       check=True, capture_output=True)
        try:
            env = {**os.environ, "PYTHONPATH": str(wt / "src"), "OMP_NUM_THREADS": "1"}
            out = subprocess.run([sys.executable, "-c", DRIVER, floors], cwd=wt, env=env,
                                 check=True, stdout=subprocess.PIPE, text=True).stdout
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(wt)], cwd=ROOT,
                           capture_output=True)
    replay = json.loads(out)
    rows = replay["rows"]
    # the replay must give the measured answer to every request the measurement answered
    # (one it refused, with no word to read, has candidates here but no answer then)
    then = {i["id"]: i for i in measured["items"]}
    differ = [r["id"] for r in rows if then[r["id"]]["pred"]
              and bool(r["gold"][r["chosen"]]) != then[r["id"]]["exact"]]
    if differ:
        print(f"the replay is not the measurement on {', '.join(differ)}", file=sys.stderr)
        return 1
    rows = [r for r in rows if then[r["id"]]["pred"]]
    exact = 100 * sum(r["gold"][r["chosen"]] for r in rows) / len(rows)
    for r in rows:
        r["set"] = "blind"
        r["exact"] = bool(r["gold"][r["chosen"]])
    doc = {"command": command_line("python scripts/replay_blind.py", argv),
           "commit": git_commit(), "date": utc_now(), "replayed_commit": commit,
           "floors_then": floors, "exact": exact, "features_names": replay["features_names"],
           "rows": rows}
    target = Path(args.out or Path(args.results) / "answers.json")
    write_atomic(target, json.dumps(doc) + "\n")
    print(f"{target}: {len(rows)} answers replayed at {commit[:8]}, {exact:.2f}% exact "
          f"(as measured)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
