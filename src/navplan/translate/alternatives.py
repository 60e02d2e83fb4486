"""How sure an answer is: the other plans a model finds for the same request, what the
calibration (:mod:`navplan.translate.calibration`) makes of their probabilities, the answer's
``alternatives`` (the plan and the next best distinct executable plans) and its ``clarify``
question where the best two are close (docs/confidence.md).

The candidates are the same beam search whatever the decoder (the checkpoint's beam settings,
:data:`~navplan.translate.calibration.CANDIDATES` wide), so the same plan gets the same confidence from
every decoder. :class:`navplan.api.Navigator` calls these for every batch it translates.
"""
from __future__ import annotations

from .calibration import CANDIDATES, Calibration
from .describe import clarify_question, plan_in_words
from ..core.config import Range
from ..core.errors import NavplanError
from ..maps.graph import Map, node_name

DEFAULT_ALTERNATIVES = 3
MAX_ALTERNATIVES = CANDIDATES + 1    # the plan and every candidate the confidence reads
# how many plans an answer may list: the one range of every interface (the flags, the ROS
# parameter, the service's and the MCP tools' schemas)
ALTERNATIVES = Range(1, MAX_ALTERNATIVES)


def check_alternatives(k) -> int:
    """``k`` as how many plans an answer lists, else a NavplanError saying the range."""
    if isinstance(k, bool) or not isinstance(k, int) or ALTERNATIVES.problem(k):
        raise NavplanError(f"alternatives must be an integer from 1 to {MAX_ALTERNATIVES} "
                           "(how many plans to list, the plan itself first)", token=str(k))
    return k


def alternative(m: Map, start: str, behaviors, probability: float, log_prob: float) -> dict:
    """One entry of ``Result.alternatives``."""
    ends = sorted(m.walk(start, behaviors).end_nodes)
    return {"behaviors": list(behaviors), "end_nodes": ends,
            "end_room": node_name(ends[0]) if len(ends) == 1 else None,
            "probability": probability, "log_prob": log_prob,
            "in_words": plan_in_words(m, start, behaviors)}


def other_candidates(model, batch, beam_spec, plans, memory) -> tuple[list, list[list[float]]]:
    """Per example of ``batch``, the candidates of a ``beam_spec`` search
    :data:`~navplan.translate.calibration.CANDIDATES` wide that are not its chosen plan (of ``plans``),
    and their total log-probabilities read back as the chosen plan's are."""
    from ..decode import nbest     # decode loads torch: only where a model is run
    others = [[c for c in cs if c.behaviors != p.behaviors] for cs, p in
              zip(nbest(model, batch, beam_spec, CANDIDATES, memory=memory), plans)]
    return others, _score_others(model, batch, plans, others, memory)


def _score_others(model, batch, plans, others, memory) -> list[list[float]]:
    """Each example's other candidates' total log-probabilities, read back as the chosen
    plan's are (one teacher-forced pass per rank, each on the batch's own encoding: one
    pass over a row per candidate saved 2 ms of a single translation's 16 but cost 1 ms of
    each batched one's 6.5, copying the encoding's rows)."""
    # torch, and the decoder's scoring that loads it: only where a model is run
    import torch
    from ..decode.score import plan_step_log_probs
    out: list[list[float]] = [[] for _ in plans]
    for r in range(max(map(len, others), default=0)):
        ranked = [o[r] if r < len(o) else p for o, p in zip(others, plans)]
        with torch.inference_mode():
            steps = plan_step_log_probs(model, batch, ranked, memory)
        for i, o in enumerate(others):
            if r < len(o):
                out[i].append(float(sum(steps[i])))
    return out


def weigh(calibration: Calibration, m: Map, start: str, behaviors, log_prob: float, others,
          other_lps: list[float], k: int) -> tuple[float, list[dict], str | None]:
    """(the plan's confidence, the answer's ``k`` alternatives, its clarify question or None)
    from the plan (``behaviors`` from ``start`` on ``m``, its ``log_prob``) and its other
    candidates with their log-probabilities."""
    probs = calibration.probabilities([log_prob] + other_lps)
    ranked = sorted(zip(probs[1:], other_lps, others), key=lambda t: -t[0])
    clarify = None
    # asked on the calibrated chances, as the margin was fitted
    if ranked and probs[0] - ranked[0][0] < calibration.margin:
        clarify = clarify_question(m, start, behaviors, ranked[0][2].behaviors)
    # each candidate's chance is mapped on its own, so together they may pass 1: the others
    # then share what the plan leaves, in their proportions
    rest = sum(q for q, _, _ in ranked)
    scale = min(1.0, (1.0 - probs[0]) / rest) if rest > 0 else 1.0
    alts = [alternative(m, start, behaviors, probs[0], log_prob)]
    alts += [alternative(m, start, o.behaviors, q * scale, lp) for q, lp, o in ranked]
    return probs[0], alts[:k], clarify


def weigh_reranked(calibration: Calibration, m: Map, start: str, candidates, k: int,
                   margin: float | None = None) -> tuple[float, list[dict], str | None]:
    """The same three from the routes decoder's candidates, ``(behaviors, probability,
    log_prob)`` best first (decode/rerank.py): its reranker's probabilities, fitted on dev
    (the dataset's and the floors'), stand for the calibration's, and its clarify ``margin``
    (fitted with them; None: the calibration's) for the calibration's."""
    margin = calibration.margin if margin is None else margin
    alts = [alternative(m, start, b, p, lp) for b, p, lp in candidates]
    clarify = None
    if len(alts) > 1 and alts[0]["probability"] - alts[1]["probability"] < margin:
        clarify = clarify_question(m, start, alts[0]["behaviors"], alts[1]["behaviors"])
    return alts[0]["probability"], alts[:k], clarify
