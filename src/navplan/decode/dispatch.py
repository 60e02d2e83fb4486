"""The one way into the decoders: a :class:`DecodeSpec` names one and its settings, and
:func:`decode` runs it on a batch, for one model or an ensemble.

Everything that decodes (evaluation, reproduce, bench, the API and so the CLI, the service and
the ROS node) comes through here; the decoder names are ``config.DECODERS``.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from ..core.cache import IdentityCache
# BEAM_WIDTHS, ALPHAS: beam search's bounds, config's (every interface reads them there)
from ..core.config import (ALPHAS, BEAM, BEAM_WIDTHS, DECODERS, DEFAULT_ALPHA, DEFAULT_BEAM,
                           DEFAULT_DECODER, DEFAULT_REQUIRE_ROOM, GREEDY, MASKED_NAMES, MASKED_ZANG,
                           ROUTES, field_expected, field_problem, option)
from ..core.errors import NavplanError
from .goal import apply_goal_names   # no torch: the rule reads names and walks the map
from .plan import Plan


# torch, and the decoders that need it, are imported where a batch is encoded or decoded:
# DecodeSpec makes the --beam/--alpha flags, and building those must stay instant.
def beam_decode(*args, **kwargs) -> list[Plan]:
    from .beam import beam_decode as run
    return run(*args, **kwargs)


def greedy_decode(*args, **kwargs) -> list[Plan]:
    from .greedy import greedy_decode as run
    return run(*args, **kwargs)


def beam_nbest(*args, **kwargs) -> list[list[Plan]]:
    from .beam import beam_nbest as run
    return run(*args, **kwargs)


@dataclass(frozen=True)
class DecodeSpec:
    """A decoder and its settings. The beam settings are read by beam search only (their
    defaults: config.DEFAULT_BEAM, DEFAULT_ALPHA, DEFAULT_REQUIRE_ROOM); their help text and
    range make the --beam, --alpha and --require-room flags (apps/common.add_beam_args)."""
    name: str = DEFAULT_DECODER     # one of DECODERS; the commands' --decoder
    beam: int = option(DEFAULT_BEAM, "beam search: hypotheses kept per example",
                       range=BEAM_WIDTHS, what="the beam width")
    alpha: float = option(DEFAULT_ALPHA, "beam search: length normalisation, finished plans "
                          "ranked by log p / len**alpha (0: none)",
                          range=ALPHAS, what="the length normalisation alpha")
    require_room: bool = option(DEFAULT_REQUIRE_ROOM, "beam search: a plan may only end where "
                                "the robot can be in a room")

    def __post_init__(self):
        if self.name not in DECODERS:
            raise NavplanError(f"unknown decoder (expected one of {', '.join(DECODERS)})",
                               token=str(self.name))
        for f in dataclasses.fields(self):   # the settings: each field's own type and range
            v = getattr(self, f.name)
            if f.name != "name" and field_problem(DecodeSpec, f.name, v):
                raise NavplanError(f"{f.metadata['what'] or f.name} must be "
                                   f"{field_expected(DecodeSpec, f.name)}", token=str(v))

    @classmethod
    def of(cls, spec: "DecodeSpec | str", **settings) -> "DecodeSpec":
        """``spec`` itself, or the spec of a decoder name; ``settings`` override fields."""
        if isinstance(spec, DecodeSpec):
            return dataclasses.replace(spec, **settings) if settings else spec
        return cls(spec, **settings)

    @classmethod
    def resolve(cls, decoder: "DecodeSpec | str", defaults: dict | None = None,
                **settings) -> "DecodeSpec":
        """The spec a request asks for: ``decoder`` (a name or a spec), the beam ``settings``
        it gives (None: not given) and, for the rest, ``defaults`` (a checkpoint's dev-chosen
        beam settings, :func:`navplan.translate.checkpoint.decode_settings`). Beam settings given for
        a decoder that does not read them are an error, not silently ignored."""
        given = {k: v for k, v in settings.items() if v is not None}
        unknown = sorted(set(given) - set(BEAM_SETTINGS))
        if unknown:
            raise NavplanError(f"unknown decoder setting(s) {', '.join(unknown)} (expected "
                               f"{', '.join(BEAM_SETTINGS)})")
        name = decoder.name if isinstance(decoder, DecodeSpec) else decoder
        if given and name != BEAM:
            raise NavplanError(f"{', '.join(given)}: beam search settings, which decoder "
                               f"{name!r} does not read (choose the beam decoder, or drop them)")
        if isinstance(decoder, DecodeSpec):
            return cls.of(decoder, **given)
        if name == BEAM:
            given = {**{k: v for k, v in (defaults or {}).items() if k in BEAM_SETTINGS}, **given}
        return cls(name, **given)

    @property
    def masked(self) -> bool:
        """Every plan is executable on the map (masked greedy and beam search)."""
        return self.name != GREEDY

    def settings(self) -> dict:
        """The settings this decoder reads: beam's three, none for the greedy decoders (what
        results.json records and the evaluation cache keys on)."""
        if self.name != BEAM:
            return {}
        return {name: getattr(self, name) for name in BEAM_SETTINGS}


# beam search's settings, the fields of DecodeSpec besides the decoder's name: what
# DecodeSpec.settings() returns, the flags (add_beam_args), the ROS node's beam parameters
BEAM_SETTINGS = tuple(f.name for f in dataclasses.fields(DecodeSpec) if f.name != "name")


def encode(model, batch, graph_cache: IdentityCache | None = None):
    """The batch's encoding in eval mode. ``graph_cache`` keeps each map's graph encoding across
    calls (a map recurs across batches and requests)."""
    import torch
    with torch.inference_mode():
        from .ensemble import eval_mode
        eval_mode(model)  # before encoding: no dropout, and the graph cache is for eval only
        return model.encode(batch, graph_cache=graph_cache)


def decode(models, batch, spec: DecodeSpec | str = DEFAULT_DECODER, memory=None,
           one_pass: bool = True) -> list[Plan]:
    """One plan per example of ``batch``.

    ``models``: a model, or an :class:`Ensemble` of models with the same vocabularies whose
    step probabilities are averaged; every decoder takes either. ``memory``: the batch's
    encoding where the caller has made it (the API keeps its attention weights), so the batch
    is not encoded twice: a model's, or one per member (Ensemble.encode). ``one_pass``: see
    :func:`routes_decode` (read by the routes decoder only)."""
    spec = DecodeSpec.of(spec)
    if spec.name == BEAM:
        return beam_decode(models, batch, beam=spec.beam, alpha=spec.alpha,
                           require_room=spec.require_room, memory=memory)
    if spec.name == ROUTES:
        return routes_decode(models, batch, spec, memory, one_pass)
    plans = greedy_decode(models, batch, masked=spec.masked, memory=memory,
                          feed_unmasked=spec.name == MASKED_ZANG)
    if spec.name == MASKED_NAMES:
        plans = apply_goal_names(plans, batch.maps, batch.start_nodes, batch.tokens)
    return plans


def routes_decode(models, batch, spec: DecodeSpec, memory=None, one_pass: bool = True
                  ) -> list[Plan]:
    """The ``routes`` decoder (decode/rerank.py): the masked greedy plan, the beam's best and
    the route search's cheapest walks, weighed by the fitted reranker. An ensemble's members
    read each candidate back and their log-probabilities are averaged.

    ``one_pass``: the model's candidates and every candidate's read-back score from one decode
    loop (decode/candidates.py) where it applies; False: the passes it replaced (greedy,
    beam, then a teacher-forced read-back), which the equivalence tests compare it with."""
    from .candidates import candidates_in_one_pass, one_pass_applies  # torch: only here
    from .ensemble import Ensemble
    from .rerank import MODEL_CANDIDATES, rerank_decode, route_plans, route_searches
    ensemble = Ensemble.of(models)
    if memory is None:
        memory = ensemble.encode(batch)
    memories = memory if isinstance(memory, list) else [memory]
    searches = route_searches(batch)    # no model: its walks are rows of the one loop
    if one_pass and one_pass_applies(ensemble, batch):
        greedy, beams, route_scores = candidates_in_one_pass(
            ensemble, batch, memories, route_plans(searches), MODEL_CANDIDATES, spec.beam,
            spec.alpha, spec.require_room)
    else:
        greedy = greedy_decode(ensemble, batch, masked=True, memory=memories)
        beams = beam_nbest(ensemble, batch, MODEL_CANDIDATES, beam=spec.beam,
                           alpha=spec.alpha, require_room=spec.require_room, memory=memories)
        route_scores = None
    return rerank_decode(ensemble.models, batch, memories, greedy, beams, searches=searches,
                         route_scores=route_scores)


def nbest(models, batch, spec: DecodeSpec, n: int, memory=None) -> list[list[Plan]]:
    """Per example up to ``n`` distinct executable plans, best first: beam search with the beam
    settings of ``spec`` (its width raised to ``n``), whatever decoder ``spec`` names. What the
    answers' alternatives and the confidence read (navplan.api)."""
    spec = DecodeSpec.of(spec)
    return beam_nbest(models, batch, n, beam=spec.beam, alpha=spec.alpha,
                      require_room=spec.require_room, memory=memory)
