"""Poses in the map frame for the nodes of a layout map: where a robot stands and which way it
faces, in metres, so that a plan can be handed to a navigation stack.

A layout map (see :mod:`navplan.maps.format_layout`) says where every corridor slot and door is in
*slots*. Its ``frame`` setting (:mod:`navplan.maps.frame`) turns slots into metres and aligns the layout with a robot's map
(a SLAM map's ``map`` frame)::

    frame: {slot_m: 2.0, origin: [12.5, -3.0], rotation_deg: 90, room_depth_m: 1.0}

- ``slot_m``: metres between two neighbouring slots of a corridor (default
  :data:`~navplan.maps.frame.SLOT_M`);
- ``origin``: where the layout's point (0, 0) (slot 0 of its first corridor) lies in the map
  frame (default ``[0, 0]``);
- ``rotation_deg``: how far the layout is turned, counter-clockwise, in the map frame: with 0 the
  layout's east is the map's +x and its north the map's +y (default 0);
- ``room_depth_m``: how far from the corridor's centre line a room's pose is, through its door
  (default :data:`~navplan.maps.frame.ROOM_DEPTH_M`), i.e. just inside the room.

Poses: a corridor position (``C-1 nt O-4 N``) stands on its slot facing its heading; a room
stands at its door, ``room_depth_m`` inside, facing into the room (the way one enters it). Yaw is
in radians, counter-clockwise from the map's +x, in (-pi, pi]. Named places (``places:
{reception: O-3, printer: C-1@2}``) stand where their room or slot does (a slot faces its
corridor's direction).

:func:`geometry_of` is the one coordinate function: the poses of the API's answers (and so of
``--json``, HTTP and ROS), the ROS node's markers, ``~/path`` and ``~/goal``, the Route Server
export and the drawings of ``navplan show`` and the web page all come from it. A map without
geometry (a graph map) has none: :func:`geometry_of` returns None.
"""
from __future__ import annotations

import math
from collections import defaultdict, deque
from dataclasses import dataclass, field
from functools import cached_property

from .frame import Frame, place_target
from .graph import natural_key
from .layout import Layout, position_names
from .layoutdoc import LayoutDoc, is_position_graph, layout_doc_from_map
from ..core.domain import HEADING_UNIT
from ..core.errors import NavplanError

GROUP_GAP = 2.5       # slots between corridor groups that no junction ties together
DECIMALS = 4          # poses in answers: 0.1 mm, 1e-4 rad


def _wrap(a: float) -> float:
    """An angle in (-pi, pi]."""
    a = math.remainder(a, 2 * math.pi)
    return math.pi if a == -math.pi else a


@dataclass(frozen=True)
class Pose:
    x: float
    y: float
    yaw: float

    def to_dict(self) -> dict:
        return {"x": round(self.x, DECIMALS), "y": round(self.y, DECIMALS),
                "yaw": round(self.yaw, DECIMALS)}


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


def layout_grid(lay) -> dict[str, tuple[float, float]]:
    """Each corridor's slot 0 in slot units, x east and y north: carried along junctions from
    the first corridor of each connected group (:func:`place_corridors`); groups that no
    junction ties together are laid side by side, ``GROUP_GAP`` slots apart (their relative
    place is not in the map: a frame cannot align more than one of them)."""
    origin, group, _ = place_corridors(lay)

    def raw(c, s):
        dx, dy = HEADING_UNIT[lay.corridors[c].direction]
        return origin[c][0] + s * dx, origin[c][1] + s * dy

    shift, x_end = {}, 0.0
    for g in sorted(set(group.values())):
        cs = [c for c in lay.corridors if group[c] == g]
        pts = [raw(c, s) for c in cs for s in (0, lay.corridors[c].length)]
        lo = min(p[0] for p in pts)
        shift[g] = x_end - lo + (GROUP_GAP if g else 0.0)
        x_end = shift[g] + max(p[0] for p in pts)
    return {c: (origin[c][0] + shift[group[c]], origin[c][1]) for c in lay.corridors}


