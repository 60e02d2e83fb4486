"""Navigator API on a tiny random-weight model (conftest.tiny_checkpoint; no dataset needed)."""
from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st
import torch

from navplan.api import MAX_TOKENS, Navigator, Result
from navplan.core.errors import NavplanError

from conftest import EXAMPLES, run_threads, tiny_checkpoint

@pytest.fixture(scope="module")
def nav(tmp_path_factory):
    return Navigator.load(tiny_checkpoint(tmp_path_factory.mktemp("m") / "tiny.pt"))


@pytest.fixture(scope="module")
def floor():
    from navplan.maps.mapfile import load_map
    return load_map(EXAMPLES / "floor.json")


def test_translate_masked_is_executable(nav, floor):
    r = nav.translate("go out of the office and turn left", floor, "O-0")
    assert isinstance(r, Result)
    assert 1 <= len(r.behaviors) <= 6
    assert r.executable and r.failed_at is None
    walk = floor.walk("O-0", r.behaviors)
    assert sorted(walk.end_nodes) == r.end_nodes
    assert len(r.nodes) == len(r.behaviors) + 1 and r.nodes[0] == "O-0"
    for n, f in zip(r.nodes, walk.frontiers):
        assert (n == next(iter(f))) if len(f) == 1 else (n == sorted(f))
    assert 0.0 < r.confidence <= 1.0
    d = r.to_dict()
    json.dumps(d)
    assert d["attention"] is None and d["end_room"] == r.end_room   # every key, always


def test_translate_accepts_path_and_object(nav, floor):
    obj = json.loads((EXAMPLES / "floor.json").read_text())
    a = nav.translate("walk down the corridor", floor, "O-1")
    b = nav.translate("walk down the corridor", EXAMPLES / "floor.json", "O-1")
    c = nav.translate("walk down the corridor", obj, "O-1")
    assert a.behaviors == b.behaviors == c.behaviors


def test_translate_many_matches_single(nav, floor):
    items = [("go out and turn right", floor, "O-0"), ("enter the kitchen", floor, "K-0"),
             ("cross the hall then turn left first room on your right", floor, "R-2")]
    many = nav.translate_many(items)
    single = [nav.translate(*it) for it in items]
    assert [r.behaviors for r in many] == [r.behaviors for r in single]
    for r, s in zip(many, single):
        assert r.confidence == pytest.approx(s.confidence, rel=1e-4)


def test_attention_weights(nav, floor):
    r = nav.translate("go out of the office", floor, "O-0", attention=True)
    att = r.attention
    assert len(att["heads"]) == 2
    assert len(att["heads"][0]) == len(floor.triplets) == len(att["triplets"])
    assert len(att["heads"][0][0]) == len(att["words"]) == 5
    assert sum(att["heads"][0][0]) == pytest.approx(1.0, abs=1e-3)


@pytest.fixture(scope="module")
def corridor_minded(tmp_path_factory):
    """A Navigator whose model always wants to follow a corridor ("cf"), which no office's
    door allows."""
    n = Navigator.load(tiny_checkpoint(tmp_path_factory.mktemp("cf") / "cf.pt"))
    with torch.no_grad():
        n.model.decoder.out.bias[n.vocabs.behaviors.stoi["cf"]] += 30.0
    return n


def test_unmasked_decoder_may_leave_the_map(corridor_minded, floor):
    assert "cf" not in floor.allowed_behaviors(["O-0"])
    r = corridor_minded.translate("go", floor, "O-0", decoder="greedy")
    assert r.decoder == "greedy" and r.behaviors[0] == "cf"
    assert not r.executable and r.failed_at == 0 and r.end_nodes == []
    masked = corridor_minded.translate("go", floor, "O-0", decoder="masked")
    assert masked.executable and masked.behaviors[0] in floor.allowed_behaviors(["O-0"])


