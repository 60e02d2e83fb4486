"""Greedy decoding, optionally masked to the behaviors the map allows (as Zang et al. did).

Masked decoding walks the map as it goes: it keeps the *frontier*, every node the robot may be at
(more than one where a rebuilt graph's step is ambiguous), and allows only behaviors executable
from some frontier node. A plan that reaches a node with no way out must stop there.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import torch

from ..data.batch import Batch


@dataclass
class Plan:
    behaviors: list[str]
    log_prob: float = 0.0                  # sum of the chosen steps' log-probabilities
    step_probs: list[float] = field(default_factory=list)

    @property
    def confidence(self) -> float:
        """Probability of the whole plan (product of the step probabilities, <eos> included)."""
        import math
        return math.exp(self.log_prob)


def allowed_mask(batch: Batch, frontiers, vocabs, step: int, device) -> torch.Tensor:
    """(B, n_behaviors) bool: behaviors executable from each example's frontier; <eos> after
    the first step, or always where nothing is executable."""
    beh = vocabs.behaviors
    mask = torch.zeros(len(frontiers), len(beh), dtype=torch.bool)
    for i, (m, frontier) in enumerate(zip(batch.maps, frontiers)):
        allowed = m.allowed_behaviors(frontier)
        for b in allowed:
            mask[i, beh.stoi[b]] = True
        if step > 0 or not allowed:
            mask[i, vocabs.eos] = True
    return mask.to(device)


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
    done = torch.zeros(B, dtype=torch.bool)
    x, state = memory.start, memory.state
    for t in range(max_len):
        logits, state, _ = model.step(memory, x, state)
        if masked:
            logits = logits.masked_fill(~allowed_mask(batch, frontiers, vocabs, t, device),
                                        float("-inf"))
        logp = torch.log_softmax(logits, dim=-1)
        best_lp, best = logp.max(dim=-1)
        best_l, best_lp_l = best.tolist(), best_lp.tolist()
        for i in range(B):
            if done[i]:
                continue
            plans[i].log_prob += best_lp_l[i]
            plans[i].step_probs.append(float(torch.tensor(best_lp_l[i]).exp()))
            if best_l[i] == vocabs.eos:
                done[i] = True
                continue
            b = vocabs.behaviors.itos[best_l[i]]
            plans[i].behaviors.append(b)
            if masked:
                frontiers[i] = batch.maps[i].step(frontiers[i], b)
        if bool(done.all()):
            break
        x = model.embed_behaviors(best)
    return plans
