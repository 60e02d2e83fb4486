"""Maps with geometry, written by people: corridors as straight rows of slots with doors on their
sides, junctions, hall crossings and a compass (JSON or YAML, one schema; see docs/maps.md).

    name: my-floor
    rooms: {O-1: office, O-2: office, K-1: kitchen}
    corridors:
      C-1:
        direction: E                  # the way its slots count up: N, W, S or E
        slots:
          - {left: O-1, right: O-2}   # slot 0: doors left and right of the direction
          - {landmarks: [window]}     # slot 1: no door
          - {left: K-1}
      C-2:
        slots: [{}, {right: R-1}]     # its direction follows from the junction's turn
    junctions:
      - [C-1@2, C-2@0, left]          # C-1's slot 2 meets C-2's slot 0; going along C-1 and
                                      # turning left you go along C-2 (the turn is optional)
    halls:
      - [C-2@1, C-3@0]                # a hall crossed between two corridors (chl/chr/chs)

The document becomes a :class:`~navplan.maps.layout.Layout` (the corridor-geometry object that
``reconstruct`` builds from plans) and, through :func:`~navplan.maps.layout.position_graph`, the
position-aware ``.graph`` triplets the model reads: a corridor position is
``C-1 nt O-1 O-2 E`` (corridor, the places at the slot, the heading). Because every position
names its slot and heading, a walk on such a graph ends at exactly one node.

:func:`layout_doc_from_map` reads such a graph back into a document (``navplan map convert
x.graph x.yaml``), and :func:`layout_doc_from_layout` writes a dataset map's rebuilt layout
(``navplan map export``). Round trips are lossless: document -> graph -> document gives the same
document, and a position graph -> document -> graph the same triplets.
"""
from __future__ import annotations

import json
import re
from collections import defaultdict, deque
from dataclasses import dataclass, field
from typing import Any

from ..domain import (ACROSS, DOOR_BEHAVIORS, DOOR_EXITS, DOOR_SIDES, FOLLOW,
                      HALL_BEHAVIORS, HEADING_UNIT, HEADING_WORDS, HEADINGS, NODE_KINDS, ROOM_KINDS,
                      TURN_BEHAVIORS, node_kind)
from ..errors import NavplanError
from ..progress import stage
from .graph import (Map, Triplet, natural_key, node_aliases, node_name, node_parts,
                    unknown_names_message)
from .layout import Corridor, Door, Junction, Layout, position_names, position_triplets
from .position import ONE_WORD, CorridorPosition, bad_name, is_position
from .confusables import check_ids, lookalike_chars, skeleton
from .frame import Frame, parse_frame, place_target
from .problems import Problems

SIDES = ("left", "right")
# a wall (or a corridor's direction) by its heading letter or word -> the heading's index
WALLS = {**{h: i for i, h in enumerate(HEADINGS)}, **{w: i for i, w in enumerate(HEADING_WORDS)}}
TURN_WORDS = {"left": 1, "right": 3, "straight": 0}       # quarter turns counter-clockwise
TOP_KEYS = ("name", "rooms", "corridors", "junctions", "halls", "across", "turns", "frame",
            "places", "notes")
# "O- office, R- room, ...": the id prefixes that say a room's kind
ROOM_PREFIXES = ", ".join(f"{p}- {k}" for p, k in NODE_KINDS.items() if k in ROOM_KINDS)
# slot numbers in ASCII digits only ("@١" is no slot), read by _slot_number
_END = re.compile(r"^(?P<c>[^\s@;()]+)@(?P<s>[0-9]+|end)$")


def _shown_slot(s: str) -> str:
    """A slot as a message shows it: a number of thousands of digits cut short."""
    return s if len(s) <= 12 else f"{s[:6]}... ({len(s)} digits)"


def _slot_number(s: str, last: int) -> int:
    """A CORRIDOR@SLOT's slot: ``end`` is the last; a number too long to be any corridor's
    slot is read as one past the end (the caller says it is outside), never converted."""
    if s == "end":
        return last
    return int(s) if len(s) <= 9 else last + 1


def is_layout_obj(obj: Any) -> bool:
    """A document in the layout format (it has corridors, or without nodes and edges a key only
    a layout has: rooms, junctions, ...) rather than the nodes/edges one. A layout that lacks
    its corridors is then told so, not that it lacks 'nodes'."""
    if not isinstance(obj, dict):
        return False
    if "corridors" in obj:
        return True
    return "nodes" not in obj and "edges" not in obj and any(
        k in TOP_KEYS and k != "name" for k in obj)


