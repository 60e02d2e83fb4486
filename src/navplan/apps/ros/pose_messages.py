"""Poses between ROS messages and the API: a robot's pose in (:func:`pose_of`), a plan's
~/path and ~/goal out (:func:`path_msgs`), and what may go out to a robot at all
(:func:`path_problem`: executable, ending at one room, every pose finite and on the map)."""
from __future__ import annotations

import math

from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path

from ...maps.poses import check_plan_poses, geometry_of


def path_problem(m, answer: dict) -> str | None:
    """Why a plan answer must not go out on ~/path and ~/goal, or None (see the module)."""
    geo = geometry_of(m)
    return check_plan_poses(answer.get("poses"), answer.get("end_nodes", []),
                            answer.get("executable", False),
                            geo.bounds() if geo is not None else None,
                            geo.doors if geo is not None else ())


def yaw_of(q) -> float:
    """The heading of a quaternion (its rotation about z), radians counter-clockwise from +x."""
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def pose_of(pose) -> dict:
    """A geometry_msgs/Pose -> the start pose {x, y, yaw} the API reads."""
    return {"x": float(pose.position.x), "y": float(pose.position.y),
            "yaw": yaw_of(pose.orientation)}


def _pose_stamped(p: dict, frame_id: str, stamp) -> PoseStamped:
    ps = PoseStamped()
    ps.header.frame_id, ps.header.stamp = frame_id, stamp
    ps.pose.position.x, ps.pose.position.y = float(p["x"]), float(p["y"])
    ps.pose.orientation.z = math.sin(p["yaw"] / 2)      # a rotation about z by yaw
    ps.pose.orientation.w = math.cos(p["yaw"] / 2)
    return ps


def path_msgs(answer: dict, frame_id: str, stamp) -> tuple[Path, PoseStamped]:
    """A valid plan answer's ~/path (every pose of the walk, the start room's first) and
    ~/goal (the last pose: the room the plan ends in)."""
    path = Path()
    path.header.frame_id, path.header.stamp = frame_id, stamp
    path.poses = [_pose_stamped(p, frame_id, stamp) for p in answer["poses"]]
    return path, _pose_stamped(answer["poses"][-1], frame_id, stamp)
