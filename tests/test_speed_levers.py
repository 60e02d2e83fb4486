"""The speed levers change how the model computes, not what: each is checked against the
straightforward formulation it replaced (the whole of it: tests/reference_model.py)."""
import pytest
import torch
from torch import nn
from torch.nn.utils.rnn import pack_padded_sequence, pad_packed_sequence

from navplan.core.cache import IdentityCache
from navplan.model.encoders import BiGRU, reverse_padded
from navplan.model.layers import Dropout
from reference_model import reference_formulation


def test_bigru_equals_packed_bidirectional_gru():
    torch.manual_seed(0)
    ours = BiGRU(5, 7)
    ref = nn.GRU(5, 7, batch_first=True, bidirectional=True)
    with torch.no_grad():  # the same weights: forward direction, then the reverse one
        for name in ("weight_ih", "weight_hh", "bias_ih", "bias_hh"):
            getattr(ref, f"{name}_l0").copy_(getattr(ours.forward_gru, f"{name}_l0"))
            getattr(ref, f"{name}_l0_reverse").copy_(getattr(ours.backward_gru, f"{name}_l0"))
    lens = torch.tensor([6, 1, 4, 6, 2])
    x = torch.randn(5, 6, 5)
    packed = pack_padded_sequence(x, lens, batch_first=True, enforce_sorted=False)
    ref_out, ref_h = ref(packed)
    ref_out, _ = pad_packed_sequence(ref_out, batch_first=True, total_length=6)
    for chunk in (64, 2):  # one piece, and chunked by length
        out, final = ours(x, lens, chunk=chunk)
        assert torch.allclose(out, ref_out, atol=1e-6)
        assert torch.allclose(final, torch.cat([ref_h[0], ref_h[1]], -1), atol=1e-6)


def test_reverse_padded_is_its_own_inverse_and_keeps_padding():
    x = torch.arange(12.).view(2, 6, 1)
    lens = torch.tensor([4, 6])
    r = reverse_padded(x, lens)
    assert r[0, :, 0].tolist() == [3, 2, 1, 0, 4, 5]
    assert torch.equal(reverse_padded(r, lens), x)


def test_rand_dropout_keeps_the_expectation_and_rate():
    torch.manual_seed(0)
    d = Dropout(0.5).train()
    y = d(torch.ones(200_000))
    assert abs(float((y == 0).float().mean()) - 0.5) < 0.01
    assert abs(float(y.mean()) - 1.0) < 0.02
    assert torch.equal(d.eval()(torch.ones(3)), torch.ones(3))


def test_folded_projection_equals_projecting_the_fusion_output():
    from navplan.model.fusion import MultiHeadFusion, SoftAttention
    torch.manual_seed(0)
    graph_maps, graph_of = torch.randn(2, 5, 8), torch.tensor([0, 1, 1])
    words = torch.randn(3, 4, 8)
    mask = torch.tensor([[1, 1, 1, 0], [1, 1, 1, 1], [1, 0, 0, 0]], dtype=torch.bool)
    project = nn.Linear(8, 3)
    for fusion in (MultiHeadFusion(8, 2), SoftAttention(8)):
        read, w = fusion(graph_maps, graph_of, words, mask)
        folded, w2 = fusion(graph_maps, graph_of, words, mask, project=project)
        assert torch.allclose(folded, project(read), atol=1e-6)
        assert torch.equal(w, w2)


def test_graph_cache_gives_the_same_encodings(tmp_path):
    """A service's per-map cache of graph encodings changes nothing, on a miss or a hit, even
    when the cached map is padded into a batch with a larger one, or when a cache of one map
    drops one of the batch's maps while storing the next."""
    from conftest import batch_of, build, write_glove
    glove = write_glove(tmp_path / "g.txt")
    for kind in ("baseline", "multihead"):
        ds, model = build(glove, kind)
        model.eval()
        cache = IdentityCache()
        with torch.inference_mode():
            for idx in ([0], [0, 1, 2, 3, 4, 5], [5]):
                batch = batch_of(ds, model, idx, with_targets=False)
                plain, cached = model.encode(batch), model.encode(batch, graph_cache=cache)
                assert torch.allclose(plain.context, cached.context, atol=1e-6)
        assert len(cache) == 2
        tiny = IdentityCache(maxsize=1)
        with torch.inference_mode():
            batch = batch_of(ds, model, [0, 1, 2, 3, 4, 5], with_targets=False)
            assert len(batch.graph_maps) == 2
            plain, cached = model.encode(batch), model.encode(batch, graph_cache=tiny)
            assert torch.allclose(plain.context, cached.context, atol=1e-6) and len(tiny) == 1


