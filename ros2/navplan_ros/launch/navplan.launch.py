"""``ros2 launch navplan_ros navplan.launch.py map:=FILE [params_file:=YAML] [namespace:=NS]``:
the navplan node with the package's parameters file, the map from the command line."""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue

PACKAGE = "navplan_ros"
EXECUTABLE = "navplan_node"          # setup.py's console script
PARAMS_FILE = "navplan.params.yaml"  # config/, installed to share/navplan_ros/config


def generate_launch_description() -> LaunchDescription:
    params = os.path.join(get_package_share_directory(PACKAGE), "config", PARAMS_FILE)
    return LaunchDescription([
        # no default: the node cannot start without a map, so launch says so up front
        DeclareLaunchArgument("map", description="the map file (.json, .yaml, .graph)"),
        DeclareLaunchArgument("params_file", default_value=params,
                              description="a ROS 2 parameters file for the node"),
        DeclareLaunchArgument("namespace", default_value="",
                              description="the node's namespace (e.g. robot1)"),
        Node(
            package=PACKAGE,
            executable=EXECUTABLE,
            name="navplan",
            namespace=LaunchConfiguration("namespace"),
            output="screen",
            # the later entry wins: the map argument over the file's empty map; as a str, so
            # a path that reads as a number or a bool in YAML stays a path
            parameters=[LaunchConfiguration("params_file"),
                        {"map": ParameterValue(LaunchConfiguration("map"), value_type=str)}],
        ),
    ])
