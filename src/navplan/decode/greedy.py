"""Greedy decoding, optionally masked to the behaviors the map allows (as Zang et al. did).

Masked decoding walks the map as it goes: it keeps the *frontier*, every node the robot may be at
(more than one where a rebuilt graph's step is ambiguous), and allows only behaviors executable
from some frontier node. A plan that reaches a node with no way out must stop there.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import torch

from ..cache import IdentityCache
from ..data.batch import Batch


@dataclass
class Plan:
    behaviors: list[str]
    log_prob: float = 0.0                  # sum of the chosen steps' log-probabilities
    step_probs: list[float] = field(default_factory=list)

    @property
    def confidence(self) -> float:
        """Probability of the whole plan (product of the step probabilities, <eos> included)."""
        return math.exp(self.log_prob)


def allowed_rows(batch: Batch, frontiers, vocabs, step: int) -> list[list[bool]]:
    """Per example, a row of booleans over the behavior vocabulary: the behaviors executable
    from its frontier; <eos> after the first step, or always where nothing is executable.
    Rows are memoised per (map, frontier): decoding revisits the same few frontiers."""
    beh, eos = vocabs.behaviors, vocabs.eos
    rows = []
    for m, frontier in zip(batch.maps, frontiers):
        per_frontier = _ROWS.get_or_make(m, lambda m: {})
        row = per_frontier.get(frontier)
        if row is None:
            row = [False] * len(beh)
            for b in m.allowed_behaviors(frontier):
                row[beh.stoi[b]] = True
            per_frontier[frontier] = row
        if step > 0 or not any(row):
            row = row.copy()
            row[eos] = True
        rows.append(row)
    return rows


_ROWS = IdentityCache()  # map -> {frontier: row}; kept across calls (a service's maps recur)


def allowed_mask(batch: Batch, frontiers, vocabs, step: int, device) -> torch.Tensor:
    """(B, n_behaviors) bool tensor of :func:`allowed_rows`."""
    return torch.tensor(allowed_rows(batch, frontiers, vocabs, step), dtype=torch.bool,
                        device=device)


@torch.inference_mode()
def greedy_decode(model, batch: Batch, masked: bool = True, max_len: int | None = None,
                  memory=None) -> list[Plan]:
    model.eval()
    vocabs = model.vocabs
    max_len = max_len or model.config.max_decode_len
    memory = memory or model.encode(batch)
    B = len(batch)
    device = memory.context.device
    frontiers = [frozenset([s]) for s in batch.start_nodes]
    plans = [Plan([]) for _ in range(B)]
    done = [False] * B
    x, state = memory.start, memory.state
    itos, eos = vocabs.behaviors.itos, vocabs.eos
    for t in range(max_len):
        logits, state, _ = model.step(memory, x, state)
        if masked:
            logits = logits.masked_fill(~allowed_mask(batch, frontiers, vocabs, t, device),
                                        float("-inf"))
        best_lp, best = torch.log_softmax(logits, dim=-1).max(dim=-1)
        for i, (b_id, lp) in enumerate(zip(best.tolist(), best_lp.tolist())):
            if done[i]:
                continue
            plans[i].log_prob += lp
            plans[i].step_probs.append(math.exp(lp))
            if b_id == eos:
                done[i] = True
                continue
            b = itos[b_id]
            plans[i].behaviors.append(b)
            if masked:
                frontiers[i] = batch.maps[i].step(frontiers[i], b)
        if all(done):
            break
        x = model.embed_behaviors(best)
    return plans
