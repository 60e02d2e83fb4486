"""Read-back of the route reader on generated instructions in users' forms and registers
(navplan.data.forms): how often the route search alone (the reader's sketch, the map's walks
ranked by the sketch's cost only, no model) gives exactly the gold plan, per form and per
register, and how often the sketch holds what the generator meant, clause by clause.

    python scripts/generator_readback.py --n 2000 --seed 1    # writes results/generator-readback.json

A clause is read back where the sketch's part equals the generator's meaning
(navplan.data.forms Meant): the exit's side (the room across: as the exit or as the door across
the start); the turns' ways in order (a junction passed straight may be read as a straight turn
or not at all) and, where the ways are right and the words say them, each turn's hall
crossing, its Nth opening, "at the end"; the goal's side where said, its count (N, from an
anchor where one was said: the same landmark or room, "after" or "at"), "the last", "at the
end" (or "the last": the same door), its name; a goal-only request read as one, to the room
named. A form's clause figure is over the clauses that form says (``ordinal``: the goal's side
and N; ``counted-turn``: the turns and their counts; ``named-goal``: the name; ...); a
register's, over every clause of its examples. The table goes to the .md beside the .json, with
a few misread instructions per form.
"""
from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
from collections import defaultdict
from pathlib import Path

from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, utc_now
from navplan.data.forms import FORMS, REGISTERS, Meant, form_examples, take_forms
from navplan.routes.search import search_routes

OUT = Path("results/generator-readback.json")
EXAMPLES_KEPT = 3          # misread instructions kept per form


def _turns_ok(meant: Meant, turns) -> dict[str, bool]:
    """The turns read back: their ways in order ("turns"), and where said, each one's hall
    crossing ("hall"), its Nth opening ("turn-count") and "at the end" ("turn-end"); a junction
    the words pass straight may be read as a straight turn or as nothing."""
    said = [(t.direction, t.hall, t.nth, t.at_end) for t in turns]
    optional = sorted(meant.optional_turns)
    for k in range(len(optional) + 1):
        for dropped in itertools.combinations(optional, k):
            want = [t for i, t in enumerate(meant.turns) if i not in dropped]
            if len(want) == len(said) and all(m[0] == s[0] for m, s in zip(want, said)):
                pairs = list(zip(want, said))
                out = {"turns": True}
                if any(m[1] for m, _ in pairs):
                    out["hall"] = all(s[1] for m, s in pairs if m[1])
                if any(m[2] and m[2] >= 2 for m, _ in pairs):
                    out["turn-count"] = all(s[2] == m[2] for m, s in pairs if m[2] and m[2] >= 2)
                if any(m[3] for m, _ in pairs):
                    out["turn-end"] = all(s[3] for m, s in pairs if m[3])
                return out
    out = {"turns": False}
    for key, i in (("hall", 1), ("turn-end", 3)):
        if any(m[i] for m in meant.turns):
            out[key] = False
    if any(m[2] and m[2] >= 2 for m in meant.turns):
        out["turn-count"] = False
    return out


def clause_checks(meant: Meant, sketch) -> dict[str, bool]:
    """Each clause the generator meant, and whether the sketch holds it."""
    goal = sketch.goal
    out = {}
    if meant.destination:
        out["request"] = bool(sketch.destination) and set(goal.rooms) == set(meant.rooms)
        return out
    if meant.exit == "across":       # "the room across": an exit, or a door across the start
        out["exit"] = sketch.exit == "across" or goal.relation == "across"
    elif meant.exit is not None:
        out["exit"] = sketch.exit == meant.exit
    if meant.exit != "across":
        out.update(_turns_ok(meant, sketch.turns))
    if meant.side is not None:
        out["side"] = goal.side == meant.side
    if meant.nth is not None:
        out["count"] = goal.nth == meant.nth
    if meant.last:
        out["last"] = goal.last
    if meant.at_end:
        out["end"] = goal.at_end or goal.last
    if meant.relation is not None:
        a = goal.anchor
        out["anchor"] = goal.relation == meant.relation and a is not None and (
            a.landmark == meant.landmark if meant.landmark else meant.anchor_room in a.rooms)
    if meant.rooms:
        out["name"] = set(goal.rooms) == set(meant.rooms)
    return out


# the clauses each form says (a form absent here is judged on all of its example's clauses)
FORM_CLAUSES = {
    "exit": ("exit",), "across": ("exit",),
    "turn": ("turns", "turn-end"), "counted-turn": ("turns", "turn-count"),
    "pass-corridor": ("turns",), "straight": ("turns",), "hall": ("turns", "hall"),
    "ordinal": ("side", "count"), "ordinal-high": ("side", "count"),
    "door-count": ("side", "count"), "next": ("side", "count"),
    "last": ("side", "last"), "end": ("side", "end"),
    "landmark-after": ("side", "count", "anchor"), "landmark-by": ("side", "anchor"),
    "room-anchor": ("count", "anchor"), "named-goal": ("name",), "goal-only": ("request",),
    "place-name": ("name", "anchor", "request"), "digits": ("count", "turn-count"),
}


