"""Apps on top of the pipeline, one room an interface: cli/ (the `navplan` command), http/ (the
service and its page), ros/ (the ROS 2 node), and draw/ (pictures and coordinates, which the
interfaces share). instructions.py, the instruction-file format, is read by every interface.
No interface imports another's module, except the CLI, which starts them (docs/architecture.md;
tests/test_architecture.py checks it)."""
