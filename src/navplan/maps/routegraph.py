"""A layout map as a Nav2 Route Server graph (GeoJSON), and back.

The Route Server (``nav2_route``, its ``GeoJsonGraphFileLoader``) reads a ``FeatureCollection``:

- a node is a ``Point`` feature, ``properties: {id, frame, metadata}``, ``coordinates: [x, y]``
  in metres in ``frame``;
- an edge is a ``LineString`` (or ``MultiLineString``) feature, ``properties: {id, startid,
  endid, metadata}`` (``cost`` and ``overridable`` optional): directed, from ``startid`` to
  ``endid``;
- ids are unsigned integers, unique over nodes and edges together; metadata values are numbers,
  booleans, strings, arrays of those, or objects of them (no null).

What navplan writes (:func:`route_graph`): one node per node of the map's position graph (a room,
or a corridor position: a slot and a heading, so the two headings of a slot are two nodes at one
point), at its pose (:mod:`navplan.maps.poses`), with metadata ``{name, kind, yaw}`` and, where
it is a named place, ``places``; one edge per triplet with metadata ``{behavior}`` (and
``landmarks``). Node ids are the ``id`` of the answers' poses and the ``route`` of every
answer, so ``ComputeRoute`` can be called with a plan's first and last ids. The map's name and
frame ride in a foreign member ``navplan`` that the Route Server ignores.

Corridor positions: the two headings of a slot are two nodes, each ``HEADING_OFFSET_M``
(0.25 m) to the right of the slot's centre seen along its heading (right-hand traffic), so that
a route request by pose snaps to the heading the robot drives; ``metadata.centre`` keeps the
centre, where the answers' poses stand. Ids must fit the Route Server's uint16
(:data:`MAX_ID`): a map that needs more is refused with how many it needs.

:func:`check_route_graph` checks a document against that schema; :func:`doc_from_route_graph`
reads what :func:`route_graph` wrote back into the layout document (round trip), and reads a
*plain* Route Server graph (no navplan member: written by hand or by another tool) as the
layout its geometry gives (:func:`doc_from_plain_route_graph`), whose poses and ids are the
file's; exporting that map writes the file back unchanged.
"""
from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

from ..domain import NODE_KINDS, ROOM_KINDS, node_kind
from ..errors import NavplanError
from .frame import parse_frame, place_target
from .graph import Map, Triplet
from .layout import position_names
from .poses import Geometry, _wrap
from .problems import Problems, errors_of
from .position import bad_name
from .usermap import layout_doc_from_map, parse_layout_obj, parse_places

FORMAT = "nav2-route"


HEADING_OFFSET_M = 0.25   # a corridor position's node, right of its slot's centre (see above)


def check_ids(n_nodes: int, n_edges: int, what: str = "the map") -> None:
    """NavplanError where ``n_nodes`` nodes and ``n_edges`` edges, numbered from 0 over both,
    need an id past the Route Server's uint16."""
    if n_nodes + n_edges - 1 > MAX_ID:
        raise NavplanError(f"{what} needs {n_nodes + n_edges:,} Route Server ids ({n_nodes:,} "
                           f"nodes and {n_edges:,} edges) but the Route Server reads ids as "
                           f"uint16, at most {MAX_ID:,}: split the map into graphs that fit")


def route_graph(doc, frame_id: str = "map") -> dict:
    """The Route Server GeoJSON of a layout document (a usermap.LayoutDoc). One read from a
    plain Route Server graph is that graph again, unchanged (its ids are the answers')."""
    if doc.source is not None:
        return copy.deepcopy(doc.source)
    geo = Geometry(doc)
    m = doc.to_map()
    check_ids(len(geo.ids), len(m.triplets))
    places_at: dict[str, list[str]] = {}
    for name, (c, s) in doc.places.items():
        for n in ([c] if s is None else [n for n, w in geo.where.items() if w[:2] == (c, s)]):
            places_at.setdefault(n, []).append(name)
    features = []
    for n, i in sorted(geo.ids.items(), key=lambda kv: kv[1]):
        p = geo.pose(n)
        meta: dict[str, Any] = {"name": n, "kind": doc.kinds.get(n, "corridor"),
                                "yaw": round(p.yaw, 6)}
        if n in places_at:
            meta["places"] = sorted(places_at[n])
        x, y = p.x, p.y
        if n in geo.where:     # a heading of a slot: right of the centre line, seen along it
            meta["centre"] = [round(p.x, 6), round(p.y, 6)]
            x, y = p.x + HEADING_OFFSET_M * math.sin(p.yaw), p.y - HEADING_OFFSET_M * math.cos(p.yaw)
        features.append({"type": "Feature",
                         "geometry": {"type": "Point",
                                      "coordinates": [round(x, 6), round(y, 6)]},
                         "properties": {"id": i, "frame": frame_id, "metadata": meta}})
    next_id = len(geo.ids)
    at = {f["properties"]["id"]: f["geometry"]["coordinates"] for f in features}
    for k, t in enumerate(m.triplets):
        meta = {"behavior": t.behavior}
        if t.attributes:
            meta["landmarks"] = list(t.attributes)
        features.append({"type": "Feature",
                         "geometry": {"type": "LineString",
                                      "coordinates": [at[geo.ids[t.src]], at[geo.ids[t.dst]]]},
                         "properties": {"id": next_id + k, "startid": geo.ids[t.src],
                                        "endid": geo.ids[t.dst], "metadata": meta}})
    return {"type": "FeatureCollection", "name": doc.name or "graph",
            "navplan": {"format": FORMAT, "map": doc.name, "frame": doc.frame.to_obj(),
                        "places": {k: place_target(v) for k, v in doc.places.items()},
                        "notes": list(doc.notes)},
            "features": features}


