"""`navplan data report`: what the dataset holds, split by split, to check it against its README
(and to see at a glance whether the graphs are the originals or rebuilt ones)."""
from __future__ import annotations

import json
import sys
import threading
from typing import Sequence
from collections import Counter, defaultdict

from .common import add_data_arg
from ...core.domain import TURN_BEHAVIORS
from ...data.dataset import SPLIT_TITLES, load_dataset
from ...maps.layout import reconstruct


def register(sub) -> None:
    p = sub.add_parser("data", help="inspect the dataset")
    dsub = p.add_subparsers(dest="data_command", metavar="ACTION")
    dsub.required = True
    r = dsub.add_parser("report", help="per-split counts: examples, maps, plan and instruction "
                        "lengths, graph sizes, graph source")
    add_data_arg(r)
    r.add_argument("--json", action="store_true", help="print the report as JSON")
    r.add_argument("--graphs", choices=("layout", "coarse"), default="layout",
                   help="which rebuild to report when the original graphs are absent")
    r.add_argument("--protocol", choices=("leak-free", "all-plans"), default="leak-free")
    r.set_defaults(func=report)


def _quantile(xs: Sequence[float], q: float) -> float:
    """Linear interpolation between order statistics (numpy's default), without numpy."""
    s = sorted(xs)
    pos = (len(s) - 1) * q
    lo = int(pos)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (pos - lo)


def _load_with_status(data, graphs="layout", protocol="leak-free"):
    # Loading takes over a second on the full dataset; say so on stderr, but only if it is slow,
    # so quick runs and tests stay quiet. The status line is erased again on a terminal.
    shown = threading.Event()

    def show():
        shown.set()
        print("navplan: loading the dataset ...", end="\r" if sys.stderr.isatty() else "\n",
              file=sys.stderr, flush=True)

    timer = threading.Timer(1.0, show)
    timer.start()
    try:
        return load_dataset(data, graphs=graphs, protocol=protocol)
    finally:
        timer.cancel()
        if shown.is_set() and sys.stderr.isatty():
            print("\033[K", end="", file=sys.stderr, flush=True)


def _misses(exs) -> tuple[float, dict]:
    """Share of gold plans that run on their example's graph and end at the goal alone, and why
    the others do not."""
    why: Counter = Counter()
    for ex in exs:
        g = ex.graph
        w = g.walk(ex.start, ex.behaviors)
        if w.executable and w.end_nodes == frozenset([ex.goal]):
            continue
        nodes = set(g.nodes)
        if w.executable and len(w.end_nodes) > 1:
            why["ends at several nodes (the graph cannot tell them apart)"] += 1
        elif w.executable:
            why["ends somewhere else (a plan that stops in a corridor)"] += 1
        elif ex.goal not in nodes or ex.start not in nodes:
            why["a door no other plan visits"] += 1
        elif ex.behaviors[w.failed_at] in TURN_BEHAVIORS:
            why["a turn no other plan takes there"] += 1
        else:
            why["a corridor stretch no other plan walks"] += 1
    return 1 - sum(why.values()) / len(exs), dict(why)


def layout_report(ds) -> dict:
    """Corridors, slots and doors of the layout rebuilt from every plan, per map."""
    plans = defaultdict(list)
    for split, exs in ds.examples.items():
        for ex in exs:
            plans[ex.map_id].append((f"{split}:{ex.index + 1}", ex.plan))
    layouts = [reconstruct(ps, m) for m, ps in plans.items()]
    per_map = [lay.summary() for lay in layouts]
    doors = [x["doors"] for x in per_map]
    return {"maps": len(layouts), "corridors": sum(x["corridors"] for x in per_map),
            "slots": sum(x["slots"] for x in per_map),
            "doors_per_map": {"min": min(doors), "median": _quantile(doors, 0.5), "max": max(doors)},
            "conflicts": sum(x["conflicts"] for x in per_map),
            "conflict_list": [f"{lay.name}: {c.what} (plans {', '.join(map(str, c.plans[:5]))})"
                              for lay in layouts for c in lay.conflicts],
            "undecided": [f"{lay.name}: {u}" for lay in layouts for u in lay.undecided]}