@dataclass
class LayoutDoc:
    """A user map with geometry: the layout, each room's kind, landmarks at slots, notes."""
    layout: Layout
    kinds: dict[str, str]                                   # room -> kind, in document order
    landmarks: dict[tuple[str, int], tuple[str, ...]] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    frame: Frame = field(default_factory=Frame)             # slots -> metres in the map frame
    places: dict[str, tuple[str, int | None]] = field(default_factory=dict)  # name -> room or slot
    # A layout inferred from a plain Route Server graph (maps/format_route_server_plain.py): per node its id
    # and pose in that file {node: (id, x, y, yaw)}, which the answers report instead of the
    # slots' evenly spaced ones, and the file itself, which an export writes back unchanged.
    # None for every other layout.
    points: dict | None = field(default=None, compare=False)
    source: dict | None = field(default=None, repr=False, compare=False)

    @property
    def name(self) -> str:
        return self.layout.name

    def to_map(self) -> Map:
        return layout_map(self)

    def to_obj(self) -> dict:
        return layout_obj(self)


# ------------------------------------------------------------------------------ document -> doc

def parse_layout_obj(obj: dict, ck: Problems) -> LayoutDoc | None:
    """Validate a layout document; every problem goes to ``ck`` with its path. Returns the
    document when it has no errors (warnings allowed), else None."""
    stage("checking the layout")
    n_err = ck.error_count()
    for key in obj:
        if key not in TOP_KEYS:
            ck.warning("unknown key ignored (expected " + ", ".join(TOP_KEYS) + ")", (key,),
                       token=str(key))
    name = obj.get("name", "")
    if not isinstance(name, (str, int)):
        ck.error("name must be a string", ("name",))
        name = ""
    notes = obj.get("notes") or []
    if not isinstance(notes, list) or not all(isinstance(n, str) for n in notes):
        ck.error("'notes' must be a list of strings", ("notes",))
        notes = []

    kinds = _rooms(obj.get("rooms"), ck)
    corridors, slots = _corridors(obj.get("corridors"), ck)
    junctions = []
    for key, kind in (("junctions", "junction"), ("halls", "hall")):
        junctions += _junctions(obj.get(key), key, kind, corridors, slots, ck)
    directions = _directions(corridors, junctions, ck)

    # Doors, now that each corridor's direction says which wall is its left.
    doors: list[Door] = []
    door_at: dict[str, tuple] = {}
    landmarks: dict[tuple[str, int], tuple[str, ...]] = {}
    for c, rows in slots.items():
        for s, (entries, lms) in enumerate(rows):
            if lms:
                landmarks[(c, s)] = lms
            taken: dict[int, tuple] = {}
            for wall, room, path in entries:
                side = _side(wall, directions.get(c), c, path, ck)
                if side is None:
                    continue
                if side in taken:
                    ck.error(f"two doors on the {SIDES[side]} of {c} slot {s}: {taken[side][0]} "
                             f"and {room} (a slot has at most one door a side)", path, token=room)
                    continue
                taken[side] = (room, path)
                if room in door_at:
                    oc, os_, _ = door_at[room]
                    where = "a second door on" if oc == c else "a door on two corridors:"
                    ck.error(f"room {room} has {where} {oc} slot {os_} and {c} slot {s} (a room "
                             "has one door)", path, token=room)
                    continue
                door_at[room] = (c, s, path)
                doors.append(Door(room, c, s, side))
                if room not in kinds:
                    kind = node_kind(room)
                    if kind not in ROOM_KINDS:
                        looks = node_kind(skeleton(room))
                        said = (f"; it looks like one that does, but is written with "
                                f"{lookalike_chars(room)}" if looks in ROOM_KINDS else "")
                        ck.error("room not listed under 'rooms' and its name does not say its "
                                 f"kind ({ROOM_PREFIXES}){said}", path, token=room)
                        continue
                    kinds[room] = kind
    for room in list(kinds):
        if room not in door_at:
            ck.error("room has no door on any corridor", ("rooms", room), token=room)
        if room in corridors:
            ck.error("a name is both a room and a corridor", ("rooms", room), token=room)

    oio = _across(obj.get("across"), door_at, ck)
    observed = _turns(obj.get("turns"), corridors, ck)
    frame = parse_frame(obj.get("frame"), ck)
    places = parse_places(obj.get("places"), kinds, corridors, slots, ck)
    listed = obj.get("rooms") if isinstance(obj.get("rooms"), dict) else {}
    check_ids([(r, ("rooms", r) if r in listed else door_at.get(r, (0, 0, ("rooms",)))[2])
               for r in kinds] + [(c, ("corridors", c)) for c in corridors]
              + [(p, ("places", p)) for p in places], ck)
    if ck.error_count() > n_err:
        return None
    lay = Layout(str(name), {c: Corridor(c, len(slots[c]) - 1, directions[c]) for c in corridors},
                 doors, _canonical_junctions(junctions), list(kinds), observed=observed, oio=oio)
    return LayoutDoc(lay, kinds, landmarks, list(notes), frame, places)