def _uint(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool) and v >= 0


def _meta_ok(v, depth=0) -> bool:
    if isinstance(v, bool) or isinstance(v, str):
        return True
    if isinstance(v, (int, float)):
        return math.isfinite(v)
    if isinstance(v, list):
        return all(not isinstance(x, (list, dict)) and x is not None and _meta_ok(x) for x in v)
    if isinstance(v, dict):
        return depth < 8 and all(isinstance(k, str) and _meta_ok(x, depth + 1)
                                 for k, x in v.items())
    return False


def check_route_graph(obj) -> list[tuple[str, str]]:
    """Every way ``obj`` breaks the Route Server's GeoJSON graph schema: [(JSON path, problem)]
    (empty: the Route Server's loader accepts it)."""
    out: list[tuple[str, str]] = []
    if not isinstance(obj, dict) or obj.get("type") != "FeatureCollection":
        return [("type", "a Route Server graph is a GeoJSON FeatureCollection")]
    feats = obj.get("features")
    if not isinstance(feats, list):
        return [("features", "'features' must be a list of Feature objects")]
    nodes, edges, ids = {}, [], {}
    for i, f in enumerate(feats):
        path = f"features[{i}]"
        if not isinstance(f, dict) or f.get("type") != "Feature":
            out.append((path, "not a GeoJSON Feature"))
            continue
        g, props = f.get("geometry"), f.get("properties")
        if not isinstance(g, dict) or not isinstance(props, dict):
            out.append((path, "a feature needs 'geometry' and 'properties' objects"))
            continue
        fid = props.get("id")
        if not _uint(fid):
            out.append((path + ".properties.id", "id must be an unsigned integer"))
            continue
        if fid > MAX_ID:
            out.append((path + ".properties.id", f"id {fid} is over {MAX_ID:,}: the Route "
                                                 "Server reads node and edge ids as uint16"))
            continue
        if fid in ids:
            out.append((path + ".properties.id", f"id {fid} is also {ids[fid]} (ids are unique "
                                                 "over nodes and edges)"))
            continue
        ids[fid] = path
        if "metadata" in props and not (isinstance(props["metadata"], dict)
                                        and _meta_ok(props["metadata"])):
            out.append((path + ".properties.metadata",
                        "metadata must be an object of numbers, booleans, strings, their arrays "
                        "or objects"))
        if g.get("type") == "Point":
            c = g.get("coordinates")
            if not (isinstance(c, list) and len(c) >= 2 and all(
                    isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
                    for x in c[:2])):
                out.append((path + ".geometry.coordinates", "a node's coordinates are [x, y], "
                                                            "finite numbers"))
                continue
            if "frame" in props and not isinstance(props["frame"], str):
                out.append((path + ".properties.frame", "frame must be a string"))
            nodes[fid] = f
        elif g.get("type") in ("LineString", "MultiLineString"):
            for key in ("startid", "endid"):
                if _uint(props.get(key)) and props[key] > MAX_ID:
                    out.append((path + f".properties.{key}", f"{key} {props[key]} is over "
                                f"{MAX_ID:,}: the Route Server reads ids as uint16"))
                elif not _uint(props.get(key)):
                    out.append((path + f".properties.{key}", f"an edge needs '{key}', an "
                                                             "unsigned integer"))
            if "cost" in props and not (isinstance(props["cost"], (int, float))
                                        and not isinstance(props["cost"], bool)):
                out.append((path + ".properties.cost", "cost must be a number"))
            if "overridable" in props and not isinstance(props["overridable"], bool):
                out.append((path + ".properties.overridable", "overridable must be true or false"))
            edges.append((path, props))
        else:
            out.append((path + ".geometry.type", "a feature is a Point (node) or a LineString "
                                                 "or MultiLineString (edge)"))
    if not nodes or not edges:
        out.append(("features", "the Route Server refuses a graph without nodes or edges"))
    for path, props in edges:
        for key in ("startid", "endid"):
            v = props.get(key)
            if _uint(v) and v not in nodes:
                out.append((path + f".properties.{key}", f"{key} {v} is not a node's id"))
    return out