def _grads(module, inputs, out_fn):
    """Values of ``out_fn()`` and the gradients of a random projection of them with respect to
    the parameters of ``module`` and ``inputs``."""
    for p in module.parameters():
        p.grad = None
    for x in inputs:
        x.grad = None
    outs = out_fn()
    g = torch.Generator().manual_seed(5)
    loss = sum((o * torch.randn(o.shape, generator=g, dtype=o.dtype)).sum() for o in outs)
    loss.backward()
    return ([o.detach().clone() for o in outs],
            {n: p.grad.clone() for n, p in module.named_parameters() if p.grad is not None},
            [x.grad.clone() for x in inputs])


def _assert_same(a, b, atol=1e-5):
    (va, ga, ia), (vb, gb, ib) = a, b
    for x, y in zip(va, vb):
        assert torch.allclose(x, y, atol=atol), (x - y).abs().max()
    assert ga.keys() == gb.keys() and ga  # the fused path trains the same parameters
    for n in ga:
        assert torch.allclose(ga[n], gb[n], atol=atol), (n, (ga[n] - gb[n]).abs().max())
    for x, y in zip(ia, ib):
        assert torch.allclose(x, y, atol=atol), (x - y).abs().max()


def _reference_and_fused(module, inputs, out_fn):
    """:func:`_grads` of ``module`` the reference way (tests/reference_model.py), then as the
    package computes it."""
    with reference_formulation(module):
        reference = _grads(module, inputs, out_fn)
    return reference, _grads(module, inputs, out_fn)


def test_fused_bigru_equals_nn_gru_values_and_gradients():
    """GRULayer (hand-written backward, padding never computed) against nn.GRU on packed
    sequences: the outputs, final states and every gradient agree."""
    torch.manual_seed(0)
    gru = BiGRU(5, 7)
    lens = torch.tensor([6, 1, 4, 6, 2, 3])
    x = torch.randn(6, 8, 5, requires_grad=True)        # padded beyond the longest, too
    results = _reference_and_fused(gru, [x], lambda: gru(x, lens))
    _assert_same(*results)
    out = results[1][0][0]
    assert out.shape == (6, 8, 14) and torch.equal(out[1, 1:], torch.zeros(7, 14))


def test_fused_decoder_equals_the_step_loop_values_and_gradients():
    """Teacher forcing through AttentiveGRU + batched output layers against Decoder.step in a
    loop (dropout off, as it is the only random part): logits and all gradients agree."""
    from navplan.model.decoder import Decoder
    torch.manual_seed(0)
    dec = Decoder(6, 8, dropout=0.0).train()
    B, L, M = 3, 4, 5
    x0 = torch.randn(B, 8, requires_grad=True)
    inputs = torch.randn(B, L - 1, 8, requires_grad=True)
    h0 = torch.randn(B, 8, requires_grad=True)
    context = torch.randn(B, M, 8, requires_grad=True)
    mask = torch.tensor([[1, 1, 1, 0, 0], [1, 1, 1, 1, 1], [1, 0, 0, 0, 0]], dtype=torch.bool)

    def run():
        logits = dec(x0, inputs, (h0, torch.zeros(B, 8)), context, mask)
        return [logits.masked_fill(torch.isinf(logits), 0.0)]
    _assert_same(*_reference_and_fused(dec, [x0, inputs, h0, context], run))
    assert torch.isinf(dec(x0, inputs, (h0, torch.zeros(B, 8)), context, mask)[..., 0]).all()


@pytest.mark.parametrize("fusion_chunk", [64, 2])
def test_fused_model_trains_like_the_reference(tmp_path, monkeypatch, fusion_chunk):
    """The whole translator gives the reference formulation's loss and gradients (dropout 0),
    with its fusion over the whole batch and in length chunks (of two examples here)."""
    from conftest import batch_of, build, write_glove
    from navplan.model import translator
    monkeypatch.setattr(translator, "FUSION_CHUNK", fusion_chunk)
    glove = write_glove(tmp_path / "g.txt")
    for kind in ("baseline", "multihead"):
        ds, model = build(glove, kind, dropout=0.0)
        batch = batch_of(ds, model, [0, 1, 2, 3, 4, 5])
        model.train()
        _assert_same(*_reference_and_fused(model, [],
                                           lambda: [model(batch).clamp(min=-1e4)]))


