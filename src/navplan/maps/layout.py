"""Corridor geometry rebuilt from plans, and the position-aware graphs built from it.

Coarse rebuilt graphs make a corridor one node, so ``cf`` is a self-loop and nothing says how many
segments lie between a corridor's entry and a door. The plans carry that geometry. Cut each plan
into *runs*: a stay in one corridor, entered by one behavior, then k x ``cf``, left by another.
The reading that fits every run of the dataset (see ../shared/LAYOUT-NOTES.md):

- the exit is exactly k slots from the entry, in the direction of travel;
- ``ool``/``iol`` put the door on the left of the heading, ``oor``/``ior`` on the right;
- corridors are straight, ``lt``/``rt`` (and ``chl``/``chr``) turn by 90 degrees, ``sp``/``chs`` go
  straight on, and one compass fits a whole map.

Reconstruction, per map (:func:`reconstruct`):

1. *Orientation* is linear algebra over GF(2). Unknowns: a travel sign per run type (the pair of
   events it joins, in order), a side per door, an orientation per junction. A door gives
   ``side = sign (+1 on the right)``, a turn ``junction = sign + sign' (+ a constant)``. Equations
   go in most frequent first (incremental Gaussian elimination); one that contradicts the span so
   far is a conflict, reported with the plans that gave it.
2. *Positions* per corridor: a weighted union-find over events, ``pos(exit) - pos(entry) = +-k``
   for every run whose sign is known. A run of unknown sign between two events already placed
   fixes its sign: that goes back into step 1, until nothing changes. Signs that stay free are
   pieces whose relative reflection the plans do not decide: the first is fixed arbitrarily and
   reported, and so on.
3. *Slots*: positions normalised to 0..L; at most one door a side a slot (else a conflict); the
   compass from the junction orientations (a corridor's + direction as 0..3 quarter turns).

:func:`position_graph` turns a :class:`Layout` into triplets in Zang et al.'s line format: a
corridor position is ``<corridor> nt <places at that slot> <heading>``, e.g. ``C-1 nt O-4 K-0 N``.
"""
from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from typing import Iterable, Sequence

from .graph import Map, Triplet, natural_key
from .position import CorridorPosition
from .solvers import GF2, UnionFind
from ..core.domain import ACROSS, DOOR_SIDES, FOLLOW, HALL_BEHAVIORS, TURN_OF, TURNS


def is_corridor(node: str) -> bool:
    return node.startswith("C-")


@dataclass(frozen=True, order=True)
class Event:
    """A point where plans enter or leave a corridor: a room's door, or where another corridor
    meets it (``junction``) or is reached across a hall (``hall``)."""
    corridor: str
    kind: str        # "door" | "junction" | "hall"
    other: str       # the room, or the other corridor


@dataclass(frozen=True)
class Run:
    corridor: str
    entry: Event
    entry_behavior: str
    exit: Event
    exit_behavior: str
    k: int           # cf steps


def plan_runs(plan: Sequence[str]) -> list[Run]:
    """The corridor runs of ``n0 b1 n1 ... bk nk`` (a plan that never enters a corridor has none)."""
    nodes, behaviors = plan[0::2], plan[1::2]
    runs = []
    i = 0
    while i < len(nodes):
        c = nodes[i]
        if not is_corridor(c) or i == 0:
            i += 1
            continue
        j = i
        while j + 1 < len(nodes) and nodes[j + 1] == c and behaviors[j] == FOLLOW:
            j += 1
        if j + 1 >= len(nodes):          # a plan ending in a corridor: no exit event
            break
        entry_b, exit_b = behaviors[i - 1], behaviors[j]
        entry = _event(c, entry_b, nodes[i - 1])
        exit_ = _event(c, exit_b, nodes[j + 1])
        if entry is not None and exit_ is not None:
            runs.append(Run(c, entry, entry_b, exit_, exit_b, j - i))
        i = j + 1
    return runs


def _event(corridor: str, behavior: str, other: str) -> Event | None:
    if behavior in DOOR_SIDES:
        return Event(corridor, "door", other)
    if behavior in TURNS and is_corridor(other):
        return Event(corridor, "hall" if behavior in HALL_BEHAVIORS else "junction", other)
    return None


