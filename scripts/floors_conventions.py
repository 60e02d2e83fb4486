"""How the dataset's writers count doors, measured on train: the conventions the hand-written
floors (data/floors/) follow in their gold plans.

    python scripts/floors_conventions.py [--split train] [--json FILE]

On the layout rebuilt graphs (every example's graph; train's are built from the train and dev
plans of its map), for each instruction whose last ordinal is "the Nth door/room on the
left/right" (N = 1..5; not counted from a landmark or a place passed) and whose plan ends entering a room on that
side, it walks the last corridor run of the gold plan: the entry position (where the plan came
into that corridor: out of a room, or by a turn or a hall crossing), k x `cf`, the goal. Then:

1. one `cf` per slot: how k relates to N (k - N after leaving a room, k - N + 1 after a turn);
2. the door straight across after leaving a room: when the entry slot has a door on the counted
   side, does N count it?
3. the door at a corridor's first slot after a turn or hall crossing: counted or not?
4. overall: the share of ordinals whose N equals the count of doors on the said side from the
   entry (each rule) to the goal.

Only train is read unless --split says otherwise; nothing here is tuned on a test split.
"""
from __future__ import annotations

import argparse
import json
import re
from collections import Counter

from navplan.core.provenance import command_line

ORDINALS = {"first": 1, "1st": 1, "second": 2, "2nd": 2, "third": 3, "3rd": 3,
            "fourth": 4, "4th": 4, "fifth": 5, "5th": 5}
_ORD = "|".join(ORDINALS)
# "the third door on your right", "the 2nd room on the left", "first doorway to the left"
ORDINAL_RE = re.compile(rf"\b({_ORD})\s+(?:\w+\s+)?(?:door|doorway|room|office|entrance|opening)s?"
                        rf"\b[^.,;]{{0,25}}?\b(?:on|to)\s+(?:the|your)\s+(left|right)\b", re.I)
ENTRIES_ROOM = {"ool", "oor"}
ENTRIES_TURN = {"lt", "rt", "sp", "chl", "chr", "chs"}


# an ordinal counted from a landmark or a place ("the first door after the window") is not
# counted from where the corridor is entered: its sentence is left out
RELATIVE_RE = re.compile(r"\b(after|past|pass|passes|passed|passing|beyond|once|until|when|"
                         r"opposite|across|before)\b", re.I)


def last_ordinal(text: str):
    """(N, side) of the instruction's last "Nth door on the left/right", or None where there
    is none or its sentence counts from something passed on the way."""
    found = list(ORDINAL_RE.finditer(text))
    if not found:
        return None
    m = found[-1]
    start = max(text.rfind(ch, 0, m.start()) for ch in ".!?;") + 1
    ends = [i for i in (text.find(ch, m.end()) for ch in ".!?;") if i >= 0]
    if RELATIVE_RE.search(text[start:min(ends) if ends else len(text)]):
        return None
    return ORDINALS[m.group(1).lower()], m.group(2).lower()


def door_on(graph, node: str, side: str) -> str | None:
    """The room whose door is on ``side`` of the position ``node`` (iol: left, ior: right)."""
    dst = graph.outgoing(node).get("iol" if side == "left" else "ior", [])
    return dst[0] if dst else None


def final_run(plan):
    """(entry behavior, entry node, k, goal behavior) of the plan's last corridor run."""
    nodes, beh = plan[0::2], plan[1::2]
    if len(beh) < 2 or beh[-1] not in ("iol", "ior"):
        return None
    j = len(beh) - 1            # the goal's entry behavior
    k = 0
    while j - 1 >= 0 and beh[j - 1] == "cf":
        j -= 1
        k += 1
    if j - 1 < 0:
        return None
    entry_b = beh[j - 1]
    return entry_b, nodes[j], k, beh[-1]


