"""Model stage: encoders -> fusion -> FC (context C) -> GRU decoder. See translator.py."""
from .translator import Translator  # noqa: F401