# ------------------------------------------------------------------------------ the layout

SIDES = ("left", "right")     # a Door's side 0 and 1, as a layout document names them


@dataclass
class Door:
    room: str
    corridor: str
    slot: int
    side: int        # 0: left of the corridor's + direction, 1: right


@dataclass
class Junction:
    kind: str        # "junction" | "hall"
    a: str
    a_slot: int
    b: str
    b_slot: int


@dataclass
class Corridor:
    name: str
    length: int      # segments (slots are 0..length)
    direction: int   # the + direction in quarter turns counter-clockwise from north (0 = N)


@dataclass
class Conflict:
    what: str
    plans: list      # the plan references (whatever the caller passed) behind the evidence


@dataclass
class Layout:
    """Corridors as straight rows of slots, doors with slot and side, junctions, one compass."""
    name: str
    corridors: dict[str, Corridor]
    doors: list[Door]
    junctions: list[Junction]
    rooms: list[str]                                  # every room the plans name
    observed: set = field(default_factory=set)        # (src, b, dst) position triplets walked
    oio: set = field(default_factory=set)             # (room, room) pairs a plan crossed
    conflicts: list[Conflict] = field(default_factory=list)
    undecided: list[str] = field(default_factory=list)  # arbitrary choices the plans left open

    def heading(self, corridor: str, sign: int) -> int:
        return (self.corridors[corridor].direction + 2 * sign) % 4

    def doors_at(self, corridor: str, slot: int) -> list[Door]:
        # An index, rebuilt when the door list changes (doors are only ever appended): a scan
        # of every door for every slot made a 5,000-room floor's check take minutes.
        key = (id(self.doors), len(self.doors))
        if getattr(self, "_doors_key", None) != key:
            index: dict[tuple[str, int], list[Door]] = defaultdict(list)
            for d in self.doors:
                index[(d.corridor, d.slot)].append(d)
            self._doors_index = {k: sorted(v, key=lambda d: d.side) for k, v in index.items()}
            self._doors_key: tuple[int, int] | None = key
        return list(self._doors_index.get((corridor, slot), ()))

    def junctions_at(self, corridor: str, slot: int) -> list[tuple[str, str, int]]:
        """(kind, other corridor, its slot) for every corridor that meets this slot."""
        # An index as doors_at's (junctions are only appended, or moved in place by
        # Floor.insert_slots, which resets the key): a scan of every junction for every slot
        # grew with rooms x corridors (100,000 rooms: ~10^8 comparisons).
        key = (id(self.junctions), len(self.junctions))
        if getattr(self, "_junctions_key", None) != key:
            index: dict[tuple[str, int], list[tuple[str, str, int]]] = defaultdict(list)
            for j in self.junctions:
                # in junction order, a's side first: the order the scan gave
                index[(j.a, j.a_slot)].append((j.kind, j.b, j.b_slot))
                index[(j.b, j.b_slot)].append((j.kind, j.a, j.a_slot))
            self._junctions_index = dict(index)
            self._junctions_key: tuple[int, int] | None = key
        return list(self._junctions_index.get((corridor, slot), ()))

    def summary(self) -> dict:
        return {"corridors": len(self.corridors),
                "slots": sum(c.length + 1 for c in self.corridors.values()),
                "doors": len(self.doors), "junctions": len(self.junctions),
                "conflicts": len(self.conflicts), "undecided": len(self.undecided)}


def reconstruct(plans: Iterable[tuple[object, Sequence[str]]], name: str = "") -> Layout:
    """The layout of one map from ``(reference, plan)`` pairs; references name plans in reports."""
    run_refs, turn_refs, oio, rooms = _evidence(plans)
    unknowns = _Unknowns()
    equations, kinds_of_pair = _equations(run_refs, turn_refs, unknowns)

    layout = Layout(name, {}, [], [], sorted(rooms, key=natural_key), oio=oio)
    for pair, turns in kinds_of_pair.items():
        if len(turns) > 1:
            layout.conflicts.append(Conflict(
                f"{pair[1]} and {pair[2]} meet both at a right angle and straight on", []))

    system = GF2()
    for mask, const, refs, what in equations:
        if system.add(mask, const) is False:
            layout.conflicts.append(Conflict(f"orientation: {what}", refs))
    uf, position_conflicts = _solve(layout, run_refs, unknowns.sign_of, system)
    for r, refs in position_conflicts:
        layout.conflicts.append(Conflict(f"position: {r.corridor} {r.entry.other} -> "
                                         f"{r.exit.other} in {r.k} cf", refs))
    _place(layout, run_refs, turn_refs, uf, unknowns.sign_of, unknowns.door_var,
           unknowns.junction_var, system)
    return layout


