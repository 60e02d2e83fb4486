"""The map mask every masked decoder shares: which tokens may come next on a walk.

A walk keeps its *frontier*, every node the robot may be at (more than one where a rebuilt
graph's step is ambiguous). Allowed next: each behavior executable from some frontier node, and
<eos> after the first step — or at any step where nothing is executable, so a plan that reaches
a node with no way out (or starts at one) can stop there. With ``require_room`` <eos> is
allowed only where the robot can be in a room, office, kitchen, bathroom or lab.
"""
from __future__ import annotations

from dataclasses import dataclass

import torch

from ..core.cache import MASK_ROWS_BYTES, IdentityCache, approx_bytes
from ..core.domain import ROOM_KINDS, node_kind
from ..maps.graph import place_kind


def in_room(frontier, m=None) -> bool:
    """Whether the robot may be in a room: by the kind ``m`` declares (``Q-7: kitchen``, whose
    prefix says none), else its id prefix's."""
    if m is None:
        return any(node_kind(n) in ROOM_KINDS for n in frontier)
    return any(place_kind(m, n) in ROOM_KINDS for n in frontier)


def allowed_rows(maps, frontiers, vocabs, step: int, require_room: bool = False,
                 eos_any_step: bool = False) -> list[list[bool]]:
    """Per walk (a map and its frontier), a row of booleans over the behavior vocabulary.
    ``eos_any_step``: <eos> at the first step too (Zang et al.'s masking, decoder
    ``masked-zang``)."""
    return [row.tolist() for row in _rows(maps, frontiers, vocabs, step, require_room,
                                          eos_any_step)]


def allowed_mask(maps, frontiers, vocabs, step: int, device=None,
                 require_room: bool = False, eos_any_step: bool = False) -> torch.Tensor:
    """(walks, n_behaviors) bool tensor of :func:`allowed_rows`."""
    rows = _rows(maps, frontiers, vocabs, step, require_room, eos_any_step)
    if not rows:
        return torch.zeros(0, len(vocabs.behaviors), dtype=torch.bool, device=device)
    mask = torch.stack(rows)
    return mask if device is None else mask.to(device)


def _rows(maps, frontiers, vocabs, step: int, require_room: bool, eos_any_step: bool
          ) -> list[torch.Tensor]:
    """:func:`allowed_rows` as bool tensors, each kept with its map (the caller must not
    change them): a decode asks at every step for the same few frontiers of one map."""
    beh, eos = vocabs.behaviors, vocabs.eos
    rows = []
    m_before = None
    per_frontier: dict = {}
    for m, frontier in zip(maps, frontiers):
        if m is not m_before:      # a batch's walks come map by map: one lookup each
            m_before = m
            per_frontier = _ROWS.get_or_make(beh, _rows_of_maps).get_or_make(m, lambda m: {})
        executable = _executable_row(per_frontier, m, frontier, beh)
        end = bool((step > 0 or eos_any_step or not any(executable))
                   and (not require_room or in_room(frontier, m)))
        key = (frontier, end)
        row = per_frontier.get(key)
        if row is None:
            if end:
                executable = executable.copy()
                executable[eos] = True
            row = per_frontier[key] = torch.tensor(executable, dtype=torch.bool)
        rows.append(row)
    return rows


@dataclass(frozen=True)
class MapMask:
    """The map as a constraint a decode strategy is given (fairseq's
    PrefixConstrainedBeamSearch): which behaviors each walk may take next. ``require_room``
    and ``eos_any_step`` as in :func:`allowed_rows`."""
    require_room: bool = False
    eos_any_step: bool = False

    def allowed(self, maps, frontiers, vocabs, step: int, device=None) -> torch.Tensor:
        return allowed_mask(maps, frontiers, vocabs, step, device, self.require_room,
                            self.eos_any_step)


def _executable_row(per_frontier: dict, m, frontier, beh) -> list[bool]:
    """Memoised per (behavior vocabulary, map, frontier) in ``per_frontier`` (the map's rows,
    made by :func:`_rows_of_maps`): decoding revisits the same few frontiers, and a service
    the same maps (the caller copies a row before changing it). A row holds ids of ``beh``,
    so each vocabulary has its own rows. Beside a frontier's row, the dict keeps its final
    rows as tensors, keyed (frontier, whether <eos> is allowed) (:func:`_rows`)."""
    row = per_frontier.get(frontier)
    if row is None:
        if len(per_frontier) >= 3 * MAX_ROWS_PER_MAP:   # a bound for the budget below
            per_frontier.clear()
        row = [False] * len(beh)
        for b in m.allowed_behaviors(frontier):
            row[beh.stoi[b]] = True
        per_frontier[frontier] = row   # a dict store is atomic: two threads write equal rows
    return row


def _rows_of_maps(_) -> IdentityCache:
    """map -> {frontier: row}, within its byte budget. A map's rows grow after it is stored,
    so an entry weighs what it may come to: the map it keeps alive and MAX_ROWS_PER_MAP rows."""
    return IdentityCache(max_bytes=MASK_ROWS_BYTES,
                         weigh=lambda m, rows: approx_bytes(m) + MAX_ROWS_PER_MAP * ROW_BYTES)


MAX_ROWS_PER_MAP = 20_000   # frontiers a decode visits: a few per step and hypothesis
# a frontier (frozenset), its row (a list of booleans) and its final rows (two small bool
# tensors), about
ROW_BYTES = 1000
# behavior vocabulary -> map -> {frontier: executable row}; a handful of vocabularies at most
_ROWS = IdentityCache(maxsize=16)