@dataclass
class Geometry:
    """Where every node of a layout map stands: in the layout (slot units, x east, y north,
    what the drawings scale) and in the map frame (metres, what a robot is sent)."""
    doc: LayoutDoc
    grid: dict = field(init=False)
    where: dict = field(init=False)               # position name -> (corridor, slot, heading)
    doors: dict = field(init=False)               # room -> Door
    ids: dict = field(init=False)                 # node -> Route Server node id

    def __post_init__(self):
        lay = self.doc.layout
        self.grid = layout_grid(lay)
        self.where = {name: key for key, name in position_names(lay).items()}
        self.doors = {d.room: d for d in lay.doors}
        rooms = sorted(self.doors, key=natural_key)
        positions = sorted(self.where, key=lambda n: (natural_key(self.where[n][0]),
                                                      self.where[n][1], self.where[n][2]))
        self.ids = {n: i for i, n in enumerate(rooms + positions)}
        if self.doc.points is not None:       # a Route Server graph's own ids (format_route_server_plain.py)
            self.ids = {n: p[0] for n, p in self.doc.points.items()}

    @property
    def frame(self) -> Frame:
        return self.doc.frame

    # ------------------------------------------------------------------ layout (slot units)

    def slot_xy(self, c: str, s: int) -> tuple[float, float]:
        dx, dy = HEADING_UNIT[self.doc.layout.corridors[c].direction]
        ox, oy = self.grid[c]
        return ox + s * dx, oy + s * dy

    def normal(self, c: str, side: int) -> tuple[float, float]:
        """The unit vector from a corridor's centre line to its left (side 0) or right wall."""
        d = self.doc.layout.corridors[c].direction
        return HEADING_UNIT[(d + 1) % 4] if side == 0 else HEADING_UNIT[(d + 3) % 4]

    def layout_pose(self, node: str) -> tuple[float, float, int] | None:
        """(x, y) in slot units and the heading index the node faces, or None for a node the
        layout does not have."""
        if node in self.doors:
            d = self.doors[node]
            (x, y), (nx, ny) = self.slot_xy(d.corridor, d.slot), self.normal(d.corridor, d.side)
            depth = self.frame.room_depth_m / self.frame.slot_m
            facing = (self.doc.layout.corridors[d.corridor].direction + (1 if d.side == 0 else 3)
                      ) % 4
            return x + depth * nx, y + depth * ny, facing
        if node in self.where:
            c, s, h = self.where[node]
            return (*self.slot_xy(c, s), h)
        return None

    def point(self, node: str, unit: float = 1.0, lane: float = 0.0
              ) -> tuple[float, float] | None:
        """A node's point in the layout's frame (north up), ``unit`` a slot: a room's at its
        pose inside its door, a corridor position's ``lane`` (in the same units) to the right of
        its heading, so that the way there and the way back are two lines; None for a node the
        layout does not have. What the drawings draw (navplan.apps.draw.coords)."""
        lp = self.layout_pose(node)
        if lp is None:
            return None
        x, y = unit * lp[0], unit * lp[1]
        if node in self.doors:
            return x, y
        dx, dy = HEADING_UNIT[lp[2]]
        return x + lane * dy, y - lane * dx           # right of (dx, dy) is (dy, -dx)

    # ------------------------------------------------------------------ map frame (metres)

    def to_map(self, x: float, y: float, heading: int | float = 3) -> Pose:
        """A layout point (slot units) and heading (quarter turns from north) -> map Pose."""
        f = self.frame
        th = math.radians(f.rotation_deg)
        c, s = math.cos(th), math.sin(th)
        mx, my = f.slot_m * x, f.slot_m * y
        return Pose(f.origin[0] + c * mx - s * my, f.origin[1] + s * mx + c * my,
                    _wrap(math.pi / 2 * (heading + 1) + th))

    def pose(self, node: str) -> Pose | None:
        if self.doc.points is not None:       # the file's own coordinates, not the slots'
            p = self.doc.points.get(node)
            return None if p is None else Pose(p[1], p[2], p[3])
        lp = self.layout_pose(node)
        return None if lp is None else self.to_map(*lp)

    def pose_of(self, node: str) -> Pose:
        """:meth:`pose` of a node the geometry places (one of ``ids``: every node of its map)."""
        p = self.pose(node)
        if p is None:
            raise NavplanError(f"node {node!r} has no pose on this map")
        return p

    def place_pose(self, name: str) -> Pose:
        c, s = self.doc.places[name]
        if s is None:
            return self.pose_of(c)
        return self.to_map(*self.slot_xy(c, s), self.doc.layout.corridors[c].direction)

    def places(self) -> dict[str, dict]:
        """Every named place: {name: {target, x, y, yaw}}."""
        return {name: {"target": place_target(self.doc.places[name]),
                       **self.place_pose(name).to_dict()} for name in self.doc.places}

    @cached_property
    def _bounds(self) -> tuple[float, float, float, float]:
        pts = [self.pose_of(n) for n in self.ids]
        xs, ys = [p.x for p in pts], [p.y for p in pts]
        return min(xs), max(xs), min(ys), max(ys)

    def bounds(self) -> tuple[float, float, float, float]:
        """(min x, max x, min y, max y) of every node's pose: the map's extent in the map
        frame, against which goals are checked before they are sent."""
        return self._bounds

    def plan_places(self, nodes) -> list[dict]:
        """The named places a walk passes: [{name, step, node}] in walk order (a slot place
        is passed at either heading)."""
        out = []
        for name, (c, s) in self.doc.places.items():
            for i, n in enumerate(nodes):
                if not isinstance(n, str):
                    continue
                hit = n == c if s is None else (n in self.where and self.where[n][:2] == (c, s))
                if hit:
                    out.append({"name": name, "step": i, "node": n})
        return sorted(out, key=lambda p: (p["step"], p["name"]))