def test_fusion_in_length_chunks_trains_like_the_whole_batch(tmp_path, monkeypatch):
    """In training the fusion runs in chunks of similar length, each padded to its own longest
    instruction: the same loss and gradients as the whole batch padded to its longest."""
    from conftest import batch_of, build, write_glove
    from navplan.model import translator
    glove = write_glove(tmp_path / "g.txt")
    for kind in ("baseline", "multihead"):
        ds, model = build(glove, kind, dropout=0.0)
        batch = batch_of(ds, model, [0, 1, 2, 3, 4, 5])
        lens = batch.word_lens.tolist()
        assert len(set(lens)) > 2 and max(lens) == batch.words.shape[1]
        results = []
        for chunk in (len(lens), 2):       # the whole batch; three chunks of two
            monkeypatch.setattr(translator, "FUSION_CHUNK", chunk)
            model.train()
            results.append(_grads(model, [], lambda: [model(batch).clamp(min=-1e4)]))
        _assert_same(*results)


def test_decoding_step_with_transposed_context_is_the_same():
    """At decoding, Translator.step keeps C transposed and attends with row-vector products."""
    from navplan.model.decoder import Decoder
    torch.manual_seed(0)
    dec = Decoder(6, 8, dropout=0.0).eval()
    x, h, read = torch.randn(3, 8), torch.randn(3, 8), torch.randn(3, 8)
    context = torch.randn(3, 5, 8)
    mask = torch.tensor([[1, 1, 1, 0, 0], [1, 1, 1, 1, 1], [1, 0, 0, 0, 0]], dtype=torch.bool)
    with torch.inference_mode():
        a = dec.step(x, (h, read), context, mask)
        b = dec.step(x, (h, read), context, mask, context.transpose(1, 2).contiguous())
    assert torch.allclose(a[0], b[0], atol=1e-6) and torch.allclose(a[1][1], b[1][1], atol=1e-6)
    assert torch.allclose(a[2], b[2], atol=1e-6)


def test_max_words_cuts_instructions_and_bf16_stays_close(tmp_path):
    """The near-exact switches: Config.max_words reads only the first N tokens (the same as
    feeding the cut instructions), and Config.bf16 gives a loss close to float32's."""
    from conftest import batch_of, build, write_glove
    glove = write_glove(tmp_path / "g.txt")
    ds, model = build(glove, "multihead")
    batch = batch_of(ds, model, [0, 1, 2, 3])
    n = int(batch.word_lens.min())
    model.eval()
    with torch.no_grad():
        cut = model.config.replace(max_words=n)
        plain = model.encode(batch).context
        model.config = cut
        a = model.encode(batch).context
        batch.words, batch.word_lens = batch.words[:, :n], batch.word_lens.clamp(max=n)
        model.config = cut.replace(max_words=0)
        b = model.encode(batch).context
    assert torch.allclose(a, b, atol=1e-6) and not torch.allclose(a, plain, atol=1e-3)

    losses = []
    for bf16 in (False, True):  # the same seed: the same weights
        ds, model = build(glove, "multihead", bf16=bf16)
        batch = batch_of(ds, model, [0, 1, 2, 3])
        logits = model.train()(batch)
        losses.append(float(nn.functional.cross_entropy(
            logits.reshape(-1, logits.shape[-1]), batch.targets.reshape(-1),
            ignore_index=0).detach()))
    assert abs(losses[0] - losses[1]) < 0.02 * abs(losses[0]), losses


def test_landmark_attributes_embedded_where_there_are_some_equal_the_dense_mean():
    """GraphEncoder adds the mean of a triplet's attribute embeddings only at the triplets
    that carry some: the same values (and gradients) as embedding every padded slot."""
    from navplan.model.encoders import GraphEncoder
    torch.manual_seed(0)
    enc = GraphEncoder(12, 6, 5, 8, 0.0)
    triplets = torch.randint(1, 6, (3, 7, 3))
    attributes = torch.zeros(3, 7, 2, dtype=torch.long)
    attributes[0, 1] = torch.tensor([2, 0])
    attributes[2, 4] = torch.tensor([3, 4])
    lens = torch.tensor([7, 5, 6])
    got = enc(triplets, lens, attributes)[0]
    # the dense formulation it replaced, on the same module
    x = torch.cat([enc.node(triplets[..., 0]), enc.behavior(triplets[..., 1]),
                   enc.node(triplets[..., 2])], dim=-1)
    n = (attributes > 0).sum(-1, keepdim=True).clamp(min=1)
    want = enc.gru(x + enc.attribute(attributes).sum(-2) / n, lens)[0]
    assert torch.allclose(got, want, atol=1e-6)
    got.sum().backward()
    grad = enc.attribute.weight.grad.clone()
    enc.zero_grad()
    want.sum().backward()
    assert torch.allclose(grad, enc.attribute.weight.grad, atol=1e-6)


