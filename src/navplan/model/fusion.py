"""Fusion layers: how each graph triplet reads the instruction.

This is the only part where Zang's baseline and the seed paper's model differ. Both take the
graph encoding per *map* (G, M, 2h) — queries that depend only on the map are computed once per
distinct map, not once per example — plus ``graph_of`` (B,) to pair examples with maps, and the
instruction encoding U (B, T, 2h). Both return what each triplet read, (B, M, 2h), and the
attention weights (B, heads, M, T) for analysis and pictures. The translator then concatenates
the graph encoding with the read and reduces it with the FC layer.
"""
from __future__ import annotations

import math

import torch
from torch import nn

from .layers import Dropout, WeightProducts


class SoftAttention(nn.Module):
    """Zang et al.: one soft attention from each triplet over the instruction words.

    ``bilinear`` (Config.attention_score = "bilinear", their code): the score is G W U^T with a
    learned W (dim x dim) and the read passes through dropout; otherwise the plain dot product
    G U^T (W = I) without dropout."""

    heads = 1

    def __init__(self, dim: int, bilinear: bool = False, dropout: float = 0.0):
        super().__init__()
        self.bilinear = nn.Linear(dim, dim, bias=False) if bilinear else None
        if self.bilinear is not None:   # TensorFlow's default initializer, as their code had
            nn.init.xavier_uniform_(self.bilinear.weight)
        self.read_dropout = Dropout(dropout if bilinear else 0.0)

    def forward(self, graph_maps, graph_of, instruction, instruction_mask, project=None,
                extra=None):
        """``extra``: see :func:`add_code_rows`."""
        w = self.bilinear.weight.t() if self.bilinear is not None else None
        if extra is not None:    # the codes' common row once per map, the rest sparsely
            graph_maps = graph_maps + extra[1][0]
        if w is not None:   # G W, once per map: (G W) U^T = G W U^T
            graph_maps = graph_maps @ w
        graph = torch.index_select(graph_maps, 0, graph_of)             # (B, M, 2h)
        if extra is not None:
            add_code_rows(graph, extra, w)
        scores = torch.baddbmm(mask_bias(instruction_mask, graph.dtype).unsqueeze(1), graph,
                               instruction.transpose(1, 2))              # (B, M, T)
        weights = torch.softmax(scores, dim=-1, dtype=torch.float32)  # (float32 under bf16, too)
        read = self.read_dropout(torch.bmm(weights, instruction))
        return (read if project is None else project(read)), weights.unsqueeze(1)


