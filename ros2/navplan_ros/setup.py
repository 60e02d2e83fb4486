"""The navplan_ros ament_python package: the entry point and the files `ros2 launch` and the
ament index read (installed under share/navplan_ros)."""
from glob import glob

from setuptools import setup

PACKAGE = "navplan_ros"

setup(
    name=PACKAGE,
    version="0.2.0",                       # package.xml's (tests/test_ros_package.py checks)
    packages=[PACKAGE],
    data_files=[
        # the marker by which ament_index (ros2 run, ros2 launch, ros2 pkg) finds the package
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        (f"share/{PACKAGE}/launch", glob("launch/*.launch.py")),
        (f"share/{PACKAGE}/config", glob("config/*.yaml")),
    ],
    # navplan itself is not listed: colcon installs no requirements, and navplan comes from
    # pip ('navplan[ros]') into the interpreter that runs colcon
    install_requires=["setuptools"],
    zip_safe=True,
    description="The navplan ROS 2 node (navigation instructions to behavior plans)",
    entry_points={"console_scripts": [f"navplan_node = {PACKAGE}.main:main"]},
)
