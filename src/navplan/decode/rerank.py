"""The ``routes`` decoder: the learnt model and the route search, weighed together.

The model reads the dataset's words well and cannot count past what its writers said; the
route search (:mod:`navplan.routes`) counts any number of doors and reads what the dataset
lacks, but it has only rules for the words and the two are wrong on different examples. So
each gets its say: the candidates are the model's masked greedy plan, its beam search's best
:data:`MODEL_CANDIDATES` and the route search's :data:`ROUTE_CANDIDATES` cheapest walks; each
candidate is read back by the model (its teacher-forced log-probability, as
:mod:`navplan.decode.score` reads any plan) and weighed by the sketch (its cost, part by part);
a conditional logit over those features picks one. Its weights are fitted on dev, the
dataset's and the floors', by ``scripts/fit_rerank.py`` (cross-validated there), and ship with
the package (:data:`navplan.core.paths.RERANK_WEIGHTS`).

On a map without corridor positions (a graph map) there is nothing to count on: the answer
is the most probable of the model's own candidates (its masked greedy plan and its beam's) that
ends by entering a room, so a walk that runs along a self-looping corridor to the length limit
is never the plan while a plan to a door was weighed.
"""
from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

from .plan import Plan
from ..core.domain import ACROSS, DOOR_ENTRIES
from ..core.errors import NavplanError
from ..core.paths import RERANK_WEIGHTS
from ..routes.score import PARTS, Fit
from ..routes.search import RouteSearch, search_routes

MODEL_CANDIDATES = 5       # the model's beam search's best plans weighed
ROUTE_CANDIDATES = 5       # the route search's cheapest walks weighed
NOT_A_WALK = 12.0          # the cost of a plan the route search does not list (too many turns)
RULE_PARTS = tuple(p for p in PARTS if p != "length")
ENTERING = frozenset({*DOOR_ENTRIES, ACROSS})     # the behaviors that end in a room

# The features of a candidate, in order (what a weights file names). "delta" features are
# relative to the best candidate of the same request, so a request's own difficulty cancels.
FEATURES = (
    "lp", "lp_delta", "lp_mean", "greedy", "beam_rank", "in_beam",
    "cost", "cost_delta", "not_walk", "route_rank", "in_routes", "route_top",
    *[f"part_{p}" for p in RULE_PARTS],
    "said_x_cost_delta", "said_x_route_top", "said_x_lp_delta", "destination_x_route_top",
    "drawn_x_cost_delta", "drawn_x_route_top", "drawn_x_lp_delta", "drawn_x_greedy",
    "length",
)


# What the answer knows about itself beside the reranker's probability, read by the confidence
# model (RerankWeights.confidence): how sure the reranker is and by how much over the next
# plan, whether the model's own plan and the route search's best are the plan (and each
# other), how badly the plan fits the words, how long it is.
# Only on maps drawn by hand (users' floors): there the reranker's probability alone is too
# sure of some wrong answers; on the dataset's graphs it is calibrated as it is (both measured
# held out by scripts/fit_rerank.py).
CONFIDENCE_FEATURES = ("logit", "margin", "model_agrees", "rules_agree", "readers_agree",
                       "cost", "length")
_F = {name: i for i, name in enumerate(FEATURES)}


def confidence_features(features: list[list[float]], probs: list[float], chosen: int
                        ) -> list[float]:
    """:data:`CONFIDENCE_FEATURES` of the plan ``chosen`` among candidates with reranker
    features ``features`` (FEATURES order) and probabilities ``probs``."""
    p = min(max(probs[chosen], 1e-6), 1 - 1e-6)
    second = max((q for i, q in enumerate(probs) if i != chosen), default=0.0)
    f = features[chosen]
    readers = any(g[_F["greedy"]] and g[_F["route_top"]] for g in features)
    return [math.log(p / (1 - p)), probs[chosen] - second, f[_F["greedy"]],
            f[_F["route_top"]], float(readers), min(f[_F["cost"]], 5.0), f[_F["length"]]]


def calibrated(probs: list[float], chosen: int, features: list[list[float]],
               model: dict) -> list[float]:
    """``probs`` with the chosen plan's probability replaced by the confidence model's
    (a logistic regression over :func:`confidence_features`, fitted on held-out dev answers by
    scripts/fit_rerank.py), the others scaled to share the rest in their proportions."""
    z = model["bias"] + sum(w * x for w, x in zip(model["weights"],
                                                  confidence_features(features, probs, chosen)))
    conf = 1.0 / (1.0 + math.exp(-max(min(z, 30.0), -30.0)))
    rest = sum(q for i, q in enumerate(probs) if i != chosen)
    second = max((q for i, q in enumerate(probs) if i != chosen), default=0.0)
    if rest > 0:
        # the plan stays the most probable plan the answer lists: at worst level with the next
        conf = max(conf, second / (rest + second) * (1 + 1e-9))
    share = (1.0 - conf) / rest if rest > 0 else 0.0
    return [conf if i == chosen else q * share for i, q in enumerate(probs)]


