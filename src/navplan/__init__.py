"""navplan: natural-language navigation instructions -> behavior plans on a topological map.

Pipeline (one folder a stage): data -> model -> decode -> metrics; apps (CLI, HTTP, pictures) on top.
"""
__version__ = "0.1.0"