def parse_places(value, kinds, corridors, slots, ck: Problems
                 ) -> dict[str, tuple[str, int | None]]:
    """``places: {reception: O-3, printer: C-1@2}`` -> {name: (room, None) or (corridor, slot)}."""
    out: dict[str, tuple[str, int | None]] = {}
    if value is None:
        return out
    if not isinstance(value, dict):
        ck.error("'places' must map each name to a room or a slot, e.g. {reception: O-3, "
                 "printer: C-1@2}", ("places",))
        return out
    for name, target in value.items():
        path = ("places", name)
        name = str(name)
        if not name.strip() or name in kinds or name in corridors:
            ck.error("a place needs a name of its own (not empty, not a room or corridor)",
                     path, token=name)
            continue
        if isinstance(target, str) and target in kinds:
            out[name] = (target, None)
            continue
        m = _END.match(target) if isinstance(target, str) else None
        if m and m.group("c") in slots:
            last = len(slots[m.group("c")]) - 1
            s = _slot_number(m.group("s"), last)
            if s <= last:
                out[name] = (m.group("c"), s)
                continue
            ck.error(f"place slot {_shown_slot(m.group('s'))} is outside corridor "
                     f"{m.group('c')} (its slots are "
                     f"0..{last})", path, token=str(target)[:40])
            continue
        ck.error("a place is a room of the map or a slot CORRIDOR@SLOT, e.g. O-3 or C-1@2",
                 path, token=str(target))
    return out


def _rooms(value, ck) -> dict[str, str]:
    kinds: dict[str, str] = {}
    if value is None:
        return kinds
    if isinstance(value, dict):
        items = [((("rooms", k),), k, v) for k, v in value.items()]
    elif isinstance(value, list):
        items = []
        for i, r in enumerate(value):
            if isinstance(r, dict):
                items.append(((("rooms", i),), r.get("id"), r.get("kind")))
            else:
                items.append(((("rooms", i),), r, None))
    else:
        ck.error("'rooms' must map each room to its kind, e.g. {O-1: office, K-1: kitchen}",
                 ("rooms",))
        return kinds
    for (path,), room, kind in items:
        if not isinstance(room, str) or not room:
            ck.error("a room needs a name (a string)", path)
            continue
        why = bad_name(room)
        if why:
            ck.error(f"room name {why}", path, token=room)
            continue
        if isinstance(kind, dict):
            kind = kind.get("kind")
        if kind is None:
            kind = node_kind(room)
            if kind not in ROOM_KINDS:
                ck.error("room needs a kind (one of " + ", ".join(ROOM_KINDS) + ")", path,
                         token=room)
                continue
        if kind not in ROOM_KINDS:
            ck.error("unknown room kind (expected one of " + ", ".join(ROOM_KINDS) + ")", path,
                     token=str(kind))
            continue
        if room in kinds:
            ck.error("room listed twice", path, token=room)
            continue
        kinds[room] = kind
    return kinds


def _corridors(value, ck):
    """(corridor -> explicit direction or None, corridor -> [(door entries, landmarks)] a slot)."""
    corridors: dict[str, int | None] = {}
    slots: dict[str, list] = {}
    if value is None:
        ck.error("missing 'corridors': a layout map (it has rooms, junctions or the like) "
                 "lists its corridors, each {direction, slots} (docs/maps.md)")
        return corridors, slots
    if not isinstance(value, dict) or not value:
        ck.error("'corridors' must map each corridor to {direction, slots}", ("corridors",))
        return corridors, slots
    for c, spec in value.items():
        path = ("corridors", c)
        c = str(c)
        why = bad_name(c)
        if why:
            ck.error(f"corridor name {why}", path, token=c)
            continue
        if isinstance(spec, list):                      # shorthand: just the slots
            spec = {"slots": spec}
        if not isinstance(spec, dict):
            ck.error("a corridor must be {direction, slots: [...]}", path)
            continue
        for key in spec:
            if key not in ("direction", "slots"):
                ck.warning("unknown key ignored (expected direction, slots)", path + (key,),
                           token=str(key))
        d = spec.get("direction")
        if d is not None and d not in WALLS:
            ck.error("direction must be N, W, S or E (the way the slots count up)",
                     path + ("direction",), token=str(d))
            d = None
        rows = spec.get("slots")
        if not isinstance(rows, list) or not rows:
            ck.error("a corridor needs 'slots': a list with one entry per slot, {} for a slot "
                     "without doors", path + (("slots",) if "slots" in spec else ()))
            continue
        parsed = []
        for s, row in enumerate(rows):
            parsed.append(_slot(row, path + ("slots", s), ck))
        corridors[c] = None if d is None else WALLS[d]
        slots[c] = parsed
    return corridors, slots


def _slot(row, path, ck):
    """[(wall key, room, path)], landmarks."""
    if row is None:
        return [], ()
    if not isinstance(row, dict):
        ck.error("a slot must be an object like {left: O-1, right: O-2, landmarks: [window]} "
                 "({} for none)", path)
        return [], ()
    entries, lms = [], ()
    for key, v in row.items():
        if key == "landmarks":
            if not isinstance(v, list) or not all(isinstance(x, str) and ONE_WORD.match(x)
                                                  for x in v):
                ck.error("'landmarks' must be a list of words", path + (key,))
            else:
                lms = tuple(v)
            continue
        if key not in SIDES and key not in WALLS:
            ck.error("unknown slot key (expected left, right, a wall N/W/S/E, or landmarks)",
                     path + (key,), token=str(key))
            continue
        rooms = v if isinstance(v, list) else [v]
        if len(rooms) > 1:
            ck.error(f"two doors on one side of a slot ({key}: {', '.join(map(str, rooms))}); "
                     "a slot has at most one door a side", path + (key,), token=str(rooms[1]))
        room = rooms[0] if rooms else None
        if not isinstance(room, str) or not room:
            ck.error("a door names its room (a string)", path + (key,))
            continue
        why = bad_name(room)
        if why:
            ck.error(f"room name {why}", path + (key,), token=room)
            continue
        entries.append((key, room, path + (key,)))
    return entries, lms


