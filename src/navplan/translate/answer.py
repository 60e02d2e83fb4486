"""The answer to one translation, as every interface sends it: :class:`Result` (the plan, its
walk, its poses, how sure it is), :func:`plan_json` (the JSON of `navplan translate --json`, the
HTTP service and the ROS node), :func:`answer_types` (what the service's response model is built
from) and :func:`attention_dict` (the attention weights an answer may carry).

Only the shape of an answer: :mod:`navplan.api` fills it, :mod:`navplan.translate.alternatives` says how
sure it is.
"""
from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass, field
from typing import Any

from ..data.tokenize import shown as shown_token
from ..maps.graph import node_name


ROUTE_DECODER = "route"     # Result.decoder of a route: searched on the map, not decoded


@dataclass
class Result:
    """One translation. ``confidence`` is the chance that the plan is exactly right, as the
    checkpoint's calibration (navplan.translate.calibration, fitted on dev by ``navplan calibrate``) reads
    the plan's share of probability among its candidates; a checkpoint without a calibration
    gives the raw share. ``alternatives`` lists the plan and the next best distinct executable
    plans (the plan first), each with its end and its own such probability; ``clarify`` asks
    which one is meant where the best two are closer than the calibration's margin.

    ``step_confidence`` is the same number whichever decoder found the plan: the plan's
    per-step geometric-mean probability under the model, each behavior and the final <eos>
    read back by teacher forcing on the model's unmasked distribution (so a map-masked
    decoder's renormalised choices do not inflate it); ``log_prob`` is that plan's total
    log-probability, ``step_confidence = exp(log_prob / (len(behaviors) + 1))``. ``warnings``
    say what makes the plan doubtful: unknown words or node names, too few known words, no
    word naming where to end, a plan that ends where it started."""
    instruction: str
    start: str
    behaviors: list[str]
    nodes: list[Any]            # per step: the node, or a sorted list where the step is ambiguous
    executable: bool
    failed_at: int | None       # index of the first behavior that cannot be executed
    end_nodes: list[str]
    confidence: float           # calibrated chance that the plan is exactly right (see above)
    log_prob: float             # its total log-probability under the model, <eos> included
    decoder: str
    tokens: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    # Fewer than MIN_KNOWN_WORDS known words say where to go ("left", "go there"): the plan is
    # mostly the model's guess (a warning says which words). The ROS node sends no such plan
    # to a robot unless its publish_guesses parameter is set.
    guess: bool = False
    attention: dict | None = None   # {"heads": [[[w]*T]*M]*H, "words": [...], "triplets": [...]}
    # On a layout map, per node of ``nodes`` its pose in the map frame {node, id, x, y, yaw}
    # (navplan.maps.poses), the Route Server node ids of the walk, and the named places it
    # passes; on a map without geometry None, None, [] and ``poses_note`` says why.
    poses: list[dict] | None = None
    route: list[int] | None = None
    places: list[dict] = field(default_factory=list)
    poses_note: str | None = None
    # The plan in words, step by step (navplan.translate.describe): "Leave office 12 and turn left; ..."
    in_words: str = ""
    step_confidence: float = 0.0     # per-step geometric-mean probability (see above)
    # The plan and the next best distinct executable plans, the plan first: {behaviors,
    # end_nodes, end_room, probability, log_prob, in_words} each (see above).
    alternatives: list[dict] = field(default_factory=list)
    # A question in words where the best two plans are close ("Do you mean office 6 or
    # office 7?"), else None. Not ``ambiguous``, which is about one plan's steps on a graph map.
    clarify: str | None = None
    # Where the start came from a pose {x, y, yaw}: the pose, the node it was resolved to and
    # how far that node's pose is (navplan.maps.poses.locate); None for a start node.
    start_pose: dict | None = None
    # A route's destination as it was read ("the nearest kitchen (K-0)", "place reception
    # (O-3)"); None for a translation.
    destination: str | None = None
    # The routes decoder's account (docs/routes.md): the constraints the words were read as
    # ("exit to the left", "enter door 3 on the right after the kitchen"), the parts of them
    # the plan breaks, the route words the reader could not place, and whose candidate the plan
    # is ("model", "route search", "both"); None from the other decoders and on graph maps.
    reading: dict | None = None

    @property
    def ambiguous(self) -> bool:
        """Whether a step of the plan may lead to more than one node (a map without geometry)."""
        return any(isinstance(n, list) for n in self.nodes)

    @property
    def end(self) -> str | None:
        return self.end_nodes[0] if len(self.end_nodes) == 1 else None

    @property
    def end_room(self) -> str | None:
        """The place the plan ends in: the room, or for a corridor position (``C-1 nt O-4 N``)
        its corridor; None where the plan fails or the map cannot tell which node it reached."""
        return node_name(self.end) if self.end is not None else None

    # What an answer holds besides the dataclass fields: these properties (``end`` is left
    # out: ``end_nodes`` and ``end_room`` say it). answer_types() reads the same two lists.
    ANSWER_PROPERTIES = ("ambiguous", "end_room")

    def to_dict(self) -> dict:
        """The answer's fields, as every interface sends them: each key always (``attention``
        is null unless asked for), the big attention last."""
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
             if f.name != "attention"}
        d.update({k: getattr(self, k) for k in self.ANSWER_PROPERTIES})
        d["attention"] = self.attention
        return d

    def plan_line(self) -> str:
        """``O-1 ool C-1 ...`` with ambiguous steps written {C-1|C-2}, '?' after a failure."""
        parts = [_node_str(self.start)]
        for i, b in enumerate(self.behaviors):
            parts += [b, _node_str(self.nodes[i + 1]) if i + 1 < len(self.nodes) else "?"]
        return " ".join(parts)