def _evidence(plans):
    """(run -> the plans that walk it, (run, next run, turn) -> its plans, oio pairs, rooms)."""
    run_refs: dict[Run, list] = defaultdict(list)
    turn_refs: dict[tuple[Run, Run, str], list] = defaultdict(list)
    oio: set = set()
    rooms: set = set()
    for ref, plan in plans:
        nodes = plan[0::2]
        rooms.update(n for n in nodes if not is_corridor(n))
        for a, b, c in zip(plan[0::2], plan[1::2], plan[2::2]):
            if b == ACROSS:
                oio.add((a, c))
        runs = plan_runs(plan)
        for r in runs:
            run_refs[r].append(ref)
        for r1, r2 in zip(runs, runs[1:]):
            if r1.exit_behavior in TURNS and r1.exit.other == r2.corridor:
                turn_refs[(r1, r2, r1.exit_behavior)].append(ref)
    return run_refs, turn_refs, oio, rooms


class _Unknowns:
    """The unknowns of the GF(2) system, numbered in the order they are first asked for. A run
    type is the ordered pair of events it joins; the reverse pair is the same unknown with a
    flipped sign. A run with k = 0 joins two events of one slot and may go either way, so its
    sign is keyed by its behaviors too."""

    def __init__(self):
        self.index: dict = {}

    def var(self, key) -> int:
        if key not in self.index:
            self.index[key] = len(self.index)
        return self.index[key]

    def sign_of(self, r: Run) -> tuple[int, int]:
        """(variable, flip): the run's travel sign is variable + flip."""
        if r.k == 0:
            return self.var(("run0", r.entry, r.entry_behavior, r.exit, r.exit_behavior)), 0
        a, b = r.entry, r.exit
        return (self.var(("run", a, b)), 0) if a <= b else (self.var(("run", b, a)), 1)

    def door_var(self, e: Event) -> int:
        return self.var(("side", e))

    def junction_var(self, c: str, d: str, kind: str) -> int:
        a, b = sorted((c, d), key=natural_key)
        return self.var(("junction", kind, a, b))


def _equations(run_refs, turn_refs, unknowns: _Unknowns):
    """([(mask, const, refs, description)], the most evidenced first; (kind, a, b) -> whether
    each turn between a and b was a right angle)."""
    sign_of = unknowns.sign_of
    equations: list[tuple[int, int, list, str]] = []      # (mask, const, refs, description)
    for r, refs in run_refs.items():
        v, f = sign_of(r)
        for e, b in ((r.entry, r.entry_behavior), (r.exit, r.exit_behavior)):
            if e.kind == "door":
                side = DOOR_SIDES[b]
                equations.append(((1 << unknowns.door_var(e)) | (1 << v), side ^ f, refs,
                                  f"door {e.other} on {e.corridor} ({b})"))
    kinds_of_pair: dict = defaultdict(set)
    for (r1, r2, b), refs in turn_refs.items():
        v1, f1 = sign_of(r1)
        v2, f2 = sign_of(r2)
        kind = "hall" if b in HALL_BEHAVIORS else "junction"
        c, d = r1.corridor, r2.corridor
        kinds_of_pair[(kind,) + tuple(sorted((c, d), key=natural_key))].add(TURNS[b] != 0)
        t = TURNS[b]
        forward = natural_key(c) <= natural_key(d)
        const = (1 if (t == -1 and forward) or (t == 1 and not forward) else 0) ^ f1 ^ f2
        mask = (1 << unknowns.junction_var(c, d, kind)) ^ (1 << v1) ^ (1 << v2)
        equations.append((mask, const, refs, f"{b} from {c} to {d}"))
    equations.sort(key=lambda e: -len(e[2]))
    return equations, kinds_of_pair