def _end(value, corridors, slots, path, ck):
    if not isinstance(value, str) or not _END.match(value):
        ck.error("a junction end is CORRIDOR@SLOT, e.g. C-1@3 or C-1@end", path,
                 token=str(value))
        return None
    m = _END.match(value)
    c, s = m.group("c"), m.group("s")
    if c not in slots:
        if c not in corridors:
            ck.error("junction names a corridor that is not under 'corridors'", path, token=c)
        return None
    last = len(slots[c]) - 1
    said, s = s, _slot_number(s, last)
    if s > last:
        ck.error(f"junction slot {_shown_slot(said)} is outside corridor {c} (its slots are "
                 f"0..{last})",
                 path, token=value if len(value) <= 40 else value[:40] + "...")
        return None
    return c, s


def _junctions(value, key, kind, corridors, slots, ck) -> list[tuple]:
    """[(kind, a, a_slot, b, b_slot, turn or None, path)]"""
    out = []
    if value is None:
        return out
    if not isinstance(value, list):
        ck.error(f"'{key}' must be a list of [CORRIDOR@SLOT, CORRIDOR@SLOT, turn?]", (key,))
        return out
    for i, j in enumerate(value):
        path = (key, i)
        if not isinstance(j, list) or len(j) < 2:
            ck.error(f"a {kind} is [CORRIDOR@SLOT, CORRIDOR@SLOT, ...] (the corridors that meet "
                     "there), with an optional turn (left, right, straight) after two", path)
            continue
        turn = None
        if len(j) == 3 and isinstance(j[2], str) and "@" not in j[2]:
            if j[2] not in TURN_WORDS:
                ck.error("a junction's turn is left, right or straight (along the first "
                         "corridor's direction, turning into the second's)", path + (2,),
                         token=str(j[2]))
                continue
            turn = TURN_WORDS[j[2]]
            j = j[:2]
        ends = [_end(e, corridors, slots, path + (k,), ck) for k, e in enumerate(j)]
        if any(e is None for e in ends):
            continue
        names = [e[0] for e in ends]
        if len(set(names)) < len(names):
            ck.error("a corridor cannot meet itself (corridors are straight)", path,
                     token=next(n for n in names if names.count(n) > 1))
            continue
        # Several corridors meeting at one point (or one hall): every pair of them meets.
        for x in range(len(ends)):
            for y in range(x + 1, len(ends)):
                a, b = ends[x], ends[y]
                out.append((kind, a[0], a[1], b[0], b[1], turn, path))
    seen: dict = {}
    for j in out:
        pair = (j[0],) + tuple(sorted((j[1], j[3])))
        if pair in seen:
            ck.error(f"{j[1]} and {j[3]} meet twice ({key}); two straight corridors meet at "
                     "most once", j[6])
        seen[pair] = j
    return out


def _directions(corridors, junctions, ck) -> dict[str, int]:
    """Every corridor's direction: given, or carried along junction turns from one that is.
    Disagreements mean the corridors cannot all be straight on one compass."""
    direction = {c: d for c, d in corridors.items() if d is not None}
    links = defaultdict(list)
    for kind, a, _, b, _, turn, path in junctions:
        if turn is not None:
            links[a].append((b, turn, path))
            links[b].append((a, (-turn) % 4, path))
    origin = {c: ("its direction", ("corridors", c, "direction")) for c in direction}
    queue = deque(sorted(direction, key=natural_key))
    while queue:
        x = queue.popleft()
        for y, turn, path in links[x]:
            want = (direction[x] + turn) % 4
            if y not in direction:
                direction[y] = want
                origin[y] = (f"the turn from {x}", path)
                queue.append(y)
            elif direction[y] != want:
                ck.error(f"corridors cannot all be straight on one compass: this turn makes {y} "
                         f"run {HEADINGS[want]}, {origin[y][0]} makes it run "
                         f"{HEADINGS[direction[y]]}", path, token=y)
    for c in corridors:
        if c not in direction:
            ck.error("corridor needs a direction (N, W, S or E) or a junction with a turn to a "
                     "corridor that has one", ("corridors", c), token=c)
    return direction


