"""What every decoder returns: one plan per example."""
from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass
class Plan:
    behaviors: list[str]
    log_prob: float = 0.0                  # sum of the chosen steps' log-probabilities
    step_probs: list[float] = field(default_factory=list)
    # the routes decoder's account of the plan (decode/rerank.py: what the words were read
    # as and which of those constraints the plan meets); None from the other decoders
    reading: dict | None = None
    # the plan's read-back score (decode/score.py: its behaviors' and <eos>'s unmasked
    # teacher-forced log-probabilities, summed), where the search that found it kept one
    # (decode/candidates.py); None: read it back
    read_back: float | None = None

    @property
    def confidence(self) -> float:
        """The decoder's own probability of the whole plan (product of its step probabilities,
        <eos> included; masked decoders renormalise over the allowed steps, so this differs
        between decoders). What the interfaces report is decode/score.py's instead."""
        return math.exp(self.log_prob)
