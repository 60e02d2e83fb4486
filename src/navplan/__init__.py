"""navplan: natural-language navigation instructions -> behavior plans on a topological map.

Pipeline (one folder a layer): core/ (what every layer reads) -> maps -> data -> model ->
decode (routes/ beside it) -> translate/ (what an answer is) -> api.py (the Navigator) ->
experiments/ (models made and measured); apps/ (CLI, HTTP, ROS, MCP, pictures) on top. The
domain's words are navplan.core.domain; see docs/architecture.md.
"""
# the one place the version is written: pyproject.toml and the HTTP schema read it
__version__ = "0.2.0"
