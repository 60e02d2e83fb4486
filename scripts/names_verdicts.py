"""The verdicts of the names table: each lever against its reference, by a paired test.

Reads only committed files (dev prediction files of results/names and results/names-phase1,
the hand-written floors' JSON of
`navplan evaluate --floors --json`) and writes results/names/verdicts.md and .json. Each row is
navplan.experiments.metrics.paired_gap (a system's per-example score is its mean over seeds, then a 95%
paired bootstrap over examples and a sign-flip p-value), as scripts/paired_test.py computes it:

- names and location input (phase 1, 30 epochs) against the reference runs of the same 30
  epochs without them (results/layout-dev-chosen), on dev;
- the complete-floors fine-tuning (phase 2) against phase 1, on dev and on the floors;
- landmarks read as names (a phase 2 with Config.name_landmarks) against phase 2, and the same
  with the training graphs' landmarks placed from train only (Config.landmark_evidence);
- the goal-name rule (`masked-names`) against masked greedy, on dev and on the floors;
- the multi-head model against the baseline after each phase (the same levers and epochs).

``--seeds``: the multi-head model's phase 2; ``--pair-seeds``: everything else (both models'
phase 1, the baseline's phase 2, the levers' runs).

    python scripts/names_verdicts.py [--gold ../shared/zang2018/dev.answer] [--seeds 1 2 3]
        [--pair-seeds 1 2]
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, utc_now
from navplan.experiments.metrics import paired_gap

ROOT = Path(__file__).resolve().parent.parent
NAMES = ROOT / "results" / "names"
PHASE1 = ROOT / "results" / "names-phase1"
REFERENCE = ROOT / "results" / "layout-dev-chosen"
BASELINE = ROOT / "results" / "names-baseline"
LANDMARKS = ROOT / "results" / "names-landmarks"
# the same lever, training graphs' landmarks placed from train only and dev graphs' from train
# and the other dev plans (Config.landmark_evidence train: scripts/train_landmarks_strict.sh)
LANDMARKS_STRICT = ROOT / "results" / "names-landmarks-strict"
# the floors files' run directories (scripts/evaluate_names.sh), as the floors table names them
PHASES = {"names": "1", "names-ft": "2", "names-lm": "2 + landmarks"}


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
    # phase 1 before phase 2 and the levers, masked before the names rule
    def phase_of(stem: str) -> str:
        return max((p for p in PHASES if stem.startswith(p + "-")), key=len)

    order = list(PHASES)
    files = sorted((NAMES / "floors").glob("*.json"),
                   key=lambda f: (order.index(phase_of(f.stem)), f.stem.endswith("-names"),
                                  f.stem))
    if not files:
        return []
    runs = [json.loads(f.read_text()) for f in files]
    kinds = sorted({k for r in runs for k in r["kinds"]}, key=lambda k: -runs[0]["kinds"].get(k, {}).get("n", 0))
    head = ["## The hand-written floors (data/floors, a dev set): M@0 in %", "",
            "phase 1: `runs/names`, phase 2: `runs/names-ft` (complete floors), 2 + landmarks: "
            "`runs/names-lm` (phase 2 with landmarks read as names); per kind, n instructions "
            "(an instruction may have several kinds).", "",
            "| phase | run | decoder | all | " + " | ".join(
                f"{k} ({runs[0]['kinds'].get(k, {}).get('n', 0)})" for k in kinds) + " |",
            "|---|---|---|---|" + "---|" * len(kinds)]
    for f, r in zip(files, runs):
        phase = phase_of(f.stem)
        run, _, decoder = f.stem[len(phase) + 1:].partition("-masked")
        cells = [f"{r['kinds'][k]['M@0']:.1f}" if k in r["kinds"] else "" for k in kinds]
        head.append(f"| {PHASES[phase]} | {run} | masked{decoder} | "
                    f"{r['all']['M@0']:.2f} | " + " | ".join(cells) + " |")
    return head


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gold", default=str(ROOT.parent / "shared" / "zang2018" / "dev.answer"),
                    help="dev's .answer file")
    ap.add_argument("--seeds", nargs="+", type=int, default=[1, 2, 3],
                    help="the multi-head model's phase 2 seeds")
    ap.add_argument("--pair-seeds", nargs="+", type=int, default=[1, 2],
                    help="the seeds of both models' phase 1, the baseline's phase 2 and the "
                         "levers' runs")
    args = ap.parse_args(argv)
    gold = Path(args.gold).read_text().splitlines()

    def dev(where: Path, model: str, seeds, decoder: str = "masked"
            ) -> list[list[float]] | None:
        files = [where / "predictions" / f"layout-{model}-s{s}-{decoder}-dev.txt" for s in seeds]
        return [exact_of_file(gold, f) for f in files] if all(f.exists() for f in files) else None

    def floors(phase: str, model: str, seeds, decoder: str = "masked"
               ) -> list[list[float]] | None:
        files = [NAMES / "floors" / f"{phase}-{model}-s{s}-{decoder}.json" for s in seeds]
        return [exact_of_floors(f) for f in files] if all(f.exists() for f in files) else None

    rows = []

    def row(lever: str, where: str, better, worse, better_is: str, worse_is: str) -> None:
        if better is None or worse is None:
            return
        test = paired_gap(better, worse)
        rows.append({"lever": lever, "on": where, "system": better_is, "reference": worse_is,
                     "seeds": [len(better), len(worse)], **test})

    pair = args.pair_seeds
    ft_seeds = {"multihead": args.seeds, "baseline": pair}
    ft_dir = {"multihead": NAMES, "baseline": BASELINE}
    for model in ("multihead", "baseline"):
        ft = ft_seeds[model]
        ft_dev = dev(ft_dir[model], model, ft)
        phase1_dev = dev(PHASE1, model, pair)
        row("names + location input", "dev", phase1_dev, dev(REFERENCE, model, [1, 2, 3]),
            f"{model}, phase 1 (30 epochs)", f"{model}, 30 epochs without them")
        row("complete floors (fine-tuning)", "dev", ft_dev, phase1_dev,
            f"{model}, phase 2", f"{model}, phase 1")
        row("complete floors (fine-tuning)", "hand-written floors",
            floors("names-ft", model, ft), floors("names", model, pair),
            f"{model}, phase 2", f"{model}, phase 1")
        row("goal-name rule (masked-names)", "dev",
            dev(ft_dir[model], model, ft, "masked-names"), ft_dev,
            f"{model}, phase 2, masked-names", f"{model}, phase 2, masked")
        row("goal-name rule (masked-names)", "hand-written floors",
            floors("names-ft", model, ft, "masked-names"), floors("names-ft", model, ft),
            f"{model}, phase 2, masked-names", f"{model}, phase 2, masked")
    # the landmarks lever against phase 2 of the same seeds (the same phase 1 checkpoints,
    # the same 6 epochs with complete floors)
    lever, label = "landmarks read as names", "multihead, phase 2 with landmarks read as names"
    row(lever, "dev", dev(LANDMARKS, "multihead", pair), dev(NAMES, "multihead", pair), label,
        "multihead, phase 2")
    row(lever, "hand-written floors", floors("names-lm", "multihead", pair),
        floors("names-ft", "multihead", pair), label, "multihead, phase 2")
    row(lever + ", placed from train only", "dev", dev(LANDMARKS_STRICT, "multihead", pair),
        dev(NAMES, "multihead", pair), label + " (landmark evidence: train)",
        "multihead, phase 2")
    for phase, label, mh, bl, mh_seeds, bl_seeds in (
            ("names", "phase 1", PHASE1, PHASE1, pair, pair),
            ("names-ft", "phase 2", NAMES, BASELINE, args.seeds, pair)):
        row("multi-head over baseline", "dev", dev(mh, "multihead", mh_seeds),
            dev(bl, "baseline", bl_seeds), f"multihead, {label}", f"baseline, {label}")
        row("multi-head over baseline", "hand-written floors",
            floors(phase, "multihead", mh_seeds), floors(phase, "baseline", bl_seeds),
            f"multihead, {label}", f"baseline, {label}")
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
