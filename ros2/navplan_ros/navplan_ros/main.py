"""``ros2 run navplan_ros navplan_node [flags] [--ros-args ...]``: the same as ``navplan ros``.

The node, its parameters and topics live in the navplan Python package
(navplan.apps.ros); this only hands the command line to it, so the two cannot differ."""
import sys


def main(argv=None) -> int:
    try:
        from navplan.apps.cli import main as navplan_main
    except ImportError as e:      # colcon does not install pip requirements: say which is missing
        print(f"navplan_node: the navplan Python package is not importable ({e}); install it "
              "into the interpreter this workspace was built with: pip install 'navplan[ros]'",
              file=sys.stderr)
        return 2
    return navplan_main(["ros", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
