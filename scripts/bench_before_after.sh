#!/bin/sh
# The answer's bench (navplan bench translate) on the code of an earlier commit and then on this
# checkout's, back to back on the same machine, so both meet the same load:
#
#     scripts/bench_before_after.sh b9fe011
#
# writes results/bench-translate-answer-before.json (the earlier commit's src, exported with
# git archive into a temporary directory and run from here; its "commit" field names it) and
# results/bench-translate-answer.json (this checkout). PYTHON: the interpreter (default python).
set -eu
before=${1:?usage: scripts/bench_before_after.sh COMMIT}
py=${PYTHON:-python}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
git archive "$before" src | tar -x -C "$tmp"
bench="-m navplan.apps.cli bench translate --model src/navplan/bundled/multihead.pt --threads 1"
PYTHONPATH="$tmp/src" $py $bench --json results/bench-translate-answer-before.json
$py - "$before" <<'PY'
import json, subprocess, sys
path = "results/bench-translate-answer-before.json"
r = json.load(open(path))
r["commit"] = subprocess.run(["git", "rev-parse", sys.argv[1]], capture_output=True, text=True,
                             check=True).stdout.strip()
r["command"] = f"scripts/bench_before_after.sh {sys.argv[1]} (its first run: that commit's src)"
open(path, "w").write(json.dumps(r, indent=2) + "\n")
PY
$py $bench --json results/bench-translate-answer.json