@dataclass
class Candidate:
    """One plan weighed for a request, with what the two readers say of it."""
    behaviors: tuple[str, ...]
    greedy: bool = False
    beam_rank: int | None = None
    route_rank: int | None = None
    lp: float = 0.0                      # the model's teacher-forced log-probability
    steps: int = 1                       # behaviors + <eos>
    fit: Fit | None = None               # None where not a listed walk
    read: bool = False                   # lp is its read-back score (gather_candidates)
    features: list[float] = field(default_factory=list)


@dataclass(frozen=True)
class RerankWeights:
    """A fitted conditional logit: one weight per feature name; with it, fitted on the same dev
    rows, the confidence of a request that only names a place (how often the route there was
    right) and the clarify margin of the reranker's probabilities (None: the model's own)."""
    weights: dict[str, float]
    source: str = ""
    destination_confidence: float = 1.0
    clarify_margin: float | None = None
    confidence: dict | None = None       # drawn maps' confidence model, None: the logit's

    @classmethod
    def load(cls, path: str | Path = RERANK_WEIGHTS) -> "RerankWeights":
        p = Path(path)
        try:
            doc = json.loads(p.read_text(encoding="utf-8"))
            weights = {str(k): float(v) for k, v in doc["weights"].items()}
            dest = float(doc.get("destination_confidence", 1.0))
            margin = doc.get("clarify_margin")
            margin = None if margin is None else float(margin)
            conf = doc.get("confidence")
            if conf is not None:
                conf = {"bias": float(conf["bias"]),
                        "weights": [float(w) for w in conf["weights"]],
                        "features": [str(f) for f in conf["features"]]}
                if conf["features"] != list(CONFIDENCE_FEATURES):
                    raise ValueError(f"confidence model over {conf['features']}, expected "
                                     f"{list(CONFIDENCE_FEATURES)}")
        except (OSError, ValueError, KeyError, TypeError, AttributeError) as e:
            raise NavplanError(f"cannot read the reranker's weights: {e}", file=str(p)) from None
        unknown = sorted(set(weights) - set(FEATURES))
        if unknown:
            raise NavplanError(f"unknown reranker feature(s) {', '.join(unknown)} (expected "
                               f"some of {', '.join(FEATURES)})", file=str(p))
        for name, v in (("destination_confidence", dest), ("clarify_margin", margin)):
            if v is not None and not 0.0 <= v <= 1.0:
                raise NavplanError(f"the reranker's {name} must be from 0 to 1", file=str(p),
                                   token=str(v))
        return cls(weights, str(p), dest, margin, conf)

    def vector(self) -> list[float]:
        return [self.weights.get(f, 0.0) for f in FEATURES]


_DEFAULT: RerankWeights | None = None


def default_weights() -> RerankWeights:
    """The weights that ship with the package, read once."""
    global _DEFAULT
    if _DEFAULT is None:
        _DEFAULT = RerankWeights.load()
    return _DEFAULT


def instruction_of(tokens) -> str:
    """The words the route reader reads: a request's tokens, as they were tokenized."""
    return " ".join(tokens)


def route_plans(searches: list[RouteSearch | None]) -> list[list[tuple[str, ...]]]:
    """Each example's route candidates weighed, as plans (none without a search)."""
    return [[] if s is None else [rc.behaviors for rc in s.candidates[:ROUTE_CANDIDATES]]
            for s in searches]


def gather_candidates(models, batch, memories, greedy_plans: list[Plan],
                      searches: list[RouteSearch | None], nbest: list[list[Plan]],
                      route_scores: list[list[float]] | None = None
                      ) -> list[list[Candidate]]:
    """Per example of ``batch``: its candidates (the greedy plan first), each read back by the
    model and given its features. ``searches``: each example's route search (None: a map
    without positions, where the greedy plan is the only candidate). A candidate whose
    read-back score the search kept (Plan.read_back, ``route_scores``: the
    :func:`route_plans`' in their order, decode/candidates.py) is not read back again."""
    out: list[list[Candidate]] = []
    known: dict[int, float] = {}      # id(candidate) -> its read-back score, where kept
    for i, (plan, search, beams) in enumerate(zip(greedy_plans, searches, nbest)):
        cands = {tuple(plan.behaviors): Candidate(tuple(plan.behaviors), greedy=True)}
        scored = [(cands[tuple(plan.behaviors)], plan.read_back)]
        for r, p in enumerate(beams[:MODEL_CANDIDATES]):
            c = cands.setdefault(tuple(p.behaviors), Candidate(tuple(p.behaviors)))
            c.beam_rank = r if c.beam_rank is None else c.beam_rank
            scored.append((c, p.read_back))
        if search is not None:
            for j, rc in enumerate(search.candidates[:ROUTE_CANDIDATES]):
                c = cands.setdefault(rc.behaviors, Candidate(rc.behaviors))
                c.route_rank = rc.rank if c.route_rank is None else c.route_rank
                scored.append((c, route_scores[i][j] if route_scores is not None else None))
            for c in cands.values():
                c.fit = search.fit_of(c.behaviors)
        for c, lp in scored:
            if lp is not None:
                known.setdefault(id(c), lp)      # the first kept, as a candidate's ranks are
        out.append(list(cands.values()))
    for listed in out:
        for c in listed:
            if id(c) in known:
                c.lp, c.steps, c.read = known[id(c)], len(c.behaviors) + 1, True
    _read_back(models, batch, memories, [[c for c in cs if not c.read] for cs in out])
    for listed, search in zip(out, searches):
        _features(listed, search)
    return out