@pytest.mark.parametrize("instruction,start,msg", [
    ("go out", "X-9", "start node is not in map"),
    ("", "O-0", "empty"),
    # emoji are tokens, but no word the model knows: nothing to translate
    ("\U0001f600 \U0001f44b", "O-0", "no word of the instruction is known"),
    ("go out \udcff", "O-0", "not UTF-8 text"),    # an undecodable byte of a command line
    ("go " * (MAX_TOKENS + 1), "O-0", "too long"),
])
def test_bad_input(nav, floor, instruction, start, msg):
    with pytest.raises(NavplanError, match=msg):
        nav.translate(instruction, floor, start)


def test_known_punctuation_alone_is_nothing_to_translate(nav, floor):
    """"." is in the model's vocabulary, but a plan decoded from punctuation alone would be
    made from nothing: an instruction needs one known word with a letter or digit."""
    from navplan.data.tokenize import tokenize
    tokens = tokenize("  ... ")
    assert tokens and all(t in nav.vocabs.words for t in tokens)
    with pytest.raises(NavplanError, match="no word of the instruction is known"):
        nav.translate("  ... ", floor, "O-0")
    assert nav.translate("go ...", floor, "O-0").behaviors   # with one word it translates


def test_bad_maps(nav, tmp_path):
    from navplan.maps.graph import Map
    with pytest.raises(NavplanError, match="no triplets"):
        nav.translate("go", Map([], name="empty"), "O-0")
    with pytest.raises(NavplanError, match="no edges"):
        nav.translate("go", {"nodes": [{"id": "O-0"}], "edges": []}, "O-0")
    with pytest.raises(NavplanError, match="unknown behavior"):
        nav.translate("go", {"nodes": ["O-0", "C-0"],
                             "edges": [{"from": "O-0", "behavior": "fly", "to": "C-0"}]}, "O-0")
    with pytest.raises(NavplanError, match="not found"):
        nav.translate("go", tmp_path / "nope.json", "O-0")
    with pytest.raises(NavplanError, match="unknown decoder"):
        nav.translate("go", EXAMPLES / "floor.json", "O-0", decoder="psychic")


def test_unknown_nodes_are_warned(nav):
    r = nav.translate("go", {"nodes": ["O-77", "C-55"],
                             "edges": [{"from": "O-77", "behavior": "ool", "to": "C-55"}]}, "O-77")
    assert any("<unk>" in w for w in r.warnings)
    assert r.behaviors == ["ool"] and r.end_nodes == ["C-55"]


def test_bad_checkpoint(tmp_path):
    with pytest.raises(NavplanError, match="not found"):
        Navigator.load(tmp_path / "none.pt")
    (tmp_path / "junk.pt").write_bytes(b"junk")
    with pytest.raises(NavplanError, match="not a navplan checkpoint"):
        Navigator.load(tmp_path / "junk.pt")


def test_beam_decodes_the_batch_the_api_encoded_once(nav, floor, monkeypatch):
    """Beam through the API is beam_decode on the same batch, from the memory the API made for
    the attention weights: the batch is encoded once, not again inside beam search."""
    from navplan.data.batch import BatchItem, make_batch
    from navplan.decode.beam import beam_decode
    text = "go out of the office and turn left"
    tokens = nav.prepare(text, floor, "O-0").tokens
    with torch.inference_mode():
        direct = beam_decode(nav.model, make_batch([BatchItem(tokens, floor, "O-0")], nav.vocabs),
                             beam=3, alpha=1.0)[0]
    encodes = []
    real_encode = nav.model.encode
    monkeypatch.setattr(nav.model, "encode", lambda *a, **k: encodes.append(1) or real_encode(*a, **k))
    r = nav.translate(text, floor, "O-0", decoder="beam", attention=True, beam=3, alpha=1.0)
    assert len(encodes) == 1
    assert r.decoder == "beam" and r.executable and r.attention is not None
    assert r.behaviors == direct.behaviors
    with pytest.raises(NavplanError, match="beam width"):
        nav.translate(text, floor, "O-0", decoder="beam", beam=0)


