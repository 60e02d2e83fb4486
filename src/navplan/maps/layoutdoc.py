"""The layout map's document, :class:`LayoutDoc`: a :class:`~navplan.maps.layout.Layout` (corridors
as straight rows of slots, doors on their sides, junctions, one compass) with what the geometry
does not say (room kinds, landmarks at slots, the frame in metres, named places, a Route Server
file's own poses). The layout format reads and writes it (:mod:`navplan.maps.format_layout`,
:mod:`navplan.maps.format_layout_write`); this module holds it and its graph, both ways.

Through :func:`~navplan.maps.layout.position_graph` a document becomes the position-aware
``.graph`` triplets the model reads (:func:`layout_map`): a corridor position is
``C-1 nt O-1 O-2 E`` (corridor, the places at the slot, the heading). Because every position
names its slot and heading, a walk on such a graph ends at exactly one node.

:func:`layout_doc_from_map` reads such a graph back into a document (``navplan map convert
x.graph x.yaml``), and :func:`layout_doc_from_layout` makes one of a dataset map's rebuilt
layout (``navplan map export``). Round trips are lossless: document -> graph -> document gives
the same document, and a position graph -> document -> graph the same triplets.
"""
from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field

from .format_layout_write import layout_obj
from .frame import Frame
from .graph import Map, Triplet, natural_key
from .layout import Corridor, Door, Junction, Layout, position_names, position_triplets
from .position import CorridorPosition, is_position
from ..core.domain import (ACROSS, DOOR_BEHAVIORS, DOOR_EXITS, DOOR_SIDES, FOLLOW, HALL_BEHAVIORS,
                           ROOM_KINDS, TURN_BEHAVIORS, node_kind)
from ..core.errors import NavplanError


@dataclass
class LayoutDoc:
    """A user map with geometry: the layout, each room's kind, landmarks at slots, notes."""
    layout: Layout
    kinds: dict[str, str]                                   # room -> kind, in document order
    landmarks: dict[tuple[str, int], tuple[str, ...]] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    frame: Frame = field(default_factory=Frame)             # slots -> metres in the map frame
    places: dict[str, tuple[str, int | None]] = field(default_factory=dict)  # name -> room or slot
    # A layout inferred from a plain Route Server graph (maps/format_route_server_plain.py): per
    # node its id and pose in that file {node: (id, x, y, yaw)}, which the answers report
    # instead of the slots' evenly spaced ones, and the file itself, which an export writes
    # back unchanged. None for every other layout.
    points: dict | None = field(default=None, compare=False)
    source: dict | None = field(default=None, repr=False, compare=False)

    @property
    def name(self) -> str:
        return self.layout.name

    def to_map(self) -> Map:
        return layout_map(self)

    def to_obj(self) -> dict:
        """The canonical layout document (format_layout_write.layout_obj)."""
        return layout_obj(self)


# ---------------------------------------------------------------------------- doc -> graph

def layout_map(doc: LayoutDoc) -> Map:
    """The position graph the model reads (:func:`layout_triplets`)."""
    return Map(layout_triplets(doc), name=doc.layout.name)


def layout_triplets(doc: LayoutDoc) -> list[Triplet]:
    """The position graph's triplets; a slot's landmarks ride on the cf triplets that arrive at
    it (as Zang et al.'s attribute lists do)."""
    trips = position_triplets(doc.layout)
    if not doc.landmarks:
        return trips
    where = {name: (c, s) for (c, s, _), name in position_names(doc.layout).items()}
    return [Triplet(t.src, t.behavior, t.dst,
                    doc.landmarks.get(where[t.dst], ()) if t.dst in where else ())
            if t.behavior == FOLLOW else t for t in trips]


def is_position_graph(m: Map) -> bool:
    return any(is_position(n) for n in m.nodes)


# ---------------------------------------------------------------------------- graph -> doc

def _not_layout(msg, token=None):
    raise NavplanError(f"not a layout graph: {msg}", token=token)


