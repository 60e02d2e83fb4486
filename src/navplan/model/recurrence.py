"""Hand-written backward passes for the two recurrences of a training step: a GRU layer over
variable-length sequences, and the decoder's GRU + attention loop (teacher forced).

Why: autograd records a dozen small nodes per time step of a recurrence, and its backward
computes every weight gradient and every context gradient once per step, accumulating
(B, M, h)-sized tensors. Here each recurrence is one autograd node whose backward walks the
steps in reverse doing only what is truly sequential (the state's gradient), and computes the
weight and context gradients afterwards as one large matrix product over all steps. The math
is the one of ``nn.GRU`` / ``nn.GRUCell`` (r, z, n gates, PyTorch's bias convention) and of the
decoder's dot-product attention; ``tests/test_speed_levers.py`` checks values and gradients
against the autograd formulation they replace.

Both functions run the forward pass with autograd off (inside ``autograd.Function.forward``),
so they are also cheaper to run forward.
"""
from __future__ import annotations

import torch


def active_counts(sorted_lens: list[int], steps: int) -> list[int]:
    """For lengths sorted in descending order: how many sequences are still running at each
    time step (a prefix of the batch, as in a packed sequence)."""
    counts, n = [], len(sorted_lens)
    for t in range(steps):
        while n and sorted_lens[n - 1] <= t:
            n -= 1
        counts.append(n)
    return counts


def _gru_gates(gi, gh, hp, rz_out, n_out, h_out):
    """One GRU cell from its input and hidden projections (biases included), writing the
    gates the backward pass needs and the new state straight into the caller's buffers (no
    per-step copies): r, z -> rz_out, n -> n_out, h' = (1 - z) n + z h -> h_out."""
    hid = n_out.shape[-1]
    torch.sigmoid(gi[:, :2 * hid] + gh[:, :2 * hid], out=rz_out)
    torch.tanh(torch.addcmul(gi[:, 2 * hid:], rz_out[:, :hid], gh[:, 2 * hid:]), out=n_out)
    torch.lerp(n_out, hp, rz_out[:, hid:], out=h_out)
    return h_out


def _gru_gates_backward(dh, rz, n, ghn, hp, dgh_out, dan_out):
    """Gradients of the gate pre-activations, written into the caller's buffers: the hidden
    side (r, z, n parts) -> dgh_out; the input side's n part -> dan_out (its r and z parts are
    the hidden side's). Returns the part of the previous state's gradient that does not go
    through W_hh."""
    hid = n.shape[-1]
    r, z = rz[:, :hid], rz[:, hid:]
    one_minus_z = 1 - z
    da_n = torch.mul(dh * one_minus_z, 1 - n * n, out=dan_out)
    torch.mul(dh * (hp - n), z * one_minus_z, out=dgh_out[:, hid:2 * hid])
    torch.mul(da_n * ghn, r * (1 - r), out=dgh_out[:, :hid])
    torch.mul(da_n, r, out=dgh_out[:, 2 * hid:])
    return dh * z


