"""The two encoders: a Bi-GRU over the instruction's GloVe vectors and a Bi-GRU over the map's
triplets. Padding never changes what they compute (see BiGRU)."""
from __future__ import annotations

import torch
from torch import nn

from .layers import Dropout
from .recurrence import gru_layer


def reverse_padded(x: torch.Tensor, lens: torch.Tensor) -> torch.Tensor:
    """Reverse each sequence of ``x`` (B, T, d) within its own length; padding stays at the end.
    Applying it twice gives ``x`` back."""
    T = x.shape[1]
    t = torch.arange(T, device=x.device)[None, :]
    idx = torch.where(t < lens[:, None], lens[:, None] - 1 - t, t)       # (B, T)
    return x.gather(1, idx.unsqueeze(-1).expand_as(x))


def chunk_bounds(length: int, chunk: int) -> list[tuple[int, int]]:
    """``range(length)`` as (start, stop) pieces of ``chunk``, a last piece of under half a
    chunk joined to the one before it. Why: on the CPU a matrix product of a few rows (three
    or fewer here) runs another kernel, whose sums differ from the big product's in the last
    bit; pieces of at least half a chunk keep the products, and so the outputs, bit for bit
    those of the whole."""
    starts = list(range(0, length, chunk))
    if len(starts) > 1 and length - starts[-1] < chunk // 2:
        starts.pop()
    return [(i, stop) for i, stop in zip(starts, starts[1:] + [length])]


class BiGRU(nn.Module):
    """A bidirectional GRU over right-padded sequences that padding cannot influence.

    Packed sequences give the same guarantee but run step by step in Python-sized pieces and
    were several times slower on CPU here (development profiling). Instead both directions are forward GRUs over the whole padded
    tensor (one fused kernel): the backward one reads each sequence reversed *within its
    length*, so for both, the padding comes after every valid step and never reaches it.
    """

    def __init__(self, input_size: int, hidden: int):
        super().__init__()
        self.forward_gru = nn.GRU(input_size, hidden, batch_first=True)
        self.backward_gru = nn.GRU(input_size, hidden, batch_first=True)
        self.bf16 = False   # Config.bf16: the input projections in bfloat16 when training

    def forward(self, x: torch.Tensor, lens: torch.Tensor, chunk: int = 64):
        """Outputs (B, T, 2h), zero at padding, and both directions' final states (B, 2h).

        With gradients (training) both directions are recurrence.py's GRU layer, whose
        backward is written by hand (:meth:`_run_fused`); without them, nn.GRU's kernel over
        chunks of similar length (each trimmed to its own longest), so a batch whose lengths
        vary wildly does not pay for its longest sequence everywhere.
        """
        if torch.is_grad_enabled():
            return self._run_fused(x, lens)
        B, T = x.shape[:2]
        if B <= chunk:
            return self._run(x[:, :int(lens.max())], lens, T)
        order = torch.argsort(lens)
        outs, finals = [], []
        for i in range(0, B, chunk):
            idx = order[i:i + chunk]
            sub_lens = lens[idx]
            out, final = self._run(x[idx, :int(sub_lens.max())], sub_lens, T)
            outs.append(out)
            finals.append(final)
        inverse = torch.argsort(order)
        return torch.cat(outs)[inverse], torch.cat(finals)[inverse]

    def run_long(self, inputs, length: int, chunk: int, emit) -> torch.Tensor:
        """One sequence of ``length`` steps whose inputs ``inputs(i, j)`` (1, j - i, d) are made
        a chunk of steps at a time (:func:`chunk_bounds`): calls ``emit(i, j, outputs)`` with
        each chunk's outputs (j - i, 2h), first chunk first, and returns the final states
        (1, 2h), all as :meth:`forward` computes them for that sequence alone. A GRU over a
        sequence in pieces, each starting from the state the piece before it ended with, is
        the same computation step for step; so only the backward direction's outputs are held
        whole (0.5 KB a step), never the inputs or the gate projections of every step (a
        100,000-room map: ~8 KB a triplet at once). The backward direction runs first, over
        the chunks last first, each reversed (the whole sequence reversed); then the forward
        one, a chunk's outputs handed on as soon as they are made."""
        bounds = chunk_bounds(length, chunk)
        backward, state = None, None
        for i, j in reversed(bounds):
            piece, state = self.backward_gru(inputs(i, j).flip(1), state)
            if backward is None:
                backward = piece.new_empty(length, piece.shape[-1])
            backward[i:j] = piece[0].flip(0)
        assert state is not None and backward is not None     # (bounds: one piece at least)
        backward_final, state = state[0], None
        for i, j in bounds:
            piece, state = self.forward_gru(inputs(i, j), state)
            emit(i, j, torch.cat([piece[0], backward[i:j]], dim=-1))
        assert state is not None
        return torch.cat([state[0], backward_final], dim=-1)

    def _run_fused(self, x, lens):
        """Both directions as :class:`GRULayer` over the batch sorted longest first: at step t
        only the sequences still running are computed (a prefix of the batch), so there is
        no padding work and no need for chunks."""
        B, T = x.shape[:2]
        order = torch.argsort(lens, descending=True, stable=True)
        sorted_lens = lens[order].tolist()
        xs = x[order, :sorted_lens[0]]
        fwd, fwd_final = gru_layer(xs, sorted_lens, self.forward_gru, False, self.bf16)
        bwd, bwd_final = gru_layer(xs, sorted_lens, self.backward_gru, True, self.bf16)
        out = torch.cat([fwd, bwd], dim=-1)
        if T > out.shape[1]:
            out = nn.functional.pad(out, (0, 0, 0, T - out.shape[1]))
        inverse = torch.argsort(order)
        return out[inverse], torch.cat([fwd_final, bwd_final], dim=-1)[inverse]

    def _run(self, x, lens, total_length):
        if x.shape[0] == 1 and int(lens[0]) == x.shape[1]:
            return self._run_one(x, total_length)
        fwd, _ = self.forward_gru(x)
        bwd, _ = self.backward_gru(reverse_padded(x, lens))
        bwd = reverse_padded(bwd, lens)
        T = x.shape[1]
        valid = (torch.arange(T, device=x.device)[None, :] < lens[:, None]).unsqueeze(-1)
        out = torch.cat([fwd, bwd], dim=-1) * valid
        if total_length > T:
            out = nn.functional.pad(out, (0, 0, 0, total_length - T))
        last = (lens - 1).clamp(min=0)[:, None, None].expand(-1, 1, fwd.shape[-1])
        final = torch.cat([fwd.gather(1, last).squeeze(1), bwd[:, 0]], dim=-1)
        return out, final


    def _run_one(self, x, total_length):
        """:meth:`_run` of one sequence without padding (a request's instruction, a map's
        triplets): reversing it within its length is flipping it, every step is valid and its
        last is the forward direction's final state, so the same values without the index
        tensors a padded batch needs."""
        fwd, _ = self.forward_gru(x)
        bwd, _ = self.backward_gru(x.flip(1))
        bwd = bwd.flip(1)
        out = torch.cat([fwd, bwd], dim=-1)
        if total_length > x.shape[1]:
            out = nn.functional.pad(out, (0, 0, 0, total_length - x.shape[1]))
        return out, torch.cat([fwd[:, -1], bwd[:, 0]], dim=-1)


