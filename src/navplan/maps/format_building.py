"""The building format: a layout map of several storeys joined by lifts and stairs (JSON or
YAML, one schema; docs/maps.md, "Buildings of several storeys").

    name: clinic
    storeys:
      - level: 0                        # 0 the ground floor, 1 the one above, -1 a basement
        name: ground floor
        rooms: {...}                    # the rest of a storey is a layout map of today
        corridors: {...}
      - level: 1
        name: first floor
        corridors: {...}
    links:
      lift-A:
        kind: lift                      # lift or stairs
        name: main lift                 # optional: what people call it
        at: {0: C-1@2 left, 1: C-11@0 right}   # per level: CORRIDOR@SLOT and the door's side

:func:`check_building` reads such a document into a map document whose ``building`` is the
:class:`~navplan.maps.building.Building`: each storey is checked as the layout map it is
(:func:`navplan.maps.format_layout.check_layout`) with each link it serves as a room whose door
is at the link's place; every problem is located at its line. Node ids are unique across the
building, and a link serves at least two storeys.
"""
from __future__ import annotations

import copy
import re
from typing import Any

from .building import Building, Link, Storey
from .format_layout import check_layout
from .mapdoc import MapDoc
from .position import bad_name
from .problems import Problems
from ..core.domain import LINK_KINDS

BUILDING_KEYS = ("name", "storeys", "links", "notes")
STOREY_KEYS = ("level", "name")        # a storey's own keys; the rest are a layout map's
LINK_KEYS = ("kind", "at", "name")
# a link's place on a storey: CORRIDOR@SLOT (or @end) and the side its door is on
_PLACE = re.compile(r"^(?P<c>[^\s@;()]+)@(?P<s>[0-9]{1,9}|end)\s+(?P<side>left|right)$")


def is_building_obj(obj: Any) -> bool:
    """A document in the building format: it has ``storeys``."""
    return isinstance(obj, dict) and "storeys" in obj


class _StoreyProblems(Problems):
    """The problems of one storey, reported into the building's collector with the storey's
    path in front (``storeys[1].corridors.C-11``), so each is found at its line."""

    def __init__(self, parent: Problems, prefix: tuple):
        super().__init__(parent.file, parent.find_line)
        self.problems = parent.problems
        self.prefix = prefix

    def add(self, severity, message, path=(), token=None, line=None) -> None:
        super().add(severity, message, self.prefix + tuple(path), token, line)


def check_building(obj: dict, ck: Problems, vocabs=None) -> MapDoc | None:
    """A building document already parsed -> its map document (``building`` set), or None
    where it has errors; every problem goes to ``ck``, located."""
    n_err = ck.error_count()
    for key in obj:
        if key not in BUILDING_KEYS:
            ck.warning("unknown key ignored (expected " + ", ".join(BUILDING_KEYS) + ")",
                       (key,), token=str(key))
    name = obj.get("name", "")
    if not isinstance(name, (str, int)):
        ck.error("name must be a string", ("name",))
        name = ""
    name = str(name)
    storeys = _storeys(obj.get("storeys"), ck)
    links = _links(obj.get("links"), storeys, ck)
    docs: dict[int, MapDoc] = {}
    for i, (level, sname, sobj) in storeys.items():
        served = [lk for lk in links.values() if level in lk.at]
        layout = _storey_layout(sobj, f"{name} {sname}".strip(), served)
        doc = check_layout(layout, _StoreyProblems(ck, ("storeys", i)), vocabs)
        if doc is not None:
            docs[i] = doc
    _unique_ids(docs, storeys, links, ck)
    if ck.error_count() > n_err:
        return None
    building = Building(name, {lv: Storey(lv, sname, docs[i])
                               for i, (lv, sname, _) in storeys.items()}, links)
    return MapDoc(name=name, building=building)


