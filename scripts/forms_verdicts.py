"""The users' forms lever (navplan.data.forms, mixed into training by Config.complete_floors
``both+forms``) against its control (``both``: the same fine-tuning without the new examples),
by a paired test on the two dev sets, the learnt model alone (masked greedy).

Both arms start from the bundled model and train the same epochs with the same seeds, so they
differ only in the forms examples (configs/forms/forms-ft.json, configs/forms/control-ft.json):

    navplan train --config configs/forms/ARM-ft.json --graphs layout --arch multihead \\
        --seed S --epochs 2 --patience 20 --threads 1 \\
        --init-from src/navplan/bundled/multihead.pt --out runs/forms-ft/ARM-sS
    python scripts/forms_verdicts.py --runs runs/forms-ft --seeds 1 2

Each arm's best checkpoint (selected on the dataset's dev M@0, as every run) is scored on the
dataset's dev split (layout rebuilt, leak-free graphs) and on the floors dev set (data/floors);
each row of the verdict is navplan.experiments.metrics.paired_gap (per-example scores averaged over seeds,
a 95% paired bootstrap over examples, a sign-flip p-value). The bundled model, where both
start, is scored beside them. Test splits are never read. Writes results/forms-ft/verdicts.json
and .md.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

from navplan.api import Navigator
from navplan.core.files import write_atomic
from navplan.core.paths import BUNDLED_MODEL
from navplan.core.provenance import command_line, git_commit, repo_path, utc_now
from navplan.data.dataset import dataset_for
from navplan.experiments.evaluate import predict
from navplan.experiments.floors.devset import DEFAULT_FLOORS, load_floors, predict_floors
from navplan.experiments.metrics import paired_gap

ROOT = Path(__file__).resolve().parent.parent
ARMS = ("forms", "control")


def exact_scores(nav: Navigator, dev, maps, floors) -> dict[str, list[float]]:
    """Per-example exact match (1 or 0) of the model's masked greedy plans on both dev sets."""
    plans = predict(nav.model, dev, maps, "masked")
    preds = predict_floors(nav, floors, "masked")
    return {"dataset dev": [float(list(p.behaviors) == list(ex.behaviors))
                            for p, ex in zip(plans, dev)],
            "floors dev": [float(list(preds[it.id].behaviors) == list(it.behaviors))
                           for fl in floors for it in fl.items]}


def checkpoint_record(path: Path, nav: Navigator) -> dict:
    return {"path": repo_path(path), "sha256": hashlib.sha256(path.read_bytes()).hexdigest(),
            "epoch": nav.ckpt.get("epoch")}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", default="runs/forms-ft", help="ARM-sSEED run directories")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--data", default=None, help="the dataset's directory (NAVPLAN_DATA)")
    ap.add_argument("--floors", default=str(DEFAULT_FLOORS))
    ap.add_argument("--out", default=str(ROOT / "results" / "forms-ft"))
    args = ap.parse_args(argv)
    floors = load_floors(args.floors)
    runs = {arm: [Path(args.runs) / f"{arm}-s{s}" / "best.pt" for s in args.seeds]
            for arm in ARMS}
    missing = [str(p) for ps in runs.values() for p in ps if not p.is_file()]
    if missing:
        print(f"error: no checkpoint at {', '.join(missing)} (train the runs first: see "
              f"this script's docstring)", file=sys.stderr)
        return 2
    scores: dict[str, list[dict]] = {}
    records: dict[str, list[dict]] = {}
    dev = maps = None
    for arm, paths in {"bundled": [BUNDLED_MODEL], **runs}.items():
        for path in paths:
            nav = Navigator.load(path, threads=1)
            if dev is None:
                ds = dataset_for(nav.model.config, args.data)
                dev, maps = ds.examples["dev"], ds.maps
            print(f"{arm}: {repo_path(path)}", file=sys.stderr)
            scores.setdefault(arm, []).append(exact_scores(nav, dev, maps, floors))
            records.setdefault(arm, []).append(checkpoint_record(Path(path), nav))
    sets = ("dataset dev", "floors dev")
    table = {arm: {s: 100 * sum(sum(x[s]) for x in per) / sum(len(x[s]) for x in per)
                   for s in sets} for arm, per in scores.items()}
    seeds = {arm: {s: [100 * sum(x[s]) / len(x[s]) for x in per] for s in sets}
             for arm, per in scores.items()}
    verdict = {s: paired_gap([x[s] for x in scores["forms"]],
                             [x[s] for x in scores["control"]]) for s in sets}
    doc = {"command": command_line("python scripts/forms_verdicts.py", argv),
           "commit": git_commit(), "date": utc_now(),
           "graphs": "dataset dev: layout rebuilt, leak-free; floors: data/floors layout maps",
           "decoder": "masked greedy (the learnt model alone)", "seeds": args.seeds,
           "checkpoints": records, "mean_M@0": table, "per_seed_M@0": seeds,
           "forms_vs_control": verdict}
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "verdicts.json", json.dumps(doc, indent=1) + "\n")
    lines = ["# Users' forms in training: the learnt model alone, against its control", "",
             f"`{doc['command']}` at commit `{doc['commit']}` ({doc['date']}). Masked greedy "
             f"M@0; the dataset's dev on its layout rebuilt, leak-free graphs, the floors dev "
             f"set on data/floors' layout maps. Seeds {', '.join(map(str, args.seeds))}; the "
             f"verdict is a paired test over examples (per-example scores averaged over seeds).",
             "", "| model | dataset dev | floors dev |", "| --- | --- | --- |"]
    for arm in ("bundled", *ARMS):
        per = seeds[arm]
        lines.append(f"| {arm} | {table[arm]['dataset dev']:.2f} "
                     f"({', '.join(f'{v:.2f}' for v in per['dataset dev'])}) | "
                     f"{table[arm]['floors dev']:.2f} "
                     f"({', '.join(f'{v:.2f}' for v in per['floors dev'])}) |")
    lines += ["", "| forms - control | gap | 95% interval | p |", "| --- | --- | --- | --- |"]
    for s in sets:
        v = verdict[s]
        lines.append(f"| {s} | {v['gap']:+.2f} | [{v['ci95'][0]:+.2f}, {v['ci95'][1]:+.2f}] | "
                     f"{v['p']:.3f} |")
    write_atomic(out / "verdicts.md", "\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
