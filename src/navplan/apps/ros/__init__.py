"""The ROS 2 room: the `navplan` node (node.py) and ``python -m navplan.apps.ros``. Imports the
pipeline and the drawings' coordinates (draw/); never the HTTP service or pydantic."""
