"""The translator's parts on hand-made tiny data: shapes, padding invariance, the two fusion
layers on hand-made inputs, overfitting a handful of examples, and masked decoding staying on
the map. Nothing here reads the real dataset or the big GloVe table; the tiny world is in
conftest.py."""
from __future__ import annotations

import math
import random
from pathlib import Path

import numpy as np
import pytest
import torch

from navplan.core.domain import BEHAVIORS
from navplan.data.batch import BatchItem, make_batch
from navplan.data.tokenize import tokenize
from navplan.decode.greedy import greedy_decode
from navplan.maps.graph import Map, Triplet
from navplan.model.factory import build_vocabs, new_model
from navplan.model.fusion import MultiHeadFusion, SoftAttention

from conftest import GLOVE_WORDS, MAP_B, RAW, batch_of, build, overfit, tiny_config, tiny_dataset

MODELS = ("baseline", "multihead")


@pytest.fixture(autouse=True)
def _one_thread():
    old = torch.get_num_threads()
    torch.set_num_threads(1)  # keep CPU use modest; the tiny models do not need more
    yield
    torch.set_num_threads(old)


# ------------------------------------------------------------------------------ shapes

@pytest.mark.parametrize("kind", MODELS)
def test_shapes(glove, kind):
    ds, model = build(glove, kind, hidden=16, heads=2)
    batch = batch_of(ds, model, range(6))
    B, T = batch.words.shape
    G, M, _ = batch.triplets.shape
    assert (B, G) == (6, 2) and M == len(MAP_B)
    memory = model.encode(batch)
    assert memory.context.shape == (B, M, 16)
    assert memory.context_mask.shape == (B, M)
    assert memory.state[0].shape == memory.state[1].shape == (B, 16)
    assert memory.start.shape == (B, 16)
    heads = 1 if kind == "baseline" else 2
    assert memory.fusion_weights.shape == (B, heads, M, T)
    logits = model(batch)
    L = batch.targets.shape[1]
    assert logits.shape == (B, L, len(model.vocabs.behaviors))
    assert torch.isinf(logits[..., 0]).all()          # <pad> is never predicted
    assert torch.isfinite(logits[..., 1:]).all()


def test_glove_rows_are_kept_and_missing_words_are_trained(glove):
    ds, model = build(glove)
    enc = model.instruction_encoder
    itos = model.vocabs.words.itos
    assert not enc.found[itos.index("kitchen")] and enc.found[itos.index("office")]
    assert "glove" in dict(enc.named_buffers())          # frozen by default
    ids = torch.tensor([[itos.index("office"), itos.index("kitchen")]])
    vectors = enc.embed(ids)[0]
    row = np.array(Path(glove).read_text().split("\n")[GLOVE_WORDS.index("office")].split()[1:],
                   dtype=np.float32)
    assert torch.allclose(vectors[0], torch.from_numpy(row))
    assert torch.equal(vectors[1], enc.oov[itos.index("kitchen")].detach())  # the trained row


# ------------------------------------------------------------------ padding invariance

@pytest.mark.parametrize("kind", MODELS)
def test_padding_never_changes_the_output(glove, kind):
    """Example 0 (short, on the small map) alone vs. in a batch with longer instructions and a
    larger map: the same encodings, attention and logits (dropout on but model.eval())."""
    ds, model = build(glove, kind, dropout=0.5)
    model.eval()
    alone = batch_of(ds, model, [0])
    mixed = batch_of(ds, model, [3, 0, 5, 1])
    assert mixed.words.shape[1] > alone.words.shape[1]
    assert mixed.triplets.shape[1] > alone.triplets.shape[1]
    T, M = alone.words.shape[1], alone.triplets.shape[1]
    with torch.no_grad():
        m1, m2 = model.encode(alone), model.encode(mixed)
        l1, l2 = model(alone), model(mixed)
        U1, _ = model.instruction_encoder(alone.words, alone.word_lens)
        U2, _ = model.instruction_encoder(mixed.words, mixed.word_lens)
    close = dict(atol=1e-6, rtol=1e-5)
    assert torch.allclose(U1[0], U2[1, :T], **close)
    assert (U2[1, T:] == 0).all()                                # zero at padding
    assert torch.allclose(m1.context[0], m2.context[1, :M], **close)
    assert torch.allclose(m1.state[0][0], m2.state[0][1], **close)
    w1, w2 = m1.fusion_weights[0], m2.fusion_weights[1]
    assert torch.allclose(w1, w2[:, :M, :T], **close)
    assert (w2[:, :M, T:] == 0).all()                            # padded words get no weight
    L = alone.targets.shape[1]
    assert torch.allclose(l1[0], l2[1, :L], **close)