def _storeys(value, ck: Problems) -> dict[int, tuple[int, str, dict]]:
    """index under 'storeys' -> (level, name, its layout document)."""
    out: dict[int, tuple[int, str, dict]] = {}
    if not isinstance(value, list) or not value:
        ck.error("'storeys' must be a list of storeys, each {level, name, corridors, ...}",
                 ("storeys",))
        return out
    levels: dict[int, int] = {}
    names: dict[str, int] = {}
    for i, s in enumerate(value):
        path = ("storeys", i)
        if not isinstance(s, dict):
            ck.error("a storey is {level, name, rooms, corridors, ...}: a layout map with its "
                     "level and name", path)
            continue
        level, sname = s.get("level"), s.get("name")
        if isinstance(level, bool) or not isinstance(level, int):
            ck.error("a storey needs a level: a whole number (0 the ground floor, 1 the one "
                     "above, -1 a basement)", path + (("level",) if "level" in s else ()),
                     token=None if level is None else str(level))
            continue
        if not isinstance(sname, str) or not sname.strip():
            ck.error("a storey needs a name (\"ground floor\", \"first floor\")",
                     path + (("name",) if "name" in s else ()))
            continue
        sname = " ".join(sname.split())
        if level in levels:
            ck.error(f"level {level} given twice: storeys[{levels[level]}] has it (a level is "
                     "one storey)", path + ("level",), token=str(level))
            continue
        if sname.lower() in names:
            ck.error(f"storey name {sname!r} given twice: storeys[{names[sname.lower()]}] has "
                     "it", path + ("name",), token=sname)
            continue
        levels[level], names[sname.lower()] = i, i
        out[i] = (level, sname, s)
    return out


def _links(value, storeys, ck: Problems) -> dict[str, Link]:
    out: dict[str, Link] = {}
    if value is None:
        return out
    if not isinstance(value, dict):
        ck.error("'links' must map each lift or stairs to {kind, at: {LEVEL: CORRIDOR@SLOT "
                 "SIDE, ...}}", ("links",))
        return out
    by_level = {lv: (i, sobj) for i, (lv, _, sobj) in storeys.items()}
    for lid, spec in value.items():
        path = ("links", lid)
        lid = str(lid)
        why = bad_name(lid)
        if why:
            ck.error(f"link name {why}", path, token=lid)
            continue
        if not isinstance(spec, dict):
            ck.error("a link is {kind: lift or stairs, at: {LEVEL: CORRIDOR@SLOT SIDE, ...}}",
                     path, token=lid)
            continue
        for key in spec:
            if key not in LINK_KEYS:
                ck.warning("unknown key ignored (expected " + ", ".join(LINK_KEYS) + ")",
                           path + (key,), token=str(key))
        kind = spec.get("kind")
        if kind not in LINK_KINDS:
            ck.error("a link's kind is " + " or ".join(LINK_KINDS), path + (
                ("kind",) if "kind" in spec else ()), token=None if kind is None else str(kind))
            continue
        lname = spec.get("name", "")
        if not isinstance(lname, str):
            ck.error("a link's name is text (\"main lift\")", path + ("name",))
            continue
        at = _link_places(lid, spec.get("at"), path, by_level, ck)
        if at is None:
            continue
        if len(at) < 2:
            ck.error(f"link {lid} serves one storey only (level {next(iter(at))}): a lift or "
                     "stairs joins two storeys or more", path + ("at",), token=lid)
            continue
        out[lid] = Link(lid, kind, at, " ".join(lname.split()))
    return out