class GRULayer(torch.autograd.Function):
    """One direction of a GRU layer over a batch sorted by length, longest first.

    ``gi`` (B, T, 3h) is the input projection x W_ih^T + b_ih of every step (one matrix product,
    left to autograd); ``counts[t]`` sequences are running at step t (a prefix of the batch);
    ``reverse`` runs each sequence from its last valid step to its first; ``lens`` (B,) are
    the lengths (counts in another form). Returns the outputs
    (B, T, h), zero at padding, and each sequence's final state (B, h). Padding is never
    computed, so it cannot influence anything.

    The state before step t is the output of the step before (the sequences running at t
    ran then too; in reverse, a sequence starting at t reads the zero padding after it), so
    the outputs double as the saved states."""

    @staticmethod
    def forward(ctx, gi, w_hh, b_hh, counts, reverse, lens):
        B, T, three_h = gi.shape
        hid = three_h // 3
        # one zero step beyond each end: the "previous output" of a sequence's first step
        out = gi.new_zeros(B, T + 2, hid)
        RZ, N, GH = (gi.new_zeros(B, T, 2 * hid), gi.new_zeros(B, T, hid),
                     gi.new_zeros(B, T, three_h))
        w_t = w_hh.t()
        prev = 1 if reverse else -1
        for t in (reversed(range(T)) if reverse else range(T)):
            n_t = counts[t]
            hp = out[:n_t, t + 1 + prev]
            gh = torch.addmm(b_hh, hp, w_t, out=GH[:n_t, t])
            _gru_gates(gi[:n_t, t], gh, hp, RZ[:n_t, t], N[:n_t, t], out[:n_t, t + 1])
        out = out[:, 1:T + 1]
        if reverse:
            final = out[:, 0]
        else:  # each sequence's state after its last step
            final = out.gather(1, (lens - 1).clamp(min=0)[:, None, None].expand(-1, 1, hid))
            final = final.squeeze(1)
        ctx.save_for_backward(w_hh, RZ, N, GH, out)
        ctx.counts, ctx.reverse = counts, reverse
        return out.clone(), final.clone()   # (copies: outputs are not views of saved state)

    @staticmethod
    def backward(ctx, d_out, d_final):
        w_hh, RZ, N, GH, out = ctx.saved_tensors
        B, T, hid = N.shape
        zero = N.new_zeros(B, 1, hid)
        # the state before each step: the output next to it (zeros where a sequence starts)
        HP = torch.cat([out[:, 1:], zero] if ctx.reverse else [zero, out[:, :-1]], dim=1)
        # A sequence's final state is its state after its last step: that gradient enters
        # there and is carried, untouched, by the rows that are not running yet.
        dh = d_final.clone() if d_final is not None else N.new_zeros(B, hid)
        if d_out is None:
            d_out = N.new_zeros(B, T, hid)
        DGH, DAN = N.new_zeros(B, T, 3 * hid), N.new_zeros(B, T, hid)
        counts = ctx.counts
        for t in (range(T) if ctx.reverse else reversed(range(T))):
            n_t = counts[t]
            g = dh[:n_t] + d_out[:n_t, t]
            dh_direct = _gru_gates_backward(g, RZ[:n_t, t], N[:n_t, t], GH[:n_t, t, 2 * hid:],
                                            HP[:n_t, t], DGH[:n_t, t], DAN[:n_t, t])
            torch.addmm(dh_direct, DGH[:n_t, t], w_hh, out=dh[:n_t])
        # the weight gradients of every step at once (padding rows of DGH are zero)
        flat = DGH.reshape(-1, 3 * hid)
        d_w_hh = flat.t() @ HP.reshape(-1, hid)
        d_b_hh = flat.sum(0)
        DGI = torch.cat([DGH[..., :2 * hid], DAN], dim=-1)
        return DGI, d_w_hh, d_b_hh, None, None, None


def gru_layer(x, lens_sorted: list[int], gru: torch.nn.GRU, reverse: bool, bf16: bool = False):
    """:class:`GRULayer` with ``gru``'s weights on ``x`` (B, T, d) sorted by length, longest
    first; returns outputs (B, T, h) and final states (B, h). ``bf16``: the input projection
    (one large product, outside the recurrence) in bfloat16."""
    with torch.autocast(x.device.type, dtype=torch.bfloat16, enabled=bf16):
        # (nn.GRU's per-layer weights are attributes torch's stubs do not declare)
        gi = torch.nn.functional.linear(x, gru.weight_ih_l0, gru.bias_ih_l0  # type: ignore[arg-type]
                                        ).float()
    counts = active_counts(lens_sorted, x.shape[1])
    lens = torch.tensor(lens_sorted, device=x.device)
    return GRULayer.apply(gi, gru.weight_hh_l0, gru.bias_hh_l0, counts, reverse, lens)