class MultiHeadFusion(nn.Module):
    """Cerda-Mardini et al.: multi-head attention (Vaswani et al. 2017) with the triplets as
    queries and the instruction words as keys and values, so that each head can fuse a
    different pattern between the two. Written out (rather than nn.MultiheadAttention) so the
    query projection runs per map and the per-head weights are at hand."""

    def __init__(self, dim: int, heads: int = 4, dropout: float = 0.0):
        super().__init__()
        if dim % heads:
            raise ValueError(f"{heads} heads do not divide the encoding size {dim}")
        self.heads, self.head_dim = heads, dim // heads
        self.query = nn.Linear(dim, dim)
        self.key_value = nn.Linear(dim, 2 * dim)
        self.out = nn.Linear(dim, dim)
        self.dropout = nn.Dropout(dropout) if dropout else nn.Identity()
        self.products = WeightProducts()   # the folded projections, once per model at inference

    def _split(self, x):                        # (N, L, dim) -> (N, heads, L, head_dim)
        n, l, _ = x.shape
        return x.view(n, l, self.heads, self.head_dim).transpose(1, 2)

    def map_queries(self, base):
        """The maps' queries (G, heads, M, head_dim), scaled: what every example on a map
        asks of its words (``base``: the maps' encodings, with the codes' common row added)."""
        return self._split(self.query(base)) / math.sqrt(self.head_dim)

    def forward(self, graph_maps, graph_of, instruction, instruction_mask, project=None,
                extra=None, queries=None):
        """``extra``: what each example adds to its triplets' encodings before they query, see
        :func:`add_code_rows`; ``queries``: :meth:`map_queries` of the maps where made already
        (a map the caller keeps them for). ``project``: an nn.Linear applied to the result. The output projection and it are
        two linear maps in a row, so they are folded into one matrix before touching the
        (B, M, ...) rows: P(W r + b) + c = (P W) r + (P b + c), the same function and
        gradients for a third of the work on the largest tensors of a training step; that
        matrix also moves inside the read (see below)."""
        k, v = self.key_value(instruction).chunk(2, dim=-1)
        k, v = self._split(k), self._split(v)                            # (B, H, T, d)
        # scaled once per map's queries, not per (example, triplet, word) score;
        # query(G + e) = query(G) + W_q e: the codes' common row e_0 once per map, the
        # rows that differ from it per example (a few of a map's triplets are named)
        if queries is None:
            base = graph_maps if extra is None else graph_maps + extra[1][0]
            queries = self.map_queries(base)
        q = torch.index_select(queries, 0, graph_of)                 # (B, H, M, d)
        if extra is not None:
            scaled = self.products.get(
                "scaled query", (self.query.weight,),
                lambda: self.query.weight.t() / math.sqrt(self.head_dim))
            add_code_rows(q, extra, scaled, heads=self.heads)
        B, H, M, d = q.shape
        bias = mask_bias(instruction_mask, q.dtype).repeat_interleave(H, 0).unsqueeze(1)
        scores = torch.baddbmm(bias, q.reshape(B * H, M, d),
                               k.reshape(B * H, -1, d).transpose(1, 2)).view(B, H, M, -1)
        weights = torch.softmax(scores, dim=-1, dtype=torch.float32)  # (float32 under bf16, too)
        out_w, out_b = self.out.weight, self.out.bias
        if project is not None:
            out_w, out_b = self.products.get(
                "folded output", (project.weight, out_w, out_b) + (
                    () if project.bias is None else (project.bias,)),
                lambda: (project.weight @ out_w, project.weight @ out_b
                         + (project.bias if project.bias is not None else 0)))
        # Project the values before reading them: sum_h W_h (a_h V_h) = sum_h a_h (V_h W_h^T),
        # i.e. one (M x H*T) @ (H*T x out) product per example. Per (example, triplet) that
        # is H*T*out multiply-adds instead of H*T*d + dim*out: less wherever an
        # instruction is shorter than dim*out / (H*(out - d)) tokens (128 at the paper's
        # sizes; the values are projected per word, not per triplet).
        B, H, M, T = weights.shape
        vp = v @ out_w.view(out_w.shape[0], H, self.head_dim).permute(1, 2, 0)  # (B,H,T,o)
        a = self.dropout(weights).to(vp.dtype).transpose(1, 2).reshape(B, M, H * T)
        return torch.baddbmm(out_b, a, vp.reshape(B, H * T, -1)), weights


def add_code_rows(x: torch.Tensor, extra, weight: torch.Tensor | None = None,
                  heads: int | None = None) -> None:
    """Add to ``x`` (B, M, out), or (B, heads, M, out / heads) with ``heads``, what the rows of
    ``extra`` = (codes (B, M), table (K, dim): each example's additions to its triplet
    encodings, Config.names) add beyond the table's row 0, times ``weight`` where given: in
    place, at the (example, triplet) pairs whose code is not 0. With row 0 already added once
    per map, ``x`` is then what adding every triplet's row of the table (times ``weight``)
    would have made it, for the work of the few named triplets rather than every one."""
    codes, table = extra
    b, j = torch.nonzero(codes, as_tuple=True)
    if not len(b):
        return
    delta = table[codes[b, j]] - table[0]
    if weight is not None:
        delta = delta @ weight
    if heads is None:
        x[b, j] += delta.to(x.dtype)
    else:
        x[b, :, j] += delta.to(x.dtype).view(len(b), heads, -1)


def mask_bias(mask: torch.Tensor, dtype=torch.float32) -> torch.Tensor:
    """(B, T) bool mask -> additive bias, 0 where True and -inf where False. Added by the score
    matrix product itself (baddbmm), it masks without another pass over the (B, ..., M, T)
    scores; index_select's backward (index_add) is also far cheaper than advanced indexing's
    (index_put with accumulation) on CPU."""
    return torch.zeros(mask.shape, dtype=dtype, device=mask.device).masked_fill_(
        ~mask, float("-inf"))


def make_fusion(model: str, dim: int, heads: int, dropout: float,
                attention_score: str = "dot") -> nn.Module:
    if model == "baseline":
        return SoftAttention(dim, bilinear=attention_score == "bilinear", dropout=dropout)
    if model == "multihead":
        # No dropout on the attention weights (nn.MultiheadAttention's default); the paper's
        # dropout 0.5 applies to the encoders' inputs and the fused representation.
        return MultiHeadFusion(dim, heads, dropout=0.0)
    raise ValueError(f"unknown model {model!r} (baseline or multihead)")