def geometry_of(m) -> Geometry | None:
    """The geometry of a Map: the layout document it was loaded from (with its frame and
    places), or for a position graph without one (a .graph line, a dataset map) the layout read
    back from it with the default frame; None for a map without geometry. Kept on the map."""
    cached: Geometry | None | bool = getattr(m, "_geometry", False)
    if not isinstance(cached, bool):
        return cached
    doc = getattr(m, "layout", None)
    if doc is None:
        if is_position_graph(m):
            try:
                doc = layout_doc_from_map(m)
            except NavplanError:
                doc = None
    geo = Geometry(doc) if doc is not None else None
    if geo is not None and any(n not in geo.ids for n in m.nodes):
        geo = None            # a graph that only looks like a layout's
    try:
        m._geometry = geo
    except AttributeError:
        pass
    return geo


NO_GEOMETRY = ("the map has no geometry (a graph map: nodes and edges only), so the plan has no "
               "poses; a layout map (docs/maps.md) gives them")


def plan_poses(m, nodes) -> tuple[list[dict] | None, list[int] | None, list[dict]]:
    """(poses, route, places) of a walk's nodes on map ``m``: one pose {node, id, x, y, yaw}
    per node, the Route Server ids of those nodes, and the named places passed; (None, None,
    []) on a map without geometry."""
    geo = geometry_of(m)
    if geo is None:
        return None, None, []
    poses, route = [], []
    for n in nodes:
        # an ambiguous step (no layout map has one), or a node the layout lacks (a dataset
        # graph's start that only its own, left-out, plan reached)
        if not isinstance(n, str) or n not in geo.ids:
            return None, None, []
        p = geo.pose_of(n)
        poses.append({"node": n, "id": geo.ids[n], **p.to_dict()})
        route.append(geo.ids[n])
    places = [{**pl, **geo.place_pose(pl["name"]).to_dict()} for pl in geo.plan_places(nodes)]
    return poses, route, places


def check_plan_poses(poses, end_nodes, executable: bool, bounds, rooms) -> str | None:
    """Why a plan's poses must not be sent to a robot, or None: the plan is executable and ends
    at one room, and every pose is finite and inside ``bounds`` (min x, max x, min y, max y)."""
    if not executable:
        return "the plan is not executable on the map"
    if poses is None:
        return NO_GEOMETRY
    if len(end_nodes) != 1 or end_nodes[0] not in rooms:
        return ("the plan does not end at one room (it ends at "
                + (", ".join(end_nodes) or "nothing") + ")")
    x0, x1, y0, y1 = bounds
    tol = 1e-3               # poses are rounded to DECIMALS, bounds are not
    for i, p in enumerate(poses):
        vals = (p["x"], p["y"], p["yaw"])
        if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in vals):
            return f"pose {i} ({p['node']}) is not finite: {vals}"
        if not (x0 - tol <= p["x"] <= x1 + tol and y0 - tol <= p["y"] <= y1 + tol):
            return (f"pose {i} ({p['node']}) at ({p['x']}, {p['y']}) is outside the map's "
                    f"bounds x {x0:.3f}..{x1:.3f}, y {y0:.3f}..{y1:.3f}")
    return None