def _solve(layout, run_refs, sign_of, system):
    """Every run's sign fixed: from the positions where they imply one, else chosen (a
    corridor's first choice is its own + direction; later ones are reported undecided).
    Returns the positions' union-find and the runs whose positions conflict."""
    gauged: set = set()
    runs_by_freq = sorted(run_refs, key=lambda r: (-len(run_refs[r]), r.corridor, r.entry, r.exit))
    while True:
        uf, position_conflicts, derived = _positions(runs_by_freq, run_refs, sign_of, system)
        if derived:
            for mask, const, refs in derived:
                if system.add(mask, const) is False:
                    layout.conflicts.append(Conflict("orientation from positions", refs))
            continue
        free = [r for r in runs_by_freq if system.value(sign_of(r)[0]) is None]
        if not free:
            break
        # Canonical, not by frequency: with consistent evidence the layout depends only on
        # which runs were seen, so dropping one plan whose runs others repeat changes nothing.
        r = min(free, key=lambda r: (natural_key(r.corridor), r.entry, r.exit, r.entry_behavior,
                                     r.exit_behavior))
        system.add(1 << sign_of(r)[0], 0)
        if r.corridor not in gauged:      # the first choice is the corridor's own + direction
            gauged.add(r.corridor)
            continue
        layout.undecided.append(f"{r.corridor}: the direction of the run {r.entry.other} -> "
                                f"{r.exit.other} relative to the rest (reflection of a piece)")
    return uf, position_conflicts


def _positions(runs, run_refs, sign_of, system):
    uf = UnionFind()
    conflicts, derived = [], []
    for r in runs:
        v, f = sign_of(r)
        s = system.value(v)
        uf.find(r.entry)
        uf.find(r.exit)
        if r.k == 0:
            ok = uf.union(r.entry, r.exit, 0)
        elif s is not None:
            ok = uf.union(r.entry, r.exit, r.k if (s ^ f) == 0 else -r.k)
        else:
            ra, oa = uf.find(r.entry)
            rb, ob = uf.find(r.exit)
            if ra == rb:
                d = ob - oa
                if abs(d) == r.k:
                    derived.append((1 << v, f ^ (0 if d > 0 else 1), run_refs[r]))
                else:
                    conflicts.append((r, run_refs[r]))
            continue
        if ok is False:
            conflicts.append((r, run_refs[r]))
    return uf, conflicts, derived


def _place(layout, run_refs, turn_refs, uf, sign_of, door_var, junction_var, system):
    """Slots, door sides, junctions and the compass from the solved unknowns."""
    events = sorted({e for r in run_refs for e in (r.entry, r.exit)})
    by_corridor: dict[str, list[Event]] = defaultdict(list)
    for e in events:
        by_corridor[e.corridor].append(e)
    position, lengths = _slots(layout, by_corridor, uf)
    direction = _compass(layout, by_corridor, turn_refs, junction_var, system)
    for c in by_corridor:
        layout.corridors[c] = Corridor(c, lengths[c], direction[c])
    _doors_and_junctions(layout, events, position, door_var, system)

    # Rooms only ever crossed to with oio get the slot across from their partner's door.
    placed = {d.room: d for d in layout.doors}
    for a, b in sorted(layout.oio):
        for x, y in ((a, b), (b, a)):
            if x in placed and y not in placed:
                d = placed[x]
                placed[y] = Door(y, d.corridor, d.slot, 1 - d.side)
                layout.doors.append(placed[y])

    # The position triplets the plans walked at turns (kept even where the geometry alone would
    # not offer them, e.g. into a corridor of one slot).
    for (r1, r2, b) in turn_refs:
        s1, f1 = sign_of(r1)
        s2, f2 = sign_of(r2)
        v1, v2 = system.value(s1), system.value(s2)
        if v1 is None or v2 is None or r1.exit not in position or r2.entry not in position:
            continue
        layout.observed.add(((r1.corridor, position[r1.exit], layout.heading(r1.corridor, v1 ^ f1)),
                             b,
                             (r2.corridor, position[r2.entry], layout.heading(r2.corridor, v2 ^ f2))))


