"""The routes decoder against the model's masked greedy decoder, on one model (the bundled one
by default): the floors dev set per building and per kind, the dataset's splits with paired
tests, the misses classified, the speed of one answer. Writes results/routes/ (results.json,
table.md, predictions/).

The dataset rows are scored on the layout-rebuilt, leak-free graphs the model was trained on;
the floors on data/floors' layout maps (drawn with every door). dev and the floors are what
the decoder's reranker was fitted and chosen on (its cross-validated figures are in
navplan/bundled/rerank.json); test and test_diff_maps were read once, for this report.

    python scripts/evaluate_routes.py                    # everything
    python scripts/evaluate_routes.py --splits dev       # dev and the floors only
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections import Counter
from pathlib import Path

from navplan.api import Navigator
from navplan.core.errors import NavplanError
from navplan.core.provenance import (command_line, git_commit, machine_info, repo_path, torch_info,
                                     utc_now)
from navplan.data.dataset import dataset_for
from navplan.experiments.evaluate import predict, write_predictions
from navplan.experiments.floors.devset import (DEFAULT_FLOORS, load_floors, predict_floors,
                                               score_floors)
from navplan.experiments.metrics import paired_gap, score
from navplan.routes.search import search_routes

DECODERS = ("masked", "routes")
SPLIT_NAMES = {"dev": "dev", "test": "Test-Repeated", "test_diff_maps": "Test-New"}


def classify(item, m, pred: list[str]) -> str:
    """Why the routes decoder missed an item of the floors."""
    s = search_routes(item.instruction, m, item.start)
    if s is None:
        return "no corridor positions"
    gold = s.fit_of(item.behaviors)
    mine = s.fit_of(pred)
    if gold is None:
        return "gold beyond the search (more than 3 turns)"
    if mine is not None and gold.total > mine.total + 1e-9:
        broken = [p for p, v in gold.parts.items() if v > 0 and p != "length"]
        return "reading: the sketch prefers another walk (gold breaks " + \
            (", ".join(broken) or "nothing") + ")"
    return "reranker: the sketch ranks gold at least as well, the model's plan was taken"


def speed(nav, floors, decoder, n=60) -> dict:
    """Milliseconds per translation, one at a time, as a user calls it (default answer), on
    the first ``n`` floors requests the decoder answers (a request it refuses with a reason,
    no word it can read, is left out and counted)."""
    items = [(it, fl.map) for fl in floors for it in fl.items]
    times, refused = [], 0
    for k, (it, m) in enumerate(items):
        if len(times) == n:
            break
        try:
            if k < 5:
                nav.translate(it.instruction, m, it.start, decoder=decoder)   # warm the caches
            t0 = time.perf_counter()
            nav.translate(it.instruction, m, it.start, decoder=decoder)
            times.append(1000 * (time.perf_counter() - t0))
        except NavplanError:
            refused += 1
    times.sort()
    return {"n": len(times), "refused": refused, "p50_ms": statistics.median(times),
            "p90_ms": times[int(0.9 * (len(times) - 1))], "mean_ms": statistics.mean(times)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default=None, help="checkpoint (default: the bundled model)")
    ap.add_argument("--data", default=None)
    ap.add_argument("--floors", default=str(DEFAULT_FLOORS))
    ap.add_argument("--splits", nargs="+", default=list(SPLIT_NAMES), choices=list(SPLIT_NAMES))
    ap.add_argument("--out", default="results/routes")
    args = ap.parse_args(argv)
    out = Path(args.out)
    (out / "predictions").mkdir(parents=True, exist_ok=True)
    nav = Navigator.load(args.model, threads=1)
    res = {"command": command_line("python scripts/evaluate_routes.py", argv),
           "commit": git_commit(), "date": utc_now(), "model": repo_path(nav.path),
           "torch": torch_info(), "machine": machine_info(),
           "graphs": {"dataset": "layout rebuilt, leak-free (the model's own)",
                      "floors": "data/floors layout maps, every door drawn"},
           "dataset": {}, "floors": {}}
    # the floors
    floors = load_floors(args.floors)
    preds = {}
    for d in DECODERS:
        t0 = time.time()
        preds[d] = predict_floors(nav, floors, d)
        res["floors"][d] = score_floors(floors, preds[d])
        print(f"floors {d}: M@0 {res['floors'][d]['all']['M@0']:.2f} "
              f"({time.time() - t0:.0f} s)", file=sys.stderr)
    items = {it.id: (it, fl.map) for fl in floors for it in fl.items}
    exact = {d: [float(preds[d][i].behaviors == items[i][0].behaviors) for i in items]
             for d in DECODERS}
    res["floors"]["paired"] = paired_gap([exact["routes"]], [exact["masked"]])
    misses = []
    for i, (it, m) in items.items():
        p = preds["routes"][i].behaviors
        if p != it.behaviors:
            misses.append({"id": i, "kinds": list(it.kinds), "instruction": it.instruction,
                           "gold": " ".join(it.behaviors), "pred": " ".join(p),
                           "class": classify(it, m, p)})
    res["floors"]["misses"] = misses
    res["floors"]["miss_classes"] = dict(Counter(x["class"].split(":")[0] for x in misses))
    for d in DECODERS:
        res["floors"][d].pop("items")
    # the dataset
    ds = dataset_for(nav.model.config, args.data)
    for split in args.splits:
        exs = ds.examples[split]
        row = {}
        per = {}
        for d in DECODERS:
            t0 = time.time()
            plans = predict(nav.model, exs, ds.maps, d)
            write_predictions(out / "predictions" / f"{d}-{split}.txt", plans)
            got = [p.behaviors for p in plans]
            row[d] = score(got, [ex.behaviors for ex in exs])
            per[d] = [float(list(g) == list(ex.behaviors)) for g, ex in zip(got, exs)]
            print(f"{split} {d}: M@0 {row[d]['M@0']:.2f} ({time.time() - t0:.0f} s)",
                  file=sys.stderr)
        row["paired"] = paired_gap([per["routes"]], [per["masked"]])
        res["dataset"][split] = row
    # one answer's time, one thread, as a user calls it
    res["speed"] = {d: speed(nav, floors, d) for d in DECODERS}
    (out / "results.json").write_text(json.dumps(res, indent=1) + "\n")
    (out / "table.md").write_text(table(res))
    print(table(res))
    return 0


def table(res) -> str:
    lines = [f"# The routes decoder against masked greedy\n",
             f"`{res['command']}` at commit `{res['commit'][:7]}` ({res['date']}), model "
             f"`{res['model']}`. Dataset: {res['graphs']['dataset']}; floors: "
             f"{res['graphs']['floors']}. dev and the floors chose and fitted the reranker "
             "(its cross-validated figures: navplan/bundled/rerank.json).\n",
             "| set | masked M@0 | routes M@0 | gain [95% paired interval] |",
             "| --- | --- | --- | --- |"]
    f = res["floors"]
    pg = f["paired"]
    lines.append(f"| floors dev ({f['masked']['all']['n']}) | {f['masked']['all']['M@0']:.2f} | "
                 f"{f['routes']['all']['M@0']:.2f} | {pg['gap']:+.2f} "
                 f"[{pg['ci95'][0]:+.2f}, {pg['ci95'][1]:+.2f}] |")
    for split, row in res["dataset"].items():
        pg = row["paired"]
        lines.append(f"| {SPLIT_NAMES[split]} ({row['masked']['n']}) | {row['masked']['M@0']:.2f} | "
                     f"{row['routes']['M@0']:.2f} | {pg['gap']:+.2f} "
                     f"[{pg['ci95'][0]:+.2f}, {pg['ci95'][1]:+.2f}] |")
    lines += ["", "## The floors per kind", "", "| kind | n | masked | routes |",
              "| --- | --- | --- | --- |"]
    for k, v in f["routes"]["kinds"].items():
        lines.append(f"| {k} | {v['n']} | {f['masked']['kinds'][k]['M@0']:.1f} | "
                     f"{v['M@0']:.1f} |")
    lines += ["", "## The floors per building", "", "| building | n | masked | routes |",
              "| --- | --- | --- | --- |"]
    for b, v in f["routes"]["buildings"].items():
        lines.append(f"| {b} | {v['n']} | {f['masked']['buildings'][b]['M@0']:.1f} | "
                     f"{v['M@0']:.1f} |")
    lines += ["", "## The floors' misses of the routes decoder, by cause", ""]
    for c, n in sorted(f["miss_classes"].items(), key=lambda t: -t[1]):
        lines.append(f"- {c}: {n}")
    lines += ["", "## One answer's time (ms, one thread, floors instructions one at a time)",
              "", "| decoder | p50 | p90 | mean |", "| --- | --- | --- | --- |"]
    for d, v in res["speed"].items():
        lines.append(f"| {d} | {v['p50_ms']:.1f} | {v['p90_ms']:.1f} | {v['mean_ms']:.1f} |")
    m = res["machine"]
    lines.append(f"\nMachine: {m.get('cpu', m)}.")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())
