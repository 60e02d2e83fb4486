"""What every decoder returns: one plan per example."""
from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass
class Plan:
    behaviors: list[str]
    log_prob: float = 0.0                  # sum of the chosen steps' log-probabilities
    step_probs: list[float] = field(default_factory=list)

    @property
    def confidence(self) -> float:
        """Probability of the whole plan (product of the step probabilities, <eos> included)."""
        return math.exp(self.log_prob)
