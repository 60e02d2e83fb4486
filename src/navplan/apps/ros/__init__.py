"""The ROS 2 room: the `navplan` node (node.py), the messages it reads (request_message.py: by
the request schema's plain checks) and sends (markers.py, pose_messages.py), its parameters
(parameters.py) and ``python -m navplan.apps.ros``. Imports the pipeline, apps/ and the
drawings' coordinates (draw/); never the HTTP service or pydantic."""