def test_a_decoders_location_read_from_the_rows_a_walk_leaves_equals_the_dense_product(glove):
    """embed_behaviors with SparseWeights (a decoder's step) is the dense weights' product."""
    from conftest import location_read_case
    from navplan.data.location import SparseWeights, sparse_weights_at, weights_at
    model, m, frontiers = location_read_case(glove)
    walks = [(m, f) for f in frontiers]
    h = model.config.hidden

    class Mem:
        context = torch.randn(3, 6, h)
        location_rows = None
    ids = torch.tensor([3, 4, 5])
    with torch.no_grad():
        sparse = model.embed_behaviors(ids, None, sparse_weights_at(walks), Mem())
        dense_mem = Mem()
        dense_mem.location_rows = None
        dense = model.embed_behaviors(ids, None, weights_at(walks, 6), dense_mem)
    assert isinstance(sparse_weights_at(walks), SparseWeights)
    assert torch.allclose(sparse, dense, atol=1e-6)


def test_the_fusions_folded_weights_are_made_once_at_inference_and_again_after_a_change():
    """MultiHeadFusion folds its output projection into the caller's (and scales the query
    weight) from the weights alone: kept across inference calls, never stale after an update."""
    from navplan.model.fusion import MultiHeadFusion
    torch.manual_seed(0)
    fusion, project = MultiHeadFusion(8, heads=2), nn.Linear(8, 4)
    G, U = torch.randn(1, 5, 8), torch.randn(2, 3, 8)
    of, mask = torch.tensor([0, 0]), torch.ones(2, 3, dtype=torch.bool)
    made = []
    real_matmul = torch.Tensor.__matmul__

    def counting(a, b):
        made.append(a.shape)
        return real_matmul(a, b)
    with torch.no_grad():
        first, _ = fusion(G, of, U, mask, project=project)
        torch.Tensor.__matmul__ = counting
        try:
            again, _ = fusion(G, of, U, mask, project=project)
        finally:
            torch.Tensor.__matmul__ = real_matmul
        assert torch.equal(first, again)
        assert (4, 8) not in made        # project.weight @ out.weight: not made again
        project.weight.add_(1.0)         # an update (an optimizer step, a load) in place
        changed, _ = fusion(G, of, U, mask, project=project)
    fresh = nn.functional.linear(fusion(G, of, U, mask)[0], project.weight, project.bias)
    assert torch.allclose(changed, fresh, atol=1e-5) and not torch.allclose(changed, first)


def test_the_decode_loops_step_is_the_written_out_step_bit_for_bit():
    """Decoding, the step calls the kernels directly and carries <pad>'s -inf in the output
    bias: the same logits, state and weights as the modules' step, to the bit."""
    from navplan.model.decoder import Decoder
    torch.manual_seed(0)
    dec = Decoder(6, 8, dropout=0.0).eval()
    x, h, read = torch.randn(3, 8), torch.randn(3, 8), torch.randn(3, 8)
    context = torch.randn(1, 5, 8)     # the rows of one example share its context
    mask = torch.tensor([[1, 1, 1, 0, 0]], dtype=torch.bool)
    with torch.inference_mode():
        logits, (h2, r2), w = dec.step(x, (h, read), context, mask,
                                       context.transpose(1, 2).contiguous())
        want_h = dec.cell(torch.cat([x, read], dim=-1), h)
        scores = torch.bmm(dec.attn(want_h).view(1, 3, 8), context.transpose(1, 2))
        want_w = torch.softmax(scores.masked_fill(~mask.unsqueeze(1), float("-inf")), dim=-1)
        want_r = torch.bmm(want_w, context).view(3, 8)
        want = dec.out(torch.tanh(dec.combine(torch.cat([want_h, want_r], dim=-1))))
        want[:, 0] = float("-inf")
    assert torch.equal(h2, want_h) and torch.equal(r2, want_r)
    assert torch.equal(w, want_w.view(3, 5)) and torch.equal(logits, want)


