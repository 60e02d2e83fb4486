"""The papers' metrics, on behavior sequences only (start and goal nodes left out).

F1 is SQuAD's bag-of-tokens F1; ED is Levenshtein distance (insert, delete, substitute, each
cost 1); M@k is the share of examples with ED <= k, so M@0 is exact match. Corpus scores are
reported as the papers do: F1, M@k and goal in percent, ED as a plain mean.
"""
from __future__ import annotations

from collections import Counter
from typing import Sequence

import numpy as np

from ..core.domain import BEHAVIOR_SET
from ..core.errors import NavplanError
from ..data.dataset import example_graph, parse_answer


def edit_distance(a: Sequence[str], b: Sequence[str]) -> int:
    """Levenshtein distance between two token sequences."""
    # One rolling row of the DP table: plans are short, but memory stays O(len(b)) regardless.
    prev = list(range(len(b) + 1))
    for i, x in enumerate(a, 1):
        cur = [i]
        for j, y in enumerate(b, 1):
            cur.append(min(prev[j] + 1,              # delete x
                           cur[j - 1] + 1,           # insert y
                           prev[j - 1] + (x != y)))  # substitute (free if equal)
        prev = cur
    return prev[-1]


def f1(pred: Sequence[str], gold: Sequence[str]) -> float:
    """Bag-of-tokens F1 (SQuAD): overlap counts each token at most as often as both have it."""
    if not pred and not gold:
        return 1.0  # predicting "nothing to do" when there is nothing to do is right
    same = sum((Counter(pred) & Counter(gold)).values())
    if same == 0:  # also covers exactly one side empty
        return 0.0
    precision, recall = same / len(pred), same / len(gold)
    return 2 * precision * recall / (precision + recall)


def score(preds: Sequence[Sequence[str]], golds: Sequence[Sequence[str]],
          goal_reached: Sequence[bool] | None = None) -> dict:
    """Corpus means: F1, M@0/1/2 and goal in percent, ED plain; ``n`` examples."""
    if len(preds) != len(golds):
        raise NavplanError(f"{len(preds)} predictions for {len(golds)} gold plans")
    if not golds:
        raise NavplanError("nothing to score: no gold plans")
    if goal_reached is not None and len(goal_reached) != len(golds):
        raise NavplanError(f"{len(goal_reached)} goal flags for {len(golds)} gold plans")
    n = len(golds)
    eds = [edit_distance(p, g) for p, g in zip(preds, golds)]
    out = {
        "F1": 100.0 * sum(f1(p, g) for p, g in zip(preds, golds)) / n,
        **{f"M@{k}": 100.0 * sum(e <= k for e in eds) / n for k in (0, 1, 2)},
        "ED": sum(eds) / n,
        "n": n,
    }
    if goal_reached is not None:
        out["goal"] = 100.0 * sum(bool(r) for r in goal_reached) / n
    return out


def goal_reached(plans, examples, maps) -> list[bool]:
    """Per example: the plan is executable from the start and ends at the goal and nowhere else.
    (A walk on a coarse graph often may end at several doors; counting those as reached
    inflated the figure.)"""
    out = []
    for p, ex in zip(plans, examples):
        walk = example_graph(ex, maps).walk(ex.start, p.behaviors)
        out.append(walk.executable and walk.end_nodes == frozenset([ex.goal]))
    return out


def paired_gap(better: Sequence[Sequence[float]], worse: Sequence[Sequence[float]],
               rounds: int = 10000, seed: int = 0) -> dict:
    """Is system A's per-example score above system B's by more than noise?

    ``better`` and ``worse`` are per-seed lists of per-example scores (e.g. 1.0 for an exact
    match) on the same examples. Each system's score for an example is its mean over seeds, so
    seed variance is averaged in; the examples are then the unit of resampling. Returns the gap
    in points (percent), a 95% paired-bootstrap interval (Koehn 2004) and the two-sided p-value
    of a paired sign-flip permutation test: under "no difference", each example's gap is as
    likely negative as positive.
    """
    a = np.asarray(better, dtype=float).reshape(len(better), -1).mean(axis=0)
    b = np.asarray(worse, dtype=float).reshape(len(worse), -1).mean(axis=0)
    if a.shape != b.shape or a.size == 0:
        raise NavplanError(f"paired test needs the same examples: {a.size} vs {b.size}")
    diff = a - b
    rng = np.random.default_rng(seed)
    boot = diff[rng.integers(0, diff.size, size=(rounds, diff.size))].mean(axis=1)
    flips = rng.choice((-1.0, 1.0), size=(rounds, diff.size))
    null = np.abs((flips * diff).mean(axis=1))
    observed = abs(diff.mean())
    # add-one so the estimate is never exactly zero for a finite number of rounds
    p_value = (1 + int((null >= observed - 1e-12).sum())) / (rounds + 1)
    return {"gap": 100.0 * float(diff.mean()),
            "ci95": [100.0 * float(np.percentile(boot, 2.5)), 100.0 * float(np.percentile(boot, 97.5))],
            "p": p_value, "n": int(diff.size), "rounds": rounds}


def plan_behaviors(tokens: str | Sequence[str], *, file: str | None = None,
                   line: int | None = None) -> tuple[list[str], list[str] | None]:
    """A predicted plan -> (behaviors, nodes or None).

    Two formats are accepted, told apart by the first token: ``node behavior ... node`` (as in
    ``.answer`` files; nodes are returned) or behaviors only (nodes are None). An empty plan is
    a valid behaviors-only plan with no behaviors. Unknown tokens raise :class:`NavplanError`.
    """
    toks = tokens.split() if isinstance(tokens, str) else list(tokens)
    if not toks:
        return [], None
    if toks[0] in BEHAVIOR_SET:
        for tok in toks:
            if tok not in BEHAVIOR_SET:
                raise NavplanError("unknown behavior in a behaviors-only plan", file=file,
                                   line=line, token=tok)
        return toks, None
    # Starts with a node: it must be the full alternating form; parse_answer checks that.
    plan = parse_answer(" ".join(toks), file=file, lineno=line)
    return plan[1::2], plan[0::2]