class InstructionEncoder(nn.Module):
    """GloVe -> Bi-GRU. Words GloVe knows keep their vectors (frozen by default, so the model
    generalises to phrasings seen with other words); words it lacks get trained vectors.

    ``n_trained``: only the first n words came from the training instructions (Config.vocab =
    "glove" appends every other GloVe word, all of which have vectors), so only they need a
    trainable row for the case GloVe lacks them."""

    glove: torch.Tensor     # a buffer (frozen) or a parameter
    found: torch.Tensor     # a buffer

    def __init__(self, glove: torch.Tensor, found: torch.Tensor, hidden: int, dropout: float,
                 freeze_glove: bool = True, n_trained: int = 0):
        super().__init__()
        vocab, dim = glove.shape
        if freeze_glove:
            self.register_buffer("glove", glove.clone())
        else:
            self.glove = nn.Parameter(glove.clone())
        self.register_buffer("found", found.clone().bool().unsqueeze(1))
        self.oov = nn.Parameter(torch.randn(n_trained or vocab, dim) * 0.1)
        self.dropout = Dropout(dropout)
        self.gru = BiGRU(dim, hidden)

    def embed(self, words: torch.Tensor) -> torch.Tensor:
        """(B, T) ids -> (B, T, dim): the GloVe vector where there is one, else the trained one.
        Looked up per token, so a 400k-word vocabulary costs nothing per step."""
        f = nn.functional
        glove = f.embedding(words, self.glove)
        oov = f.embedding(words.clamp(max=self.oov.shape[0] - 1), self.oov)
        return torch.where(f.embedding(words, self.found), glove, oov)

    def forward(self, words, lens, extra=None):
        """``extra``: (B, T, dim) added to the word vectors (Config.names), or None."""
        x = self.embed(words)
        return self.gru(self.dropout(x if extra is None else x + extra), lens)


PARTS_CHUNK = 8192    # triplets whose part embeddings are looked up together when translating
# Translating a map of more triplets than this, the graph Bi-GRU runs a chunk of this many at a
# time (BiGRU.run_long); smaller maps, every map of the dataset among them, run whole.
RECURRENCE_CHUNK = 8192


