"""How the dataset's writers count doors, and how often a graph's count agrees with their words.

For every instruction whose goal is given by a plain ordinal ("... the second door on your
right", its last such phrase, not counted from a landmark: "next" and "... after the sink" are
left out; the gold plan entering a door on that side at its end), the
door the plan enters is numbered along the final corridor run on that side, by two rules:

- writers' (navplan.data.walk_counters, the walk counters' rule now): after a turn or a hall
  crossing the door at the corridor's first slot is the first door; after leaving a room the
  slot one came out at is not counted (neither one's own door nor the one straight across);
- entry never counts (the walk counters' rule before): the first slot never counts.

The count is read on each example's leak-free graph, and on it filled by navplan.data.dense:
``across`` (the door across at non-junction slots with one door) and ``sides`` (a door on every
empty side). Agreement: the share where the count is the ordinal's number.

    python scripts/counting_rule.py [--splits train dev test test_diff_maps] [--out FILE]
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))
from navplan.core.provenance import command_line, git_commit, today  # noqa: E402

ORDINALS = {"first": 1, "1st": 1, "second": 2, "2nd": 2, "third": 3, "3rd": 3, "fourth": 4,
            "4th": 4, "fifth": 5, "5th": 5}
# "the Nth door on your right", not counted from a landmark ("... after the sink"; "the next
# door" is nearly always that)
PHRASE = re.compile(r"\b(" + "|".join(ORDINALS) + r") (?:door|room|doorway|entrance|office)s? "
                    r"(?:on|to) (?:your|the) (left|right)\b(?! (?:\S+ ){0,2}"
                    r"(?:after|past|beyond|following)\b)")
SIDES = {"left": 0, "right": 1}
ENTRY = {0: "iol", 1: "ior"}


def plain_ordinal(tokens) -> tuple[int, int] | None:
    """(number, side) of the instruction's last "the Nth door on the left/right", or None."""
    found = PHRASE.findall(" ".join(tokens))
    if not found:
        return None
    word, side = found[-1]
    return ORDINALS[word], SIDES[side]


def door_numbers(m, start, behaviors, side) -> tuple[int, int] | None:
    """(writers' number, entry-never-counts number) of the door the plan's last step enters on
    ``side``, or None where the walk cannot be followed."""
    from navplan.data.walk_counters import WalkCount, here
    frontier, count = frozenset([start]), WalkCount()
    plain, at_entry = 0, True           # the old rule, followed beside the writers'
    for b in behaviors[:-1]:
        if b == "cf":
            if not at_entry:
                plain += here(m, frontier)[side]
            at_entry = False
        else:
            plain, at_entry = 0, True
        count = count.after(m, frontier, b)
        frontier = m.step(frontier, b)
        if not frontier:
            return None
    return count.door_number(side), plain + 1


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", help="dataset (default: $NAVPLAN_DATA, then ../shared/zang2018)")
    ap.add_argument("--splits", nargs="+", default=["train", "dev", "test", "test_diff_maps"])
    ap.add_argument("--out", help="write the figures as JSON here")
    args = ap.parse_args(argv)
    from navplan.data.dataset import example_graph, load_dataset
    from navplan.data.dense import densify
    dataset = load_dataset(args.data)
    commit = git_commit(short=True)
    command = command_line("python scripts/counting_rule.py", argv)
    print(f"command: {command}\ncommit {commit}; {dataset.graph_label}")
    figures = {}
    for split in args.splits:
        filled: dict[tuple[int, str], object] = {}
        agree: Counter = Counter()
        n = 0
        for ex in dataset.examples.get(split, []):
            ordinal = plain_ordinal(ex.tokens)
            if ordinal is None or not ex.behaviors or ex.behaviors[-1] != ENTRY[ordinal[1]]:
                continue
            number, side = ordinal
            n += 1
            g = example_graph(ex, dataset.maps)
            for variant in ("graph", "across", "sides"):
                if variant == "graph":
                    m = g
                else:
                    m = filled.get((id(g), variant))
                    if m is None:
                        m = filled[(id(g), variant)] = densify(g, variant)
                counts = door_numbers(m, ex.start, ex.behaviors, side)
                if counts is None:
                    continue
                agree[(variant, "writers")] += counts[0] == number
                agree[(variant, "entry never counts")] += counts[1] == number
        row = {f"{v} / {r}": round(100 * c / max(n, 1), 1) for (v, r), c in sorted(agree.items())}
        figures[split] = {"plain ordinals": n, **row}
        print(f"{split}: {n} plain ordinals; agreement %: " +
              ", ".join(f"{k} {v}" for k, v in row.items()))
    if args.out:
        Path(args.out).write_text(json.dumps({
            "command": command, "commit": commit, "date": today(),
            "graphs": dataset.graph_label, "figures": figures}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