def test_a_cached_maps_own_products_are_made_once_and_change_nothing(glove):
    """Translating one map whose encoding the cache holds, the graph half of the FC layer and
    the fusion's queries are kept beside it: the next answer on that map makes neither, and
    its context is the uncached one to the bit."""
    from conftest import batch_of, build
    ds, model = build(glove)
    model.eval()
    cache, calls = IdentityCache(), []
    model.reduce_graph.register_forward_hook(lambda *a: calls.append("reduce_graph"))
    model.fusion.query.register_forward_hook(lambda *a: calls.append("query"))
    with torch.inference_mode():
        batch = batch_of(ds, model, [0], with_targets=False)
        plain = model.encode(batch)
        model.encode(batch, graph_cache=cache)
        calls.clear()
        again = model.encode(batch, graph_cache=cache)
    assert calls == []
    assert torch.equal(again.context, plain.context)
    assert torch.equal(again.fusion_weights, plain.fusion_weights)


def test_a_decodes_location_reads_are_made_once_per_place_and_equal_the_sparse_read(glove):
    """Translator.embed_walks reads each (context row, frontier) once a decode: the same
    inputs as the sparse weights' read, to the bit, and no projected row read again for a
    place already read."""
    from conftest import location_read_case
    from navplan.data.location import sparse_weights_at
    model, m, (here, room, both) = location_read_case(glove)
    h = model.config.hidden

    class Mem:      # two examples' contexts, two rows (walks) each
        context = torch.randn(2, 6, h)
        location_rows = None
        location_reads = None
    mem, ids = Mem(), torch.tensor([3, 4, 5, 6])
    read_rows, made = [], []
    real = model._location_rows
    model._location_rows = lambda *a: read_rows.append(len(a[2])) or real(*a)
    with torch.inference_mode():
        for walks in ([(m, here), (m, room), (m, both), (m, here)],
                      [(m, room), (m, here), (m, here), (m, both)],
                      [(m, both), (m, both), (m, room), (m, here)]):
            read_rows.clear()
            got = model.embed_walks(ids, mem, walks)
            made.append(list(read_rows))
            want = model.embed_behaviors(ids, None, sparse_weights_at(walks), Mem())
            assert torch.equal(got, want)
    # rows read: the first step its four places' (2 + 0 + 2 + 2 triplets leave them); the
    # second none (the same places); the third the first example's new place only
    assert made == [[6], [], [2]]


def test_a_maps_walks_and_node_aliases_are_made_once():
    """The route search lists a map's walks from a start once (the same walks as
    enumerate_walks); a map's node aliases are made once per vocabulary."""
    from navplan.maps.graph import declared_kinds, map_node_aliases, node_aliases
    from navplan.core.paths import EXAMPLES
    from navplan.translate.request import as_map
    from navplan.routes.walks import corridor_view, enumerate_walks, walks_from
    m = as_map(str(EXAMPLES / "floor.json"))
    view = corridor_view(m)
    walks = walks_from(view, "O-12")
    assert walks_from(view, "O-12") is walks
    assert [w.behaviors for w in walks] == [w.behaviors for w in enumerate_walks(view, "O-12")]

    class Known(list):
        itos = property(lambda self: list(self))
    known = Known(["O-1", "C-1"])
    aliases = map_node_aliases(m, known)
    assert map_node_aliases(m, known) is aliases
    assert aliases == node_aliases(m.nodes, known, declared_kinds(m))
    assert map_node_aliases(m, Known(["O-1"])) is not aliases


def test_one_unpadded_sequence_takes_the_short_path_with_the_same_values():
    """BiGRU on one sequence without padding (a request's instruction, a map's triplets)
    flips it instead of gathering by lengths: the padded path's values, to the bit."""
    torch.manual_seed(0)
    gru = BiGRU(5, 7).eval()
    x, lens = torch.randn(1, 6, 5), torch.tensor([6])
    with torch.inference_mode():
        out, final = gru(x, lens)
        fwd, _ = gru.forward_gru(x)
        bwd = reverse_padded(gru.backward_gru(reverse_padded(x, lens))[0], lens)
    assert torch.equal(out, torch.cat([fwd, bwd], dim=-1))
    assert torch.equal(final, torch.cat([fwd[:, -1], bwd[:, 0]], dim=-1))