def doc_from_route_graph(obj, file: str | None = None):
    """A Route Server graph that navplan wrote -> its layout document (usermap.LayoutDoc), with
    its frame and places. Raises NavplanError (with the JSON path) where it is not one."""

    def fail(msg, path=""):
        raise NavplanError(f"{path + ': ' if path else ''}{msg}", file=file)

    problems = check_route_graph(obj)
    if problems:
        path, msg = problems[0]
        fail(msg + (f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""), path)
    info = obj.get("navplan")
    if is_plain(obj):
        return doc_from_plain_route_graph(obj, file)[0]
    names: dict[int, str] = {}
    kinds: dict[str, str] = {}
    trips = []
    for i, f in enumerate(obj["features"]):
        props = f["properties"]
        meta = props.get("metadata") or {}
        if f["geometry"]["type"] == "Point":
            if not isinstance(meta.get("name"), str):
                fail("a node needs metadata.name (the map's node)",
                     f"features[{i}].properties.metadata")
            names[props["id"]] = meta["name"]
            if isinstance(meta.get("kind"), str):
                kinds[meta["name"]] = meta["kind"]
    for i, f in enumerate(obj["features"]):
        props = f["properties"]
        if f["geometry"]["type"] == "Point":
            continue
        meta = props.get("metadata") or {}
        lms = meta.get("landmarks", [])
        if not isinstance(meta.get("behavior"), str) or not isinstance(lms, list):
            fail("an edge needs metadata.behavior", f"features[{i}].properties.metadata")
        trips.append(Triplet(names[props["startid"]], meta["behavior"], names[props["endid"]],
                             tuple(lms)))
    m = Map(trips, name=str(info.get("map") or obj.get("name") or ""))
    doc = layout_doc_from_map(m)
    doc.kinds.update({r: k for r, k in kinds.items() if r in doc.kinds and k in ROOM_KINDS})
    ck = Problems(file)                   # the frame and places, as a layout document has them
    doc.frame = parse_frame(info.get("frame") or None, ck)
    lay = doc.layout
    slots = {c: [None] * (cor.length + 1) for c, cor in lay.corridors.items()}
    doc.places = parse_places(info.get("places") or None, doc.kinds, lay.corridors, slots, ck)
    if errors_of(ck.problems):
        first = errors_of(ck.problems)[0]
        fail(first.message, f"navplan.{first.path}")
    notes = info.get("notes") or []
    if not (isinstance(notes, list) and all(isinstance(n, str) for n in notes)):
        fail("notes must be a list of strings", "navplan.notes")
    doc.notes = list(notes)
    return doc


# ------------------------------------------------------------------ plain Route Server graphs

MAX_ID = 65_535      # the Route Server's node and edge ids are uint16
ANGLE_TOL_DEG = 20.0  # an edge this close to a compass heading runs along it


def is_plain(obj) -> bool:
    """A Route Server graph without navplan's member: one written by hand or by another tool."""
    return not (isinstance(obj, dict) and isinstance(obj.get("navplan"), dict)
                and obj["navplan"].get("format") == FORMAT)


def _room_name(meta, kind, taken: set) -> str:
    name = meta.get("name") if isinstance(meta.get("name"), str) else None
    if name and bad_name(name) is None and name not in taken:
        return name
    letter = next(p for p, k in NODE_KINDS.items() if k == kind)
    k = 0
    while f"{letter}-{k}" in taken:
        k += 1
    return f"{letter}-{k}"


