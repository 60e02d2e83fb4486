"""Several translators decoding as one (fairseq's EnsembleModel); one model is an ensemble of one.

The decode loop (search.py) talks to an :class:`Ensemble` only: encode the batch, score the
next behavior, reorder the hypotheses, feed the choices. The next-behavior distribution of an
ensemble is the mean of its members' step probabilities, p(b | prefix) = mean_k p_k(b | prefix);
the members must share their vocabularies (be trained on the same data).
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass

import torch

from ..core.cache import IdentityCache
from ..data.location import sparse_weights_at, weights_at as location_weights
from ..model.translator import Memory


def eval_mode(model) -> None:
    """``model.eval()`` where some part of it is training: a decode asks at every call, and
    eval() sets every submodule's flag anew (a third of a millisecond an answer), where
    reading them is a tenth of that."""
    modules = getattr(model, "modules", None)    # a member that is no torch module: eval()
    if modules is None or any(m.training for m in modules()):
        model.eval()


@dataclass
class MemberState:
    """One member's decoding state: its encoding, the next input and the recurrent state."""
    memory: Memory
    x: torch.Tensor
    state: tuple


class Ensemble:
    def __init__(self, models):
        self.models = list(models)
        if not self.models:
            raise ValueError("an ensemble needs at least one model")
        first = self.models[0].vocabs.to_dict()
        if any(m.vocabs.to_dict() != first for m in self.models[1:]):
            raise ValueError("ensemble members must share vocabularies (same training data)")
        self.vocabs = self.models[0].vocabs
        self.config = self.models[0].config   # max_decode_len: the first member's

    @classmethod
    def of(cls, model_or_ensemble) -> "Ensemble":
        """An ensemble as it is; a model as the ensemble of one."""
        if isinstance(model_or_ensemble, Ensemble):
            return model_or_ensemble
        return cls([model_or_ensemble])

    def __len__(self) -> int:
        return len(self.models)

    def parameters(self):
        """Every member's weights (navplan.core.devices.device_of reads where they are)."""
        return itertools.chain.from_iterable(m.parameters() for m in self.models)

    @property
    def counting(self) -> bool:
        """Whether some member reads the walk counters (Config.walk_counters), so the decode
        loop must follow every walk on its map even where no mask asks for it (a model without
        the switch, such as a test's scripted one, reads none)."""
        return any(getattr(m, "walk_counters", False) for m in self.models)

    @property
    def locating(self) -> bool:
        """Whether some member reads where each walk is (Config.location_input), so the decode
        loop must follow every walk and hand the walks to :meth:`feed`."""
        return any(getattr(m, "location_input", False) for m in self.models)

    def eval(self) -> "Ensemble":
        for m in self.models:
            eval_mode(m)
        return self

    def encode(self, batch, graph_cache: IdentityCache | None = None) -> list[Memory]:
        """Each member's encoding of ``batch`` in eval mode. ``graph_cache`` keeps each
        member's map encodings (one cache per member inside it) across calls."""
        self.eval()
        return [m.encode(batch, graph_cache=None if graph_cache is None else
                         graph_cache.get_or_make(m, lambda _: IdentityCache()))
                for m in self.models]

    def forward_encoder(self, batch, repeat: int = 1, memory=None,
                        share: bool = False) -> list[MemberState]:
        """The members' first decoding states, each example repeated ``repeat`` times (the
        beam). ``memory``: the encoding the caller made, a model's (an ensemble of one's) or
        a list of one per member (:meth:`encode`); None: each member encodes the batch.
        ``share``: an example's rows share its one context (Decoder.step), only the states
        and first inputs are repeated (Luong decoders; a Zang decoder reads a row's own)."""
        self.eval()
        if memory is None:
            memories = self.encode(batch)
        else:
            memories = memory if isinstance(memory, list) else [memory]
        if len(memories) != len(self.models):
            raise ValueError(f"{len(memories)} encoding(s) for an ensemble of {len(self)}")
        states = []
        for mem in memories:
            if repeat > 1:
                idx = torch.arange(len(batch), device=mem.context.device).repeat_interleave(repeat)
                mem = Memory(mem.context if share else mem.context[idx],
                             mem.context_mask if share else mem.context_mask[idx],
                             (mem.state[0][idx], mem.state[1][idx]), mem.start[idx],
                             None if mem.fusion_weights is None else mem.fusion_weights[:0])
            states.append(MemberState(mem, mem.start, mem.state))
        return states

    def forward_decoder(self, states: list[MemberState], read: bool = False):
        """(walks, behaviors) log-probabilities of the next behavior: the log of the members'
        mean step probability, floored at 1e-30 (a masked step may leave only such choices).

        ``read``: also (as a pair) the same step as a plan is read back (decode/score.py): the
        members' mean unmasked log-softmax, what a candidate's score sums, so a search that
        keeps it needs no teacher-forced pass afterwards."""
        probs, reads = [], []
        for m, s in zip(self.models, states):
            logits, s.state, _ = m.step(s.memory, s.x, s.state)
            probs.append(torch.softmax(logits, dim=-1))
            if read:
                reads.append(torch.log_softmax(logits.float(), dim=-1))
        p = probs[0] if len(probs) == 1 else torch.stack(probs).mean(0)
        logp = torch.log(p.clamp(min=1e-30))
        if not read:
            return logp
        return logp, reads[0] if len(reads) == 1 else torch.stack(reads).mean(0)

    def reorder(self, states: list[MemberState], order: torch.Tensor) -> None:
        """Keep, in their new places, the hypotheses ``order`` names (beam search)."""
        for s in states:
            s.state = tuple(t[order] for t in s.state)

    def keep_rows(self, states: list[MemberState], rows: torch.Tensor) -> None:
        """Keep only the hypotheses ``rows`` names, their states and next inputs, before the
        first step (every row then holds the same start)."""
        for s in states:
            s.state = tuple(t[rows] for t in s.state)
            s.x = s.x[rows]

    def feed(self, states: list[MemberState], chosen: torch.Tensor, walk=None,
             walks=None) -> None:
        """The next inputs: the ``chosen`` behaviors and, to the members that read them, the
        walk counters ``walk`` of where each hypothesis is now and (Config.location_input) the
        hypotheses' ``walks``, (map, frontier) pairs."""
        where = None
        for m, s in zip(self.models, states):
            if walks is not None and walk is None and not torch.is_grad_enabled() \
                    and hasattr(m, "embed_walks") and getattr(m, "location_input", False):
                s.x = m.embed_walks(chosen, s.memory, walks)   # each place's read made once
            elif walks is not None and getattr(m, "location_input", False):
                if where is None:   # the same for every member: they read the same batch
                    where = location_weights(walks, s.memory.context.shape[1],
                                             s.memory.context.device) \
                        if torch.is_grad_enabled() else \
                        sparse_weights_at(walks, s.memory.context.device)
                s.x = m.embed_behaviors(chosen, walk, where, s.memory)
            else:
                s.x = m.embed_behaviors(chosen, walk)
