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


class WeightProducts:
    """Products of weights alone (a folded projection, a scaled matrix) that a forward pass
    makes, kept across inference calls: made again only where a weight changed (an optimizer
    step or a load bumps its version, ``.to()`` makes a new tensor) or where gradients are
    recorded (training makes them every step, as before). At inference they are the same
    numbers every request, and a 256 x 256 product is ~0.5 ms of a one-thread answer."""

    def __init__(self):
        self._kept: dict[str, tuple] = {}

    def get(self, name: str, weights: tuple[torch.Tensor, ...], make):
        if torch.is_grad_enabled():
            return make()
        try:
            versions = tuple(w._version for w in weights)
        except RuntimeError:     # an inference tensor has no version: nothing to key on
            return make()
        hit = self._kept.get(name)
        if hit is not None and hit[1] == versions and all(a is b for a, b in zip(hit[0], weights)):
            return hit[2]
        value = make()
        self._kept[name] = (weights, versions, value)   # one store: atomic for two threads
        return value
