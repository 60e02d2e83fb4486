<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>navplan_ros</name>
  <!-- the navplan release it wraps (navplan.__version__; tests/test_ros_package.py checks) -->
  <version>0.2.0</version>
  <description>
    The navplan ROS 2 node as a colcon package: navigation instructions on ~/instruction,
    behavior plans as JSON on ~/plan, nav_msgs/Path on ~/path, geometry_msgs/PoseStamped on
    ~/goal, RViz markers on ~/plan_markers. A thin ament_python wrapper: the node itself is
    the navplan Python package (pip install 'navplan[ros]' into the interpreter colcon uses).
  </description>
  <!-- the repository's commit identity: the project names no other maintainer -->
  <maintainer email="maintainers@users.noreply.navplan.example">navplan maintainers</maintainer>
  <!-- the project declares no license (pyproject.toml names none); REP 149 requires the
       element, so it says so rather than guess one -->
  <license>none declared</license>

  <!-- no rosdep key names navplan (it comes from pip), so it is no exec_depend here -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <!-- only where the tf_base_frame parameter asks for TF lookups -->
  <exec_depend>tf2_ros</exec_depend>
  <!-- navplan.launch.py -->
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>ament_index_python</exec_depend>

  <test_depend>ament_xmllint</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
