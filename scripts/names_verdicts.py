"""The verdicts of the names table: each lever against its reference, by a paired test.

Reads only committed files (dev prediction files of results/names and results/names-phase1,
the hand-written floors' JSON of
`navplan evaluate --floors --json`) and writes results/names/verdicts.md and .json. Each row is
navplan.metrics.paired_gap (a system's per-example score is its mean over seeds, then a 95%
paired bootstrap over examples and a sign-flip p-value), as scripts/paired_test.py computes it:

- names and location input (phase 1, 30 epochs) against the reference runs of the same 30
  epochs without them (results/layout-dev-chosen), on dev;
- the complete-floors fine-tuning (phase 2) against phase 1, on dev and on the floors;
- the goal-name rule (`masked-names`) against masked greedy, on dev and on the floors;
- the multi-head model against the baseline, both after phase 1 (the same levers and epochs).

    python scripts/names_verdicts.py [--gold ../shared/zang2018/dev.answer] [--seeds 1 2]
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from navplan.files import write_atomic
from navplan.metrics import paired_gap
from navplan.provenance import command_line, git_commit, utc_now

ROOT = Path(__file__).resolve().parent.parent
NAMES = ROOT / "results" / "names"
PHASE1 = ROOT / "results" / "names-phase1"
REFERENCE = ROOT / "results" / "layout-dev-chosen"


def exact_of_file(gold: list[str], path: Path) -> list[float]:
    pred = path.read_text().splitlines()
    if len(pred) != len(gold):
        sys.exit(f"{path}: {len(pred)} plans, but the gold file has {len(gold)}")
    return [float(g.split()[1::2] == p.split()) for g, p in zip(gold, pred)]


def exact_of_floors(path: Path) -> list[float]:
    return [float(item["exact"]) for item in json.loads(path.read_text())["items"]]


def floors_table() -> list[str]:
    """Exact match on the hand-written floors, overall and per instruction kind, for every
    floors file `scripts/evaluate_names.sh` wrote (phase, run, decoder)."""
    # phase 1 before phase 2, masked before the names rule
    files = sorted((NAMES / "floors").glob("*.json"),
                   key=lambda f: (f.stem.startswith("names-ft"), f.stem.endswith("-names"), f.stem))
    if not files:
        return []
    runs = [json.loads(f.read_text()) for f in files]
    kinds = sorted({k for r in runs for k in r["kinds"]}, key=lambda k: -runs[0]["kinds"].get(k, {}).get("n", 0))
    head = ["## The hand-written floors (data/floors, a dev set): M@0 in %", "",
            "phase 1: `runs/names`, phase 2: `runs/names-ft` (complete floors); per kind, n "
            "instructions (an instruction may have several kinds).", "",
            "| phase | run | decoder | all | " + " | ".join(
                f"{k} ({runs[0]['kinds'].get(k, {}).get('n', 0)})" for k in kinds) + " |",
            "|---|---|---|---|" + "---|" * len(kinds)]
    for f, r in zip(files, runs):
        phase = "names-ft" if f.stem.startswith("names-ft-") else "names"
        run, _, decoder = f.stem[len(phase) + 1:].partition("-masked")
        cells = [f"{r['kinds'][k]['M@0']:.1f}" if k in r["kinds"] else "" for k in kinds]
        head.append(f"| {'2' if phase == 'names-ft' else '1'} | {run} | masked{decoder} | "
                    f"{r['all']['M@0']:.2f} | " + " | ".join(cells) + " |")
    return head


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gold", default=str(ROOT.parent / "shared" / "zang2018" / "dev.answer"),
                    help="dev's .answer file")
    ap.add_argument("--seeds", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--models", nargs="+", default=["multihead", "baseline"])
    args = ap.parse_args(argv)
    gold = Path(args.gold).read_text().splitlines()
    preds = NAMES / "predictions"

    def dev(pattern: str, seeds) -> list[list[float]] | None:
        files = [Path(pattern.format(seed=s)) for s in seeds]
        return [exact_of_file(gold, f) for f in files] if all(f.exists() for f in files) else None

    def floors(phase: str, model: str, decoder: str) -> list[list[float]] | None:
        files = [NAMES / "floors" / f"{phase}-{model}-s{s}-{decoder}.json" for s in args.seeds]
        return [exact_of_floors(f) for f in files] if all(f.exists() for f in files) else None

    rows = []

    def row(lever: str, where: str, better, worse, better_is: str, worse_is: str) -> None:
        if better is None or worse is None:
            return
        test = paired_gap(better, worse)
        rows.append({"lever": lever, "on": where, "system": better_is, "reference": worse_is,
                     "seeds": [len(better), len(worse)], **test})

    for model in args.models:
        ft_dev = dev(f"{preds}/layout-{model}-s{{seed}}-masked-dev.txt", args.seeds)
        phase1_dev = dev(f"{PHASE1}/predictions/layout-{model}-s{{seed}}-masked-dev.txt",
                         args.seeds)
        reference = dev(f"{REFERENCE}/predictions/layout-{model}-s{{seed}}-masked-dev.txt",
                        [1, 2, 3])
        row("names + location input", "dev", phase1_dev, reference,
            f"{model}, phase 1 (30 epochs)", f"{model}, 30 epochs without them (3 seeds)")
        row("complete floors (fine-tuning)", "dev", ft_dev, phase1_dev,
            f"{model}, phase 2", f"{model}, phase 1")
        row("complete floors (fine-tuning)", "hand-written floors",
            floors("names-ft", model, "masked"), floors("names", model, "masked"),
            f"{model}, phase 2", f"{model}, phase 1")
        row("goal-name rule (masked-names)", "dev",
            dev(f"{preds}/layout-{model}-s{{seed}}-masked-names-dev.txt", args.seeds), ft_dev,
            f"{model}, phase 2, masked-names", f"{model}, phase 2, masked")
        row("goal-name rule (masked-names)", "hand-written floors",
            floors("names-ft", model, "masked-names"), floors("names-ft", model, "masked"),
            f"{model}, phase 2, masked-names", f"{model}, phase 2, masked")
    if len(args.models) > 1:
        row("multi-head over baseline", "dev",
            dev(f"{PHASE1}/predictions/layout-multihead-s{{seed}}-masked-dev.txt", args.seeds),
            dev(f"{PHASE1}/predictions/layout-baseline-s{{seed}}-masked-dev.txt", args.seeds),
            "multihead, phase 1", "baseline, phase 1")
        row("multi-head over baseline", "hand-written floors",
            floors("names", "multihead", "masked"), floors("names", "baseline", "masked"),
            "multihead, phase 1", "baseline, phase 1")
    record = {"command": command_line("python scripts/names_verdicts.py"), "commit": git_commit(), "date": utc_now(),
              "graphs": "layout rebuilt, leak-free", "decoder": "masked greedy unless named",
              "rows": rows}
    lines = ["# Paired tests of the names levers (layout rebuilt graphs, leak-free)", "",
             f"Command: `{record['command']}`  ", f"Commit: `{record['commit']}`, "
             f"date {record['date']}. Exact match (M@0) gap in points, system minus reference; "
             "95% paired bootstrap over examples (each system's score is its mean over seeds); "
             "sign-flip p. Masked greedy unless named.", "",
             "| lever | on | system | reference | seeds | n | gap | 95% interval | p |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['lever']} | {r['on']} | {r['system']} | {r['reference']} | "
                     f"{r['seeds'][0]} vs {r['seeds'][1]} | {r['n']} | {r['gap']:+.2f} | "
                     f"[{r['ci95'][0]:+.2f}, {r['ci95'][1]:+.2f}] | {r['p']:.4f} |")
    lines += ["", *floors_table()]
    write_atomic(NAMES / "verdicts.md", "\n".join(lines) + "\n")
    write_atomic(NAMES / "verdicts.json", json.dumps(record, indent=1) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
