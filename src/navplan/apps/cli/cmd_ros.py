"""`navplan ros`: the ROS 2 node (navplan.apps.ros.node); needs the `ros` extra."""
from __future__ import annotations

import argparse

from .common import add_beam_args, beam_settings, range_int, threads_int
from ..ros.parameters import PARAMETERS, NodeParameter
from ...core.errors import NavplanError

INSTALL_HINT = "pip install -e '.[ros]' (rclpy and the messages as wheels from the package index)"


def register(sub) -> None:
    p = sub.add_parser(
        "ros", help="run the ROS 2 node (needs the 'ros' extra)",
        description="Run the ROS 2 node `navplan`: instructions on ~/instruction, the robot's "
                    "node on ~/start, plans as JSON on ~/plan, RViz markers on ~/plan_markers. "
                    "The flags set the node's parameters; --ros-args -p NAME:=VALUE overrides "
                    "them. Stop it with Ctrl-C or SIGTERM.")
    for param in PARAMETERS:          # one flag a parameter of the node (ros/parameters.py)
        add_parameter_arg(p, param)
    add_beam_args(p)
    p.add_argument("--threads", type=threads_int, default=1, help="torch threads (default 1)")
    p.add_argument("--ros-args", dest="ros_args", nargs=argparse.REMAINDER, default=[],
                   help="everything after it goes to ROS (-p name:=value, -r from:=to, ...)")
    p.set_defaults(func=run)


def add_parameter_arg(p: argparse.ArgumentParser, param: NodeParameter) -> None:
    """The flag of one parameter of the node: None when not given (the node's default), but a
    choice's flag has its default itself, as every command's --device and --decoder have."""
    if isinstance(param.default, bool):
        p.add_argument(param.flag, dest=param.name, action="store_true", default=None,
                       help=param.described())
        return
    typed = {"type": range_int(param.range, param.name)} if param.range else {}
    p.add_argument(param.flag, dest=param.name, default=param.default if param.choices else None,
                   metavar=param.metavar, choices=param.choices, help=param.described(),
                   **typed)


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
    return run_node(threads=args.threads, ros_args=args.ros_args,
                    **{param.name: getattr(args, param.name) for param in PARAMETERS},
                    **beam_settings(args))
