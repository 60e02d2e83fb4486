"""GRU decoder: starts from the start node, soft-attends the context C at every step (Luong
attention with input feeding), and emits a behavior or <eos>."""
from __future__ import annotations

import torch
from torch import nn

from .layers import Dropout, bf16_autocast


class Decoder(nn.Module):
    def __init__(self, n_behaviors: int, hidden: int, dropout: float):
        super().__init__()
        self.behavior = nn.Embedding(n_behaviors, hidden, padding_idx=0)
        self.cell = nn.GRUCell(2 * hidden, hidden)
        self.attn = nn.Linear(hidden, hidden, bias=False)
        self.combine = nn.Linear(2 * hidden, hidden)
        self.out = nn.Linear(hidden, n_behaviors)
        self.dropout = Dropout(dropout)
        # True: teacher forcing with gradients runs the recurrence as one AttentiveGRU node
        # (recurrence.py) and the rest over all steps at once; False: step() in a loop.
        self.fused = True
        self.bf16 = False   # Config.bf16: combine and output layers in bfloat16 when training

    def step(self, x, state, context, context_mask, context_t=None):
        """One step. ``x`` (B, h) input embedding; ``state`` = (hidden, previous read) each (B, h).
        Returns logits (B, n_behaviors), the new state and the attention over C (B, M).
        ``context_t``: C transposed and contiguous (B, h, M), where the caller keeps one
        (decoding); the attention then runs as row-vector products (see recurrence.py)."""
        h, prev_read = state
        h = self.cell(torch.cat([x, prev_read], dim=-1), h)
        if context_t is not None:
            scores = torch.bmm(self.attn(h).unsqueeze(1), context_t).squeeze(1)
            scores = scores.masked_fill(~context_mask, float("-inf"))
            weights = torch.softmax(scores, dim=-1)
            read = torch.bmm(weights.unsqueeze(1), context).squeeze(1)
        else:
            # Broadcast multiply-and-sum rather than bmm: with a length-1 dimension bmm's
            # backward was the slowest op of a training step on CPU.
            scores = (context * self.attn(h).unsqueeze(1)).sum(-1)              # (B, M)
            scores = scores.masked_fill(~context_mask, float("-inf"))
            weights = torch.softmax(scores, dim=-1)
            read = (weights.unsqueeze(-1) * context).sum(1)                     # (B, h)
        combined = torch.tanh(self.combine(torch.cat([h, read], dim=-1)))
        logits = self.out(self.dropout(combined))
        logits[:, 0] = float("-inf")  # <pad> is never a prediction
        return logits, (h, read), weights

    def forward(self, x0, inputs, state, context, context_mask):
        """Teacher-forced logits (B, L, n_behaviors): ``x0`` (B, h) is the first input, ``inputs``
        (B, L - 1, h) the embeddings of the gold behaviors fed at the later steps."""
        if not (self.fused and torch.is_grad_enabled()):
            logits, x = [], x0
            for t in range(inputs.shape[1] + 1):
                step_logits, state, _ = self.step(x, state, context, context_mask)
                logits.append(step_logits)
                if t < inputs.shape[1]:
                    x = inputs[:, t]
            return torch.stack(logits, dim=1)
        from .recurrence import AttentiveGRU
        hid = x0.shape[-1]
        cell = self.cell
        # Only the state and the read are fed back (input feeding), so the gold inputs' share
        # of the cell's input projection, the combine layer and the output layer need no loop.
        xs = torch.cat([x0.unsqueeze(1), inputs], dim=1)                          # (B, L, h)
        xproj = nn.functional.linear(xs, cell.weight_ih[:, :hid], cell.bias_ih)
        H, R = AttentiveGRU.apply(xproj, state[0], state[1], context, context_mask,
                                  cell.weight_ih[:, hid:], cell.weight_hh, cell.bias_hh,
                                  self.attn.weight)
        with bf16_autocast(self.bf16, H):
            combined = torch.tanh(self.combine(torch.cat([H, R], dim=-1)))
            logits = self.out(self.dropout(combined)).float()
        # <pad> is never a prediction (out of place: a tensor hook on an in-place-modified
        # output crashed torch 2.13 in `bench train --profile`)
        return logits.index_fill(-1, torch.zeros(1, dtype=torch.long, device=logits.device),
                                 float("-inf"))
