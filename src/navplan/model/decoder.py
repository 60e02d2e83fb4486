"""GRU decoders: each starts from the start node, attends the context C at every step and emits
a behavior or <eos>.

- :class:`Decoder` (Config.decoder = "luong", ours): Luong attention with input feeding.
- :class:`ZangDecoder` ("zang"): Zang et al.'s code, TensorFlow's AttentionWrapper around a GRU
  cell with Bahdanau (additive) attention.

Both have the same interface: ``prepare(context, decoding)`` once per plan (what every step
reuses), ``step(x, state, context, context_mask, prepared)``, ``forward`` (teacher forcing,
or scheduled sampling where ``sample`` is given) and ``embed(ids)`` for behaviors.
"""
from __future__ import annotations

import torch
from torch import nn

from torch.nn import functional as F

from .layers import Dropout, WeightProducts, bf16_autocast
from .recurrence import AttentiveGRU

_PAD = torch.zeros(1, dtype=torch.long)    # <pad>'s id, never a prediction


class Decoder(nn.Module):
    def __init__(self, n_behaviors: int, hidden: int, dropout: float):
        super().__init__()
        self.behavior = nn.Embedding(n_behaviors, hidden, padding_idx=0)
        self.cell = nn.GRUCell(2 * hidden, hidden)
        self.attn = nn.Linear(hidden, hidden, bias=False)
        self.combine = nn.Linear(2 * hidden, hidden)
        self.out = nn.Linear(hidden, n_behaviors)
        self.dropout = Dropout(dropout)
        self.bf16 = False   # Config.bf16: combine and output layers in bfloat16 when training
        self.products = WeightProducts()    # the decode step's output bias, once per model
        self._padding = None    # (a decode's context mask, where its scores are filled)

    def embed(self, ids):
        return self.behavior(ids)

    def prepare(self, context, decoding: bool):
        """Decoding: C transposed and contiguous (B, h, M), so the attention runs as row-vector
        products (see recurrence.py); training: None (broadcast products, see step)."""
        return context.transpose(1, 2).contiguous() if decoding else None

    def step(self, x, state, context, context_mask, context_t=None):
        """One step. ``x`` (B, h) input embedding; ``state`` = (hidden, previous read) each (B, h).
        Returns logits (B, n_behaviors), the new state and the attention over C (B, M).
        ``context_t``: what :meth:`prepare` made. Decoding, ``context`` may hold one row per
        example for ``B`` a multiple of its examples: each example's rows, in a row, share its
        context (decode/candidates.py), one product per example instead of a copy per row."""
        h, prev_read = state
        if context_t is not None and not self.training:
            return self._decoding_step(x, h, prev_read, context, context_mask, context_t)
        h = self.cell(torch.cat([x, prev_read], dim=-1), h)
        if context_t is not None:
            n = context.shape[0]            # (n, B / n, h) queries: B / n rows an example
            scores = torch.bmm(self.attn(h).view(n, -1, h.shape[-1]), context_t)
            scores = scores.masked_fill(~context_mask.unsqueeze(1), float("-inf"))
            weights = torch.softmax(scores, dim=-1)
            read = torch.bmm(weights, context).view(h.shape)
            weights = weights.view(h.shape[0], -1)
        else:
            # Broadcast multiply-and-sum rather than bmm: with a length-1 dimension bmm's
            # backward was the slowest op of a training step on CPU.
            scores = (context * self.attn(h).unsqueeze(1)).sum(-1)              # (B, M)
            scores = scores.masked_fill(~context_mask, float("-inf"))
            weights = torch.softmax(scores, dim=-1)
            read = (weights.unsqueeze(-1) * context).sum(1)                     # (B, h)
        combined = torch.tanh(self.combine(torch.cat([h, read], dim=-1)))
        logits = self.out(self.dropout(combined))
        logits[:, 0] = float("-inf")  # <pad> is never a prediction
        return logits, (h, read), weights

    def _decoding_step(self, x, h, prev_read, context, context_mask, context_t):
        """:meth:`step` as a decode loop runs it (eval mode, C transposed): the same kernels
        on the same operands, called without the modules' call machinery, and <pad>'s -inf
        carried by the output bias (-inf + a finite logit is -inf; every other logit is its
        own sum, so the logits are those of the written-out step, bit for bit). A decode
        makes ~15 steps an answer, each a dozen small operations whose own cost is most of
        their time."""
        cell = self.cell
        h = torch.gru_cell(torch.cat([x, prev_read], dim=-1), h, cell.weight_ih,
                           cell.weight_hh, cell.bias_ih, cell.bias_hh)
        n = context.shape[0]                # (n, B / n, h) queries: B / n rows an example
        scores = torch.bmm(F.linear(h, self.attn.weight).view(n, -1, h.shape[-1]), context_t)
        # the padding to fill, made once a decode (its mask is the same tensor every step);
        # none where nothing is padded (one example), so nothing to fill
        fill = self._padding
        if fill is None or fill[0] is not context_mask:
            fill = self._padding = (context_mask, None if bool(context_mask.all())
                                    else ~context_mask.unsqueeze(1))
        if fill[1] is not None:
            scores = scores.masked_fill(fill[1], float("-inf"))
        weights = torch.softmax(scores, dim=-1)
        read = torch.bmm(weights, context).view(h.shape)
        combined = torch.tanh(F.linear(torch.cat([h, read], dim=-1), self.combine.weight,
                                       self.combine.bias))
        out_bias = self.products.get("pad-masked output bias", (self.out.bias,),
                                     lambda: self.out.bias.index_fill(
                                         0, _PAD.to(self.out.bias.device), float("-inf")))
        logits = F.linear(combined, self.out.weight, out_bias)
        return logits, (h, read), weights.view(h.shape[0], -1)

    def forward(self, x0, inputs, state, context, context_mask, sample=None):
        """Teacher-forced logits (B, L, n_behaviors): ``x0`` (B, h) is the first input, ``inputs``
        (B, L - 1, h) the embeddings of the gold behaviors fed at the later steps. ``sample``
        (scheduled sampling, see :func:`step_loop`) replaces some of them by the model's own.
        With gradients and no sampling (training), the recurrence runs as one AttentiveGRU
        node (recurrence.py) and the rest over all steps at once; otherwise step() in a loop."""
        if sample is not None or not torch.is_grad_enabled():
            return step_loop(self, x0, inputs, state, context, context_mask, sample)
        hid = x0.shape[-1]
        cell = self.cell
        # Only the state and the read are fed back (input feeding), so the gold inputs' share
        # of the cell's input projection, the combine layer and the output layer need no loop.
        xs = torch.cat([x0.unsqueeze(1), inputs], dim=1)                          # (B, L, h)
        xproj = nn.functional.linear(xs, cell.weight_ih[:, :hid], cell.bias_ih)
        H, R = AttentiveGRU.apply(xproj, state[0], state[1], context, context_mask,
                                  cell.weight_ih[:, hid:], cell.weight_hh, cell.bias_hh,
                                  self.attn.weight)
        with bf16_autocast(self.bf16, H):
            combined = torch.tanh(self.combine(torch.cat([H, R], dim=-1)))
            logits = self.out(self.dropout(combined)).float()
        # <pad> is never a prediction (out of place: a tensor hook on an in-place-modified
        # output crashed torch 2.13 in `bench train --profile`)
        return logits.index_fill(-1, torch.zeros(1, dtype=torch.long, device=logits.device),
                                 float("-inf"))


