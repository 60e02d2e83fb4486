"""Where each node of a map stands in a picture or a marker: the one coordinate function that
the page (navplan.apps.http.webui), the ROS node's markers (navplan.apps.ros.node) and, node by
node, the floor plan (:meth:`navplan.maps.poses.Geometry.point`) share.

A map with geometry (:func:`navplan.maps.poses.geometry_of`: a layout map, or a position graph)
puts each node at its pose: in the layout's frame, north up, ``unit`` a slot (what the drawings
scale), or with ``frame="map"`` in the map frame, in metres (what a robot is sent, the answers'
``poses``). A map without geometry gets the deterministic force-directed drawing of the pictures
(:func:`navplan.apps.draw.show.layout`, in [0, 1]^2) times ``bare_scale``.
"""
from __future__ import annotations

from ...maps.poses import geometry_of
from .show import layout

FRAMES = ("layout", "map")


def node_xy(m, *, frame: str = "layout", unit: float = 1.0, lane: float = 0.0,
            bare_scale: float = 1.0) -> dict[str, tuple[float, float]]:
    """Node -> (x, y) for every node of map ``m``: x grows to the east, y to the north.

    ``frame`` "layout": the layout's frame, ``unit`` a slot, corridor positions ``lane`` to the
    right of their heading; "map": the nodes' poses in metres. ``bare_scale``: the size of a map
    without geometry (its drawing fills a square of that side)."""
    if frame not in FRAMES:
        raise ValueError(f"frame is one of {FRAMES}, not {frame!r}")
    geo = geometry_of(m)
    if geo is not None:
        if frame == "map":
            pos = {n: (p.x, p.y) if p is not None else None
                   for n in m.nodes for p in [geo.pose(n)]}
        else:
            pos = {n: geo.point(n, unit, lane) for n in m.nodes}
        if all(p is not None for p in pos.values()):
            return {n: p for n, p in pos.items() if p is not None}
    return {n: (x * bare_scale, y * bare_scale) for n, (x, y) in layout(m).items()}
