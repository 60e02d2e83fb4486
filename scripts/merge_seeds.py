"""Join the seeds of two `navplan reproduce` runs of the same setting into one results directory:
for a seed trained later, once the checkpoints of the first seeds are gone.

    python scripts/merge_seeds.py results/names-baseline results/names-baseline-s3 \
        --out results/names-baseline

Both results.json files must be the same experiment: the same graphs, data manifest, models,
decoders, config (the seed aside) and compared files; their seeds must not overlap. The merged
file keeps each run's and each figure's record as its own reproduction wrote it, computes the
mean and std over all seeds with the function `navplan reproduce` uses
(navplan.experiments.reproduce.summarize), records both sources (command, commit, date) under
``merged_from`` and this command, commit and date at the top, copies the second directory's
prediction files beside the first's, and renders table.md again. Nothing is re-decoded: every
figure is the one its reproduction measured (and `navplan evaluate --pred` recomputes it from
the prediction files).
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, utc_now
from navplan.experiments.report import render_table
from navplan.experiments.reproduce import summarize

SAME = ("graphs", "graph_tag", "data_manifest", "beam_grid", "compare")


def merged(a: dict, b: dict) -> dict:
    """``a`` with ``b``'s seeds added (ValueError where the two are not one experiment)."""
    for key in SAME:
        if a.get(key) != b.get(key):
            raise ValueError(f"the two runs differ in {key!r}: not one experiment")
    ca = {k: v for k, v in a["config"].items() if k != "seed"}
    cb = {k: v for k, v in b["config"].items() if k != "seed"}
    if ca != cb:
        diff = sorted(k for k in set(ca) | set(cb) if ca.get(k) != cb.get(k))
        raise ValueError(f"the two runs' configs differ in {', '.join(diff)}")
    if set(a["summary"]) != set(b["summary"]):
        raise ValueError("the two runs trained different models")
    overlap = sorted(set(a["seeds"]) & set(b["seeds"]))
    if overlap:
        raise ValueError(f"seed(s) {overlap} are in both runs")
    out = dict(a)
    out["seeds"] = sorted(a["seeds"] + b["seeds"])
    out["runs"] = {**a["runs"], **b["runs"]}
    out["figures"] = {**a["figures"], **b["figures"]}
    out["merged_from"] = [{k: r.get(k) for k in ("command", "commit", "date", "seeds")}
                          for r in (a, b)]
    models = list(a["summary"])
    decoders = list(dict.fromkeys(d for m in a["summary"].values() for d in m))
    out["summary"] = summarize(out, models, out["seeds"], decoders)
    out["wall_seconds"] = round(a.get("wall_seconds", 0) + b.get("wall_seconds", 0), 1)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("first", help="a results directory of `navplan reproduce`")
    ap.add_argument("second", help="another, of the same setting with other seeds")
    ap.add_argument("--out", required=True, help="where the merged directory is written")
    args = ap.parse_args(argv)
    first, second, out = Path(args.first), Path(args.second), Path(args.out)
    try:
        a = json.loads((first / "results.json").read_text(encoding="utf-8"))
        b = json.loads((second / "results.json").read_text(encoding="utf-8"))
        res = merged(a, b)
    except (OSError, ValueError, KeyError) as e:
        print(f"merge_seeds: error: {e}", file=sys.stderr)
        return 2
    res["command"] = command_line("python scripts/merge_seeds.py", argv)
    res["commit"], res["date"] = git_commit(), utc_now()
    (out / "predictions").mkdir(parents=True, exist_ok=True)
    for src in (first, second):
        if src.resolve() != out.resolve():
            for f in sorted((src / "predictions").glob("*.txt")):
                shutil.copyfile(f, out / "predictions" / f.name)
    models = list(res["summary"])
    decoders = list(dict.fromkeys(d for m in res["summary"].values() for d in m))
    write_atomic(out / "results.json", json.dumps(res, indent=1) + "\n")
    write_atomic(out / "table.md", render_table(res, models, res["seeds"], decoders))
    print(f"wrote {out / 'results.json'} and table.md: seeds {res['seeds']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