def _read_back(models, batch, memories, cands: list[list[Candidate]]) -> None:
    """Each candidate's teacher-forced log-probability (an ensemble's: its members' mean),
    every candidate of the batch in one pass: each example's encoding repeated once per
    candidate of its own (the beam's way)."""
    # torch, and the scorer that loads it: only where a model is run
    import torch
    from ..model.translator import Memory
    from .score import plan_step_log_probs
    rows = [(i, c) for i, cs in enumerate(cands) for c in cs]
    if not rows:
        return
    idx = torch.tensor([i for i, _ in rows], dtype=torch.long,
                       device=memories[0].context.device)
    pick = idx.tolist()
    wide = dataclasses.replace(
        batch, words=batch.words[idx], word_lens=batch.word_lens[idx],
        graph_of=batch.graph_of[idx], start=batch.start[idx], targets=None,
        maps=[batch.maps[i] for i in pick], start_nodes=[batch.start_nodes[i] for i in pick],
        tokens=[batch.tokens[i] for i in pick] if batch.tokens is not None else None)
    plans = [Plan(list(c.behaviors)) for _, c in rows]
    total = [0.0] * len(rows)
    for model, memory in zip(models, memories):
        mem = Memory(memory.context[idx], memory.context_mask[idx],
                     tuple(s[idx] for s in memory.state), memory.start[idx], None)
        for r, st in enumerate(plan_step_log_probs(model, wide, plans, mem)):
            total[r] += float(sum(st)) / len(models)
            rows[r][1].steps = len(st)
    for (_, c), lp in zip(rows, total):
        c.lp, c.read = lp, True


def _features(cands: list[Candidate], search: RouteSearch | None) -> None:
    best_lp = max(c.lp for c in cands)
    costs = [c.fit.total if c.fit is not None else NOT_A_WALK for c in cands]
    best_cost = min(costs)
    said = min(len(search.sketch.describe()), 6) / 6 if search is not None else 0.0
    destination = 1.0 if search is not None and search.sketch.destination else 0.0
    drawn = 1.0 if search is not None and search.drawn else 0.0
    for c, cost in zip(cands, costs):
        parts = c.fit.parts if c.fit is not None else {}
        route_top = 1.0 if c.route_rank == 0 else 0.0
        lp_delta = c.lp - best_lp
        cost_delta = cost - best_cost
        f = {
            "lp": c.lp, "lp_delta": lp_delta, "lp_mean": c.lp / c.steps,
            "greedy": float(c.greedy),
            "beam_rank": float(c.beam_rank if c.beam_rank is not None else MODEL_CANDIDATES),
            "in_beam": float(c.beam_rank is not None),
            "cost": cost, "cost_delta": cost_delta, "not_walk": float(c.fit is None),
            "route_rank": float(c.route_rank if c.route_rank is not None else ROUTE_CANDIDATES),
            "in_routes": float(c.route_rank is not None), "route_top": route_top,
            **{f"part_{p}": float(parts.get(p, 0.0)) for p in RULE_PARTS},
            "said_x_cost_delta": said * cost_delta, "said_x_route_top": said * route_top,
            "said_x_lp_delta": said * lp_delta, "destination_x_route_top": destination * route_top,
            "drawn_x_cost_delta": drawn * cost_delta, "drawn_x_route_top": drawn * route_top,
            "drawn_x_lp_delta": drawn * lp_delta, "drawn_x_greedy": drawn * float(c.greedy),
            "length": len(c.behaviors) / 10,
        }
        c.features = [f[name] for name in FEATURES]


def choose(cands: list[Candidate], weights: RerankWeights) -> Candidate:
    """The candidate the conditional logit scores highest (ties: the earlier, the greedy
    plan first)."""
    scores = scores_of(cands, weights)
    return cands[max(range(len(cands)), key=lambda i: (scores[i], -i))]


