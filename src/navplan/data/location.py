"""Location-aware decoder input (Config.location_input): where the walk is now, as the
triplets that leave it.

At every decoder step the model adds to its input a projection of the mean context row (the
fused encoding C) of the triplets leaving the node(s) the walk is at: what the instruction says
about the doors and turns the robot can take from here. In training the walk is the gold one;
in decoding it is the decoded one, followed on the map. This module turns walks into the
(walks, triplets) weights that average those rows; the model (model/translator.py) applies them.
A walk with nowhere to go (an empty frontier, a dead end) reads a row of zeros.
"""
from __future__ import annotations

from typing import Collection, Iterable, NamedTuple, Sequence

import torch

from ..maps.graph import Map


def _spread(row: torch.Tensor, m: Map, frontier) -> None:
    """Write into ``row`` 1/k at the k triplets leaving ``frontier`` (none: it stays zero)."""
    rows = m.rows_leaving(frontier)
    if rows:
        row[rows] = 1.0 / len(rows)


def weights_at(walks: Iterable[tuple[Map, Collection[str]]], width: int, device=None
               ) -> torch.Tensor:
    """(walks, width) weights, each row 1/k at the k triplets leaving that walk's frontier
    (``walks``: (map, frontier) pairs; ``width``: the batch's padded triplet count). Written
    with one indexed assignment for the whole batch (a decoder asks at every step)."""
    sparse = sparse_weights_at(walks)
    out = torch.zeros(sparse.n, width)
    out[sparse.rows, sparse.cols] = sparse.vals
    return out if device is None else out.to(device)


class SparseWeights(NamedTuple):
    """weights_at's rows without their zeros, what a decoder's step reads: walk ``rows[k]``
    gives ``vals[k]`` to triplet ``cols[k]``; ``n`` walks. A walk leaves a few of its map's
    triplets, so reading these costs a few rows a walk where the dense form costs the whole
    padded width (with names, a sixth of batched decoding)."""
    rows: torch.Tensor
    cols: torch.Tensor
    vals: torch.Tensor
    n: int


def sparse_weights_at(walks: Iterable[tuple[Map, Collection[str]]], device=None
                      ) -> SparseWeights:
    """:func:`weights_at`'s weights as (walk, triplet, weight) triples."""
    rows, cols, vals = [], [], []
    n = 0
    for i, (m, frontier) in enumerate(walks):
        n = i + 1
        leaving = m.rows_leaving(frontier)
        if leaving:
            rows += [i] * len(leaving)
            cols += leaving
            vals += [1.0 / len(leaving)] * len(leaving)
    return SparseWeights(torch.tensor(rows, dtype=torch.long, device=device),
                         torch.tensor(cols, dtype=torch.long, device=device),
                         torch.tensor(vals, device=device), n)


# maps up to this many triplets have every node's read made at a decode's first step (a few
# rows of products each, where a bigger map's decode reads only the few nodes it walks)
NODE_READS_TRIPLETS = 1024


def node_weights(m: Map) -> tuple[dict[frozenset, int], SparseWeights]:
    """Every node of ``m`` as a frontier of its own: (frontier -> its row, the rows'
    :func:`sparse_weights_at`), made once a map and kept on it, as its steps are (a decode on
    a known map reads the rows of the nodes its walks reach from them)."""
    kept = getattr(m, "_node_weights", None)
    if kept is None:
        frontiers = [frozenset([n]) for n in m.nodes]
        kept = ({f: i for i, f in enumerate(frontiers)},
                sparse_weights_at((m, f) for f in frontiers))
        try:
            m.__dict__["_node_weights"] = kept     # one store: atomic for two threads
        except AttributeError:          # a map type that keeps nothing: made each time
            pass
    return kept


def gold_weights(maps: Sequence[Map], starts: Sequence[str], plans: Sequence[Sequence[str]],
                 steps: int, width: int, device=None) -> torch.Tensor:
    """(B, steps, width) weights along each gold plan, row t after t behaviors (row 0 is the
    start); rows past a plan's end, or past a step its map cannot take, are zeros."""
    out = torch.zeros(len(maps), steps, width)
    for i, (m, start, plan) in enumerate(zip(maps, starts, plans)):
        for t, frontier in enumerate(m.walk(start, plan).frontiers[:steps]):
            _spread(out[i, t], m, frontier)
    return out if device is None else out.to(device)