def build_report(ds) -> dict:
    train_maps = {ex.map_id for ex in ds.examples.get("train", [])}
    splits = {}
    for split, exs in ds.examples.items():
        if not exs:
            continue
        maps = sorted({ex.map_id for ex in exs})
        nb = [len(ex.behaviors) for ex in exs]
        nw = [len(ex.tokens) for ex in exs]
        nraw = [len(ex.instruction.split()) for ex in exs]  # the README counts these
        nt = [len(g.triplets) for g in {id(ex.graph): ex.graph for ex in exs}.values()]
        executable, misses = _misses(exs)
        splits[split] = {
            "title": SPLIT_TITLES.get(split, split),
            "examples": len(exs),
            "maps": len(maps),
            "maps_seen_in_train": len(set(maps) & train_maps),
            "behaviors_per_plan": {"min": min(nb), "mean": sum(nb) / len(nb), "max": max(nb)},
            "tokens_per_instruction": {"median": _quantile(nw, 0.5), "p99": _quantile(nw, 0.99),
                                       "max": max(nw)},
            "words_per_instruction_raw": {"median": _quantile(nraw, 0.5),
                                          "p99": _quantile(nraw, 0.99), "max": max(nraw)},
            "triplets_per_map": {"min": min(nt), "median": _quantile(nt, 0.5), "max": max(nt)},
            "executable": executable,
            "not_executable_because": misses,
        }
    nt_all = [len(m.triplets) for m in ds.maps.values()]
    nb_all = [len(ex.behaviors) for exs in ds.examples.values() for ex in exs]
    rep = {
        "data_dir": str(ds.root),
        "graphs": ds.graph_source,
        "graph_label": ds.graph_label,
        "manifest": ds.manifest,
        "splits": splits,
        "all": {"examples": len(nb_all), "behaviors_min": min(nb_all),
                "behaviors_mean": sum(nb_all) / len(nb_all), "behaviors_max": max(nb_all),
                "maps": len(nt_all), "triplets_min": min(nt_all),
                     "triplets_median": _quantile(nt_all, 0.5), "triplets_max": max(nt_all)},
    }
    if ds.manifest.get("rebuild") == "layout":
        rep["layout"] = layout_report(ds)
    return rep


def report(args) -> int:
    rep = build_report(_load_with_status(args.data, args.graphs, args.protocol))
    if args.json:
        print(json.dumps(rep, indent=2))
        return 0
    print(f"dataset {rep['data_dir']}: {rep['graph_label']}")
    if rep["graphs"] == "rebuilt" and rep["manifest"].get("cache"):
        print(f"  rebuilt graphs written to {rep['manifest']['cache']}")
    cols = ("split", "examples", "maps (in train)", "behaviors min/mean/max",
            "tokens med/p99/max", "raw words med/p99/max", "triplets min/med/max",
            "gold runs")
    rows = []
    for name, s in rep["splits"].items():
        b, w, t = s["behaviors_per_plan"], s["tokens_per_instruction"], s["triplets_per_map"]
        rw = s["words_per_instruction_raw"]
        rows.append((f"{name} ({s['title']})" if s["title"] != name else name,
                     str(s["examples"]), f"{s['maps']} ({s['maps_seen_in_train']})",
                     f"{b['min']}/{b['mean']:.1f}/{b['max']}",
                     f"{w['median']:g}/{w['p99']:.0f}/{w['max']}",
                     f"{rw['median']:g}/{rw['p99']:.0f}/{rw['max']}",
                     f"{t['min']}/{t['median']:g}/{t['max']}", f"{100 * s['executable']:.1f}%"))
    widths = [max(len(c), *(len(r[i]) for r in rows)) for i, c in enumerate(cols)]
    for r in (cols, *rows):
        print("  ".join(v.ljust(wd) for v, wd in zip(r, widths)).rstrip())
    a = rep["all"]
    print(f"all {a['examples']} examples: {a['behaviors_min']} to {a['behaviors_max']} behaviors "
          f"a plan (mean {a['behaviors_mean']:.1f}); all {a['maps']} maps: {a['triplets_min']} "
          f"to {a['triplets_max']} triplets (median {a['triplets_median']:g})")
    print("(tokens: after navplan's tokenizer, punctuation included; raw words: whitespace-split "
          "text, as the dataset README counts them; triplets: of the examples' distinct graphs; "
          "gold runs: gold plans that execute on their example's graph and end at the goal alone)")
    for name, s in rep["splits"].items():
        for why, n in s["not_executable_because"].items():
            print(f"  {name}: {n} gold plan(s) do not run: {why}")
    if "layout" in rep:
        lay = rep["layout"]
        d = lay["doors_per_map"]
        print(f"layout (from every plan): {lay['corridors']} corridors, {lay['slots']} slots on "
              f"{lay['maps']} maps; doors a map {d['min']}-{d['max']} (median {d['median']:g}); "
              f"{lay['conflicts']} conflicting runs")
        for c in lay["conflict_list"]:
            print(f"  conflict: {c}")
        for u in lay["undecided"]:
            print(f"  not decided by the plans (chosen arbitrarily): {u}")
    return 0
