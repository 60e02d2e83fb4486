"""Floors written by hand: buildings drawn as layout maps with every door, and instructions with
their gold plans (``data/floors/`` in the repository). :mod:`navplan.experiments.floors.devset` loads a set
and scores a model on it (``navplan evaluate --floors DIR``)."""
from .devset import (DEFAULT_FLOORS, Floor, FloorItem, Prediction, evaluate_floors,  # noqa: F401
                     format_scores, load_floor, load_floors, predict_floors, score_floors)