def test_bigru_chunked_run_matches_unchunked(glove):
    """BiGRU runs long batches in length-sorted chunks; the result must not depend on that."""
    from navplan.model.encoders import BiGRU
    torch.manual_seed(0)
    gru = BiGRU(5, 4).eval()
    lens = torch.tensor([random.Random(i).randint(1, 12) for i in range(20)])
    x = torch.randn(20, 12, 5) * (torch.arange(12)[None, :, None] < lens[:, None, None])
    with torch.no_grad():
        out_a, fin_a = gru(x, lens, chunk=64)
        out_b, fin_b = gru(x, lens, chunk=3)
    assert torch.allclose(out_a, out_b, atol=1e-6) and torch.allclose(fin_a, fin_b, atol=1e-6)


# --------------------------------------------------------------- fusion on hand-made inputs

def hand_made_inputs():
    """One map of 3 triplets, two examples of 4 words (the second has only 2 valid words).
    Triplet j is aligned with word j (same direction, large norm); triplet 2 with word 3."""
    dim = 8
    keys = torch.eye(dim)[:4] * 5.0                                   # (4, dim), orthogonal words
    instruction = torch.stack([keys, keys])                           # (B=2, T=4, dim)
    graph = torch.stack([keys[0], keys[1], keys[3]])[None]            # (G=1, M=3, dim)
    mask = torch.tensor([[True, True, True, True], [True, True, False, False]])
    graph_of = torch.tensor([0, 0])
    return graph, graph_of, instruction, mask


def identity_multihead(dim):
    f = MultiHeadFusion(dim, heads=1)
    with torch.no_grad():
        for lin in (f.query, f.out):
            lin.weight.copy_(torch.eye(dim))
            lin.bias.zero_()
        f.key_value.weight.copy_(torch.cat([torch.eye(dim), torch.eye(dim)]))
        f.key_value.bias.zero_()
    return f.eval()


@pytest.mark.parametrize("make", [lambda d: SoftAttention(d), identity_multihead],
                         ids=["soft", "multihead-1"])
def test_fusion_attends_sensibly(make):
    graph, graph_of, instruction, mask = hand_made_inputs()
    fusion = make(graph.shape[-1])
    read, weights = fusion(graph, graph_of, instruction, mask)
    assert read.shape == (2, 3, 8) and weights.shape == (2, 1, 3, 4)
    assert torch.allclose(weights.sum(-1), torch.ones(2, 1, 3))        # a distribution per query
    assert (weights[1, :, :, 2:] == 0).all()                           # masked words: zero weight
    # Example 0: triplet j attends (almost only) to the word it is aligned with.
    best = weights[0, 0].argmax(-1)
    assert best.tolist() == [0, 1, 3]
    assert (weights[0, 0].max(-1).values > 0.9).all()
    # ... and so reads (about) that word's vector.
    assert torch.allclose(read[0, 0], instruction[0, 0], atol=0.2)
    # Example 1: triplet 2's word is masked, so it spreads over the valid words only.
    assert torch.allclose(weights[1, 0, 2, :2], torch.full((2,), 0.5), atol=1e-5)


