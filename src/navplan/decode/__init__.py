"""Decode stage: model + batch -> plans. Greedy, map-masked greedy, beam search on the map."""
from .greedy import greedy_decode  # noqa: F401
from .plan import Plan  # noqa: F401