class AttentiveGRU(torch.autograd.Function):
    """The decoder's sequential part for L teacher-forced steps: the GRU cell on [x_t; read_{t-1}]
    (input feeding), then dot-product attention of W_a h_t over the context C.

    ``xproj`` (B, L, 3h): the gold inputs' share of the cell's input projection, bias b_ih
    included; ``w_read`` (3h, h): the previous read's share of W_ih. Returns the states H and
    the reads R, each (B, L, h); everything after them (combine, output layer) has no
    recurrence and is left to autograd over all steps at once."""

    @staticmethod
    def forward(ctx, xproj, h, read, context, context_mask, w_read, w_hh, b_hh, w_attn):
        B, L, three_h = xproj.shape
        hid = three_h // 3
        M = context.shape[1]
        masked = ~context_mask
        H = xproj.new_empty(B, L + 1, hid)        # H[:, t]: state before step t
        R = xproj.new_empty(B, L + 1, hid)        # R[:, t]: read fed into step t
        H[:, 0], R[:, 0] = h, read
        RZ, N, GH = (xproj.new_empty(B, L, 2 * hid), xproj.new_empty(B, L, hid),
                     xproj.new_empty(B, L, three_h))
        W, Q = xproj.new_empty(B, L, M), xproj.new_empty(B, L, hid)
        w_read_t, w_hh_t, w_attn_t = w_read.t(), w_hh.t(), w_attn.t()
        # Both layouts of C, so that every per-step product is a row vector times a matrix
        # whose rows are contiguous: (1, h) @ (h, M) and (1, M) @ (M, h). The matrix-times-
        # column form, (M, h) @ (h, 1), ran ~5x slower on this CPU (one thread).
        context_t = context.transpose(1, 2).contiguous()                     # (B, h, M)
        for t in range(L):
            gi = torch.addmm(xproj[:, t], R[:, t], w_read_t)
            gh = torch.addmm(b_hh, H[:, t], w_hh_t, out=GH[:, t])
            h = _gru_gates(gi, gh, H[:, t], RZ[:, t], N[:, t], H[:, t + 1])
            q = torch.mm(h, w_attn_t, out=Q[:, t])
            scores = torch.bmm(q.unsqueeze(1), context_t).squeeze(1).masked_fill_(
                masked, float("-inf"))
            weights = torch.softmax(scores, dim=-1)
            W[:, t] = weights
            R[:, t + 1] = torch.bmm(weights.unsqueeze(1), context).squeeze(1)
        ctx.save_for_backward(context, context_t, w_read, w_hh, w_attn, H, R, RZ, N, GH, W, Q)
        return H[:, 1:].clone(), R[:, 1:].clone()   # (copies: outputs are not views)

    @staticmethod
    def backward(ctx, dH, dR):
        context, context_t, w_read, w_hh, w_attn, H, R, RZ, N, GH, W, Q = ctx.saved_tensors
        B, L, hid = N.shape
        zeros = N.new_zeros(B, L, hid)
        dH = zeros if dH is None else dH
        dR = zeros if dR is None else dR
        dh, dread_next = N.new_zeros(B, hid), N.new_zeros(B, hid)
        DGH, DAN = N.new_empty(B, L, 3 * hid), N.new_empty(B, L, hid)
        DS, DREAD, DQ = N.new_empty(B, L, W.shape[-1]), N.new_empty(B, L, hid), N.new_empty(B, L, hid)
        for t in reversed(range(L)):
            dread = torch.add(dR[:, t], dread_next, out=DREAD[:, t])
            w = W[:, t]
            dw = torch.bmm(dread.unsqueeze(1), context_t).squeeze(1)            # (B, M)
            ds = torch.mul(w, dw - (w * dw).sum(-1, keepdim=True), out=DS[:, t])  # softmax'
            dq = torch.bmm(ds.unsqueeze(1), context).squeeze(1)                 # (B, h)
            DQ[:, t] = dq
            g = torch.addmm(dH[:, t] + dh, dq, w_attn)
            dh_direct = _gru_gates_backward(g, RZ[:, t], N[:, t], GH[:, t, 2 * hid:], H[:, t],
                                            DGH[:, t], DAN[:, t])
            dh = torch.addmm(dh_direct, DGH[:, t], w_hh)
            # the read's share of W_ih sees the input-side gradient: r, z parts as DGH's
            dread_next = torch.addmm(DAN[:, t] @ w_read[2 * hid:], DGH[:, t, :2 * hid],
                                     w_read[:2 * hid])
        # every step's contribution to the context and weight gradients at once
        d_context = (torch.bmm(W.transpose(1, 2), DREAD) + torch.bmm(DS.transpose(1, 2), Q))
        DGI = torch.cat([DGH[..., :2 * hid], DAN], dim=-1)
        flat_gi, flat_gh = DGI.reshape(-1, 3 * hid), DGH.reshape(-1, 3 * hid)
        d_w_read = flat_gi.t() @ R[:, :L].reshape(-1, hid)
        d_w_hh = flat_gh.t() @ H[:, :L].reshape(-1, hid)
        d_b_hh = flat_gh.sum(0)
        d_w_attn = DQ.reshape(-1, hid).t() @ H[:, 1:].reshape(-1, hid)
        return DGI, dh, dread_next, d_context, None, d_w_read, d_w_hh, d_b_hh, d_w_attn
