"""A plan's score under the model, the same whichever decoder found it.

Each decoder's own step probabilities differ for the same plan: masked greedy renormalises over
the behaviors the map allows, beam search ranks whole walks, so one plan scored 0.804 masked and
0.055 by beam. The confidence every interface reports is instead the plan read back by teacher
forcing: the model's unmasked probability of each of its behaviors and of the final <eos>,
given the instruction, the map and the plan so far, as a per-step geometric mean.
"""
from __future__ import annotations

import dataclasses
import math

import torch


@torch.inference_mode()
def plan_step_log_probs(model, batch, plans, memory) -> list[list[float]]:
    """Per plan of ``batch``: the log-probability the model gives each of its behaviors and its
    final <eos> (unmasked, teacher-forced on ``memory``, the batch's encoding)."""
    vocabs = model.vocabs
    rows = [[vocabs.behaviors.stoi[b] for b in p.behaviors] + [vocabs.eos] for p in plans]
    width = max(map(len, rows))
    device = memory.context.device
    targets = torch.zeros(len(rows), width, dtype=torch.long, device=device)   # 0: <pad>
    for i, row in enumerate(rows):
        targets[i, :len(row)] = torch.tensor(row, dtype=torch.long, device=device)
    logits = model.teacher_forced(memory, dataclasses.replace(batch, targets=targets))
    picked = torch.log_softmax(logits.float(), dim=-1).gather(2, targets.unsqueeze(-1))
    return [picked[i, :len(row), 0].tolist() for i, row in enumerate(rows)]


def confidence(log_prob: float, steps: int) -> float:
    """The per-step geometric-mean probability of a plan of total read-back ``log_prob`` over
    ``steps`` (its behaviors and <eos>): exp(mean log p)."""
    return math.exp(log_prob / steps)