def test_translate_many_names_each_bad_item_and_can_keep_going(nav, floor, tmp_path):
    bad_map = tmp_path / "b.json"
    bad_map.write_text("{")
    items = [("go out and turn right", floor, "O-0"),
             ("go out", floor),                             # a 2-tuple
             "go out",                                      # a bare string
             ("go out", floor, "Z-9"),                      # a start not in the map
             ("", floor, "O-0"),                            # empty
             ("go out", str(bad_map), "O-0"),               # a broken map file
             ("enter the kitchen", floor, "K-0")]
    with pytest.raises(NavplanError, match=r"^item 2: expected an \(instruction, map, start\) "
                                           r"triple, got a tuple of 2$"):
        nav.translate_many(items)
    out = nav.translate_many(items, errors="return")
    assert len(out) == len(items)
    assert isinstance(out[0], Result) and isinstance(out[6], Result)
    assert out[0].behaviors == nav.translate(*items[0]).behaviors
    msgs = {i: str(e) for i, e in enumerate(out) if isinstance(e, NavplanError)}
    assert set(msgs) == {1, 2, 3, 4, 5}
    assert "got a str" in msgs[2] and "unknown map file format" not in msgs[2]
    assert "item 4: start node is not in map" in msgs[3]
    assert "item 5: the instruction is empty" in msgs[4]
    assert str(bad_map) in msgs[5] and "item 6:" in msgs[5]
    with pytest.raises(NavplanError, match="list of"):
        nav.translate_many("go out")
    with pytest.raises(NavplanError, match="errors must be"):
        nav.translate_many(items, errors="ignore")
    # a single translation is not an "item"
    with pytest.raises(NavplanError, match="^the instruction is empty"):
        nav.translate("", floor, "O-0")


def test_a_directory_as_model_says_so(tmp_path):
    with pytest.raises(NavplanError, match="is a directory, not a model checkpoint"):
        Navigator.load(tmp_path)


def test_confidence_is_the_plans_score_whichever_decoder_found_it(nav, floor):
    """The same plan gets the same step confidence from every decoder: its per-step
    geometric-mean probability under the model, as the training path (Translator.forward)
    computes it; and the same calibrated confidence (the candidates are one beam search's)."""
    import math
    from navplan.data.batch import BatchItem, make_batch
    text = "go out of the office and turn left walk down the corridor"
    results = {d: nav.translate(text, floor, "O-0", decoder=d)
               for d in ("masked", "greedy", "masked-zang", "beam")}
    for r in results.values():
        steps = len(r.behaviors) + 1
        assert r.step_confidence == pytest.approx(math.exp(r.log_prob / steps), rel=1e-6)
        # independently: teacher forcing through the training forward pass
        tokens = nav.prepare(text, floor, "O-0").tokens
        batch = make_batch([BatchItem(tokens, floor, "O-0", list(r.behaviors))], nav.vocabs)
        with torch.inference_mode():
            nav.model.eval()
            logp = torch.log_softmax(nav.model(batch).float(), dim=-1)[0]
        want = sum(float(logp[t, int(batch.targets[0, t])]) for t in range(steps))
        assert r.log_prob == pytest.approx(want, abs=1e-4)
    by_plan = {}
    for r in results.values():
        by_plan.setdefault(tuple(r.behaviors), set()).add((round(r.step_confidence, 6),
                                                          round(r.confidence, 6)))
    assert all(len(c) == 1 for c in by_plan.values())


