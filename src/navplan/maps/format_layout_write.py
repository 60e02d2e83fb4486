"""The layout format's writer: a :class:`~navplan.maps.layoutdoc.LayoutDoc` as its canonical
document (:func:`layout_obj`: every room with its kind, every corridor with its direction and
slots, junctions in natural order) and as JSON or YAML text, one slot a line
(:func:`dump_layout`). The reader is :mod:`navplan.maps.format_layout`.
"""
from __future__ import annotations

import json
import re
from collections import defaultdict

from .frame import place_target
from .graph import natural_key
from .layout import SIDES, Junction, Layout, position_names, position_triplets
from ..core.domain import HEADINGS
from ..core.errors import NavplanError


def layout_obj(doc) -> dict:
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


def dump_layout(doc, fmt: str) -> str:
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