def doc_from_plain_route_graph(obj, file: str | None = None):
    """A plain Route Server graph (nodes with ``id`` and coordinates, edges ``startid`` ->
    ``endid``; no navplan member) -> (its layout document, what could not be inferred).

    What is read (docs/maps.md, "Route Server graphs from elsewhere"):

    - a node is a *room* where its ``metadata.kind`` is a room kind (office, room, kitchen,
      bathroom, lab) or its ``metadata.name`` says one by its prefix (``O-3``); its name is that
      name (else the kind's letter and a free number); every other node is a *corridor point*;
    - the compass is the graph's own: the dominant direction of the edges between corridor
      points (so a building turned in the map frame reads the same), and an edge runs along a
      heading when it is within ``ANGLE_TOL_DEG`` of one;
    - corridor points joined by east-west edges make one corridor (slots growing east), those
      joined by north-south edges another (growing north), in the order of their coordinates;
      a point on both is a junction;
    - a room's door is its edge to a corridor point, on the side of the corridor the room lies
      on; a room straight ahead of a corridor, a second door, or a second room on one side of a
      point cannot be a layout's, and is left out (said in the notes).

    The poses and ids of the answers are the file's: a room stands at its node, facing away
    from its door; a corridor position at its point, facing its heading (both headings of a
    point share its id, as the file has one node there). Raises NavplanError where no corridor
    or room is left."""
    def fail(msg, path=""):
        raise NavplanError(f"{path + ': ' if path else ''}{msg}", file=file)

    feats = obj["features"]
    pts: dict[int, tuple[float, float]] = {}
    meta_of: dict[int, dict] = {}
    edges: list[tuple[int, int, int]] = []
    for f in feats:
        props = f["properties"]
        meta = props.get("metadata") if isinstance(props.get("metadata"), dict) else {}
        if f["geometry"]["type"] == "Point":
            c = f["geometry"]["coordinates"]
            pts[props["id"]] = (float(c[0]), float(c[1]))
            meta_of[props["id"]] = meta
        else:
            edges.append((props["id"], props["startid"], props["endid"]))
    notes: list[str] = []
    kind: dict[int, str] = {}
    for i, meta in meta_of.items():
        k = meta.get("kind")
        name = meta.get("name") if isinstance(meta.get("name"), str) else ""
        if isinstance(k, str) and k in ROOM_KINDS:
            kind[i] = k
        elif node_kind(name) in ROOM_KINDS and not isinstance(k, str):
            kind[i] = node_kind(name)
        else:
            kind[i] = "corridor"
    rooms = sorted(i for i, k in kind.items() if k in ROOM_KINDS)
    if not rooms:
        notes.append("no node says it is a room (metadata.kind office, room, kitchen, bathroom "
                     "or lab, or a metadata.name such as O-3): plans have no room to end in")
    names, taken = {}, set()
    for i in rooms:
        names[i] = _room_name(meta_of[i], kind[i], taken)
        taken.add(names[i])

    # the compass: the mean of 4 x each corridor edge's angle (a quarter turn is no change)
    links = sorted({(min(a, b), max(a, b)) for _, a, b in edges
                    if a != b and kind[a] == "corridor" and kind[b] == "corridor"})
    if not links:
        fail("no edge joins two corridor points: nothing to read corridors from (nodes whose "
             "metadata says a room kind are rooms; the others corridor points)")
    angles = [math.atan2(pts[b][1] - pts[a][1], pts[b][0] - pts[a][0]) for a, b in links]
    turn = math.atan2(sum(math.sin(4 * t) for t in angles),
                      sum(math.cos(4 * t) for t in angles)) / 4
    c, s = math.cos(-turn), math.sin(-turn)
    local = {i: (c * x - s * y, s * x + c * y) for i, (x, y) in pts.items()}

    def heading(a, b) -> int | None:
        """Quarter turns counter-clockwise from east of a -> b in the graph's compass (0 E,
        1 N, 2 W, 3 S), or None off every heading."""
        (xa, ya), (xb, yb) = local[a], local[b]
        deg = math.degrees(math.atan2(yb - ya, xb - xa)) % 360
        q = round(deg / 90) % 4
        return q if abs((deg - 90 * q + 180) % 360 - 180) <= ANGLE_TOL_DEG else None

    parent: dict[tuple[int, int], tuple[int, int]] = {}

    def find(k):
        while parent.setdefault(k, k) != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k
    off = []
    for a, b in links:
        h = heading(a, b)
        if h is None:
            off.append(f"{a}-{b}")
            continue
        axis = h % 2                         # 0: east-west, 1: north-south
        parent[find((a, axis))] = find((b, axis))
    if off:
        notes.append(f"{len(off)} edge(s) between corridor points run more than "
                     f"{ANGLE_TOL_DEG:g} degrees off the graph's compass, so no corridor "
                     f"follows them: left out ({', '.join(off[:6])}{' ...' if len(off) > 6 else ''})")
    groups: dict[tuple, list[int]] = {}
    for (i, axis) in list(parent):
        groups.setdefault(find((i, axis)), []).append(i)
    corridors = []
    for root, members in groups.items():
        if len(members) < 2:
            continue
        axis = root[1]
        members.sort(key=lambda i: (local[i][axis], i))
        corridors.append((axis, members))
    corridors.sort(key=lambda cm: min(cm[1]))
    cname = {k: f"C-{k}" for k in range(len(corridors))}
    slot_of: dict[int, list[tuple[int, int]]] = {}           # point -> [(corridor, slot)]
    for k, (axis, members) in enumerate(corridors):
        for sl, i in enumerate(members):
            slot_of.setdefault(i, []).append((k, sl))
    lone = sorted(i for i in pts if kind[i] == "corridor" and i not in slot_of)
    if lone:
        notes.append(f"{len(lone)} corridor point(s) lie on no corridor (no edge along a "
                     f"heading to another point): left out ({', '.join(map(str, lone[:6]))}"
                     f"{' ...' if len(lone) > 6 else ''})")

    # doors: a room's edge to a corridor point, on the side the room lies
    sides: dict[tuple[int, int], dict[str, str]] = {}
    door_point: dict[int, int] = {}
    for r in rooms:
        near = sorted({b if a == r else a for _, a, b in edges if r in (a, b)} - {r})
        near = [p for p in near if p in slot_of]
        placed = False
        for p in near:
            for k, sl in slot_of[p]:
                axis = corridors[k][0]
                (xr, yr), (xp, yp) = local[r], local[p]
                along, across = ((xr - xp, yr - yp) if axis == 0 else (yr - yp, -(xr - xp)))
                if abs(across) <= abs(along) * math.tan(math.radians(ANGLE_TOL_DEG)):
                    continue                 # straight ahead along the corridor: no side
                side = "left" if across > 0 else "right"     # left of east is north, of north west
                if side in sides.get((k, sl), {}):
                    continue
                sides.setdefault((k, sl), {})[side] = names[r]
                door_point[r] = p
                placed = True
                break
            if placed:
                break
        if not placed:
            notes.append(f"room {names[r]} (node {r}) has no door on a side of a corridor "
                         "(no edge to a corridor point, one straight ahead along it, or its "
                         "side taken): left out")
        elif len(near) > 1:
            notes.append(f"room {names[r]} (node {r}) has edges to {len(near)} corridor points; "
                         f"a layout room has one door: kept the one at point {door_point[r]}")
    kept = [r for r in rooms if r in door_point]
    if not corridors:
        fail("no corridor: no two corridor points are joined along one of the graph's "
             "compass headings")

    layout_obj = {"name": str(obj.get("name") or (file and Path(file).stem) or "route-graph"),
                  "rooms": {names[r]: kind[r] for r in kept}, "corridors": {}, "junctions": []}
    for k, (axis, members) in enumerate(corridors):
        layout_obj["corridors"][cname[k]] = {
            "direction": "E" if axis == 0 else "N",
            "slots": [dict(sides.get((k, sl), {})) for sl in range(len(members))]}
    for i, at in sorted(slot_of.items()):
        if len(at) == 2:
            layout_obj["junctions"].append([f"{cname[at[0][0]]}@{at[0][1]}",
                                            f"{cname[at[1][0]]}@{at[1][1]}"])
    spacing = sorted(math.dist(pts[m[j]], pts[m[j + 1]]) for _, m in corridors
                     for j in range(len(m) - 1))
    first = corridors[0][1][0]
    layout_obj["frame"] = {"slot_m": round(spacing[len(spacing) // 2], 6) or 1.0,
                           "origin": [round(pts[first][0], 6), round(pts[first][1], 6)],
                           "rotation_deg": round(math.degrees(turn), 6)}
    layout_obj["notes"] = ["Read from a plain Route Server graph: " + n for n in notes]
    ck = Problems(file)
    ldoc = parse_layout_obj(layout_obj, ck)
    if ldoc is None:
        first_err = errors_of(ck.problems)[0]
        fail(f"the corridors read from the graph do not make a layout: {first_err.message}",
             first_err.path)
    # each node's own id and pose in the file
    points = {}
    for key, n in position_names(ldoc.layout).items():
        cor, sl, h = key
        p = corridors[int(cor.split("-")[1])][1][sl]
        points[n] = (p, pts[p][0], pts[p][1], _wrap(math.pi / 2 * (h + 1) + turn))
    for r in kept:
        p = door_point[r]
        yaw = math.atan2(pts[r][1] - pts[p][1], pts[r][0] - pts[p][0])
        points[names[r]] = (r, pts[r][0], pts[r][1], yaw)
    ldoc.points = points
    ldoc.source = obj
    return ldoc, notes