def measure(examples) -> dict:
    c = Counter()
    for ex in examples:
        o = last_ordinal(ex.instruction)
        if o is None:
            continue
        n, side = o
        fr = final_run(ex.plan)
        if fr is None:
            continue
        entry_b, entry_node, k, goal_b = fr
        if ("left" if goal_b == "iol" else "right") != side:
            c["side_mismatch"] += 1
            continue
        kind = "room" if entry_b in ENTRIES_ROOM else "turn" if entry_b in ENTRIES_TURN else None
        if kind is None:
            continue
        walk = ex.graph.walk(ex.start, ex.behaviors)
        if not walk.executable or walk.ambiguous:
            c["not_walkable"] += 1
            continue
        # positions of the final run: entry .. goal slot
        first = len(ex.behaviors) - 1 - k           # index of the entry position's frontier
        positions = [next(iter(walk.frontiers[first + i])) for i in range(k + 1)]
        doors = [door_on(ex.graph, p, side) for p in positions]
        counted_with = sum(d is not None for d in doors)            # entry slot counted
        counted_without = sum(d is not None for d in doors[1:])     # entry slot not counted
        c[f"{kind}:n"] += 1
        c[f"{kind}:k-N={k - n + (1 if kind == 'turn' else 0):+d}"] += 1
        entry_door = doors[0]
        if kind == "room" and entry_door == ex.start:
            entry_door = None            # the room one left is on that side: never counted
        if entry_door is not None:
            c[f"{kind}:entry_door"] += 1
            if n == counted_without:
                c[f"{kind}:entry_door:not_counted_fits"] += 1
            if n == counted_with:
                c[f"{kind}:entry_door:counted_fits"] += 1
        rule = counted_without if kind == "room" else counted_with
        c[f"{kind}:rule_fits"] += n == rule
        c[f"{kind}:never_entry_fits"] += n == counted_without
        # where every counted slot holds a door on that side (no door missing from the graph)
        span = doors[1:] if kind == "room" else doors
        if all(d is not None for d in span):
            c[f"{kind}:dense"] += 1
            c[f"{kind}:dense_rule_fits"] += n == rule
    return dict(sorted(c.items()))


def report(c: dict) -> str:
    lines = []
    for kind, what in (("room", "after leaving a room (ool/oor)"),
                       ("turn", "after a turn or hall crossing (lt/rt/sp/ch*)")):
        n = c.get(f"{kind}:n", 0)
        if not n:
            continue
        lines.append(f"{what}: {n} ordinals")
        off = {k.split("=")[1]: v for k, v in c.items() if k.startswith(f"{kind}:k-N=")}
        base = "k - N" if kind == "room" else "k - (N - 1)"
        lines.append(f"  {base} (0: one cf per slot, every slot a door on that side): " +
                     ", ".join(f"{d}: {v}" for d, v in sorted(off.items(), key=lambda x: int(x[0]))))
        e = c.get(f"{kind}:entry_door", 0)
        what_door = "the door straight across" if kind == "room" else "a door at the first slot"
        lines.append(f"  {what_door} on the counted side: {e} cases; N fits it NOT counted: "
                     f"{c.get(f'{kind}:entry_door:not_counted_fits', 0)}, counted: "
                     f"{c.get(f'{kind}:entry_door:counted_fits', 0)}")
        lines.append(f"  the rule (room: entry slot not counted; turn: counted) fits "
                     f"{c.get(f'{kind}:rule_fits', 0)}/{n} = "
                     f"{100 * c.get(f'{kind}:rule_fits', 0) / n:.1f}%; the entry slot never "
                     f"counted fits {100 * c.get(f'{kind}:never_entry_fits', 0) / n:.1f}%")
        d = c.get(f"{kind}:dense", 0)
        if d:
            lines.append(f"  where every counted slot has a door on that side ({d}): the rule "
                         f"fits {100 * c.get(f'{kind}:dense_rule_fits', 0) / d:.1f}%")
    lines.append(f"said side differs from the plan's last door: {c.get('side_mismatch', 0)}")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--split", default="train", choices=("train", "dev"))
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args(argv)
    from navplan.data.dataset import load_dataset
    ds = load_dataset(splits=(args.split,))
    c = measure(ds.examples[args.split])
    print(f"{args.split} ({ds.graph_label}):")
    print(report(c))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"split": args.split, "graphs": ds.graph_label, "counts": c,
                       "command": command_line("python scripts/floors_conventions.py", argv)},
                      f, indent=2)
            f.write("\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