def _side(wall, direction, c, path, ck) -> int | None:
    if wall in SIDES:
        return SIDES.index(wall)
    if direction is None:
        return None
    h = WALLS[wall]
    if h == (direction + 1) % 4:          # left of the direction: a quarter turn to the left
        return 0
    if h == (direction + 3) % 4:
        return 1
    ck.error(f"{c} runs {HEADINGS[direction]}: its doors are on its {HEADINGS[(direction + 1) % 4]} "
             f"(left) or {HEADINGS[(direction + 3) % 4]} (right) wall", path, token=wall)
    return None


def _across(value, door_at, ck) -> set:
    out: set = set()
    if value is None:
        return out
    if not isinstance(value, list):
        ck.error("'across' must be a list of [ROOM, ROOM] pairs", ("across",))
        return out
    for i, pair in enumerate(value):
        if not (isinstance(pair, list) and len(pair) == 2 and all(isinstance(r, str) for r in pair)):
            ck.error("an 'across' entry is [ROOM, ROOM] (oio: leave one, enter the other)",
                     ("across", i))
            continue
        for k, r in enumerate(pair):
            if r not in door_at:
                ck.error("room has no door", ("across", i, k), token=r)
        out.add((pair[0], pair[1]))
    return out


_HEADING = "[" + "".join(HEADINGS) + "]"
_TURN = re.compile(rf"^(?P<a>\S+)@(?P<as>\d+) (?P<ah>{_HEADING}) "
                   rf"(?P<b>{'|'.join(sorted(TURN_BEHAVIORS))}) "
                   rf"(?P<c>\S+)@(?P<cs>\d+) (?P<ch>{_HEADING})$")


def _turns(value, corridors, ck) -> set:
    out: set = set()
    if value is None:
        return out
    if not isinstance(value, list):
        ck.error("'turns' must be a list of 'C-1@3 N lt C-2@0 W' strings", ("turns",))
        return out
    for i, t in enumerate(value):
        m = _TURN.match(t) if isinstance(t, str) else None
        if not m or m.group("a") not in corridors or m.group("c") not in corridors:
            ck.error("a turn is 'CORRIDOR@SLOT HEADING BEHAVIOR CORRIDOR@SLOT HEADING' on known "
                     "corridors, e.g. 'C-1@3 N lt C-2@0 W'", ("turns", i), token=str(t))
            continue
        out.add(((m.group("a"), int(m.group("as")), HEADINGS.index(m.group("ah"))), m.group("b"),
                 (m.group("c"), int(m.group("cs")), HEADINGS.index(m.group("ch")))))
    return out


def _canonical_junctions(junctions) -> list[Junction]:
    """The order and orientation ``reconstruct`` gives them (position_graph's triplet order
    depends on it): each pair in natural order, the list sorted by (kind, a, b)."""
    out = []
    for kind, a, sa, b, sb, *_ in junctions:
        if natural_key(b) < natural_key(a):
            a, sa, b, sb = b, sb, a, sa
        out.append(Junction(kind, a, sa, b, sb))
    return sorted(out, key=lambda j: (j.kind, j.a, j.b))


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
    return [Triplet(t.src, t.behavior, t.dst, doc.landmarks.get(where.get(t.dst), ()))
            if t.behavior == FOLLOW else t for t in trips]


def is_position_graph(m: Map) -> bool:
    return any(is_position(n) for n in m.nodes)


