"""Decode stage: model + batch -> plans. Greedy, map-masked greedy, beam search on the map.

Callers use :func:`decode` with a :class:`DecodeSpec` (dispatch.py), for a model or an
:class:`Ensemble` (ensemble.py). search.py is the one decode loop; greedy.py and beam.py its
strategies, mask.py the map mask they are given as a constraint, plan.py what they return."""
from ..core.config import DECODERS  # noqa: F401
from .dispatch import DecodeSpec, decode, encode, nbest  # noqa: F401
from .plan import Plan  # noqa: F401


def __getattr__(name):
    # Ensemble (torch, the model) on first use: DecodeSpec alone must not import torch
    if name == "Ensemble":
        from .ensemble import Ensemble
        return Ensemble
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