def test_multihead_heads_split_and_per_map_queries():
    torch.manual_seed(0)
    f = MultiHeadFusion(8, heads=4).eval()
    graph = torch.randn(2, 5, 8)
    graph_of = torch.tensor([1, 0, 1])
    instruction = torch.randn(3, 6, 8)
    mask = torch.ones(3, 6, dtype=torch.bool)
    read, weights = f(graph, graph_of, instruction, mask)
    assert read.shape == (3, 5, 8) and weights.shape == (3, 4, 5, 6)
    assert torch.allclose(weights.sum(-1), torch.ones(3, 4, 5), atol=1e-6)
    # Per-map queries then indexing == indexing then queries (what nn.MultiheadAttention does).
    ref = torch.nn.MultiheadAttention(8, 4, batch_first=True).eval()
    with torch.no_grad():
        ref.in_proj_weight.copy_(torch.cat([f.query.weight, f.key_value.weight]))
        ref.in_proj_bias.copy_(torch.cat([f.query.bias, f.key_value.bias]))
        ref.out_proj.weight.copy_(f.out.weight)
        ref.out_proj.bias.copy_(f.out.bias)
        out, w = ref(graph[graph_of], instruction, instruction, average_attn_weights=False)
    assert torch.allclose(out, read, atol=1e-5) and torch.allclose(w, weights, atol=1e-5)
    with pytest.raises(ValueError):
        MultiHeadFusion(8, heads=3)


# ------------------------------------------------------------------------------ overfit

@pytest.mark.parametrize("kind", MODELS)
def test_tiny_model_overfits_to_exact_match(glove, kind):
    ds, model = build(glove, kind, hidden=32, heads=2)
    loss = overfit(model, batch_of(ds, model, range(6)))
    gold = [ex.behaviors for ex in ds.examples["train"]]
    for masked in (False, True):
        plans = greedy_decode(model, batch_of(ds, model, range(6), with_targets=False),
                              masked=masked)
        assert [p.behaviors for p in plans] == gold, (kind, masked, loss)
    assert all(0.5 < p.confidence <= 1.0 for p in plans)


# ------------------------------------------------------------------ masked decoding on map

def random_map(rng: random.Random, n_nodes: int) -> Map:
    nodes = [f"{rng.choice('ORCHKBL')}-{i}" for i in range(n_nodes)]
    trips = {(rng.choice(nodes), rng.choice(BEHAVIORS), rng.choice(nodes))
             for _ in range(rng.randint(1, 3 * n_nodes))}
    return Map([Triplet(*t) for t in sorted(trips)], name="rand")


@pytest.mark.parametrize("kind", MODELS)
def test_masked_decoding_stays_on_the_map(glove, kind):
    """Untrained models (several seeds) on random maps, dead ends and ambiguous steps included:
    every masked plan is executable from its start; a plan only stops early where allowed."""
    ds = tiny_dataset()
    vocabs = build_vocabs(ds)
    rng = random.Random(7)
    for seed in range(3):
        model = new_model(tiny_config(glove, model=kind, seed=seed), vocabs, quiet=True)
        items = []
        for _ in range(12):
            m = random_map(rng, rng.randint(2, 8))
            start = rng.choice(m.nodes)
            tokens = tokenize(rng.choice(RAW)[1])[:rng.randint(1, 20)]
            items.append(BatchItem(tokens, m, start))
        batch = make_batch(items, model.vocabs)
        plans = greedy_decode(model, batch, masked=True, max_len=12)
        for (tokens, m, start, _), p in zip(items, plans):
            walk = m.walk(start, p.behaviors)
            assert walk.executable, (start, p.behaviors, m.to_line())
            assert len(p.behaviors) <= 12
            if not m.outgoing(start):
                assert p.behaviors == []
            assert all(math.isfinite(x) and 0 < x <= 1 for x in p.step_probs)
        # Unmasked decoding on the same batch may wander off the map; masked never does.
        unmasked = greedy_decode(model, batch, masked=False, max_len=12)
        assert len(unmasked) == len(plans)