def layout_doc_from_map(m: Map) -> LayoutDoc:
    """Read a position graph back into a layout document; raises NavplanError where the graph
    says something a layout cannot (then it stays a graph-only map)."""
    def fail(msg, token=None):
        raise NavplanError(f"not a layout graph: {msg}", token=token)

    pos = {n: CorridorPosition.parse(n) for n in m.nodes}
    pos = {n: p for n, p in pos.items() if p is not None}
    if not pos:
        fail("no corridor positions (C-1 nt ... N)")
    by_c: dict[str, list[str]] = defaultdict(list)
    for n, p in pos.items():
        by_c[p.corridor].append(n)
    cf_next: dict[str, str] = {}
    first_cf: dict[str, str] = {}
    for t in m.triplets:
        if t.behavior == FOLLOW:
            if t.src not in pos or t.dst not in pos or pos[t.src].corridor != pos[t.dst].corridor:
                fail("cf between places that are not one corridor's positions", t.src)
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
                fail("a corridor without cf has more than one slot", c)
        slot_key = {pos[n].slot: s for s, n in enumerate(chain)}
        for n in nodes:
            k = pos[n].slot
            if k not in slot_key or pos[n].heading not in (plus, (plus + 2) % 4):
                fail("a position off its corridor's row", n)
            slot_of[n] = slot_key[k]
        corridors[c] = Corridor(c, len(chain) - 1, plus)

    doors: dict[str, Door] = {}
    junctions: dict[tuple, Junction] = {}
    for t in m.triplets:
        b = t.behavior
        if b in DOOR_BEHAVIORS:
            room, p = (t.src, t.dst) if b in DOOR_EXITS else (t.dst, t.src)
            if p not in pos or room in pos:
                fail("a door behavior between a room and something not a corridor position",
                     f"{t.src} {b} {t.dst}")
            c, h = pos[p].corridor, pos[p].heading
            left_of = h if DOOR_SIDES[b] == 0 else (h + 2) % 4     # the heading it is left of
            d = Door(room, c, slot_of[p], 0 if left_of == corridors[c].direction else 1)
            if doors.setdefault(room, d) != d:
                fail("a room with two doors", room)
        elif b in TURN_BEHAVIORS:
            if t.src not in pos or t.dst not in pos:
                fail("a turn between places that are not corridor positions", f"{t.src} {b}")
            kind = "hall" if b in HALL_BEHAVIORS else "junction"
            a, bb = pos[t.src].corridor, pos[t.dst].corridor
            sa, sb = slot_of[t.src], slot_of[t.dst]
            if natural_key(bb) < natural_key(a):
                a, sa, bb, sb = bb, sb, a, sa
            j = Junction(kind, a, sa, bb, sb)
            if junctions.setdefault((kind, a, bb), j) != j:
                fail(f"{a} and {bb} meet at two places", a)
    rooms = sorted(doors, key=natural_key)
    lay = Layout(m.name, dict(sorted(corridors.items(), key=lambda kv: natural_key(kv[0]))),
                 [doors[r] for r in rooms],
                 sorted(junctions.values(), key=lambda j: (j.kind, j.a, j.b)), rooms)
    # What the geometry gives; the rest are oio pairs and turns it does not give (kept as such).
    plain = {(t.src, t.behavior, t.dst) for t in position_triplets(lay)}
    have = {(t.src, t.behavior, t.dst) for t in m.triplets}
    if plain - have:
        x = sorted(plain - have)[0]
        fail("the graph lacks a step its geometry gives: " + " ".join(x), x[0])
    for src, b, dst in sorted(have - plain):
        if b == ACROSS and src in doors and dst in doors:
            lay.oio.add((src, dst))
        elif b in TURN_BEHAVIORS:
            lay.observed.add(((pos[src].corridor, slot_of[src], pos[src].heading), b,
                              (pos[dst].corridor, slot_of[dst], pos[dst].heading)))
        else:
            fail("a step a layout cannot say: " + " ".join((src, b, dst)), src)
    names = position_names(lay)
    for n in pos:
        c, s, h = pos[n].corridor, slot_of[n], pos[n].heading
        if names.get((c, s, h)) != n:
            fail(f"position {n!r} would be named {names.get((c, s, h))!r}", n)
    landmarks: dict = {}
    for t in m.triplets:
        if t.attributes:
            if t.behavior != FOLLOW:
                fail("landmarks on a triplet other than cf", f"{t.src} {t.behavior} {t.dst}")
            key = (pos[t.dst].corridor, slot_of[t.dst])
            if landmarks.setdefault(key, t.attributes) != t.attributes:
                fail("different landmarks on the cf steps into one slot", t.dst)
    doc = LayoutDoc(lay, {r: _kind(r) for r in rooms}, landmarks)
    def full(trips):
        return sorted((t.src, t.behavior, t.dst, t.attributes) for t in trips)
    if full(layout_triplets(doc)) != full(m.triplets):
        fail("landmarks on only some of the cf steps into a slot")
    return doc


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


# ---------------------------------------------------------------------------- doc -> document

def layout_obj(doc: LayoutDoc) -> dict:
    """The canonical document: every room with its kind, every corridor with its direction and
    slots, junction pairs in natural order; ``across`` and ``turns`` only for what the geometry
    does not already give."""
    lay = doc.layout
    door_of = {(d.corridor, d.slot, d.side): d.room for d in lay.doors}
    corridors = {}
    for c in sorted(lay.corridors, key=natural_key):
        cor = lay.corridors[c]
        rows = []
        for s in range(cor.length + 1):
            row: dict = {}
            for side in (0, 1):
                if (c, s, side) in door_of:
                    row[SIDES[side]] = door_of[(c, s, side)]
            if (c, s) in doc.landmarks:
                row["landmarks"] = list(doc.landmarks[(c, s)])
            rows.append(row)
        corridors[c] = {"direction": HEADINGS[cor.direction], "slots": rows}
    # rooms in natural order: a document's order is not part of the map (nor of its .graph)
    rooms = {r: doc.kinds[r] for r in sorted(doc.kinds, key=natural_key)}
    obj: dict = {"name": doc.name, "rooms": rooms, "corridors": corridors}
    for key, kind in (("junctions", "junction"), ("halls", "hall")):
        js = _grouped([j for j in lay.junctions if j.kind == kind])
        if js:
            obj[key] = js
    facing = set()
    for d in lay.doors:
        for e in lay.doors_at(d.corridor, d.slot):
            if e.room != d.room:
                facing.add((d.room, e.room))
    across = sorted((list(p) for p in lay.oio - facing),
                    key=lambda p: (natural_key(p[0]), natural_key(p[1])))
    if across:
        obj["across"] = across
    plain = {(t.src, t.behavior, t.dst)
             for t in position_triplets(Layout(lay.name, lay.corridors, lay.doors, lay.junctions,
                                               lay.rooms))}
    names = position_names(lay)
    turns = []
    for (a, b, c) in sorted(lay.observed):
        if a in names and c in names and (names[a], b, names[c]) not in plain:
            turns.append(f"{a[0]}@{a[1]} {HEADINGS[a[2]]} {b} {c[0]}@{c[1]} {HEADINGS[c[2]]}")
    if turns:
        obj["turns"] = turns
    if not doc.frame.is_default():
        obj["frame"] = doc.frame.to_obj()
    if doc.places:
        obj["places"] = {name: place_target(t) for name, t in doc.places.items()}
    if doc.notes:
        obj["notes"] = list(doc.notes)
    return obj


