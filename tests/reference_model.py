"""The model written the straightforward way: the formulation the package's fused model
replaced, kept here to check that the fused one computes the same function (values and
gradients, tests/test_speed_levers.py).

- the Bi-GRUs: torch's own nn.GRU over packed sequences (the package: recurrence.py's GRU
  layer, a hand-written backward, when training; nn.GRU over length chunks otherwise);
- the decoder: ``Decoder.step`` in a loop under autograd (the package: one AttentiveGRU node);
- the fusions and the FC layer: indexing per example, the mask and the scale applied to the
  scores, every triplet's name row added to it, the output projection after the read (the
  package: ``index_select``, the mask inside ``baddbmm``, per-map queries, the name rows
  added sparsely, the projection folded and moved inside the read, the fusion in length
  chunks).

``reference_formulation(model)`` runs a Translator (or any module holding these parts) this
way while it is open.
"""
from __future__ import annotations

import contextlib
import math
from functools import partial

import torch
from torch import nn
from torch.nn.utils.rnn import pack_padded_sequence, pad_packed_sequence

from navplan.model.decoder import Decoder, step_loop
from navplan.model.encoders import BiGRU, reverse_padded
from navplan.model.fusion import MultiHeadFusion, SoftAttention
from navplan.model.layers import bf16_autocast


def name_rows(extra, weight: torch.Tensor | None = None) -> torch.Tensor:
    """``extra`` = (codes (B, M), table (K, dim)): each example's additions to its triplet
    encodings (Config.names), (B, M, dim), times ``weight`` (dim, out) where given."""
    codes, table = extra
    rows = nn.functional.embedding(codes, table)
    return rows if weight is None else rows @ weight


def bigru(gru: BiGRU, x: torch.Tensor, lens: torch.Tensor, chunk: int = 64):
    """BiGRU.forward as nn.GRU over packed sequences: outputs (B, T, 2h), zero at padding, and
    both directions' final states (B, 2h)."""
    T = x.shape[1]

    def run(module, inputs):
        packed = pack_padded_sequence(inputs, lens.cpu(), batch_first=True,
                                      enforce_sorted=False)
        out, final = module(packed)
        return pad_packed_sequence(out, batch_first=True, total_length=T)[0], final[0]
    fwd, fwd_final = run(gru.forward_gru, x)
    bwd, bwd_final = run(gru.backward_gru, reverse_padded(x, lens))
    return (torch.cat([fwd, reverse_padded(bwd, lens)], dim=-1),
            torch.cat([fwd_final, bwd_final], dim=-1))


def soft_attention(fusion: SoftAttention, graph_maps, graph_of, instruction, instruction_mask,
                   project=None, extra=None):
    graph = graph_maps[graph_of] if extra is None else graph_maps[graph_of] + name_rows(extra)
    if fusion.bilinear is not None:
        graph = graph @ fusion.bilinear.weight.t()
    scores = torch.bmm(graph, instruction.transpose(1, 2))
    scores = scores.masked_fill(~instruction_mask.unsqueeze(1), float("-inf"))
    weights = torch.softmax(scores, dim=-1, dtype=torch.float32)
    read = fusion.read_dropout(torch.bmm(weights, instruction))
    return (read if project is None else project(read)), weights.unsqueeze(1)


def multihead(fusion: MultiHeadFusion, graph_maps, graph_of, instruction, instruction_mask,
              project=None, extra=None, queries=None):
    k, v = fusion.key_value(instruction).chunk(2, dim=-1)
    k, v = fusion._split(k), fusion._split(v)                            # (B, H, T, d)
    g = graph_maps[graph_of] if extra is None else graph_maps[graph_of] + name_rows(extra)
    q = fusion._split(fusion.query(g))
    scores = q @ k.transpose(-1, -2) / math.sqrt(fusion.head_dim)        # (B, H, M, T)
    scores = scores.masked_fill(~instruction_mask[:, None, None, :], float("-inf"))
    weights = torch.softmax(scores, dim=-1, dtype=torch.float32)
    read = fusion.dropout(weights) @ v                                   # (B, H, M, d)
    b, h, m, d = read.shape
    read = fusion.out(read.transpose(1, 2).reshape(b, m, h * d))
    return (read if project is None else project(read)), weights


def context(model, G_maps, graph_of, U, word_lens, word_mask, named=None, kept=None):
    """Translator._context: the whole batch's fusion at once, then the FC layer on
    [G; read] with every triplet's name row."""
    with bf16_autocast(model.config.bf16 and model.training and torch.is_grad_enabled(), U):
        reduced_read, weights = model.fusion(G_maps, graph_of, U, word_mask,
                                             project=model.reduce_read, extra=named)
        fused = model.reduce_graph(G_maps)[graph_of] + reduced_read
        if named is not None:
            fused = fused + name_rows(named, model.reduce_graph.weight.t())
        return (torch.relu(fused) if model.config.context_activation == "relu"
                else torch.tanh(fused)).float(), weights


@contextlib.contextmanager
def reference_formulation(model: nn.Module):
    """``model`` (a Translator, or one of its parts) computing the reference way inside."""
    swapped = []

    def swap(module, name, fn):
        setattr(module, name, partial(fn, module))
        swapped.append((module, name))
    for m in model.modules():
        if isinstance(m, BiGRU):
            swap(m, "forward", bigru)
        elif isinstance(m, SoftAttention):
            swap(m, "forward", soft_attention)
        elif isinstance(m, MultiHeadFusion):
            swap(m, "forward", multihead)
        elif isinstance(m, Decoder):
            swap(m, "forward", step_loop)
    if hasattr(model, "_context"):
        swap(model, "_context", context)
    try:
        yield model
    finally:
        for module, name in swapped:
            delattr(module, name)
