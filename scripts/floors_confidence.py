"""How far the default answer's confidence holds on a set of hand-written floors: each
instruction translated as a user gets it (the bundled model, the default decoder), its
confidence against whether the plan is exactly the gold one: ECE (10 bins), AUROC, the wrong
answers at confidence >= 0.8 (as a share of all answers), with 95% bootstrap intervals over
requests (the figures scripts/fit_rerank.py reports for its held-out dev answers). A request
refused with a reason (no word the model or the route reader can read) is counted apart.

    python scripts/floors_confidence.py data/floors-check --json results/floors-check/confidence.json
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from fit_rerank import with_intervals    # the same figures as the reranker's own report

from navplan.api import Navigator
from navplan.core.errors import NavplanError
from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, repo_path, utc_now
from navplan.experiments.floors.devset import load_floors


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("floors", help="a directory of NAME.instructions.yaml files and their maps")
    ap.add_argument("--model", default=None, help="checkpoint (default: the bundled model)")
    ap.add_argument("--json", help="write the figures and every answer's confidence here")
    args = ap.parse_args(argv)
    nav = Navigator.load(args.model, threads=1)
    answers = []
    for fl in load_floors(args.floors):
        for it in fl.items:
            try:
                r = nav.translate(it.instruction, fl.map, it.start)
            except NavplanError as e:     # refused with a reason: no plan to be sure of
                answers.append({"id": it.id, "refused": str(e)})
                continue
            answers.append({"id": it.id, "confidence": r.confidence,
                            "exact": list(r.behaviors) == list(it.behaviors),
                            "clarify": bool(r.clarify)})
    pairs = [(a["confidence"], a["exact"]) for a in answers if "refused" not in a]
    figures = with_intervals(pairs)
    figures["refused"] = sum("refused" in a for a in answers)
    asked = [a for a in answers if a.get("clarify")]
    figures["clarify_asked"] = len(asked)
    figures["clarify_asked_wrong"] = sum(not a["exact"] for a in asked)
    out = {"command": command_line("python scripts/floors_confidence.py", argv),
           "commit": git_commit(), "date": utc_now(), "model": repo_path(nav.path),
           "floors": repo_path(args.floors), "decoder": "the default answer",
           "figures": figures, "answers": answers}
    print(json.dumps(figures, indent=1))
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        write_atomic(args.json, json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