def _grouped(junctions: list[Junction]) -> list[list[str]]:
    """Junction pairs as entries: the corridors that all meet one another at one point (a
    crossing of three or four, one hall) as one entry, the rest as pairs."""
    pairs = {frozenset(((j.a, j.a_slot), (j.b, j.b_slot))) for j in junctions}
    link = defaultdict(set)
    for p in pairs:
        a, b = tuple(p)
        link[a].add(b)
        link[b].add(a)
    done: set = set()
    out = []
    for j in junctions:
        a, b = (j.a, j.a_slot), (j.b, j.b_slot)
        if frozenset((a, b)) in done:
            continue
        group = [a, b]
        for e in sorted(link[a] & link[b], key=lambda e: (natural_key(e[0]), e[1])):
            if e[0] not in {g[0] for g in group} and all(frozenset((e, g)) in pairs
                                                         for g in group):
                group.append(e)
        group.sort(key=lambda e: (natural_key(e[0]), e[1]))
        for x in group:
            for y in group:
                if x != y:
                    done.add(frozenset((x, y)))
        out.append([f"{c}@{s}" for c, s in group])
    return out


def _scalar(v) -> str:
    """A YAML scalar: plain where it reads back as the same string, else JSON-quoted."""
    if isinstance(v, str) and re.match(r"^[A-Za-z][A-Za-z0-9_.@-]*$", v) and v.lower() not in (
            "yes", "no", "on", "off", "true", "false", "null", "y", "n", "~"):
        return v
    return json.dumps(v)


def _flow(v) -> str:
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_scalar(k)}: {_flow(x)}" for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_flow(x) for x in v) + "]"
    return _scalar(v)


def dump_layout(doc: LayoutDoc, fmt: str) -> str:
    """JSON or YAML text, one slot a line, so a floor reads top to bottom like the building."""
    obj = layout_obj(doc)
    if fmt == "json":
        out = ["{", f'  "name": {json.dumps(obj["name"])},', '  "rooms": {']
        items = list(obj["rooms"].items())
        for i in range(0, len(items), 6):
            chunk = ", ".join(f"{json.dumps(k)}: {json.dumps(v)}" for k, v in items[i:i + 6])
            out.append(f"    {chunk}" + ("," if i + 6 < len(items) else ""))
        out.append("  },")
        out.append('  "corridors": {')
        cs = list(obj["corridors"].items())
        for k, (c, spec) in enumerate(cs):
            out.append(f"    {json.dumps(c)}: {{\"direction\": {json.dumps(spec['direction'])}, "
                       "\"slots\": [")
            rows = [json.dumps(r) for r in spec["slots"]]
            out += [f"      {r}," for r in rows[:-1]] + [f"      {rows[-1]}"]
            out.append("    ]}" + ("," if k + 1 < len(cs) else ""))
        rest = [k for k in ("junctions", "halls", "across", "turns", "frame", "places", "notes")
                if k in obj]
        out.append("  }" + ("," if rest else ""))
        for n, key in enumerate(rest):
            if isinstance(obj[key], dict):        # frame, places: one line
                out.append(f"  {json.dumps(key)}: {json.dumps(obj[key])}"
                           + ("," if n + 1 < len(rest) else ""))
                continue
            out.append(f"  {json.dumps(key)}: [")
            vals = [json.dumps(v) for v in obj[key]]
            out += [f"    {v}," for v in vals[:-1]] + [f"    {vals[-1]}"]
            out.append("  ]" + ("," if n + 1 < len(rest) else ""))
        out.append("}")
        return "\n".join(out) + "\n"
    if fmt == "yaml":
        out = [f"name: {_scalar(obj['name'])}", "rooms:"]
        out += [f"  {_scalar(r)}: {k}" for r, k in obj["rooms"].items()]
        out.append("corridors:")
        for c, spec in obj["corridors"].items():
            out += [f"  {_scalar(c)}:", f"    direction: {spec['direction']}", "    slots:"]
            out += [f"      - {_flow(r)}" for r in spec["slots"]]
        for key in ("junctions", "halls", "across", "turns", "frame", "places", "notes"):
            if key in obj and isinstance(obj[key], dict):
                out.append(f"{key}: {_flow(obj[key])}")
            elif key in obj:
                out.append(f"{key}:")
                out += [f"  - {_flow(v)}" for v in obj[key]]
        return "\n".join(out) + "\n"
    raise NavplanError(f"unknown map format {fmt!r}")


