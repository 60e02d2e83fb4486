"""A model trained with rebuilt landmarks, scored with its evaluated graphs' landmarks placed two
ways (Config.landmark_evidence, navplan.data.landmarks.add_landmarks): ``others`` (the
default: each dev or test graph from every other plan of its map, other test plans included)
and ``train`` (from train and dev plans only: no test instruction or goal places a landmark; a
map seen only in Test-New gets none). The model is the same; only where its graphs' landmarks
come from changes. Writes results/landmark-evidence/ (results.json, table.md).

    python scripts/landmark_evidence.py                  # the bundled model, masked and routes

Layout rebuilt, leak-free graphs (the model's own). dev is what chose everything; the test
splits were read once, for this report.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from navplan.api import Navigator
from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, machine_info, repo_path, utc_now
from navplan.data.dataset import dataset_for
from navplan.experiments.evaluate import predict
from navplan.experiments.metrics import paired_gap, score

SPLIT_NAMES = {"dev": "dev", "test": "Test-Repeated", "test_diff_maps": "Test-New"}
DECODERS = ("masked", "routes")
EVIDENCE = ("others", "train")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default=None, help="checkpoint (default: the bundled model)")
    ap.add_argument("--data", default=None)
    ap.add_argument("--splits", nargs="+", default=list(SPLIT_NAMES), choices=list(SPLIT_NAMES))
    ap.add_argument("--decoders", nargs="+", default=list(DECODERS), choices=list(DECODERS))
    ap.add_argument("--out", default="results/landmark-evidence")
    args = ap.parse_args(argv)
    nav = Navigator.load(args.model, threads=1)
    if not getattr(nav.model.config, "landmarks", False):
        print("error: the model was not trained with rebuilt landmarks (Config.landmarks)",
              file=sys.stderr)
        return 2
    res = {"command": command_line("python scripts/landmark_evidence.py", argv),
           "commit": git_commit(), "date": utc_now(), "model": repo_path(nav.path),
           "trained_with": nav.model.config.landmark_evidence, "machine": machine_info(),
           "graphs": "layout rebuilt, leak-free (the model's own); landmarks placed as named",
           "splits": {}}
    exact: dict = {}
    for ev in EVIDENCE:
        ds = dataset_for(nav.model.config, args.data, landmark_evidence=ev)
        for split in args.splits:
            exs = ds.examples[split]
            for d in args.decoders:
                got = [p.behaviors for p in predict(nav.model, exs, ds.maps, d)]
                m = score(got, [ex.behaviors for ex in exs])
                res["splits"].setdefault(split, {}).setdefault(d, {})[ev] = m
                exact[split, d, ev] = [float(list(g) == list(ex.behaviors))
                                       for g, ex in zip(got, exs)]
                print(f"{ev} {split} {d}: M@0 {m['M@0']:.2f}", file=sys.stderr)
    for split in args.splits:
        for d in args.decoders:
            res["splits"][split][d]["paired"] = paired_gap([exact[split, d, "train"]],
                                                           [exact[split, d, "others"]])
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "results.json", json.dumps(res, indent=1) + "\n")
    write_atomic(out / "table.md", table(res))
    print(table(res))
    return 0


def table(res) -> str:
    lines = ["# Where the evaluated graphs' landmarks come from\n",
             f"`{res['command']}` at commit `{res['commit'][:7]}` ({res['date']}), model "
             f"`{res['model']}` (trained with landmark evidence `{res['trained_with']}`). "
             f"Graphs: {res['graphs']}. `others`: each dev or test graph's landmarks placed from "
             "every other plan of its map; `train`: from train and dev plans only.\n",
             "| split | decoder | M@0, others | M@0, train + dev only | difference [95% paired "
             "interval] |", "| --- | --- | --- | --- | --- |"]
    for split, per in res["splits"].items():
        for d, row in per.items():
            pg = row["paired"]
            lines.append(f"| {SPLIT_NAMES[split]} ({row['others']['n']}) | {d} | "
                         f"{row['others']['M@0']:.2f} | {row['train']['M@0']:.2f} | "
                         f"{pg['gap']:+.2f} [{pg['ci95'][0]:+.2f}, {pg['ci95'][1]:+.2f}] |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())