# ------------------------------------------------------------------ a start from a pose

AT_SLOT = 0.25        # of a slot: closer than this to a slot's centre, the robot stands at it
POSE_KEYS = ("x", "y", "yaw")


def pose_problem(pose) -> str | None:
    """Why ``pose`` is not a start pose {x, y, yaw} (metres, radians, map frame), or None."""
    if not isinstance(pose, dict):
        return "a start pose is an object {x, y, yaw}: metres and radians in the map frame"
    missing = [k for k in POSE_KEYS if k not in pose]
    extra = sorted(set(pose) - set(POSE_KEYS), key=str)
    if missing or extra:
        return (f"a start pose has exactly the keys x, y and yaw (metres and radians in the "
                f"map frame); {'missing ' + ', '.join(missing) if missing else ''}"
                f"{'; ' if missing and extra else ''}"
                f"{'unknown ' + ', '.join(map(str, extra)) if extra else ''}")
    for k in POSE_KEYS:
        v = pose[k]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            return f"start pose {k} must be a finite number, not {v!r}"
    return None


def max_off_m(frame) -> float:
    """How far a pose may be from every node's pose and still be on the map: two slots, or a
    slot past a room's pose (a robot deep inside a room)."""
    return max(2 * frame.slot_m, frame.slot_m + frame.room_depth_m)


def locate(m, pose) -> dict:
    """The node of layout map ``m`` a robot at ``pose`` {x, y, yaw} starts from:

    - in a room: the room whose pose (inside its door) is nearest, where that is nearer than
      any corridor slot;
    - in a corridor: the slot nearest, at the heading closest to the robot's yaw (at a
      junction, among both corridors' headings); where the robot has passed that slot's centre
      by more than :data:`AT_SLOT` of a slot, the next slot ahead, the one it faces.

    Returns {x, y, yaw, node, distance_m (from the pose to that node's pose), how: "in room" |
    "at slot" | "facing slot"}. NavplanError for a pose that is no {x, y, yaw}, a map without
    geometry, or a pose farther than :func:`max_off_m` from every node (off the map)."""
    problem = pose_problem(pose)
    if problem:
        raise NavplanError(problem)
    geo = geometry_of(m)
    if geo is None:
        raise NavplanError("a start pose needs a map with geometry (a layout map, "
                           "docs/maps.md); on a graph map give the start node")
    x, y, yaw = float(pose["x"]), float(pose["y"]), float(pose["yaw"])
    best, best_d = "", math.inf
    for n in geo.ids:
        p = geo.pose_of(n)
        d = math.hypot(p.x - x, p.y - y)
        if d < best_d - 1e-9:
            best, best_d = n, d
    limit = max_off_m(geo.frame)
    if best_d > limit:
        x0, x1, y0, y1 = geo.bounds()
        raise NavplanError(
            f"the start pose ({x:g}, {y:g}) is off the map: {best_d:.1f} m from the nearest "
            f"node ({best}), more than {limit:g} m; the map's nodes span x {x0:.1f}..{x1:.1f}, "
            f"y {y0:.1f}..{y1:.1f} m (is the pose in this map's frame?)")
    how = "in room"
    if best in geo.where:
        here = geo.pose_of(best)
        # every heading standing on this point (a junction: both corridors')
        same = [n for n in geo.where if math.hypot(geo.pose_of(n).x - here.x,
                                                   geo.pose_of(n).y - here.y) < 1e-6]
        best = min(same, key=lambda n: (abs(_wrap(geo.pose_of(n).yaw - yaw)),
                                        natural_key(n)))
        h = geo.pose_of(best)
        # how far the robot is past the slot's centre, along its heading (< 0: short of it)
        ahead = (x - h.x) * math.cos(h.yaw) + (y - h.y) * math.sin(h.yaw)
        near = AT_SLOT * geo.frame.slot_m
        how = "at slot" if abs(ahead) <= near else "facing slot"
        onward = m.outgoing(best).get("cf", [])
        if ahead > near and len(onward) == 1:
            best = onward[0]
    p = geo.pose_of(best)
    return {"x": x, "y": y, "yaw": yaw, "node": best,
            "distance_m": round(math.hypot(p.x - x, p.y - y), 3), "how": how}
