"""navplan: natural-language navigation instructions -> behavior plans on a topological map.

Pipeline (one folder a stage): maps -> data -> model -> decode -> metrics; apps (CLI, HTTP,
ROS, pictures) on top. The domain's words are navplan.core.domain; see docs/architecture.md.
"""
# the one place the version is written: pyproject.toml and the HTTP schema read it
__version__ = "0.2.0"
