"""Greedy decoding, optionally masked to the behaviors the map allows (as Zang et al. did).

Masked decoding walks the map as it goes (see mask.py): only behaviors executable from the
frontier are allowed, so every plan it returns is executable. The masked choice is what the
decoder reads at the next step. ``feed_unmasked`` (decoder ``masked-zang``) is Zang et al.'s
variant instead: the decoder runs on its own *unmasked* argmax, the mask only picks what the
plan says at each step, and <eos> is allowed at any step.
"""
from __future__ import annotations

import math

import torch

from ..data.batch import Batch
from ..data.walk_counters import WalkCount
from .mask import allowed_mask
from .plan import Plan


@torch.inference_mode()
def greedy_decode(model, batch: Batch, masked: bool = True, max_len: int | None = None,
                  memory=None, feed_unmasked: bool = False) -> list[Plan]:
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
    # Config.walk_counters: the walk is followed (unmasked too) to count what it passes
    counting = getattr(model, "walk_counters", False)
    counts = [WalkCount()] * B
    for t in range(max_len):
        logits, state, _ = model.step(memory, x, state)
        fed = logits.argmax(dim=-1) if feed_unmasked else None
        if masked:
            allowed = allowed_mask(batch.maps, frontiers, vocabs, t, device,
                                   eos_any_step=feed_unmasked)
            logits = logits.masked_fill(~allowed, float("-inf"))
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
            if counting:
                counts[i] = counts[i].after(batch.maps[i], frontiers[i], b)
            if masked or counting:
                frontiers[i] = batch.maps[i].step(frontiers[i], b)
        if all(done):
            break
        walk = None
        if counting:
            walk = torch.tensor([c.features(m, f) for c, m, f in zip(counts, batch.maps, frontiers)],
                                dtype=torch.long, device=device)
        x = model.embed_behaviors(best if fed is None else fed, walk)
    return plans
