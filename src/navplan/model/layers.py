"""Small building blocks shared by the model files."""
from __future__ import annotations

import torch
from torch import nn


class Dropout(nn.Module):
    """Inverted dropout drawn with ``rand`` instead of ``bernoulli_``.

    The same distribution as nn.Dropout; on this project's 2-core CPUs ``bernoulli_`` took
    ~170 ms for a (256, 132, 256) tensor and ``rand`` ~65 ms (a development measurement).
    """

    def __init__(self, p: float):
        super().__init__()
        self.p = p

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if not self.training or self.p == 0:
            return x
        # one float mask already scaled by 1 / (1 - p): a single multiply forward and backward
        # (x * keep / (1 - p) took two); the same draws, so the same masks as before
        mask = torch.rand_like(x).ge_(self.p).mul_(1.0 / (1.0 - self.p))
        return x * mask


def bf16_autocast(enabled: bool, like: torch.Tensor):
    """Matrix products inside run in bfloat16 where ``enabled`` (Config.bf16, training only):
    on CPUs with AMX / AVX-512 BF16 they run several times the float32 rate. The recurrences
    stay in float32: their inputs are cast back before they enter them."""
    return torch.autocast(like.device.type, dtype=torch.bfloat16, enabled=enabled)
