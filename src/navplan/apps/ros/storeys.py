"""The node on a building of several storeys (navplan.maps.building): each storey has a frame
of its own, ``<frame_id>_level<L>`` (:func:`level_frame`: ``map_level0``, ``map_level1``,
``map_level-1``), in which its poses are given; a plan across storeys goes out on ~/path as
one ``nav_msgs/Path`` a storey segment, in turn, each in its storey's frame
(:func:`storey_paths`), and its goal on ~/goal in the frame of the storey it ends on; the
scene on ~/plan_markers is every storey's map and segment, each in its frame, in namespaces
``level<L>/...`` (:func:`building_markers`).

Every function here takes the node's map, a :class:`~navplan.maps.graph.Map` or a
:class:`~navplan.maps.building.Building`, and does for a map of one storey what the node
always did.
"""
from __future__ import annotations

from types import SimpleNamespace

from .markers import node_xy, plan_markers
from .pose_messages import path_msgs, path_problem
from ...core.errors import NavplanError
from ...maps.building import Building, building_closures
from ...maps.closures import parse_closures
from ...maps.poses import check_plan_poses, geometry_of, locate


def level_frame(frame_id: str, level: int) -> str:
    """The frame of storey ``level`` of a building whose frame_id parameter is ``frame_id``."""
    return f"{frame_id}_level{level}"


def frames_of(b: Building, frame_id: str) -> str:
    return ", ".join(level_frame(frame_id, lv) for lv in b.storeys)


def xy_of(m) -> dict:
    """Where each node stands in the marker frame: a map's (markers.node_xy), or a building's
    per level."""
    if isinstance(m, Building):
        return {lv: node_xy(s.map) for lv, s in m.storeys.items()}
    return node_xy(m)


def nodes_of(m) -> list[str]:
    """The node names a start may be (every storey's, on a building)."""
    if isinstance(m, Building):
        return list(dict.fromkeys(n for s in m.storeys.values() for n in s.map.nodes))
    return list(m.nodes)


def check_closures(m, tokens) -> None:
    """The closures parameter's tokens read against the map (or every storey): NavplanError."""
    if isinstance(m, Building):
        building_closures(m, tokens)
    else:
        parse_closures(tokens, m)


def has_geometry(m) -> bool:
    return isinstance(m, Building) or geometry_of(m) is not None


def start_from_pose(m, pose: dict, header_frame: str, frame_id: str) -> tuple[str, dict]:
    """(the start node, the pose as the API takes it) of a robot's pose whose header names
    ``header_frame``: on a map, the frame_id (or none); on a building, one storey's frame,
    whose level the pose then carries. NavplanError naming the frame, or the pose off the
    map."""
    if not isinstance(m, Building):
        if header_frame and header_frame != frame_id:
            raise NavplanError(f"the pose is in frame {header_frame!r}, not {frame_id!r} (the "
                               f"map's frame_id)")
        return locate(m, pose)["node"], pose
    level = next((lv for lv in m.storeys if level_frame(frame_id, lv) == header_frame), None)
    if level is None:
        raise NavplanError(f"the pose is in frame {header_frame!r}: on building "
                           f"{m.name or '?'} a pose is in the frame of its storey, one of "
                           f"{frames_of(m, frame_id)}")
    return locate(m.storeys[level].map, pose)["node"], {**pose, "level": level}


def _runs(poses: list[dict]) -> list[list[dict]]:
    """The poses split where the level changes: one run a storey segment, in turn."""
    runs: list[list[dict]] = []
    for p in poses:
        if not runs or runs[-1][-1]["level"] != p["level"]:
            runs.append([])
        runs[-1].append(p)
    return runs


def problem_of(m, answer: dict) -> str | None:
    """Why a plan answer must not go out on ~/path and ~/goal (pose_messages.path_problem):
    on a building each storey's segment is checked against that storey's bounds, each but the
    last ending in the link it takes, the last in one room."""
    if not isinstance(m, Building):
        return path_problem(m, answer)
    poses = answer.get("poses")
    if not answer.get("executable", False) or not poses:
        return check_plan_poses(poses, answer.get("end_nodes", []),
                                answer.get("executable", False), None, ())
    runs = _runs(poses)
    for i, run in enumerate(runs):
        geo = geometry_of(m.storeys[run[0]["level"]].map)
        ends = answer.get("end_nodes", []) if i == len(runs) - 1 else [run[-1]["node"]]
        problem = check_plan_poses(run, ends, True, geo.bounds() if geo else None,
                                   geo.doors if geo else ())
        if problem is not None:
            return f"on level {run[0]['level']}: {problem}"
    return None


def storey_paths(m, answer: dict, frame_id: str, stamp) -> tuple[list, object]:
    """A valid plan answer's ~/path messages and its ~/goal: on a map, one Path in
    ``frame_id`` (pose_messages.path_msgs); on a building one Path a storey segment, in turn,
    each in its storey's frame, and the goal in the frame of the storey it ends on."""
    if not isinstance(m, Building):
        path, goal = path_msgs(answer, frame_id, stamp)
        return [path], goal
    paths = []
    for run in _runs(answer["poses"]):
        frame = level_frame(frame_id, run[0]["level"])
        path, _ = path_msgs({"poses": run}, frame, stamp)
        paths.append(path)
    last = answer["poses"][-1]
    _, goal = path_msgs({"poses": [last]}, level_frame(frame_id, last["level"]), stamp)
    return paths, goal


def markers_of(m, xy: dict, result, *, frame_id: str, stamp):
    """The scene on ~/plan_markers: markers.plan_markers on a map; on a building every
    storey's map and its segment of the plan, in the storey's frame, each storey's markers in
    namespaces ``level<L>/...`` (one DELETEALL first)."""
    if not isinstance(m, Building):
        return plan_markers(m, xy, result, frame_id=frame_id, stamp=stamp)
    on = _segments(m, result)
    out = None
    for lv, storey in m.storeys.items():
        scene = plan_markers(storey.map, xy[lv], on.get(lv),
                             frame_id=level_frame(frame_id, lv), stamp=stamp)
        for mk in scene.markers[1:]:
            mk.ns = f"level{lv}/{mk.ns}"
        if out is None:
            out = scene
        else:
            out.markers += scene.markers[1:]
    return out


def _segments(b: Building, result) -> dict:
    """Per level, the plan's last segment on it as markers.plan_markers reads a plan (start,
    behaviors, nodes, executable); {} for no plan or one that cannot be walked."""
    if result is None or not result.executable:
        return {}
    level = result.poses[0]["level"] if result.poses else None
    out, at = {}, 0
    for lv, start, behaviors in b.segments(result.start, result.behaviors, level):
        nodes = result.nodes[at:at + len(behaviors) + 1]
        out[lv] = SimpleNamespace(start=start, behaviors=behaviors, nodes=nodes,
                                  executable=True)
        at += len(behaviors) + 1
    return out
