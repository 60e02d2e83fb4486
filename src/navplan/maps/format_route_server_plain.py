"""A *plain* Nav2 Route Server graph (no navplan member: written by hand or by another tool) read
as the layout its geometry gives (:func:`doc_from_plain_route_graph`): the Route Server format's
reader for the graphs navplan did not write (:mod:`navplan.maps.format_route_server` holds the
format, its schema and the graphs navplan writes). The poses and ids of the answers stay the
file's, and exporting the map writes the file back unchanged.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import NoReturn

from .format_layout import parse_layout_obj
from .layout import position_names
from .poses import _wrap
from .position import bad_name
from .problems import Problems, errors_of
from ..core.domain import NODE_KINDS, ROOM_KINDS, node_kind
from ..core.errors import NavplanError

ANGLE_TOL_DEG = 20.0  # an edge this close to a compass heading runs along it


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
    def fail(msg, path="") -> NoReturn:
        raise NavplanError(f"{path + ': ' if path else ''}{msg}", file=file)

    pts, meta_of, edges = _features(obj["features"])
    notes: list[str] = []
    kind = _node_kinds(meta_of)
    rooms = sorted(i for i, k in kind.items() if k in ROOM_KINDS)
    if not rooms:
        notes.append("no node says it is a room (metadata.kind office, room, kitchen, bathroom "
                     "or lab, or a metadata.name such as O-3): plans have no room to end in")
    names: dict[int, str] = {}
    taken: set[str] = set()
    for i in rooms:
        names[i] = _room_name(meta_of[i], kind[i], taken)
        taken.add(names[i])

    links = sorted({(min(a, b), max(a, b)) for _, a, b in edges
                    if a != b and kind[a] == "corridor" and kind[b] == "corridor"})
    if not links:
        fail("no edge joins two corridor points: nothing to read corridors from (nodes whose "
             "metadata says a room kind are rooms; the others corridor points)")
    turn, local = _compass(links, pts)
    corridors = _corridors(links, local, notes)
    slot_of = _slots(corridors, pts, kind, notes)
    sides, door_point = _doors(rooms, edges, slot_of, corridors, local, names, notes)
    kept = [r for r in rooms if r in door_point]
    if not corridors:
        fail("no corridor: no two corridor points are joined along one of the graph's "
             "compass headings")

    layout_obj = _layout_obj(obj, file, names, kind, kept, corridors, sides, slot_of, pts, turn)
    layout_obj["notes"] = ["Read from a plain Route Server graph: " + n for n in notes]
    ck = Problems(file)
    ldoc = parse_layout_obj(layout_obj, ck)
    if ldoc is None:
        first_err = errors_of(ck.problems)[0]
        fail(f"the corridors read from the graph do not make a layout: {first_err.message}",
             first_err.path)
    ldoc.points = _points(ldoc, corridors, pts, kept, door_point, names, turn)
    ldoc.source = obj
    return ldoc, notes


def _features(feats):
    """(node id -> (x, y), node id -> its metadata, [(edge id, start id, end id)])."""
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
    return pts, meta_of, edges


def _node_kinds(meta_of: dict[int, dict]) -> dict[int, str]:
    """Each node's kind: the room kind its metadata says (by kind, or by its name's prefix),
    else ``corridor``."""
    kind: dict[int, str] = {}
    for i, meta in meta_of.items():
        k = meta.get("kind")
        name = meta["name"] if isinstance(meta.get("name"), str) else ""
        if isinstance(k, str) and k in ROOM_KINDS:
            kind[i] = k
        elif node_kind(name) in ROOM_KINDS and not isinstance(k, str):
            kind[i] = node_kind(name)
        else:
            kind[i] = "corridor"
    return kind


def _compass(links, pts):
    """(the graph's compass: its turn from the map frame's east, each node's (x, y) in it).
    The turn is the mean of 4 x each corridor edge's angle (a quarter turn is no change)."""
    angles = [math.atan2(pts[b][1] - pts[a][1], pts[b][0] - pts[a][0]) for a, b in links]
    turn = math.atan2(sum(math.sin(4 * t) for t in angles),
                      sum(math.cos(4 * t) for t in angles)) / 4
    c, s = math.cos(-turn), math.sin(-turn)
    local = {i: (c * x - s * y, s * x + c * y) for i, (x, y) in pts.items()}
    return turn, local


def _heading(local, a, b) -> int | None:
    """Quarter turns counter-clockwise from east of a -> b in the graph's compass (0 E,
    1 N, 2 W, 3 S), or None off every heading."""
    (xa, ya), (xb, yb) = local[a], local[b]
    deg = math.degrees(math.atan2(yb - ya, xb - xa)) % 360
    q = round(deg / 90) % 4
    return q if abs((deg - 90 * q + 180) % 360 - 180) <= ANGLE_TOL_DEG else None


def _corridors(links, local, notes: list[str]) -> list[tuple[int, list[int]]]:
    """[(axis: 0 east-west, 1 north-south; its points in slot order)]: the corridor points
    joined by edges along one axis, each run of two or more points one corridor."""
    parent: dict[tuple[int, int], tuple[int, int]] = {}

    def find(k):
        while parent.setdefault(k, k) != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k
    off = []
    for a, b in links:
        h = _heading(local, a, b)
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
    return corridors


def _slots(corridors, pts, kind, notes: list[str]) -> dict[int, list[tuple[int, int]]]:
    """point -> [(corridor, slot)] (two at a junction); the points on no corridor noted."""
    slot_of: dict[int, list[tuple[int, int]]] = {}
    for k, (axis, members) in enumerate(corridors):
        for sl, i in enumerate(members):
            slot_of.setdefault(i, []).append((k, sl))
    lone = sorted(i for i in pts if kind[i] == "corridor" and i not in slot_of)
    if lone:
        notes.append(f"{len(lone)} corridor point(s) lie on no corridor (no edge along a "
                     f"heading to another point): left out ({', '.join(map(str, lone[:6]))}"
                     f"{' ...' if len(lone) > 6 else ''})")
    return slot_of


def _doors(rooms, edges, slot_of, corridors, local, names, notes: list[str]):
    """(the doors at each (corridor, slot): {side: room}, room -> the point its door is at):
    a room's edge to a corridor point, on the side the room lies."""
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
    return sides, door_point


def _layout_obj(obj, file, names, kind, kept, corridors, sides, slot_of, pts, turn) -> dict:
    """The layout document the graph's geometry gives (its notes added by the caller)."""
    cname = {k: f"C-{k}" for k in range(len(corridors))}
    corridors_obj: dict[str, dict] = {}
    junctions: list[list[str]] = []
    layout_obj = {"name": str(obj.get("name") or (file and Path(file).stem) or "route-graph"),
                  "rooms": {names[r]: kind[r] for r in kept}, "corridors": corridors_obj,
                  "junctions": junctions}
    for k, (axis, members) in enumerate(corridors):
        corridors_obj[cname[k]] = {
            "direction": "E" if axis == 0 else "N",
            "slots": [dict(sides.get((k, sl), {})) for sl in range(len(members))]}
    for i, at in sorted(slot_of.items()):
        if len(at) == 2:
            junctions.append([f"{cname[at[0][0]]}@{at[0][1]}", f"{cname[at[1][0]]}@{at[1][1]}"])
    spacing = sorted(math.dist(pts[m[j]], pts[m[j + 1]]) for _, m in corridors
                     for j in range(len(m) - 1))
    first = corridors[0][1][0]
    layout_obj["frame"] = {"slot_m": round(spacing[len(spacing) // 2], 6) or 1.0,
                           "origin": [round(pts[first][0], 6), round(pts[first][1], 6)],
                           "rotation_deg": round(math.degrees(turn), 6)}
    return layout_obj


def _points(ldoc, corridors, pts, kept, door_point, names, turn) -> dict:
    """Each node's own id and pose in the file: {node: (id, x, y, yaw)}."""
    points = {}
    for key, n in position_names(ldoc.layout).items():
        cor, sl, h = key
        p = corridors[int(cor.split("-")[1])][1][sl]
        points[n] = (p, pts[p][0], pts[p][1], _wrap(math.pi / 2 * (h + 1) + turn))
    for r in kept:
        p = door_point[r]
        yaw = math.atan2(pts[r][1] - pts[p][1], pts[r][0] - pts[p][0])
        points[names[r]] = (r, pts[r][0], pts[r][1], yaw)
    return points
