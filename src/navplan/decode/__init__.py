"""Decode stage: model + batch -> plans. Greedy, map-masked greedy, beam search on the map.

Callers use :func:`decode` with a :class:`DecodeSpec` (dispatch.py); greedy.py and beam.py are
the decoders, mask.py the map mask they share, plan.py what they return."""
from ..config import DECODERS  # noqa: F401
from .dispatch import DecodeSpec, decode, encode  # noqa: F401
from .plan import Plan  # noqa: F401