def _slots(layout, by_corridor, uf) -> tuple[dict, dict[str, int]]:
    """(each event's slot, each corridor's length): the pieces the plans tie together."""
    position: dict[Event, int] = {}
    lengths: dict[str, int] = {}
    for c, evs in by_corridor.items():
        pieces: dict = defaultdict(list)
        for e in evs:
            root, off = uf.find(e)
            pieces[root].append((e, off))
        # The biggest piece first; pieces the plans never tie to it are laid after it, one slot
        # apart (their shift is unknown), and reported.
        ordered = sorted(pieces.values(), key=lambda p: (-len(p), min(e for e, _ in p)))
        cursor = 0
        for n, piece in enumerate(ordered):
            lo = min(off for _, off in piece)
            hi = max(off for _, off in piece)
            for e, off in piece:
                position[e] = cursor + off - lo
            if n:
                layout.undecided.append(f"{c}: the place of {', '.join(e.other for e, _ in piece)} "
                                        "along the corridor (no plan ties it to the rest)")
            cursor += hi - lo + 1
        lengths[c] = cursor - 1
    return position, lengths


def _compass(layout, by_corridor, turn_refs, junction_var, system) -> dict[str, int]:
    """Each corridor's + direction: a breadth-first walk over the junctions."""
    links: dict[str, list] = defaultdict(list)
    straight: dict = {}
    for (r1, r2, b) in turn_refs:
        kind = "hall" if b in HALL_BEHAVIORS else "junction"
        a, bb = sorted((r1.corridor, r2.corridor), key=natural_key)
        j = system.value(junction_var(r1.corridor, r2.corridor, kind))
        if j is None:
            continue
        rot = (2 * j) % 4 if TURNS[b] == 0 else (1 + 2 * j) % 4      # dir(b) - dir(a)
        straight[(kind, a, bb)] = rot
    for (kind, a, b), rot in straight.items():
        links[a].append((b, rot))
        links[b].append((a, (-rot) % 4))
    direction: dict[str, int] = {}
    for c in sorted(by_corridor, key=natural_key):
        if c in direction:
            continue
        direction[c] = 0
        queue = [c]
        while queue:
            x = queue.pop()
            for y, rot in links[x]:
                want = (direction[x] + rot) % 4
                if y not in direction:
                    direction[y] = want
                    queue.append(y)
                elif direction[y] != want:
                    layout.conflicts.append(Conflict(
                        f"compass: {x} and {y} cannot both be straight on one compass", []))
    return direction


def _doors_and_junctions(layout, events, position, door_var, system) -> None:
    """Each door at its slot and side (undecided sides on the left), each junction at the
    slots its two corridors' events give."""
    seen_doors: dict[tuple[str, int, int], str] = {}
    for e in events:
        if e.kind == "door":
            side = system.value(door_var(e))
            if side is None:
                side = 0
                layout.undecided.append(f"{e.corridor}: the side of {e.other}'s door")
            key = (e.corridor, position[e], side)
            if key in seen_doors:
                layout.conflicts.append(Conflict(
                    f"two doors on one side of {e.corridor} slot {position[e]}: "
                    f"{seen_doors[key]} and {e.other}", []))
            seen_doors[key] = e.other
            layout.doors.append(Door(e.other, e.corridor, position[e], side))
    pairs: dict[tuple[str, str, str], dict[str, int]] = {}
    for e in events:
        if e.kind != "door":
            a, b = sorted((e.corridor, e.other), key=natural_key)
            pairs.setdefault((e.kind, a, b), {})[e.corridor] = position[e]
    for (kind, a, b), slots in sorted(pairs.items()):
        if a in slots and b in slots:
            layout.junctions.append(Junction(kind, a, slots[a], b, slots[b]))


# -------------------------------------------------------------------------- position graphs