def layout_doc_from_map(m: Map) -> LayoutDoc:
    """Read a position graph back into a layout document; raises NavplanError where the graph
    says something a layout cannot (then it stays a graph-only map)."""
    parsed = {n: CorridorPosition.parse(n) for n in m.nodes}
    pos = {n: p for n, p in parsed.items() if p is not None}
    if not pos:
        _not_layout("no corridor positions (C-1 nt ... N)")
    corridors, slot_of = _corridor_rows(m, pos)
    doors, junctions = _doors_and_junctions(m, pos, slot_of, corridors)
    rooms = sorted(doors, key=natural_key)
    lay = Layout(m.name, dict(sorted(corridors.items(), key=lambda kv: natural_key(kv[0]))),
                 [doors[r] for r in rooms],
                 sorted(junctions.values(), key=lambda j: (j.kind, j.a, j.b)), rooms)
    _steps_beyond_geometry(m, lay, pos, slot_of, doors)
    names = position_names(lay)
    for n in pos:
        c, s, h = pos[n].corridor, slot_of[n], pos[n].heading
        if names.get((c, s, h)) != n:
            _not_layout(f"position {n!r} would be named {names.get((c, s, h))!r}", n)
    doc = LayoutDoc(lay, {r: _kind(r) for r in rooms}, _slot_landmarks(m, pos, slot_of))

    def full(trips):
        return sorted((t.src, t.behavior, t.dst, t.attributes) for t in trips)
    if full(layout_triplets(doc)) != full(m.triplets):
        _not_layout("landmarks on only some of the cf steps into a slot")
    return doc


def _corridor_rows(m: Map, pos: dict) -> tuple[dict[str, Corridor], dict[str, int]]:
    """(each corridor, each position's slot): a corridor's row is its chain of cf steps."""
    by_c: dict[str, list[str]] = defaultdict(list)
    for n, p in pos.items():
        by_c[p.corridor].append(n)
    cf_next: dict[str, str] = {}
    first_cf: dict[str, str] = {}
    for t in m.triplets:
        if t.behavior == FOLLOW:
            if t.src not in pos or t.dst not in pos or pos[t.src].corridor != pos[t.dst].corridor:
                _not_layout("cf between places that are not one corridor's positions", t.src)
            cf_next[t.src] = t.dst
            first_cf.setdefault(pos[t.src].corridor, t.src)
    slot_of: dict[str, int] = {}
    corridors: dict[str, Corridor] = {}
    for c, nodes in by_c.items():
        if c in first_cf:
            # position_graph writes the corridor's first cf from slot 0 in its + direction.
            head = first_cf[c]
            chain = [head]
            while chain[-1] in cf_next and len(chain) <= len(nodes):
                chain.append(cf_next[chain[-1]])
            plus = pos[head].heading
        else:
            heads = sorted({pos[n].heading for n in nodes})
            chain, plus = [n for n in nodes if pos[n].heading == heads[0]], heads[0]
            if len(chain) != 1:
                _not_layout("a corridor without cf has more than one slot", c)
        slot_key = {pos[n].slot: s for s, n in enumerate(chain)}
        for n in nodes:
            k = pos[n].slot
            if k not in slot_key or pos[n].heading not in (plus, (plus + 2) % 4):
                _not_layout("a position off its corridor's row", n)
            slot_of[n] = slot_key[k]
        corridors[c] = Corridor(c, len(chain) - 1, plus)
    return corridors, slot_of


