"""navplan_ros: the colcon package around navplan's ROS 2 node (navplan.apps.ros)."""