def test_plans_that_go_nowhere_are_warned(nav, floor):
    from navplan.api import plan_warnings
    p = nav.prepare("go out of the office and turn left and enter the room", floor, "O-0")
    back = floor.walk("O-0", ["oor", "ior"])      # out of O-0 and straight back in
    assert back.executable and set(back.end_nodes) == {"O-0"}
    warned = plan_warnings(p, ["oor", "ior"], back)
    assert any("ends where it started (O-0)" in w for w in warned)
    assert not any("where to end" in w for w in warned)       # "enter" says where
    few = nav.prepare("turn left", floor, "O-0")
    warned = plan_warnings(few, ["ool"], floor.walk("O-0", ["ool"]))
    assert any("only 2 word(s)" in w and "left, turn" in w for w in warned)
    assert any("does not say where to end" in w for w in warned)
    r = nav.translate("go out of the office, turn left, walk down the corridor and enter the "
                      "kitchen", floor, "O-0")
    assert not any("word(s) of the instruction" in w or "where to end" in w for w in r.warnings)


def test_one_navigator_from_many_threads_on_more_inline_maps_than_its_caches_hold(
        nav, monkeypatch):
    """The service's two lanes (a navigator and its fork) and the ROS worker share caches; with
    more maps than a cache holds, every lookup meets evictions from other threads. Each
    answer must still be the one a lone thread gets."""
    from navplan.core.cache import IdentityCache
    from navplan.decode import mask
    doc = json.loads((EXAMPLES / "floor.json").read_text())
    texts = ["go out of the office and turn left", "walk down the corridor then turn right",
             "enter the kitchen on your left", "go straight and enter the room"]
    want = {(t, k): nav.translate(t, doc, "O-0", k).behaviors
            for t in texts for k in ("masked", "beam", "greedy")}
    fork = nav.fork()
    for n in (nav, fork):   # a few entries each, so that nearly every lookup is an eviction
        monkeypatch.setattr(n, "_graph_cache", IdentityCache(3))
    monkeypatch.setattr(nav, "_batch_cache", IdentityCache(2))
    monkeypatch.setattr(fork, "_batch_cache", nav._batch_cache)    # shared, as _ROWS is
    rows = IdentityCache(2)
    rows.put(nav.vocabs.behaviors, IdentityCache(2))
    monkeypatch.setattr(mask, "_ROWS", rows)
    errors, wrong = [], []

    def hammer(k):
        who = (nav, fork)[k % 2]
        try:
            for i in range(12):
                t, kind = texts[(k + i) % len(texts)], ("masked", "beam", "greedy")[i % 3]
                # a new inline map object every time (the service parses each request's map)
                got = who.translate(t, json.loads(json.dumps(doc)), "O-0", kind).behaviors
                if got != want[(t, kind)]:
                    wrong.append((t, kind, got))
        except Exception as e:   # noqa: BLE001 - any failure in a thread is the test's failure
            errors.append(repr(e))
    run_threads(hammer, 8, 1e-5)
    assert not errors and not wrong, (errors[:3], wrong[:3])


# ------------------------------------------------------------------ text that says nothing

@settings(max_examples=200, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(alphabet=st.sampled_from(list("0123456789 ,.;:!?[]()-'\"\t#%/") + ["٣", "①"]),
               min_size=1, max_size=40))
def test_digits_and_punctuation_alone_are_refused(nav, floor, text):
    """Numbers and punctuation say which door only beside a word: alone ("[1,2,3]", "1 2 3")
    they got a confident plan (0.993) to a room nobody named."""
    from navplan.core.errors import NavplanError
    with pytest.raises(NavplanError, match="no word of the instruction is known|is empty"):
        nav.prepare(text, floor, "O-0")


@pytest.mark.parametrize("text, guess", [("left", True), ("go left 1 2 3 4", True),
                                         ("the the the", True),
                                         ("go out of the office and turn left", False)])
def test_a_plan_from_too_few_words_is_flagged_a_guess(nav, floor, text, guess):
    r = nav.translate(text, floor, "O-0")
    assert r.guess is guess and r.to_dict()["guess"] is guess
    assert any("mostly a guess" in w for w in r.warnings) is guess


def test_a_start_that_is_not_text_says_so(nav, floor):
    from navplan.core.errors import NavplanError
    with pytest.raises(NavplanError, match="the start node must be text, a node id such as O-0, not the int 3"):
        nav.translate("go out and turn left", floor, 3)
