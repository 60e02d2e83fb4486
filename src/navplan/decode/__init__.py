"""Decode stage: model + batch -> plans. Greedy, map-masked greedy, beam search on the map."""
from .greedy import Plan, greedy_decode  # noqa: F401
