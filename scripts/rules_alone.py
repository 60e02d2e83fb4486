"""The route reader and search alone (no model): how often the search's cheapest walk is the
gold plan on the two dev sets, and which requests it misses. What a change to the rules is
checked with: run it before and after, and compare the miss lists (`--misses FILE` writes
them, one id a line; `--against FILE` prints what the change fixed and what it broke).

    python scripts/rules_alone.py --misses /tmp/before.txt
    python scripts/rules_alone.py --against /tmp/before.txt

Dev only: the floors dev set (data/floors) and the dataset's dev split on the bundled model's
graphs (layout rebuilt, leak-free). Test splits are never read.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from navplan.core.paths import BUNDLED_MODEL
from navplan.data.batch import example_items
from navplan.data.dataset import dataset_for
from navplan.experiments.floors.devset import DEFAULT_FLOORS, load_floors
from navplan.routes.search import search_routes
from navplan.translate.checkpoint import load_checkpoint


def top_walk(instruction: str, m, start: str) -> list[str]:
    s = search_routes(instruction, m, start)
    return list(s.candidates[0].behaviors) if s is not None and s.candidates else []


def misses(floors_dir, data) -> dict[str, list[str]]:
    """{set: [ids the search's cheapest walk gets wrong]} and prints each set's accuracy."""
    out: dict[str, list[str]] = {}
    items = [(it.id, it.instruction, fl.map, it.start, list(it.behaviors))
             for fl in load_floors(floors_dir) for it in fl.items]
    model, _ = load_checkpoint(BUNDLED_MODEL)
    ds = dataset_for(model.config, data)
    dev = ds.examples["dev"]
    dev_items = [(f"dev-{ex.index}", " ".join(bi.tokens), bi.map, bi.start, list(ex.behaviors))
                 for ex, bi in zip(dev, example_items(dev, ds.maps))]
    for name, rows in (("floors", items), ("dataset dev", dev_items)):
        wrong = [i for i, text, m, start, gold in rows if top_walk(text, m, start) != gold]
        out[name] = wrong
        print(f"{name}: {len(rows) - len(wrong)}/{len(rows)} = "
              f"{100 * (len(rows) - len(wrong)) / len(rows):.2f}")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--floors", default=str(DEFAULT_FLOORS))
    ap.add_argument("--data", default=None, help="the dataset's directory (NAVPLAN_DATA)")
    ap.add_argument("--misses", help="write the missed ids here")
    ap.add_argument("--against", help="an earlier --misses file: print what changed")
    args = ap.parse_args(argv)
    found = misses(args.floors, args.data)
    ids = sorted(i for wrong in found.values() for i in wrong)
    if args.misses:
        Path(args.misses).write_text("\n".join(ids) + "\n")
    if args.against:
        before = set(Path(args.against).read_text().split())
        print("fixed:", " ".join(sorted(before - set(ids))) or "none")
        print("broke:", " ".join(sorted(set(ids) - before)) or "none")
    return 0


if __name__ == "__main__":
    sys.exit(main())
