"""The layout map format: maps with geometry, written by people: corridors as straight rows of
slots with doors on their sides, junctions, hall crossings and a compass (JSON or YAML, one
schema; see docs/maps.md).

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

:func:`check_layout` reads such a document (parsed by the YAML loader) into a map document:
:func:`parse_layout_obj` makes its :class:`~navplan.maps.layoutdoc.LayoutDoc`, every problem
located by its JSON path, then :func:`check_layout_doc` checks the building as a whole (rooms
no walk reaches, corridors that do not fit together to scale, ambiguous steps, names a model
does not know). The writer is
:mod:`navplan.maps.format_layout_write`; the document and its graph are
:mod:`navplan.maps.layoutdoc`.
"""
from __future__ import annotations

import re
from collections import defaultdict, deque
from typing import Any

from .confusables import check_ids, lookalike_chars, skeleton
from .frame import parse_frame
from .graph import Map, natural_key, node_aliases, node_name, node_parts, unknown_names_message
from .layout import SIDES, Corridor, Door, Junction, Layout
from .layoutdoc import LayoutDoc, layout_map
from .mapdoc import MapDoc
from .poses import place_corridors
from .position import ONE_WORD, CorridorPosition, bad_name
from .problems import Problems
from ..core.domain import HEADING_WORDS, HEADINGS, NODE_KINDS, ROOM_KINDS, TURN_BEHAVIORS, node_kind
from ..core.progress import stage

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


# ------------------------------------------------------------------------------ document -> doc

def check_layout(obj: dict, ck: Problems, vocabs=None) -> MapDoc | None:
    """A layout document already parsed -> its map document, or None where it has errors;
    every problem goes to ``ck``, located."""
    ldoc = parse_layout_obj(obj, ck)
    if ldoc is None:
        return None
    return MapDoc.from_layout(ldoc, check_layout_doc(ldoc, ck, vocabs))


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
    listed = obj["rooms"] if isinstance(obj.get("rooms"), dict) else {}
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
    out: list[tuple] = []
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


# ---------------------------------------------------------------------------- the building's checks

def _check_junctions_join(lay: Layout, m: Map, ck: Problems) -> None:
    """A declared junction that gives no step between its two corridors (two corridors of
    one slot meeting end to end) is said, not left silent."""
    joined = set()
    for t in m.triplets:
        a, b = CorridorPosition.parse(t.src), CorridorPosition.parse(t.dst)
        if a is not None and b is not None and a.corridor != b.corridor:
            joined.add(frozenset((a.corridor, b.corridor)))
    for k, j in enumerate(lay.junctions):
        if j.kind == "junction" and frozenset((j.a, j.b)) not in joined:
            ck.warning(f"junction {j.a}@{j.a_slot} / {j.b}@{j.b_slot} gives no step between "
                       f"{j.a} and {j.b}: no walk turns or goes straight there (two "
                       "corridors of one slot meeting end to end do this; a second slot on "
                       "one of them gives the turn)", ("junctions", k),
                       token=f"{j.a}@{j.a_slot}")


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
    _check_junctions_join(lay, m, ck)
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
