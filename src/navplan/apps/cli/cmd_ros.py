"""`navplan ros`: the ROS 2 node (navplan.apps.ros.node); needs the `ros` extra."""
from __future__ import annotations

import argparse

from ...config import DECODERS, DEFAULT_DECODER
from ...errors import NavplanError
from .common import add_beam_args, add_bundled_model_arg, add_device_arg, alternatives_int, \
    beam_settings, threads_int

INSTALL_HINT = "pip install -e '.[ros]' (rclpy and the messages as wheels from the package index)"


def register(sub) -> None:
    p = sub.add_parser(
        "ros", help="run the ROS 2 node (needs the 'ros' extra)",
        description="Run the ROS 2 node `navplan`: instructions on ~/instruction, the robot's "
                    "node on ~/start, plans as JSON on ~/plan, RViz markers on ~/plan_markers. "
                    "The flags set the node's parameters; --ros-args -p NAME:=VALUE overrides "
                    "them. Stop it with Ctrl-C or SIGTERM.")
    add_bundled_model_arg(p)
    p.add_argument("--map", metavar="FILE", help="map file (.json, .yaml, .graph); required "
                                                 "unless given as -p map:=FILE")
    p.add_argument("--start", metavar="NODE", help="the robot's node at start-up, e.g. O-0")
    p.add_argument("--decoder", choices=DECODERS, default=None,
                   help=f"decoder (default {DEFAULT_DECODER})")
    add_beam_args(p)
    p.add_argument("--frame-id", default=None,
                   help="frame of the markers, ~/path and ~/goal (default map)")
    p.add_argument("--pose-topic", default=None, metavar="TOPIC",
                   help="PoseWithCovarianceStamped topic that sets the start from the robot's "
                        "pose (default ~/initialpose; e.g. /initialpose, /amcl_pose; '' none)")
    p.add_argument("--tf-base-frame", default=None, metavar="FRAME",
                   help="take each instruction's start from the TF transform frame_id -> FRAME "
                        "(e.g. base_link; needs tf2_ros from a ROS 2 distribution)")
    p.add_argument("--alternatives", type=alternatives_int, default=None, metavar="K",
                   help="plans each answer lists, the plan itself first (default 3)")
    p.add_argument("--publish-guesses", action="store_true", dest="publish_guesses",
                   help="send plans that are mostly a guess (too few known words say where to "
                        "go) on ~/path and ~/goal too")
    p.add_argument("--threads", type=threads_int, default=1, help="torch threads (default 1)")
    add_device_arg(p)
    p.add_argument("--ros-args", dest="ros_args", nargs=argparse.REMAINDER, default=[],
                   help="everything after it goes to ROS (-p name:=value, -r from:=to, ...)")
    p.set_defaults(func=run)


def run(args) -> int:
    try:
        import rclpy  # noqa: F401
        import std_msgs.msg  # noqa: F401
        import visualization_msgs.msg  # noqa: F401
        import nav_msgs.msg  # noqa: F401
    except ImportError as e:
        raise NavplanError(f"ROS 2 is not installed ({e.name} is missing): {INSTALL_HINT}") \
            from None
    from ..ros.node import run as run_node    # rclpy: only once it is known to be there
    return run_node(model=args.model, map=args.map, start=args.start, decoder=args.decoder,
                    frame_id=args.frame_id, threads=args.threads, device=args.device,
                    ros_args=args.ros_args, pose_topic=args.pose_topic,
                    tf_base_frame=args.tf_base_frame, alternatives=args.alternatives,
                    publish_guesses=args.publish_guesses,
                    **beam_settings(args))