def plan_json(map_name: str | None, result: Result) -> dict:
    """The answer for one translation, as `navplan translate --json`, the HTTP service and the
    ROS 2 node all send it."""
    return {"map": map_name, **result.to_dict()}


def answer_types() -> dict[str, tuple[Any, str | None]]:
    """Each key of :func:`plan_json`'s answer, in order, with its type and (for the properties)
    its docstring: what the HTTP service's response model is built from, so a new field of
    :class:`Result` is in every interface's answer."""
    hints = typing.get_type_hints(Result)
    out: dict[str, tuple[Any, str | None]] = {"map": (str | None, "the map's name")}
    out.update({f.name: (hints[f.name], None) for f in dataclasses.fields(Result)
                if f.name != "attention"})
    for name in Result.ANSWER_PROPERTIES:
        fget = getattr(Result, name).fget
        doc = " ".join((fget.__doc__ or "").split()) or None
        out[name] = (typing.get_type_hints(fget)["return"], doc)
    out["attention"] = (hints["attention"], None)
    return out


def _node_str(n) -> str:
    if isinstance(n, str):
        n = shown_token(n, limit=10**6)         # right-to-left or invisible: escaped
        return f"[{n}]" if " " in n else n      # a corridor position: C-1 nt O-4 K-0 N
    return "{" + "|".join(_node_str(x) for x in n) + "}"


def attention_dict(w, tokens, triplets, limit: int | None = None) -> dict:
    """(heads, triplets, words) weights -> the JSON-ready attention of a Result.

    With ``limit`` (weights in all), a map too big for it keeps only the triplets with the
    highest weight in any head, in map order, and says so (``truncated``, ``triplet_index``):
    a 5,000-triplet map would otherwise answer with megabytes of weights nobody reads."""
    import torch    # only where weights are read: the apps import this module without torch
    n_heads, n_trip, n_words = w.shape
    index = None
    if limit is not None and n_heads * n_trip * n_words > limit:
        keep = max(1, limit // max(1, n_heads * n_words))
        top = torch.topk(w.amax(dim=(0, 2)), keep).indices
        index = sorted(int(k) for k in top)
        w = w[:, index, :]
    shown = range(n_trip) if index is None else index
    return {"heads": torch.round(w.double(), decimals=5).tolist(), "words": list(tokens),
            "triplets": [f"{triplets[k].src} {triplets[k].behavior} {triplets[k].dst}"
                         for k in shown],
            "total_triplets": n_trip, "truncated": index is not None,
            **({"triplet_index": index} if index is not None else {})}