# ------------------------------------------------------------------------ big maps, in chunks

def test_chunk_bounds_cover_the_range_in_pieces_of_half_a_chunk_or_more():
    from navplan.model.encoders import chunk_bounds
    assert chunk_bounds(23, 10) == [(0, 10), (10, 23)]
    assert chunk_bounds(23, 8) == [(0, 8), (8, 16), (16, 23)]
    assert chunk_bounds(3, 8) == [(0, 3)]
    assert chunk_bounds(16, 8) == [(0, 8), (8, 16)]


def test_bigru_run_long_is_the_whole_run_bit_for_bit():
    """A GRU over a sequence in chunks, each from the state the chunk before ended with, is
    the same computation: equal to the last bit on the CPU in float32, one thread (the
    fixture), for chunks that do and do not divide the length (pieces of at least half a
    chunk, see chunk_bounds)."""
    from navplan.model.encoders import BiGRU
    torch.manual_seed(0)
    gru = BiGRU(6, 5).eval()
    x = torch.randn(1, 23, 6)
    with torch.inference_mode():
        whole, whole_final = gru(x, torch.tensor([23]))
        for chunk in (6, 8, 10, 23, 50):
            out, emitted = torch.full((23, 10), float("nan")), []

            def emit(i, j, rows):
                emitted.append((i, j))
                out[i:j] = rows
            final = gru.run_long(lambda i, j: x[:, i:j], 23, chunk, emit)
            assert [i for i, _ in emitted] == sorted(i for i, _ in emitted)   # first first
            assert torch.equal(out, whole[0]) and torch.equal(final, whole_final), chunk


@pytest.mark.parametrize("kind", MODELS)
@pytest.mark.parametrize("names", [False, True])
def test_a_big_map_encoded_in_chunks_is_encoded_the_same(glove, kind, names, monkeypatch):
    """Translating, a map of more triplets than RECURRENCE_CHUNK / CONTEXT_CHUNK is encoded a
    chunk at a time: straight into its context where its encoding is not kept (no cache, or
    over the cache's budget), else whole and then fused a slice at a time. Every tensor the
    decoder reads is equal, bit for bit, to the one encoded whole, and so are the plans and
    their step probabilities (with location_input, the location projection a chunk at a
    time too)."""
    from navplan.core.cache import IdentityCache
    import navplan.model.encoders as encoders
    import navplan.model.translator as translator
    ds, model = build(glove, kind, names=names, location_input=names)
    model.eval()
    batch = batch_of(ds, model, [5], with_targets=False)      # one example on the larger map
    assert batch.triplets.shape[1] > 12

    def encoded(cache=None):
        with torch.inference_mode():
            memory = model.encode(batch, cache)
            plans = greedy_decode(model, batch, memory=memory)
            return memory, [(p.behaviors, p.log_prob, p.step_probs) for p in plans]

    whole, whole_plans = encoded()
    monkeypatch.setattr(encoders, "RECURRENCE_CHUNK", 5)
    monkeypatch.setattr(translator, "CONTEXT_CHUNK", 6)
    kept = IdentityCache(max_bytes=1 << 30)
    for cache in (None, IdentityCache(max_bytes=100), kept):
        with torch.inference_mode():
            assert model._streams(batch, cache) == (cache is not kept)
        chunked, chunked_plans = encoded(cache)
        assert torch.equal(whole.context, chunked.context)
        assert torch.equal(whole.fusion_weights, chunked.fusion_weights)
        assert torch.equal(whole.start, chunked.start)
        assert all(torch.equal(a, b) for a, b in zip(whole.state, chunked.state))
        assert chunked_plans == whole_plans
    assert len(kept) == 1
