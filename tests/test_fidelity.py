"""The switches toward Zang et al.'s code: each changes what it says and nothing else.

The tiny world of tests/conftest.py; nothing reads the real dataset.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from navplan.core.config import Config
from navplan.core.errors import NavplanError
from navplan.data.batch import Vocabs
from navplan.data.tokenize import lemmatize
from navplan.decode.greedy import greedy_decode
from navplan.experiments.train import train
from navplan.model.decoder import ZangDecoder
from navplan.model.factory import build_vocabs, new_model
from navplan.model.fusion import SoftAttention
from navplan.model.translator import Translator, sampling_probability

from conftest import GLOVE_WORDS, batch_of, tiny_config, tiny_dataset

EXTRA_WORD = "staircase"   # in the GloVe file, in no training instruction


@pytest.fixture(scope="module")
def glove(tmp_path_factory):
    rng = np.random.default_rng(0)
    words = GLOVE_WORDS + [EXTRA_WORD]
    lines = [w + " " + " ".join(f"{x:.4f}" for x in rng.normal(size=8)) for w in words]
    path = tmp_path_factory.mktemp("glove") / "tiny.txt"
    path.write_text("\n".join(lines) + "\n")
    return path


def model_of(glove, **kw):
    ds = tiny_dataset()
    cfg = tiny_config(glove, **kw)
    return ds, new_model(cfg, build_vocabs(ds, cfg), quiet=True)


# ----------------------------------------------------------------------- 1. vocabulary

def test_glove_vocab_gives_unseen_words_their_vector(glove):
    ds, model = model_of(glove, vocab="glove")
    vocabs = model.vocabs
    _, reference = model_of(glove)
    # the training words keep their ids; the GloVe-only word follows them
    assert vocabs.words.itos[:len(reference.vocabs.words)] == reference.vocabs.words.itos
    assert vocabs.n_trained_words == len(reference.vocabs.words)
    ids = vocabs.word_ids([EXTRA_WORD])
    assert ids != reference.vocabs.word_ids([EXTRA_WORD]) == [reference.vocabs.words.stoi["<unk>"]]
    row = np.array(glove.read_text().splitlines()[-1].split()[1:], dtype=np.float32)
    got = model.instruction_encoder.embed(torch.tensor([ids]))[0, 0]
    assert torch.allclose(got, torch.from_numpy(row))
    # only training words have a trainable row for the case GloVe lacks them
    assert model.instruction_encoder.oov.shape[0] == vocabs.n_trained_words
    assert Vocabs.from_dict(vocabs.to_dict()).n_trained_words == vocabs.n_trained_words


# ---------------------------------------------------------------------- 2. lemmatization

def test_lemmatize_maps_inflections_to_one_id(glove):
    assert lemmatize(["doors", "offices", "was", "left"]) == ["door", "office", "was", "left"]
    ds, model = model_of(glove, lemmatize=True)
    v = model.vocabs
    assert v.lemmatize and "times" not in v.words and "time" in v.words
    assert v.word_ids(["times"]) == v.word_ids(["time"]) and v.knows("times")
    back = Vocabs.from_dict(v.to_dict())
    assert back.lemmatize and back.word_ids(["times"]) == v.word_ids(["time"])
    # a checkpoint from before the switch has no such keys: no lemmatizing
    old = {k: val for k, val in v.to_dict().items() if k not in ("lemmatize", "n_trained_words")}
    assert not Vocabs.from_dict(old).lemmatize


# -------------------------------------------------------------- 3. fusion score, activation

def test_bilinear_score_with_identity_is_the_dot_product():
    torch.manual_seed(0)
    G, U = torch.randn(2, 5, 8), torch.randn(2, 7, 8)
    mask = torch.ones(2, 7, dtype=torch.bool)
    mask[1, 4:] = False
    graph_of = torch.tensor([0, 1])
    bilinear = SoftAttention(8, bilinear=True, dropout=0.5).eval()
    with torch.no_grad():
        bilinear.bilinear.weight.copy_(torch.eye(8))
    dot = SoftAttention(8)
    a, wa = bilinear(G, graph_of, U, mask)
    b, wb = dot(G, graph_of, U, mask)
    assert torch.allclose(a, b, atol=1e-6) and torch.allclose(wa, wb, atol=1e-6)
    with torch.no_grad():   # and a learned W changes the scores
        bilinear.bilinear.weight.copy_(torch.randn(8, 8))
    assert not torch.allclose(bilinear(G, graph_of, U, mask)[1], wb)
    # dropout on the read only in training, only with the bilinear switch
    bilinear.train()
    assert not torch.allclose(bilinear(G, graph_of, U, mask)[0], bilinear.eval()(G, graph_of, U, mask)[0])


def test_bilinear_is_refused_for_the_multihead_model():
    with pytest.raises(NavplanError, match="attention_score"):
        Config(model="multihead", attention_score="bilinear")
    with pytest.raises(NavplanError, match="decoder"):
        Config(decoder="bahdanau")


@pytest.mark.parametrize("activation", ["tanh", "relu"])
def test_context_activation(glove, activation):
    ds, model = model_of(glove, context_activation=activation)
    model.eval()
    C = model.encode(batch_of(ds, model, [0, 3])).context
    if activation == "relu":
        assert (C >= 0).all() and (C == 0).any()     # no negatives; some units cut to zero
    else:
        assert (C.abs() < 1).all() and (C < 0).any()


# ------------------------------------------------------------------- 5. initial state

def test_zang_initial_state_is_constant_below_the_longest_instruction(glove):
    ds, model = model_of(glove, init_state="zang", model="baseline")
    model.eval()
    batch = batch_of(ds, model, [0, 1, 2, 3])        # example 3 is by far the longest
    h0 = model.encode(batch).state[0]
    longest = int(batch.word_lens.argmax())
    others = [i for i in range(4) if i != longest]
    constant = torch.relu(model.init_state.bias)     # the FC of a zero vector
    for i in others:
        assert torch.allclose(h0[i], constant)
    assert not torch.allclose(h0[longest], constant)
    _, ours = model_of(glove, model="baseline")
    ours.eval()
    assert not torch.allclose(ours.encode(batch).state[0][0], ours.encode(batch).state[0][1])


# ------------------------------------------------------------------------ 4. decoder

def test_zang_decoder_feeds_identity_token_embeddings(glove):
    ds, model = model_of(glove, decoder="zang")
    dec = model.decoder
    assert isinstance(dec, ZangDecoder)
    n_beh, n_nodes = len(model.vocabs.behaviors), len(model.vocabs.nodes)
    assert torch.equal(dec.tokens.weight, torch.eye(n_beh + n_nodes))
    assert dec.out.bias is None and dec.attention_layer.bias is None
    model.eval()
    batch = batch_of(ds, model, [0, 3])
    memory = model.encode(batch)
    # the start node is the one-hot of its row after the behaviors: shared matrix
    expected = torch.zeros(2, n_beh + n_nodes)
    expected[torch.arange(2), n_beh + batch.start] = 1
    assert torch.equal(memory.start, expected)
    assert torch.equal(model.embed_behaviors(torch.tensor([2])), torch.eye(n_beh + n_nodes)[2:3])
    logits = model(batch)
    assert logits.shape == (2, batch.targets.shape[1], n_beh) and torch.isinf(logits[..., 0]).all()


def test_zang_decoder_learns_the_tiny_set(glove, tmp_path):
    """Overfits six examples to exact match: the decoder trains and decodes end to end."""
    ds = tiny_dataset()
    cfg = tiny_config(glove, decoder="zang", epochs=60, lr=2e-2, patience=0)
    best = train(ds, cfg, tmp_path / "run", progress=False)
    from navplan.translate.checkpoint import load_checkpoint
    model = load_checkpoint(best)[0]
    plans = greedy_decode(model, batch_of(ds, model, range(6), with_targets=False), masked=False)
    gold = [ex.behaviors for ex in ds.examples["train"]]
    assert sum(p.behaviors == g for p, g in zip(plans, gold)) == 6


# --------------------------------------------------------------- 6. scheduled sampling

def test_sampling_schedule():
    assert sampling_probability(0) == sampling_probability(99) == 0.0
    assert sampling_probability(100) == pytest.approx(0.01)
    assert sampling_probability(250) == pytest.approx(1 - 0.99 ** 2)
    assert sampling_probability(6900) == pytest.approx(1 - 0.99 ** 69)


def test_sampler_replaces_inputs_at_the_stated_rate():
    torch.manual_seed(0)
    logits = torch.full((20000, 5), -30.0)
    logits[:, 3] = 0.0                                  # the model is sure of behavior 3
    use, ids = Translator._sampler(20000, 0.3)(0, logits)
    assert abs(float(use.float().mean()) - 0.3) < 0.02
    assert (ids == 3).all()                             # drawn from the model's distribution


def test_scheduled_sampling_changes_later_inputs_only(glove):
    ds, model = model_of(glove, scheduled_sampling=True, dropout=0.0)
    model.train()
    batch = batch_of(ds, model, range(6))
    torch.manual_seed(1)
    forced = model(batch)                               # rate 0: teacher forcing
    model.sampling_prob = 1.0
    sampled = model(batch)
    assert torch.allclose(forced[:, 0], sampled[:, 0], atol=1e-5)   # the first input: start node
    assert not torch.allclose(forced[:, 1:], sampled[:, 1:], atol=1e-3)
    model.eval()                                        # never at evaluation
    with torch.no_grad():
        assert torch.allclose(model(batch), model(batch))


def test_training_sets_the_rate_by_optimizer_steps(glove, tmp_path, monkeypatch):
    seen = []
    real = Translator.forward

    def spy(self, batch):
        if self.training:
            seen.append(self.sampling_prob)
        return real(self, batch)
    monkeypatch.setattr(Translator, "forward", spy)
    monkeypatch.setattr("navplan.experiments.train.sampling_probability", lambda step: step / 100)
    ds = tiny_dataset(dev=False)
    train(ds, tiny_config(glove, scheduled_sampling=True, epochs=3, batch_size=2), tmp_path / "r",
          progress=False)
    assert seen == [i / 100 for i in range(9)]          # 3 batches an epoch, counted across epochs


# ------------------------------------------------------------- 7. Zang's masked decoding

class _ScriptedModel:
    """Logits that depend on the token fed back, to see which one a decoder feeds: from O-1
    the model prefers cf (not executable there), then ool; after reading cf it prefers lt,
    after ool cf; then <eos>."""

    def __init__(self, eos_first=False):
        from conftest import tiny_maps
        self.maps = tiny_maps()
        ds = tiny_dataset()
        self.vocabs = build_vocabs(ds)
        self.config = Config(max_decode_len=5)
        self.eos_first = eos_first

    def eval(self):
        return self

    def embed_behaviors(self, ids, walk=None):
        return ids.clone()

    def step(self, memory, x, state):
        s = self.vocabs.behaviors.stoi
        logits = torch.full((1, len(self.vocabs.behaviors)), -10.0)
        t = state
        if t == 0:
            prefs = ["<eos>", "ool"] if self.eos_first else ["cf", "ool"]
        elif t == 1:
            prefs = ["lt", "cf"] if int(x[0]) == s["cf"] else ["cf", "lt"]
        else:
            prefs = ["<eos>"]
        for rank, b in enumerate(prefs):
            logits[0, s[b]] = 5.0 - rank
        return logits, t + 1, None


class _OneExample:
    def __init__(self, m):
        self.maps, self.start_nodes = [m], ["O-1"]

    def __len__(self):
        return 1


def _memory():
    from types import SimpleNamespace
    return SimpleNamespace(start=torch.zeros(1, dtype=torch.long), state=0,
                           context=torch.zeros(1))


def test_masked_zang_feeds_the_unmasked_choice_and_may_end_at_once():
    from navplan.decode import DecodeSpec, decode
    model = _ScriptedModel()
    batch = _OneExample(model.maps["mapA"])
    ours = decode(model, batch, DecodeSpec("masked"), memory=_memory())[0].behaviors
    theirs = decode(model, batch, DecodeSpec("masked-zang"), memory=_memory())[0].behaviors
    unmasked = decode(model, batch, DecodeSpec("greedy"), memory=_memory())[0].behaviors
    assert ours == ["ool", "cf"]          # fed ool, then prefers cf
    assert theirs == ["ool", "lt"]        # fed its own cf, then prefers lt (executable at C-1)
    assert unmasked == ["cf", "lt"]
    model = _ScriptedModel(eos_first=True)
    assert decode(model, batch, DecodeSpec("masked-zang"), memory=_memory())[0].behaviors == []
    assert decode(model, batch, DecodeSpec("masked"), memory=_memory())[0].behaviors != []


def test_ablation_table_keeps_a_row_whose_run_is_absent(tmp_path, monkeypatch):
    """A fresh checkout has no runs/: `ablation.py table` keeps the earlier table's figures for
    those runs, marked with the commit that computed them, and recomputes the deltas against a
    reference that is carried over too."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "ablation", Path(__file__).parent.parent / "scripts" / "ablation.py")
    ablation = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ablation)
    (tmp_path / "configs").mkdir()
    for name, cfg in {"reference": {}, "batch-128": {"batch_size": 128}}.items():
        (tmp_path / "configs" / f"{name}.json").write_text(json.dumps(cfg))
    monkeypatch.setattr(ablation, "CONFIGS", tmp_path / "configs")
    monkeypatch.setattr(ablation, "RUNS", tmp_path / "runs")
    monkeypatch.setattr(ablation, "FALLBACKS", {})
    out = tmp_path / "ablation.md"
    out.write_text(
        "| reference | `{}` | 20 | 35.81 (16) |  | 34.52 |  | 105 |\n"
        "| batch-128 | `{}` | 20 | 48.76 (20) | +12.95 | 44.04 | +9.52 | 77 |\n"
        "Made by `x` at commit abc1234 on 2026-12-14\n")
    assert ablation.table(20, out) == 0
    text = out.read_text()
    assert "| batch-128 |" in text and "carried over from abc1234" in text
    assert "+12.95 | 44.04 | +9.52" in text
    # carried twice, the origin stays the first table's commit
    assert ablation.table(20, out) == 0
    assert out.read_text().count("carried over from abc1234") == 2
