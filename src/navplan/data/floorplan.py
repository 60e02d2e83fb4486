"""An editable floor: a layout (corridors of slots, doors, junctions, halls) with the edits that
make floors complete, shared by the counterfactual maps (:mod:`navplan.data.complete`) and the
generated buildings (:mod:`navplan.data.generate`): a door on a free side of a slot, a corridor
made longer at one end, a side corridor leaving a slot, a hall at a corridor's end.

Edits keep a floor drawable to scale where they can: a new corridor is refused where its slots
would come near another corridor's on the grid :func:`navplan.maps.poses.place_corridors`
lays out (one unit a slot), so that rooms fit between corridors.

Fresh names (:class:`Names`) keep the dataset's forms, a kind prefix and a number (``O-7``,
``R-31``, ``C-12``), never one the floor or its instruction already uses.
"""
from __future__ import annotations

import copy
import random
from dataclasses import dataclass, field
from typing import Sequence

from ..core.domain import HEADING_UNIT, NODE_KINDS, ROOM_KINDS
from ..maps.graph import Map
from ..maps.layout import Corridor, Door, Junction, Layout
from ..maps.layoutdoc import LayoutDoc, layout_map
from ..maps.poses import place_corridors

ROOM_PREFIX = {kind: prefix for prefix, kind in NODE_KINDS.items() if kind in ROOM_KINDS}
# the kinds of the rooms of the dataset's train plans (how often each is a door of a plan)
ROOM_KIND_WEIGHTS = dict(zip(ROOM_KINDS, (0.58, 0.24, 0.07, 0.08, 0.03)))   # ROOM_KINDS' order
CLEARANCE = 3        # grid units a new corridor keeps from every other (rooms lie between)


class Names:
    """Fresh ids of the dataset's form. ``known``: ids the model has embeddings for (the train
    graphs'), drawn first so that a counterfactual door reads like a real one; with
    probability ``unseen``, or once a kind's known ids are used up, a number past them (up to
    ``beyond``: ``O-107``). ``avoid_numbers``: numbers the instruction says ("office 12"),
    which a new room must not take."""

    def __init__(self, taken, rng: random.Random, known=(), avoid_numbers=(),
                 unseen: float = 0.0, beyond: int = 120):
        self.taken = set(taken)
        self.rng = rng
        self.known: dict[str, list[int]] = {}
        for name in sorted(set(known)):
            prefix, _, number = name.partition("-")
            if number.isdigit():
                self.known.setdefault(prefix, []).append(int(number))
        self.avoid = {str(n) for n in avoid_numbers}
        self.unseen, self.beyond = unseen, beyond

    def _free(self, prefix: str, numbers) -> list[int]:
        return [n for n in numbers
                if f"{prefix}-{n}" not in self.taken and str(n) not in self.avoid]

    def fresh(self, prefix: str) -> str:
        known = sorted(self.known.get(prefix, ()))
        top = known[-1] + 1 if known else 0
        tries: list[Sequence[int]] = [] if self.rng.random() < self.unseen else [known]
        tries += [range(top, max(top + 1, self.beyond)), range(self.beyond * 10)]
        for numbers in tries:
            free = self._free(prefix, numbers)
            if free:
                name = f"{prefix}-{self.rng.choice(free)}"
                self.taken.add(name)
                return name
        raise RuntimeError(f"no free {prefix}- name")

    def room(self, kind: str | None = None) -> tuple[str, str]:
        """(name, kind) of a new room; its kind drawn as the dataset's doors are, unless given."""
        if kind is None:
            kinds = list(ROOM_KIND_WEIGHTS)
            kind = self.rng.choices(kinds, weights=[ROOM_KIND_WEIGHTS[k] for k in kinds])[0]
        return self.fresh(ROOM_PREFIX[kind]), kind


