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
layout its geometry gives (``format_route_server_plain.doc_from_plain_route_graph``, a module
of its own), whose poses and ids are the file's; exporting that map writes the file
back unchanged. :func:`check_route_server_file` and :func:`dump_route_server_file` are the
format's check and writer in the registry (:mod:`navplan.maps.mapfile`).
"""
from __future__ import annotations

import copy
import json
import math
from typing import Any, TypeGuard

from . import confusables
from .format_layout import check_layout_doc, parse_places
from .format_route_server_plain import doc_from_plain_route_graph
from .frame import parse_frame, place_target
from .graph import Map, Triplet
from .layoutdoc import layout_doc_from_map
from .mapdoc import MapDoc
from .poses import Geometry
from .problems import Problem, Problems, errors_of
from .yaml_loader import parse_text
from ..core.domain import ROOM_KINDS
from ..core.errors import NavplanError

FORMAT = "nav2-route"
MAX_ID = 65_535      # the Route Server's node and edge ids are uint16
HEADING_OFFSET_M = 0.25   # a corridor position's node, right of its slot's centre (see above)


def check_ids(n_nodes: int, n_edges: int, what: str = "the map") -> None:
    """NavplanError where ``n_nodes`` nodes and ``n_edges`` edges, numbered from 0 over both,
    need an id past the Route Server's uint16."""
    if n_nodes + n_edges - 1 > MAX_ID:
        raise NavplanError(f"{what} needs {n_nodes + n_edges:,} Route Server ids ({n_nodes:,} "
                           f"nodes and {n_edges:,} edges) but the Route Server reads ids as "
                           f"uint16, at most {MAX_ID:,}: split the map into graphs that fit")


def route_graph(doc, frame_id: str = "map") -> dict:
    """The Route Server GeoJSON of a layout document (a layoutdoc.LayoutDoc). One read from a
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
    features: list[dict[str, Any]] = []
    for n, i in sorted(geo.ids.items(), key=lambda kv: kv[1]):
        p = geo.pose_of(n)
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


def storey_route_graphs(building) -> dict[int, dict]:
    """Per storey of a building (maps.building.Building), its Route Server graph: the
    storey's layout map as :func:`route_graph` writes it, each link's node with ``link_kind``
    and ``link_levels`` in its metadata, and the ``navplan`` member naming the ``storey``
    and the ``links`` it has, so that a planner joins the storeys' graphs at their links."""
    out = {}
    for level, storey in building.storeys.items():
        g = route_graph(storey.doc.layout)
        for f in g["features"]:
            link = building.links.get(f["properties"]["metadata"].get("name"))
            if link is not None and f["geometry"]["type"] == "Point":
                f["properties"]["metadata"].update(link_kind=link.kind, link_levels=link.levels)
        g["navplan"]["storey"] = {"level": level, "name": storey.name}
        g["navplan"]["links"] = {lk.id: {"kind": lk.kind, "levels": lk.levels}
                                 for lk in building.links.values() if level in lk.at}
        out[level] = g
    return out


def _uint(v) -> TypeGuard[int]:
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
    nodes: dict = {}
    edges: list = []
    ids: dict = {}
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
    """A Route Server graph that navplan wrote -> its layout document (layoutdoc.LayoutDoc), with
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


def is_plain(obj) -> bool:
    """A Route Server graph without navplan's member: one written by hand or by another tool."""
    return not (isinstance(obj, dict) and isinstance(obj.get("navplan"), dict)
                and obj["navplan"].get("format") == FORMAT)


# ------------------------------------------------------------------ the format in the registry

def check_route_server_file(text: str, file: str | None, vocabs=None
                            ) -> tuple[MapDoc | None, list[Problem]]:
    """A Nav2 Route Server graph (GeoJSON): one navplan wrote read back into its layout, a
    plain one into the layout its geometry gives (doc_from_plain_route_graph)."""
    try:
        obj, _ = parse_text(text, "json", file)
    except NavplanError as e:
        return None, [Problem.of_error(e)]
    problems = [Problem("error", msg, path, file) for path, msg in check_route_graph(obj)]
    if problems:
        return None, problems
    try:
        if is_plain(obj):      # written by hand or another tool: read from its geometry
            ldoc, notes = doc_from_plain_route_graph(obj, file)
        else:
            ldoc, notes = doc_from_route_graph(obj, file), []
    except NavplanError as e:
        return None, [Problem.of_error(e, file)]
    ck = Problems(file)
    for note in notes:         # what the geometry could not say: warnings, the map still loads
        ck.warning(f"plain Route Server graph: {note}")
    confusables.check_ids([(n, ()) for n in [*ldoc.layout.rooms, *ldoc.layout.corridors]], ck)
    if ck.error_count():
        return None, ck.problems
    return MapDoc.from_layout(ldoc, check_layout_doc(ldoc, ck, vocabs)), ck.problems


def dump_route_server_file(doc: MapDoc) -> str:
    """A layout map as the Route Server's GeoJSON (:func:`route_graph`)."""
    if doc.layout is None:
        raise NavplanError("a Route Server graph needs coordinates: only a layout map "
                           "(corridors as rows of slots) has them")
    return json.dumps(route_graph(doc.layout), indent=1) + "\n"
