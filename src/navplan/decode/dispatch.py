"""The one way into the decoders: a :class:`DecodeSpec` names one and its settings, and
:func:`decode` runs it on a batch, for one model or an ensemble.

Everything that decodes (evaluation, reproduce, bench, the API and so the CLI, the service and
the ROS node) comes through here; the decoder names are ``config.DECODERS``.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import torch

from ..cache import IdentityCache
from ..config import DECODERS, DEFAULT_DECODER
from ..errors import NavplanError
from .beam import beam_decode
from .greedy import greedy_decode
from .plan import Plan


@dataclass(frozen=True)
class DecodeSpec:
    """A decoder and its settings. The beam settings are read by beam search only."""
    name: str = DEFAULT_DECODER
    beam: int = 5                  # hypotheses kept per example
    alpha: float = 0.0             # length normalisation: finished plans ranked by log p / len**alpha
    require_room: bool = False     # a plan may only end where the robot can be in a room

    def __post_init__(self):
        if self.name not in DECODERS:
            raise NavplanError(f"unknown decoder (expected one of {', '.join(DECODERS)})",
                               token=str(self.name))
        if isinstance(self.beam, bool) or not isinstance(self.beam, int) or self.beam < 1:
            raise NavplanError("the beam width must be a positive integer", token=str(self.beam))

    @classmethod
    def of(cls, spec: "DecodeSpec | str", **settings) -> "DecodeSpec":
        """``spec`` itself, or the spec of a decoder name; ``settings`` override fields."""
        if isinstance(spec, DecodeSpec):
            return dataclasses.replace(spec, **settings) if settings else spec
        return cls(spec, **settings)

    @property
    def masked(self) -> bool:
        """Every plan is executable on the map (masked greedy and beam search)."""
        return self.name != "greedy"

    def settings(self) -> dict:
        """The settings this decoder reads: beam's three, none for the greedy decoders (what
        results.json records and the evaluation cache keys on)."""
        if self.name != "beam":
            return {}
        return {"beam": self.beam, "alpha": self.alpha, "require_room": self.require_room}


@torch.inference_mode()
def encode(model, batch, graph_cache: IdentityCache | None = None):
    """The batch's encoding in eval mode. ``graph_cache`` keeps each map's graph encoding across
    calls (a map recurs across batches and requests)."""
    model.eval()  # before encoding: no dropout, and the graph cache is for eval only
    return model.encode(batch, graph_cache=graph_cache)


def decode(models, batch, spec: DecodeSpec | str = DEFAULT_DECODER, memory=None) -> list[Plan]:
    """One plan per example of ``batch``.

    ``models``: a model, or an ensemble (a list of models with the same vocabularies) whose
    step probabilities are averaged. An ensemble decodes by beam search only: its masked greedy
    is ``DecodeSpec("beam", beam=1)``, which takes the walk masked greedy would take on the
    averaged distribution. ``memory``: one model's encoding of the batch where the caller has
    made it (the API keeps its attention weights), so the batch is not encoded twice."""
    spec = DecodeSpec.of(spec)
    ensemble = isinstance(models, (list, tuple))
    if spec.name == "beam":
        return beam_decode(models, batch, beam=spec.beam, alpha=spec.alpha,
                           require_room=spec.require_room, memory=memory)
    if ensemble:
        raise ValueError(f"an ensemble decodes by beam search, not {spec.name!r} (its masked "
                         "greedy is DecodeSpec('beam', beam=1))")
    return greedy_decode(models, batch, masked=spec.masked, memory=memory,
                         feed_unmasked=spec.name == "masked-zang")