@dataclass
class Floor:
    """A layout being edited, with its room kinds and landmarks (as a LayoutDoc holds them)."""
    layout: Layout
    kinds: dict[str, str] = field(default_factory=dict)
    landmarks: dict[tuple[str, int], tuple[str, ...]] = field(default_factory=dict)

    @classmethod
    def from_doc(cls, doc: LayoutDoc) -> "Floor":
        lay = doc.layout
        copied = Layout(lay.name, copy.deepcopy(lay.corridors), copy.deepcopy(lay.doors),
                        copy.deepcopy(lay.junctions), list(lay.rooms),
                        observed=set(lay.observed), oio=set(lay.oio))
        return cls(copied, dict(doc.kinds), dict(doc.landmarks))

    def to_doc(self) -> LayoutDoc:
        return LayoutDoc(self.layout, dict(self.kinds), dict(self.landmarks))

    def to_map(self) -> Map:
        return layout_map(self.to_doc())

    def names(self, rng: random.Random, **kw) -> Names:
        """Fresh names for this floor (:class:`Names`)."""
        return Names(list(self.layout.rooms) + list(self.layout.corridors), rng, **kw)

    # ------------------------------------------------------------------------ what is where

    def length(self, c: str) -> int:
        return self.layout.corridors[c].length

    def ways_out(self, c: str, s: int) -> set[int]:
        """The directions (0..3, as headings) corridors leave the point ``c`` slot ``s`` in."""
        out = set()
        for cc, ss in [(c, s)] + [(o, os_) for _, o, os_ in self.layout.junctions_at(c, s)]:
            cor = self.layout.corridors[cc]
            if ss < cor.length:
                out.add(cor.direction)
            if ss > 0:
                out.add((cor.direction + 2) % 4)
        return out

    def side_direction(self, c: str, side: int) -> int:
        """The heading of side ``side`` (0: left of the + direction) of corridor ``c``."""
        return (self.layout.corridors[c].direction + (1 if side == 0 else 3)) % 4

    def is_junction(self, c: str, s: int) -> bool:
        return bool(self.layout.junctions_at(c, s))

    def free_side(self, c: str, s: int, side: int) -> bool:
        """No door on that side of the slot, and no corridor leaving that way."""
        taken = {d.side for d in self.layout.doors_at(c, s)}
        return side not in taken and self.side_direction(c, side) not in self.ways_out(c, s)

    def junction_ends(self, c: str) -> set[int]:
        return {j.a_slot if j.a == c else j.b_slot for j in self.layout.junctions
                if c in (j.a, j.b)}

    # --------------------------------------------------------------------------------- edits

    def add_door(self, c: str, s: int, side: int, room: str, kind: str) -> None:
        self.layout.doors.append(Door(room, c, s, side))
        self.layout.rooms.append(room)
        self.kinds[room] = kind

    def extend(self, c: str, at_end: bool, n: int) -> list[int]:
        """``n`` slots more at the corridor's high end (``at_end``) or before its slot 0 (every
        slot number of ``c`` then moves up by ``n``); the new slots' numbers."""
        cor = self.layout.corridors[c]
        if at_end:
            cor.length += n
            return list(range(cor.length - n + 1, cor.length + 1))
        lay = self.layout
        for d in lay.doors:
            if d.corridor == c:
                d.slot += n
        for j in lay.junctions:
            if j.a == c:
                j.a_slot += n
            if j.b == c:
                j.b_slot += n
        self.landmarks = {((cc, s + n) if cc == c else (cc, s)): v
                          for (cc, s), v in self.landmarks.items()}
        lay.observed = {tuple((p[0], p[1] + n, p[2]) if isinstance(p, tuple) and p[0] == c
                              else p for p in t) for t in lay.observed}
        cor.length += n
        lay._doors_key = None           # doors moved in place: doors_at's index is stale
        lay._junctions_key = None       # and junctions_at's
        return list(range(n))

    def attach(self, c: str, s: int, direction: int, length: int, name: str,
               kind: str = "junction", check: bool = True) -> bool:
        """A new corridor ``name`` of ``length`` segments leaving ``c`` slot ``s`` heading
        ``direction`` (its slot 0 at the point); False (nothing changed) where it would come
        within CLEARANCE of another corridor on the grid."""
        if check and not self._clear(c, s, direction, length):
            return False
        self.layout.corridors[name] = Corridor(name, length, direction)
        self.layout.junctions.append(Junction(kind, c, s, name, 0))
        return True

    def attach_hall(self, c: str, s: int, exits: list[tuple[int, int, str]]) -> list[str]:
        """A hall at ``c`` slot ``s`` (an end) with new corridors leaving it: ``(direction,
        length, name)`` each; every pair of the corridors at the hall meets there (as a
        layout map's ``halls: [[C-1@end, C-2@0, C-3@0]]`` says). The names of those placed."""
        placed: list[tuple[int, int, str]] = []
        for direction, length, name in exits:
            if self._clear(c, s, direction, length, more=placed):
                placed.append((direction, length, name))
        at = [(c, s)]
        for direction, length, name in placed:
            self.layout.corridors[name] = Corridor(name, length, direction)
            for oc, os_ in at:
                self.layout.junctions.append(Junction("hall", oc, os_, name, 0))
            at.append((name, 0))
        return [n for _, _, n in placed]

    def _clear(self, c: str, s: int, direction: int, length: int, more=()) -> bool:
        origin, _, misfits = place_corridors(self.layout)
        if misfits:
            return True      # not drawable to scale anyway (some dataset maps): no grid to keep
        cells = {}
        for name, cor in self.layout.corridors.items():
            dx, dy = HEADING_UNIT[cor.direction]
            ox, oy = origin[name]
            for k in range(cor.length + 1):
                cells[(round(ox + k * dx), round(oy + k * dy))] = name
        dx, dy = HEADING_UNIT[self.layout.corridors[c].direction]
        px, py = origin[c][0] + s * dx, origin[c][1] + s * dy
        ex, ey = HEADING_UNIT[direction]
        new = [(round(px + k * ex), round(py + k * ey)) for k in range(1, length + 1)]
        for d2, l2, _ in more:             # corridors of the same hall, placed just before
            fx, fy = HEADING_UNIT[d2]
            for k in range(1, l2 + 1):
                cells[(round(px + k * fx), round(py + k * fy))] = "hall"
        # Cells near the junction point are where the corridors meet; every other cell of
        # the floor keeps CLEARANCE from the new corridor's.
        far = [q for q in cells if abs(q[0] - px) + abs(q[1] - py) >= CLEARANCE]
        for (x, y) in new:
            if any(abs(qx - x) + abs(qy - y) < CLEARANCE for qx, qy in far):
                return False
        return True