def _doors_and_junctions(m: Map, pos: dict, slot_of: dict, corridors: dict):
    """(room -> its door, (kind, a, b) -> the junction): what the door and turn steps say."""
    doors: dict[str, Door] = {}
    junctions: dict[tuple, Junction] = {}
    for t in m.triplets:
        b = t.behavior
        if b in DOOR_BEHAVIORS:
            room, p = (t.src, t.dst) if b in DOOR_EXITS else (t.dst, t.src)
            if p not in pos or room in pos:
                _not_layout("a door behavior between a room and something not a corridor "
                            "position", f"{t.src} {b} {t.dst}")
            c, h = pos[p].corridor, pos[p].heading
            left_of = h if DOOR_SIDES[b] == 0 else (h + 2) % 4     # the heading it is left of
            d = Door(room, c, slot_of[p], 0 if left_of == corridors[c].direction else 1)
            if doors.setdefault(room, d) != d:
                _not_layout("a room with two doors", room)
        elif b in TURN_BEHAVIORS:
            if t.src not in pos or t.dst not in pos:
                _not_layout("a turn between places that are not corridor positions",
                            f"{t.src} {b}")
            kind = "hall" if b in HALL_BEHAVIORS else "junction"
            a, bb = pos[t.src].corridor, pos[t.dst].corridor
            sa, sb = slot_of[t.src], slot_of[t.dst]
            if natural_key(bb) < natural_key(a):
                a, sa, bb, sb = bb, sb, a, sa
            j = Junction(kind, a, sa, bb, sb)
            if junctions.setdefault((kind, a, bb), j) != j:
                _not_layout(f"{a} and {bb} meet at two places", a)
    return doors, junctions


def _steps_beyond_geometry(m: Map, lay: Layout, pos: dict, slot_of: dict, doors: dict) -> None:
    """What the geometry gives must all be there; the rest are oio pairs and turns it does not
    give, kept as such in ``lay`` (anything else a layout cannot say)."""
    plain = {(t.src, t.behavior, t.dst) for t in position_triplets(lay)}
    have = {(t.src, t.behavior, t.dst) for t in m.triplets}
    if plain - have:
        x = sorted(plain - have)[0]
        _not_layout("the graph lacks a step its geometry gives: " + " ".join(x), x[0])
    for src, b, dst in sorted(have - plain):
        if b == ACROSS and src in doors and dst in doors:
            lay.oio.add((src, dst))
        elif b in TURN_BEHAVIORS:
            lay.observed.add(((pos[src].corridor, slot_of[src], pos[src].heading), b,
                              (pos[dst].corridor, slot_of[dst], pos[dst].heading)))
        else:
            _not_layout("a step a layout cannot say: " + " ".join((src, b, dst)), src)


def _slot_landmarks(m: Map, pos: dict, slot_of: dict) -> dict:
    """(corridor, slot) -> the landmarks of the cf steps into it (one list a slot)."""
    landmarks: dict = {}
    for t in m.triplets:
        if t.attributes:
            if t.behavior != FOLLOW:
                _not_layout("landmarks on a triplet other than cf", f"{t.src} {t.behavior} {t.dst}")
            key = (pos[t.dst].corridor, slot_of[t.dst])
            if landmarks.setdefault(key, t.attributes) != t.attributes:
                _not_layout("different landmarks on the cf steps into one slot", t.dst)
    return landmarks


# ---------------------------------------------------------------------------- layout -> doc

def _kind(room: str) -> str:
    k = node_kind(room)
    return k if k in ROOM_KINDS else "room"


def layout_doc_from_layout(lay: Layout, notes: list[str] | None = None) -> LayoutDoc:
    """A rebuilt layout (``reconstruct``) as a document; conflicts and undecided choices go to
    its notes, so that a reader knows which parts the plans did not fix."""
    notes = list(notes or [])
    notes += [f"conflict: {c.what}" for c in lay.conflicts]
    notes += [f"undecided: {u}" for u in lay.undecided]
    rooms = sorted({d.room for d in lay.doors}, key=natural_key)
    clean = Layout(lay.name, dict(sorted(lay.corridors.items(), key=lambda kv: natural_key(kv[0]))),
                   sorted(lay.doors, key=lambda d: natural_key(d.room)),
                   sorted(lay.junctions, key=lambda j: (j.kind, j.a, j.b)), rooms,
                   observed=set(lay.observed), oio=set(lay.oio))
    return LayoutDoc(clean, {r: _kind(r) for r in rooms}, {}, notes)