def position_names(layout: Layout) -> dict[tuple[str, int, int], str]:
    """(corridor, slot, heading) -> ``C-1 nt O-4 K-0 N``: the places at the slot (doors, left side
    of the + direction first, then the corridors that meet there) and the heading. A slot with no
    place gets ``@<slot>`` so that every position keeps a name of its own."""
    names = {}
    for c, cor in layout.corridors.items():
        taken: set = set()
        for slot in range(cor.length + 1):
            places = [d.room for d in layout.doors_at(c, slot)]
            places += sorted({other for _, other, _ in layout.junctions_at(c, slot)}, key=natural_key)
            if not places or tuple(places) in taken:
                places.append(f"@{slot}")
            taken.add(tuple(places))
            for sign in (0, 1):
                h = layout.heading(c, sign)
                names[(c, slot, h)] = CorridorPosition(c, tuple(places), h).name
    return names


def slot_of(node: str) -> str | None:
    """A corridor position's slot: its name without the heading (``C-1 nt O-4 N`` ->
    ``C-1 nt O-4``; the two headings of a slot share it); None for any other node."""
    pos = CorridorPosition.parse(node)
    return pos.slot if pos is not None else None


def position_graph(layout: Layout, name: str | None = None) -> Map:
    """The map of :func:`position_triplets` (named ``name``, else the layout's name)."""
    return Map(position_triplets(layout), name=name if name is not None else layout.name)


def position_triplets(layout: Layout) -> list[Triplet]:
    """The map's triplets, in spatial order along each corridor (natural corridor order)."""
    names = position_names(layout)
    trips: list[Triplet] = []
    seen: set = set()

    def add(src, b, dst):
        if (src, b, dst) not in seen:
            seen.add((src, b, dst))
            trips.append(Triplet(src, b, dst))

    for c in sorted(layout.corridors, key=natural_key):
        cor = layout.corridors[c]
        plus, minus = layout.heading(c, 0), layout.heading(c, 1)
        for slot in range(cor.length + 1):
            for d in layout.doors_at(c, slot):
                # The door is on the left of the + heading when side == 0.
                left_h, right_h = (plus, minus) if d.side == 0 else (minus, plus)
                add(d.room, "ool", names[(c, slot, left_h)])
                add(d.room, "oor", names[(c, slot, right_h)])
                add(names[(c, slot, left_h)], "iol", d.room)
                add(names[(c, slot, right_h)], "ior", d.room)
            if slot < cor.length:
                add(names[(c, slot, plus)], "cf", names[(c, slot + 1, plus)])
            if slot > 0:
                add(names[(c, slot, minus)], "cf", names[(c, slot - 1, minus)])
            for kind, other, oslot in layout.junctions_at(c, slot):
                ocor = layout.corridors[other]
                for h in (plus, minus):
                    for osign in (0, 1):
                        oh = layout.heading(other, osign)
                        turn = (oh - h) % 4
                        if turn == 2:
                            continue
                        onward = oslot < ocor.length if osign == 0 else oslot > 0
                        if onward:
                            add(names[(c, slot, h)], TURN_OF[(kind, turn)], names[(other, oslot, oh)])
    for (c, slot, h), b, (d, dslot, dh) in sorted(layout.observed):
        if (c, slot, h) in names and (d, dslot, dh) in names:
            add(names[(c, slot, h)], b, names[(d, dslot, dh)])
    across = set(layout.oio)
    for c in sorted(layout.corridors, key=natural_key):
        for slot in range(layout.corridors[c].length + 1):
            ds = layout.doors_at(c, slot)
            if len(ds) == 2:
                across.add((ds[0].room, ds[1].room))
                across.add((ds[1].room, ds[0].room))
    for a, b in sorted(across, key=lambda p: (natural_key(p[0]), natural_key(p[1]))):
        add(a, "oio", b)
    return trips


def start_first(m: Map, start: str) -> Map:
    """Zang et al.'s ``reorganize``: the triplets that touch the start node first, the rest in
    their order."""
    first = [t for t in m.triplets if t.src == start or t.dst == start]
    if not first or len(first) == len(m.triplets):
        return m
    rest = [t for t in m.triplets if not (t.src == start or t.dst == start)]
    return Map(first + rest, name=m.name)
