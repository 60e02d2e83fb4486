"""Which plans build which example's graph, when the original ``.graph`` files are absent.

Two ways to rebuild a map from plans (``mode``, one of :data:`navplan.core.domain.GRAPH_MODES`):

- ``coarse``: the union of the triplets the plans traverse (one node per corridor, ``cf`` a
  self-loop), :func:`navplan.maps.graph.rebuild_maps`;
- ``layout``: corridor geometry reconstructed from the plans, as position-aware graphs,
  :mod:`navplan.maps.layout`.

Two protocols (``protocol``, :data:`navplan.core.domain.PROTOCOLS`):

- ``all-plans``: one graph a map from the plans of every split (what earlier results used; a
  test example's own plan helps build its graph, so it is labelled as such);
- ``leak-free``: training examples share a graph from the train and dev plans of their map;
  every dev and test example gets a graph from every *other* plan of its map (leave one out).

Leave-one-out is cheap: where every piece of evidence an example's plan gives (its triplets, or
its corridor runs and turns) is also given by another plan, dropping it leaves the evidence set
and so the graph unchanged (for layouts: when the full evidence has no conflict, because the
reconstruction then depends only on the set of evidence), and the map's full graph is shared.
"""
from __future__ import annotations

from collections import Counter, defaultdict
from typing import Sequence

from .graph import Map, natural_key, rebuild_maps
from .layout import plan_runs, position_graph, reconstruct
from ..core.domain import ACROSS

VERSION = 1    # of the rebuild rules; part of the cache key, so a change rebuilds the cache
EVAL_SPLITS = ("dev", "test", "test_diff_maps")
TRAIN_POOL = ("train", "dev")


def evidence(plan: Sequence[str], mode: str) -> set:
    """What a plan tells a rebuild of its map."""
    trips = {(plan[i], plan[i + 1], plan[i + 2]) for i in range(0, len(plan) - 2, 2)}
    if mode == "coarse":
        return trips
    runs = plan_runs(plan)
    items: set = set(runs)
    items.update(("turn", a, b) for a, b in zip(runs, runs[1:]))
    items.update(t for t in trips if t[1] == ACROSS)
    return items


def build(mode: str, map_id: str, plans: list[tuple[object, Sequence[str]]]) -> tuple[Map, list]:
    """(graph, conflicts) of one map from ``(reference, plan)`` pairs."""
    if mode == "coarse":
        return rebuild_maps((map_id, p) for _, p in plans)[map_id], []
    layout = reconstruct(plans, map_id)
    graph = position_graph(layout)
    if not graph.triplets:
        # No plan of this pool walks a corridor from door to door (toy data: plans that stop
        # in a corridor): there is no geometry to read, so the map keeps its coarse graph.
        graph = rebuild_maps((map_id, p) for _, p in plans).get(map_id, graph)
    return graph, layout.conflicts


def rebuild_graphs(examples: dict, mode: str, protocol: str) -> tuple[dict[str, Map], dict]:
    """Give every example its ``graph``; return one graph a map (the training graph under
    ``leak-free``, the only one under ``all-plans``) and a summary for the manifest."""
    by_map: dict[str, list] = defaultdict(list)
    for split, exs in examples.items():
        for ex in exs:
            by_map[ex.map_id].append(((split, ex.index), ex.plan))
    full: dict[str, Map] = {}
    conflicts: dict[str, list] = {}
    for m in sorted(by_map, key=natural_key):
        full[m], conflicts[m] = build(mode, m, by_map[m])
    info: dict[str, int | str] = {"conflicts": sum(len(c) for c in conflicts.values())}
    if protocol == "all-plans":
        for exs in examples.values():
            for ex in exs:
                ex.graph = full[ex.map_id]
        info["rule"] = f"{mode} rebuild of each map from the plans of every split"
        return full, info

    train_maps: dict[str, Map] = {}
    for m in sorted(by_map, key=natural_key):
        pool = [(ref, p) for ref, p in by_map[m] if ref[0] in TRAIN_POOL]
        if pool:
            train_maps[m] = build(mode, m, pool)[0]
    for ex in examples.get("train", []):
        ex.graph = train_maps[ex.map_id]
    counts: dict[str, Counter] = {}
    for m, plans in by_map.items():
        counts[m] = Counter(item for _, p in plans for item in evidence(p, mode))
    rebuilt = shared = 0
    for split in EVAL_SPLITS:
        for ex in examples.get(split, []):
            m = ex.map_id
            mine = evidence(ex.plan, mode)
            if not conflicts[m] and all(counts[m][item] >= 2 for item in mine):
                ex.graph = full[m]
                shared += 1
            else:
                others = [(ref, p) for ref, p in by_map[m] if ref != (split, ex.index)]
                ex.graph = build(mode, m, others)[0] if others else Map([], name=m)
                rebuilt += 1
    info.update(rule=(f"{mode} rebuild; train examples: from the train and dev plans of their "
                      "map; dev and test examples: from every other plan of their map (leave "
                      "one out)"),
                leave_one_out_rebuilt=rebuilt, leave_one_out_shared=shared)
    return {**full, **train_maps}, info