def step_loop(decoder, x0, inputs, state, context, context_mask, sample=None):
    """Logits (B, L, V) step by step. ``sample(t, logits) -> ids or None``: where it gives ids,
    the next input is their embedding in the rows it chose (scheduled sampling) instead of the
    gold one."""
    prepared = decoder.prepare(context, decoding=False)
    logits, x = [], x0
    for t in range(inputs.shape[1] + 1):
        step_logits, state, _ = decoder.step(x, state, context, context_mask, prepared)
        logits.append(step_logits)
        if t < inputs.shape[1]:
            x = inputs[:, t]
            if sample is not None:
                use, ids = sample(t, step_logits)
                if use is not None:
                    x = torch.where(use.unsqueeze(-1), decoder.embed(ids), x)
    return torch.stack(logits, dim=1)


class ZangDecoder(nn.Module):
    """Zang et al.'s decoder (their modules.py, RNNDecoder), written out in PyTorch.

    TensorFlow's AttentionWrapper around a GRU cell (hidden 128), Bahdanau attention over C
    with 128 units, attention layer size 128:

        cell input  = dropout([embedding of the previous token; previous attention vector])
        h_t         = GRU(cell input, h_{t-1})
        alpha_t     = softmax_M(v^T tanh(W_mem C + W_query h_t))      (masked to the graph)
        a_t         = W_attn [h_t; alpha_t C]        (no bias, no activation; fed back)
        logits_t    = W_out a_t                      (no bias)

    Token embeddings: one trainable matrix initialised to the identity over the behaviors and
    the nodes, shared by the start node (its first input) and the behaviors (the later ones).
    The first attention vector is zero (AttentionWrapper's zero state)."""

    def __init__(self, n_behaviors: int, n_nodes: int, hidden: int, dropout: float):
        super().__init__()
        self.n_behaviors = n_behaviors
        n_tokens = n_behaviors + n_nodes
        self.tokens = nn.Embedding(n_tokens, n_tokens)
        with torch.no_grad():
            self.tokens.weight.copy_(torch.eye(n_tokens))
        self.cell = nn.GRUCell(n_tokens + hidden, hidden)
        self.memory_layer = nn.Linear(hidden, hidden, bias=False)
        self.query_layer = nn.Linear(hidden, hidden, bias=False)
        self.score = nn.Linear(hidden, 1, bias=False)
        self.attention_layer = nn.Linear(2 * hidden, hidden, bias=False)
        self.out = nn.Linear(hidden, n_behaviors, bias=False)
        self.dropout = Dropout(dropout)
        self.bf16 = False   # (no bfloat16 path: this decoder is for fidelity, not speed)

    def embed(self, ids):
        return self.tokens(ids)

    def embed_node(self, node_ids):
        return self.tokens(node_ids + self.n_behaviors)

    def prepare(self, context, decoding: bool):
        return self.memory_layer(context)          # W_mem C (B, M, h): the same every step

    def step(self, x, state, context, context_mask, keys=None):
        h, prev_attention = state
        keys = self.memory_layer(context) if keys is None else keys
        h = self.cell(self.dropout(torch.cat([x, prev_attention], dim=-1)), h)
        scores = self.score(torch.tanh(keys + self.query_layer(h).unsqueeze(1))).squeeze(-1)
        weights = torch.softmax(scores.masked_fill(~context_mask, float("-inf")), dim=-1)
        read = torch.bmm(weights.unsqueeze(1), context).squeeze(1)
        attention = self.attention_layer(torch.cat([h, read], dim=-1))
        logits = self.out(attention)
        logits = logits.index_fill(-1, torch.zeros(1, dtype=torch.long, device=logits.device),
                                   float("-inf"))      # <pad> is never a prediction
        return logits, (h, attention), weights

    def forward(self, x0, inputs, state, context, context_mask, sample=None):
        return step_loop(self, x0, inputs, state, context, context_mask, sample)
