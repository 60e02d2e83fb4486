"""The node's RViz scene on ~/plan_markers: the map and the latest plan's path, as one
MarkerArray (a DELETEALL first: every message is the whole scene). Where each node stands
(:data:`node_xy`) is the one coordinate function of navplan.apps.draw.coords."""
from __future__ import annotations

import functools

from rclpy.time import Time
from std_msgs.msg import ColorRGBA
from geometry_msgs.msg import Point
from visualization_msgs.msg import Marker, MarkerArray

from ..draw import coords
from ..draw.show import KIND_COLORS, PRED_COLOR, path_edges
from ...core.domain import node_kind

MAP_SCALE_M = 20.0          # a graph map's drawing (unit square) in the marker frame, in metres


# Where each node of map ``m`` stands in the marker frame, in metres: the one coordinate
# function (navplan.apps.draw.coords) in the map frame. A layout map's nodes stand at their poses
# (the same as ~/path and the answers' ``poses``); a bare topological map has no geometry, so it
# gets the drawing positions of ``navplan show`` (in [0, 1]^2) scaled by MAP_SCALE_M.
node_xy = functools.partial(coords.node_xy, frame="map", bare_scale=MAP_SCALE_M)

def _color(hex_rgb: str, alpha: float = 1.0) -> ColorRGBA:
    h = hex_rgb.lstrip("#")
    r, g, b = (int(h[i:i + 2], 16) / 255.0 for i in (0, 2, 4))
    return ColorRGBA(r=r, g=g, b=b, a=alpha)


def _point(xy, z: float = 0.0) -> Point:
    return Point(x=float(xy[0]), y=float(xy[1]), z=z)


def _marker(ns: str, mtype: int, frame_id: str, stamp, mid: int = 0) -> Marker:
    mk = Marker()
    mk.header.frame_id = frame_id
    mk.header.stamp = stamp
    mk.ns, mk.id, mk.type, mk.action = ns, mid, mtype, Marker.ADD
    mk.pose.orientation.w = 1.0
    return mk


def plan_markers(m, xy: dict, result=None, *, frame_id: str = "map", stamp=None) -> MarkerArray:
    """The whole scene: a DELETEALL, then the map (namespaces map_edges, map_nodes, map_labels)
    and, with a result, its path (plan_path: a LINE_LIST of every edge the walk may use,
    plan_nodes: every node it may visit, plan_text: the behaviors above the start)."""
    stamp = stamp if stamp is not None else Time().to_msg()
    out = MarkerArray()
    clear = Marker()
    clear.header.frame_id, clear.action = frame_id, Marker.DELETEALL
    out.markers.append(clear)

    edges = _marker("map_edges", Marker.LINE_LIST, frame_id, stamp)
    edges.scale.x = 0.08
    edges.color = _color("#999999")
    seen = set()
    for t in m.triplets:
        key = tuple(sorted((t.src, t.dst)))
        if t.src != t.dst and key not in seen:
            seen.add(key)
            edges.points += [_point(xy[t.src]), _point(xy[t.dst])]
    out.markers.append(edges)

    nodes = _marker("map_nodes", Marker.SPHERE_LIST, frame_id, stamp)
    nodes.scale.x = nodes.scale.y = nodes.scale.z = 0.6
    nodes.color = _color("#ffffff")
    for n in m.nodes:
        nodes.points.append(_point(xy[n]))
        nodes.colors.append(_color(KIND_COLORS.get(node_kind(n), "#ffffff")))
    out.markers.append(nodes)

    for i, n in enumerate(m.nodes):
        label = _marker("map_labels", Marker.TEXT_VIEW_FACING, frame_id, stamp, i)
        label.pose.position = _point(xy[n], 0.6)
        label.scale.z = 0.4
        label.color = _color("#222222")
        label.text = n
        out.markers.append(label)

    if result is None:
        return out
    path = _marker("plan_path", Marker.LINE_LIST, frame_id, stamp)
    path.scale.x = 0.2
    path.color = _color(PRED_COLOR)
    for _, u, _, v in path_edges(m, result.start, result.behaviors):
        if u != v:   # a corridor's `cf` onto itself has no length to draw
            path.points += [_point(xy[u], 0.05), _point(xy[v], 0.05)]
    out.markers.append(path)

    visited = _marker("plan_nodes", Marker.SPHERE_LIST, frame_id, stamp)
    visited.scale.x = visited.scale.y = visited.scale.z = 0.9
    visited.color = _color(PRED_COLOR, 0.6)
    on_path = []
    for step in result.nodes:
        for n in ([step] if isinstance(step, str) else step):
            if n not in on_path:
                on_path.append(n)
    visited.points = [_point(xy[n]) for n in on_path]
    out.markers.append(visited)

    text = _marker("plan_text", Marker.TEXT_VIEW_FACING, frame_id, stamp)
    text.pose.position = _point(xy[result.start], 1.4)
    text.scale.z = 0.5
    text.color = _color(PRED_COLOR)
    text.text = " ".join(result.behaviors) + ("" if result.executable else "  (NOT executable)")
    out.markers.append(text)
    return out