class GraphEncoder(nn.Module):
    """Triplets -> Bi-GRU. The paper one-hot encodes (node, behavior, node); a linear layer on a
    one-hot vector is an embedding lookup, so we look up node and behavior embeddings and
    concatenate them (the same function, without multiplying by mostly-zero vectors). A compound
    node's parts are summed (a multi-hot vector times the same matrix). A real graph's landmark
    attributes are added as the mean of their embeddings."""

    def __init__(self, n_nodes: int, n_behaviors: int, n_attributes: int, hidden: int,
                 dropout: float):
        super().__init__()
        self.node = nn.Embedding(n_nodes, hidden, padding_idx=0)
        self.behavior = nn.Embedding(n_behaviors, hidden, padding_idx=0)
        self.attribute = nn.Embedding(max(n_attributes, 1), 3 * hidden, padding_idx=0)
        self.dropout = Dropout(dropout)
        self.gru = BiGRU(3 * hidden, hidden)

    def forward(self, triplets, lens, attributes, node_parts=None, chunk: int | None = None):
        """Encodings (G, M, 2h), zero at padding, and final states (G, 2h). Translating (no
        gradients) a batch of more than ``chunk`` (RECURRENCE_CHUNK) triplets a map, each map
        is encoded alone, a chunk of triplets at a time, so its memory is its outputs' and a
        chunk's."""
        M, chunk = triplets.shape[1], chunk or RECURRENCE_CHUNK
        if torch.is_grad_enabled() or M <= chunk:
            return self.gru(self.dropout(self.inputs(triplets, attributes, node_parts)), lens)
        hid = self.gru.forward_gru.hidden_size
        out = self.node.weight.new_zeros(triplets.shape[0], M, 2 * hid)
        finals = []
        for g, length in enumerate(lens.tolist()):
            def write(i, j, rows, g=g):
                out[g, i:j] = rows
            finals.append(self.run_long(triplets[g:g + 1], attributes[g:g + 1],
                                        None if node_parts is None else node_parts[g:g + 1],
                                        length, write, chunk))
        return out, torch.cat(finals)

    def run_long(self, triplets, attributes, node_parts, length: int, emit,
                 chunk: int | None = None) -> torch.Tensor:
        """One map's encoding (a batch of one: triplets (1, M, 3), ...) a chunk of triplets
        at a time: ``emit(i, j, rows)`` with the encodings (j - i, 2h) of triplets i..j-1, in
        order; returns the final states (1, 2h) (see BiGRU.run_long)."""
        def inputs(i, j):
            return self.dropout(self.inputs(triplets[:, i:j], attributes[:, i:j],
                                            None if node_parts is None else node_parts[:, i:j]))
        return self.gru.run_long(inputs, length, chunk or RECURRENCE_CHUNK, emit)

    def inputs(self, triplets, attributes, node_parts=None):
        """The recurrence's input of each triplet, (G, M, 3h): its nodes' and behavior's
        embeddings side by side, a compound node's parts and the landmarks added."""
        src, dst = self.node(triplets[..., 0]), self.node(triplets[..., 2])
        if node_parts is not None and node_parts.shape[-1]:
            # A compound node (a corridor position) is the sum of its parts' embeddings: its
            # name, the places next to it and its heading (padding rows are zero).
            M = node_parts.shape[1]
            if torch.is_grad_enabled() or M <= PARTS_CHUNK:
                extra = self.node(node_parts).sum(-2)               # (G, M, 2, h)
            else:
                # Translating a big map, a slice of triplets at a time: the same sums, bit for
                # bit (each is its own W parts' reduction), without the (G, M, 2, W, h)
                # lookup whole, 4 KB a triplet (100,000 rooms: 2.5 GB). Training keeps the one
                # lookup, whose gradient accumulates in its own order.
                extra = torch.cat([self.node(node_parts[:, i:i + PARTS_CHUNK]).sum(-2)
                                   for i in range(0, M, PARTS_CHUNK)], dim=1)
            src, dst = src + extra[..., 0, :], dst + extra[..., 1, :]
            del extra
        x = torch.cat([src, self.behavior(triplets[..., 1]), dst], dim=-1)
        del src, dst        # 1 KB a triplet, not kept through the recurrence
        if attributes.shape[-1]:
            # only the few triplets that carry landmarks: embedding every (G, M, A) slot
            # moved a batch's whole padded width through memory (a fifth of batched
            # translation); the same mean, added where there is one
            n = (attributes > 0).sum(-1)                           # (G, M)
            g, j = torch.nonzero(n, as_tuple=True)
            if len(g):
                a = self.attribute(attributes[g, j]).sum(-2) / n[g, j, None]
                x = x.index_put((g, j), a.to(x.dtype), accumulate=True)
        return x
