"""GRU decoder: starts from the start node, soft-attends the context C at every step (Luong
attention with input feeding), and emits a behavior or <eos>."""
from __future__ import annotations

import torch
from torch import nn

from .layers import Dropout


class Decoder(nn.Module):
    def __init__(self, n_behaviors: int, hidden: int, dropout: float):
        super().__init__()
        self.behavior = nn.Embedding(n_behaviors, hidden, padding_idx=0)
        self.cell = nn.GRUCell(2 * hidden, hidden)
        self.attn = nn.Linear(hidden, hidden, bias=False)
        self.combine = nn.Linear(2 * hidden, hidden)
        self.out = nn.Linear(hidden, n_behaviors)
        self.dropout = Dropout(dropout)

    def step(self, x, state, context, context_mask):
        """One step. ``x`` (B, h) input embedding; ``state`` = (hidden, previous read) each (B, h).
        Returns logits (B, n_behaviors), the new state and the attention over C (B, M)."""
        h, prev_read = state
        h = self.cell(torch.cat([x, prev_read], dim=-1), h)
        # Broadcast multiply-and-sum rather than bmm: with a length-1 dimension bmm's backward
        # was the slowest op of a training step on CPU.
        scores = (context * self.attn(h).unsqueeze(1)).sum(-1)                  # (B, M)
        scores = scores.masked_fill(~context_mask, float("-inf"))
        weights = torch.softmax(scores, dim=-1)
        read = (weights.unsqueeze(-1) * context).sum(1)                         # (B, h)
        combined = torch.tanh(self.combine(torch.cat([h, read], dim=-1)))
        logits = self.out(self.dropout(combined))
        logits[:, 0] = float("-inf")  # <pad> is never a prediction
        return logits, (h, read), weights
