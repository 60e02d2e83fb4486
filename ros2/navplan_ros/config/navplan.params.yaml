# The navplan node's parameters (navplan.apps.ros.parameters), each at its default:
#   ros2 run navplan_ros navplan_node --ros-args --params-file navplan.params.yaml -p map:=FILE
# tests/test_ros_package.py checks that every parameter is here with its default, its type
# and its description (the comment above it). Beam search's beam, alpha and require_room are
# left out on purpose: their defaults are the checkpoint's dev-chosen ones (the bundled
# model's: 3, 1.0, false), which a value here would override for every model.
/**:
  ros__parameters:
    # checkpoint (default: the bundled model); read-only
    model: ""
    # where the model runs: cpu, cuda, or auto (CUDA when present) (default: cpu); read-only
    device: "cpu"
    # map file (.json, .yaml, .graph) (default: none: it is required); read-only
    map: ""
    # the robot's current node, e.g. O-0; also set by ~/start and the pose topic (default:
    # unknown)
    start: ""
    # the decoder (default: routes)
    decoder: "routes"
    # frame of ~/plan_markers, ~/path and ~/goal (on a building each storey's is FRAME_level<L>) (default: map)
    frame_id: "map"
    # plans each answer lists, the plan itself first (default: 3; between 1 and 6)
    alternatives: 3
    # PoseWithCovarianceStamped topic whose poses set the start from the robot's pose (e.g.
    # /initialpose, /amcl_pose; '' none) (default: ~/initialpose); read-only
    pose_topic: "~/initialpose"
    # take each instruction's start from the TF transform frame_id -> this frame (e.g.
    # base_link; needs tf2_ros from a ROS 2 distribution) (default: none); read-only
    tf_base_frame: ""
    # closed parts of the map that every plan avoids: a room's door (O-3, or a place that names
    # a room), a corridor (C-2), a slot or a range of its slots (C-2@3, C-2@3-5, C-2@2-end), a
    # hall by a slot it joins (hall:C-2@end); on a graph map, a node; several separated by
    # commas; a change plans the last instruction again (default: none)
    closed: ""
    # send plans that are mostly a guess (too few known words say where to go) on ~/path and
    # ~/goal too (default: off)
    publish_guesses: false
