"""The goal-name rule (decoder ``masked-names``): a baseline for reading names, with no training.

Most instructions name the room where the walk ends ("... enter the second door on the left,
this will be office 10"). The rule keeps a decoded plan and changes only how many ``cf`` steps
its final corridor run takes, so that the walk ends in the last room the instruction names
(data/names.py: the last name that the map has, other than the start): the same entry
behavior (``iol`` / ``ior`` / ``oio``) after the same prefix, with the ``cf`` count nearest to the
decoder's. A plan that already ends there, an instruction that names no room, or a named room
whose door is not on that side of that corridor, keep the decoder's plan: the rule cannot
fix a wrong turn, and it needs the name to match.
"""
from __future__ import annotations

from typing import Sequence

from .plan import Plan
from ..core.domain import DOOR_ENTRIES, FOLLOW
from ..data.names import goal_named
from ..maps.graph import Map

ENTRIES = frozenset({*DOOR_ENTRIES, "oio"})
MAX_EXTRA_CF = 12   # how much further than the decoder's run the rule looks for the door


def retarget(behaviors: Sequence[str], m: Map, start: str, goals: frozenset[str]
             ) -> list[str] | None:
    """``behaviors`` with the final run's ``cf`` count changed to end in one of ``goals``, or
    None where no count does (or the plan ends there already)."""
    if not goals or not behaviors or behaviors[-1] not in ENTRIES:
        return None
    if m.walk(start, behaviors).end_nodes & goals:
        return None
    k = len(behaviors) - 1
    while k > 0 and behaviors[k - 1] == FOLLOW:
        k -= 1
    prefix, run, door = list(behaviors[:k]), len(behaviors) - 1 - k, behaviors[-1]
    frontier = m.walk(start, prefix).end_nodes
    best = None
    for count in range(run + MAX_EXTRA_CF + 1):
        if not frontier:
            break
        if m.step(frontier, door) & goals and (best is None or
                                               abs(count - run) < abs(best - run)):
            best = count
        frontier = m.step(frontier, "cf")
    return None if best is None else prefix + ["cf"] * best + [door]


def apply_goal_names(plans: list[Plan], maps: Sequence[Map], starts: Sequence[str],
                     tokens: Sequence[Sequence[str]]) -> list[Plan]:
    """Each plan retargeted to its instruction's named goal where the rule applies."""
    out = []
    for plan, m, start, toks in zip(plans, maps, starts, tokens):
        moved = retarget(plan.behaviors, m, start, goal_named(m, toks, start))
        out.append(plan if moved is None else Plan(moved, plan.log_prob))
    return out