# ---------------------------------------------------------------------------- semantic checks

def place_corridors(lay: Layout):
    """Each corridor's slot-0 point on a grid (one unit a slot), carried along junctions from
    the first corridor of each connected group; and the junctions that disagree with that
    placement (the corridors cannot all be straight at these lengths)."""
    def at(c, s, o):
        dx, dy = HEADING_UNIT[lay.corridors[c].direction]
        return (o[0] + s * dx, o[1] + s * dy)

    links = defaultdict(list)
    for j in lay.junctions:
        links[j.a].append((j, j.a_slot, j.b, j.b_slot))
        links[j.b].append((j, j.b_slot, j.a, j.a_slot))
    origin: dict[str, tuple[int, int]] = {}
    group: dict[str, int] = {}
    misfits = []
    for c0 in sorted(lay.corridors, key=natural_key):
        if c0 in origin:
            continue
        origin[c0] = (0, 0)
        group[c0] = len(set(group.values()))
        queue = deque([c0])
        while queue:
            x = queue.popleft()
            for j, sx, y, sy in links[x]:
                px = at(x, sx, origin[x])
                dx, dy = HEADING_UNIT[lay.corridors[y].direction]
                want = (px[0] - sy * dx, px[1] - sy * dy)
                if y not in origin:
                    origin[y] = want
                    group[y] = group[c0]
                    queue.append(y)
                elif origin[y] != want and j not in misfits:
                    misfits.append(j)
    return origin, group, misfits


def check_layout_doc(doc: LayoutDoc, ck: Problems, vocabs=None) -> Map:
    """Problems of a valid layout that are about the building as a whole: rooms no walk reaches,
    corridors that do not fit together to scale, steps that are ambiguous, unknown names. Gives
    back the map it walked (:func:`layout_map`), the one a load keeps."""
    lay = doc.layout
    stage("placing the corridors")
    _, group, misfits = place_corridors(lay)
    for j in misfits:
        key = "halls" if j.kind == "hall" else "junctions"
        ck.warning(f"the corridors do not fit together to scale: {j.a}@{j.a_slot} and "
                   f"{j.b}@{j.b_slot} would be at different points (slots are steps, not "
                   "metres; plans are unaffected, the drawing shows it as a dashed link)",
                   (key,))
    stage("building the graph")
    m = layout_map(doc)
    stage("walking the graph")
    first = lay.rooms[0] if lay.rooms else None
    if first is not None:
        reach = {first}
        queue = deque([first])
        while queue:
            for dsts in m.outgoing(queue.popleft()).values():
                for d in dsts:
                    if d not in reach:
                        reach.add(d)
                        queue.append(d)
        door = {d.room: d for d in lay.doors}
        for r in lay.rooms:
            if r not in reach and r in door:
                ck.warning(f"unreachable room: no walk from {first} reaches it (its corridor "
                           f"{door[r].corridor} meets none of {first}'s corridors)",
                           ("rooms", r), token=r)
    for n, b, dsts in m.ambiguous_steps():
        ck.error(f"ambiguous step: '{b}' from {n} leads to {' and '.join(dsts)} (two corridors "
                 "meet one slot on the same side)", ("corridors", node_name(n)), token=b)
    if vocabs is not None:
        stage("checking the names")
        known = vocabs.nodes
        places = list(lay.rooms) + list(lay.corridors)
        unknown = [n for n in places if n not in known]
        aliased = getattr(vocabs, "alias_names", False)
        if aliased:   # read as free known ids: only those left without one cost anything
            aliases = node_aliases(m.nodes, known, doc.kinds)
            unknown = [n for n in unknown if n not in aliases]
        if unknown:
            where = ("rooms", unknown[0]) if unknown[0] in lay.rooms else ("corridors", unknown[0])
            ck.warning(unknown_names_message(unknown, len(places), known, aliased), where,
                       token=unknown[0])
        named = set(lay.rooms)      # a set: a list scan per part was quadratic in the rooms
        unknown_parts = sorted({p for n in m.nodes for p in node_parts(n)
                                if p not in known and p not in named and p not in lay.corridors},
                               key=natural_key)
        if unknown_parts:
            ck.warning("position parts unknown to the model (a model trained on coarse graphs "
                       "has never seen headings or slots): " + ", ".join(unknown_parts[:8])
                       + (" ..." if len(unknown_parts) > 8 else ""))
        at = {w: where for where, words in doc.landmarks.items() for w in words}
        unknown_lm = sorted(w for w in at if w not in vocabs.attributes)
        if unknown_lm:
            c, s = at[unknown_lm[0]]
            ck.warning(f"{len(unknown_lm)} landmark(s) not in the model's vocabulary, so it "
                       "leaves each out (a landmark the words name still counts where the "
                       "route reader reads it): " + ", ".join(unknown_lm[:8])
                       + (" ..." if len(unknown_lm) > 8 else ""),
                       ("corridors", c, "slots", s, "landmarks"), token=unknown_lm[0])
    return m