def readback(n: int, seed: int) -> dict:
    drawn = take_forms(form_examples(seed), n)
    by_form = defaultdict(lambda: [0, 0, 0, 0])      # examples, exact, clause-ok, clause-judged
    by_register = defaultdict(lambda: [0, 0, 0, 0])
    clauses = defaultdict(lambda: [0, 0])            # clause -> [right, judged]
    misread = defaultdict(list)
    exact_all = 0
    for f in drawn:
        ex = f.example
        s = search_routes(ex.instruction, ex.graph, ex.start)
        top = list(s.candidates[0].behaviors) if s is not None and s.candidates else []
        exact = top == ex.behaviors
        exact_all += exact
        checks = clause_checks(f.meant, s.sketch) if s is not None else {}
        for name, ok in checks.items():
            clauses[name][0] += ok
            clauses[name][1] += 1
        row = by_register[f.register]
        row[0] += 1
        row[1] += exact
        row[2] += all(checks.values())
        row[3] += 1
        for form in f.forms:
            row = by_form[form]
            row[0] += 1
            row[1] += exact
            mine = {k: v for k, v in checks.items() if k in FORM_CLAUSES.get(form, checks)}
            if mine:
                row[2] += all(mine.values())
                row[3] += 1
            if (not exact or not all(mine.values())) and len(misread[form]) < EXAMPLES_KEPT:
                misread[form].append({
                    "instruction": ex.instruction, "register": f.register,
                    "gold": " ".join(ex.behaviors), "search": " ".join(top),
                    "sketch": s.sketch.describe() if s is not None else None,
                    "clauses_misread": sorted(k for k, v in mine.items() if not v)})

    def table(rows, names):
        return {k: {"n": rows[k][0], "exact": round(rows[k][1] / rows[k][0], 4),
                    "clauses": round(rows[k][2] / rows[k][3], 4) if rows[k][3] else None}
                for k in names if rows[k][0]}
    return {
        "n": n, "seed": seed,
        "exact": round(exact_all / n, 4),
        "per_form": table(by_form, FORMS),
        "per_register": table(by_register, REGISTERS),
        "per_clause": {k: {"judged": v[1], "right": round(v[0] / v[1], 4)}
                       for k, v in sorted(clauses.items())},
        "misread": dict(misread),
    }


def table_text(res: dict) -> str:
    lines = [f"Route search alone on {res['n']} generated instructions (seed {res['seed']}): "
             f"exact plan {100 * res['exact']:.1f}%."]
    for title, rows in (("form", res["per_form"]), ("register", res["per_register"])):
        lines += ["", f"| {title} | n | exact plan % | clauses read back % |",
                  "|---|---:|---:|---:|"]
        for k, r in rows.items():
            c = "" if r["clauses"] is None else f"{100 * r['clauses']:.1f}"
            lines.append(f"| {k} | {r['n']} | {100 * r['exact']:.1f} | {c} |")
    lines += ["", "| clause | judged | right % |", "|---|---:|---:|"]
    for k, r in res["per_clause"].items():
        lines.append(f"| {k} | {r['judged']} | {100 * r['right']:.1f} |")
    return "\n".join(lines) + "\n"


def markdown(res: dict) -> str:
    """The results as a page: how they were made, the tables, and misread instructions."""
    head = (f"# The route reader on generated users' instructions\n\n"
            f"`{res['command']}` at commit `{res['commit']}`, {res['date']} "
            f"({res['seconds']} s). Made by `scripts/generator_readback.py` (its docstring says "
            f"what each figure counts) from `navplan.data.forms`; the figures are also in "
            f"`generator-readback.json`. Generated floors and words only: no dev instruction "
            f"was read to write the generator.\n\n")
    out = [head + table_text(res), "", "## Misread instructions, a few per form", ""]
    for form, rows in res["misread"].items():
        out.append(f"- **{form}**")
        for m in rows:
            out.append(f"  - ({m['register']}) \"{m['instruction']}\": gold `{m['gold']}`, "
                       f"search `{m['search'] or '(none)'}`; clauses misread: "
                       f"{', '.join(m['clauses_misread']) or 'none'}")
    return "\n".join(out) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=2000, help="generated examples (default 2000)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", default=str(OUT), help=f"results file (default {OUT})")
    args = ap.parse_args(argv)
    if args.n < 1:
        ap.error("--n must be at least 1")
    t0 = time.time()
    res = readback(args.n, args.seed)
    res = {"command": command_line("python scripts/generator_readback.py", argv),
           "commit": git_commit(), "date": utc_now(),
           "seconds": round(time.time() - t0, 1), **res}
    print(table_text(res))
    out = Path(args.json)
    write_atomic(out, json.dumps(res, indent=1) + "\n")
    write_atomic(out.with_suffix(".md"), markdown(res))
    print(f"wrote {out} and {out.with_suffix('.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