def _link_places(lid, value, path, by_level, ck: Problems) -> dict | None:
    """``{0: C-1@2 left, 1: C-11@0 right}`` -> {level: (corridor, slot, side)}; None on an
    error (each located at its line)."""
    if not isinstance(value, dict) or not value:
        ck.error("a link's 'at' maps each level it serves to its place there: CORRIDOR@SLOT "
                 "SIDE, e.g. {0: C-1@2 left, 1: C-11@0 right}", path + (
                     ("at",) if value is not None else ()), token=lid)
        return None
    at, ok = {}, True
    for key, place in value.items():
        where = path + ("at", key)
        try:
            level = int(key) if not isinstance(key, bool) else None
        except (TypeError, ValueError):
            level = None
        if level is None or level not in by_level:
            ck.error(f"link {lid} names a level no storey has (the storeys' levels: "
                     f"{', '.join(str(lv) for lv in sorted(by_level))})", where, token=str(key))
            ok = False
            continue
        m = _PLACE.match(place.strip()) if isinstance(place, str) else None
        if m is None:
            ck.error("a link's place is a corridor slot and a side: CORRIDOR@SLOT left|right, "
                     "e.g. C-1@2 left", where, token=str(place))
            ok = False
            continue
        i, sobj = by_level[level]
        corridors = sobj.get("corridors") if isinstance(sobj.get("corridors"), dict) else {}
        c = m.group("c")
        spec = corridors.get(c)
        rows = spec.get("slots") if isinstance(spec, dict) else spec
        if not isinstance(rows, list) or not rows:
            ck.error(f"link {lid}'s place is not on a corridor slot: no corridor {c} on storey "
                     f"{sobj.get('name', level)!r}", where, token=c)
            ok = False
            continue
        s = len(rows) - 1 if m.group("s") == "end" else int(m.group("s"))
        if s >= len(rows):
            ck.error(f"link {lid}'s place is not on a corridor slot: slot {s} is outside "
                     f"{c} (its slots are 0..{len(rows) - 1})", where, token=place)
            ok = False
            continue
        row = rows[s] if isinstance(rows[s], dict) else {}
        side = m.group("side")
        if side in row:
            ck.error(f"link {lid}'s place {c}@{s} {side} has a door already ({row[side]}): a "
                     "slot has at most one door a side", where, token=place)
            ok = False
            continue
        at[level] = (c, s, side)
    return at if ok else None


def _storey_layout(sobj: dict, name: str, links: list[Link]) -> dict:
    """A storey's layout document, with each link it serves as a room whose door is at the
    link's place, and named by its kind ("the lift", where it is the storey's only one) and
    its name: what a single-storey plan enters and leaves."""
    layout = {k: v for k, v in sobj.items() if k not in STOREY_KEYS}
    layout["name"] = name
    if not links:
        return layout
    level = sobj["level"]
    layout["corridors"] = corridors = copy.deepcopy(layout.get("corridors"))
    if not isinstance(corridors, dict):
        return layout       # the layout's check says what is wrong with it
    rooms = copy.deepcopy(layout.get("rooms"))
    places = layout.get("places")
    if places is None:
        places = {}
    kinds = [lk.kind for lk in links]
    for lk in links:
        c, s, side = lk.at[level]
        spec = corridors[c]
        rows = spec["slots"] if isinstance(spec, dict) else spec
        if not isinstance(rows[s], dict):
            rows[s] = {}
        rows[s][side] = lk.id
        if isinstance(rooms, list):
            rooms.append({"id": lk.id, "kind": "room"})
        else:
            rooms = {**(rooms if isinstance(rooms, dict) else {}), lk.id: "room"}
        if isinstance(places, dict):     # else the layout's check says what is wrong with it
            places = dict(places)
            for said in ([lk.kind] if kinds.count(lk.kind) == 1 else []) + \
                    ([lk.name] if lk.name else []):
                places.setdefault(said, lk.id)
    layout["rooms"], layout["places"] = rooms, places
    return layout


def _unique_ids(docs: dict[int, MapDoc], storeys, links, ck: Problems) -> None:
    """Node ids are unique across the building: a room or corridor id on two storeys (or a
    link's id used for a room) is an error at its second place."""
    first: dict[str, int] = {lid: -1 for lid in links}
    for i, (_, _, sobj) in storeys.items():
        for key in ("rooms", "corridors"):
            said = sobj.get(key)
            for node in (said if isinstance(said, dict) else ()):
                if str(node) in links:
                    ck.error(f"id {node} is repeated: it is a link, and a storey's {key[:-1]} "
                             "too (node ids are unique across the building)",
                             ("storeys", i, key, node), token=str(node))
    for i, doc in sorted(docs.items()):
        lay = doc.layout
        if lay is None:
            continue
        ids = [(r, "rooms") for r in lay.kinds if r not in links] + \
            [(c, "corridors") for c in lay.layout.corridors]
        for node, key in ids:
            if node in first:
                ck.error(f"id {node} is repeated: storey {storeys[first[node]][1]!r} has it too "
                         "(node ids are unique across the building)",
                         ("storeys", i, key, node), token=node)
                continue
            first[node] = i