def route_searches(batch) -> list[RouteSearch | None]:
    """Each example's route search (None where its map has no corridor positions)."""
    out = []
    for toks, m, start in zip(batch.tokens or [[]] * len(batch), batch.maps, batch.start_nodes):
        out.append(search_routes(instruction_of(toks), m, start, ROUTE_CANDIDATES))
    return out


def rerank_decode(models, batch, memories, greedy_plans: list[Plan], nbest: list[list[Plan]],
                  weights: RerankWeights | None = None,
                  searches: list[RouteSearch | None] | None = None,
                  route_scores: list[list[float]] | None = None) -> list[Plan]:
    """The chosen plan of each example (see the module's docstring). ``models``: the model
    (or an ensemble's members) and ``memories`` its encoding of the batch (one per member);
    ``searches``: the route searches where made already, ``route_scores`` their candidates'
    read-back scores where kept (see :func:`gather_candidates`). Each chosen plan carries its
    read-back score (Plan.read_back), what the answer's log_prob is."""
    weights = weights or default_weights()
    searches = route_searches(batch) if searches is None else searches
    cands = gather_candidates(models, batch, memories, greedy_plans, searches, nbest,
                              route_scores)
    out = []
    for cs, plan, search in zip(cands, greedy_plans, searches):
        if search is None:
            out.append(_most_probable_entering(cs, plan))
            continue
        probs = softmax(scores_of(cs, weights))
        if search.destination is not None:
            # a request that only names a place is a route there (navplan route's plan)
            c = next(c for c in cs if c.route_rank == 0)
            probs = destination_probabilities(probs, cs.index(c),
                                              weights.destination_confidence)
        else:
            c = choose(cs, weights)
            if weights.confidence is not None and search.drawn:
                probs = calibrated(probs, cs.index(c), [o.features for o in cs],
                                   weights.confidence)
        chosen = plan if c.greedy else Plan(list(c.behaviors), c.lp)
        chosen.read_back = c.lp
        chosen.reading = reading(search, c)
        # the reranker's probability of each candidate, best first: the answer's confidence
        # and alternatives (navplan.api), fitted on dev as the weights are
        chosen.reading["candidates"] = sorted(
            ((list(o.behaviors), p, o.lp) for o, p in zip(cs, probs)), key=lambda t: -t[1])
        chosen.reading["clarify_margin"] = weights.clarify_margin
        out.append(chosen)
    return out


def _most_probable_entering(cands: list[Candidate], greedy: Plan) -> Plan:
    """On a map without positions: the candidate the model finds most probable among those
    that end by entering a room (a greedy walk may run along a corridor that loops on itself,
    ``C-0 cf C-0``, to the length limit while the beam found the door); the greedy plan
    where none enters one."""
    entering = [c for c in cands if c.behaviors and c.behaviors[-1] in ENTERING]
    if not entering:
        greedy.read_back = cands[0].lp        # the greedy plan is the first candidate
        return greedy
    c = max(entering, key=lambda c: (c.lp, c.greedy))
    chosen = greedy if c.greedy else Plan(list(c.behaviors), c.lp)
    chosen.read_back = c.lp
    return chosen


def destination_probabilities(probs: list[float], route: int, confidence: float
                              ) -> list[float]:
    """A request that only names a place: the route there (candidate ``route``) gets the
    fitted ``confidence`` (how often such a route was right on dev: the name may be read as
    the wrong room), the other candidates the rest in the reranker's proportions."""
    rest = sum(p for i, p in enumerate(probs) if i != route)
    share = (1.0 - confidence) / rest if rest > 0 else 0.0
    return [confidence if i == route else p * share for i, p in enumerate(probs)]


def scores_of(cands: list[Candidate], weights: RerankWeights) -> list[float]:
    w = weights.vector()
    return [sum(a * b for a, b in zip(w, c.features)) for c in cands]


def reading(search: RouteSearch, c: Candidate) -> dict:
    """What the answer says of the words: the constraints read, those the plan breaks (by
    part: exit, turns, side, count, name, anchor, passes), the words not placed, and whose
    candidate the plan was."""
    sk = search.sketch
    broken = [] if c.fit is None else [p for p in RULE_PARTS if c.fit.parts.get(p, 0.0) > 0]
    by = ("route search" if c.route_rank == 0 and not c.greedy else
          "model" if c.greedy and c.route_rank != 0 else "both" if c.greedy else "reranker")
    return {"constraints": sk.describe(), "broken": broken if c.fit is not None else
            ["the plan is no walk the route search lists"], "unread": list(sk.unread),
            "notes": list(sk.notes), "destination": search.destination, "chosen_by": by}


def softmax(xs: list[float]) -> list[float]:
    top = max(xs)
    e = [math.exp(x - top) for x in xs]
    s = sum(e)
    return [v / s for v in e]
