"""navplan: natural-language navigation instructions -> behavior plans on a topological map.

Pipeline (one folder a stage): data -> model -> decode -> metrics; apps (CLI, HTTP, pictures) on top.
"""
# the one place the version is written: pyproject.toml and the HTTP schema read it
__version__ = "0.1.0"
