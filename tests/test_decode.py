"""The decoders' shared map mask, and what greedy and beam search make of it."""
from __future__ import annotations

import pytest
import torch

from navplan.data.batch import BatchItem, Vocabs, make_batch
from navplan.decode.beam import beam_decode
from navplan.decode.greedy import greedy_decode
from navplan.decode.mask import allowed_rows
from navplan.maps.graph import Map, Triplet

from conftest import build

# O-1 leaves to the corridor C-1, which leads into room R-1; C-9 is a dead end (no way out).
MAP = Map([Triplet("O-1", "ool", "C-1"), Triplet("C-1", "ior", "R-1"),
           Triplet("C-1", "cf", "C-9")], name="m")
VOCABS = Vocabs.build([["go"]], [MAP])


def allowed(frontier, step, require_room=False):
    row = allowed_rows([MAP], [frozenset(frontier)], VOCABS, step, require_room)[0]
    return {VOCABS.behaviors.itos[i] for i, ok in enumerate(row) if ok}


def test_eos_after_the_first_step_or_where_nothing_is_executable():
    assert allowed({"O-1"}, 0) == {"ool"}                  # a plan has at least one step...
    assert allowed({"O-1"}, 1) == {"ool", "<eos>"}
    assert allowed({"C-9"}, 0) == {"<eos>"}                # ...unless it cannot take one
    assert allowed({"C-9"}, 3) == {"<eos>"}
    assert allowed({"C-1", "C-9"}, 2) == {"ior", "cf", "<eos>"}


def test_require_room_ends_only_where_the_robot_can_be_in_a_room():
    assert allowed({"C-1"}, 2, require_room=True) == {"ior", "cf"}
    assert allowed({"R-1"}, 2, require_room=True) == {"<eos>"}
    assert allowed({"C-9"}, 2, require_room=True) == set()   # a dead end in a corridor: no plan


@pytest.fixture(scope="module")
def model(glove):
    return build(glove)


def test_greedy_and_beam_agree_on_a_start_with_no_way_out(model):
    ds, net = model
    ex = ds.examples["train"][0]
    dead_end = Map([Triplet("C-1", "ior", "O-1")], name="one-way")   # nothing leaves O-1
    batch = make_batch([BatchItem(ex.tokens, dead_end, "O-1")], net.vocabs)
    greedy = greedy_decode(net, batch, masked=True)[0]
    beam = beam_decode(net, batch, beam=3)[0]
    assert greedy.behaviors == beam.behaviors == []
    # both ended with <eos>, whose probability is the plan's (greedy renormalises over the
    # one allowed token; beam scores it under the model)
    assert greedy.step_probs == [1.0] and beam.log_prob < 0


def test_beam_of_width_one_is_masked_greedy(model):
    ds, net = model
    exs = ds.examples["train"]
    batch = make_batch([BatchItem(e.tokens, ds.maps[e.map_id], e.start) for e in exs], net.vocabs)
    with torch.inference_mode():
        greedy = greedy_decode(net, batch, masked=True)
        beam = beam_decode(net, batch, beam=1)
    assert [p.behaviors for p in beam] == [p.behaviors for p in greedy]


def test_map_mask_rows_are_kept_per_behavior_vocabulary():
    """A row holds behavior ids: two vocabularies that order the behaviors differently must not
    share the rows the first one cached for the same map."""
    from types import SimpleNamespace

    from navplan.core.domain import BEHAVIORS
    from navplan.maps.graph import Map, Triplet
    from navplan.data.vocab import EOS, PAD, Vocab
    from navplan.decode.mask import allowed_rows
    m = Map([Triplet("O-1", "ool", "C-1"), Triplet("C-1", "iol", "K-1")])

    def vocabs(order):
        beh = Vocab([PAD, EOS, *order], unk=None)
        return SimpleNamespace(behaviors=beh, eos=beh.stoi[EOS])
    for v in (vocabs(BEHAVIORS), vocabs(tuple(reversed(BEHAVIORS)))):
        row = allowed_rows([m], [frozenset(["O-1"])], v, step=0)[0]
        assert [v.behaviors.itos[i] for i, ok in enumerate(row) if ok] == ["ool"]


def test_every_decoder_takes_an_ensemble_and_one_model_is_an_ensemble_of_one(model, glove):
    from navplan.decode import DECODERS, DecodeSpec, Ensemble, decode
    ds, net = model
    other = build(glove, seed=2)[1]
    exs = ds.examples["train"]
    batch = make_batch([BatchItem(e.tokens, ds.maps[e.map_id], e.start) for e in exs], net.vocabs)
    pair = Ensemble([net, other])
    plans = {}
    for name in DECODERS:
        alone = decode(net, batch, name)
        assert [p.behaviors for p in decode(Ensemble([net]), batch, name)] == \
            [p.behaviors for p in alone]
        plans[name] = [p.behaviors for p in decode(pair, batch, name)]
    # the ensemble's masked greedy is the walk beam search of width one takes on the members'
    # mean probabilities (what reproduce's ensemble rows used to decode with)
    assert plans["masked"] == [p.behaviors for p in decode(pair, batch, DecodeSpec("beam",
                                                                                   beam=1))]
    from types import SimpleNamespace
    with pytest.raises(ValueError, match="share vocabularies"):   # another dataset's model
        Ensemble([net, SimpleNamespace(vocabs=VOCABS)])


def test_beam_stops_sooner_with_the_plans_of_the_search_run_to_its_end():
    """An example stops once no live walk can finish among the plans read (log p only falls,
    a plan has at most max_len steps): the bundled model's plans and n-best lists on the
    example floor are those of the search without the stop, at several alphas and widths,
    and the search takes fewer steps."""
    from navplan.api import Navigator, as_map
    from navplan.decode.beam import BeamSearch
    from navplan.decode.mask import MapMask
    from navplan.decode.search import search
    from conftest import EXAMPLES
    nav = Navigator.load()
    floor = as_map(EXAMPLES / "floor.json")
    lines = [ln.split("\t") for ln in (EXAMPLES / "instructions.txt").read_text().splitlines()
             if ln.strip() and not ln.startswith("#")]
    items = [BatchItem(p.tokens, floor, start) for start, text in lines
             for p in [nav.prepare(text, floor, start)]]
    items += [BatchItem(items[0].tokens, floor, s) for s in ("O-3", "K-0", "R-1")]   # other starts
    batch = make_batch(items, nav.vocabs, device=nav.device)
    max_len = nav.model.config.max_decode_len

    def run(width, alpha, keep, stop):
        strategy = BeamSearch(width, alpha, MapMask(), keep=keep,
                              max_len=max_len if stop else None)
        steps = []
        advance = strategy.advance
        strategy.advance = lambda logp, step: steps.append(step) or advance(logp, step)
        search(nav.model, batch, strategy, max_len)
        return strategy, len(steps)

    def same(a, b):
        return [[(p.behaviors, round(p.log_prob, 5)) for p in plans] for plans in a] == \
            [[(p.behaviors, round(p.log_prob, 5)) for p in plans] for plans in b]

    sooner = 0
    for width, alpha in ((3, 1.0), (5, 1.0), (5, 0.5), (5, 2.0), (8, 1.0)):
        for keep in (1, 5):
            fast, fast_steps = run(width, alpha, keep, stop=True)
            full, full_steps = run(width, alpha, keep, stop=False)
            assert same(fast.ranked(keep), full.ranked(keep)), (width, alpha, keep)
            if keep == 1:
                assert same([[p] for p in fast.plans()], [[p] for p in full.plans()])
            assert fast_steps <= full_steps == max_len
            sooner += fast_steps < full_steps
    assert sooner >= 8, sooner


def test_greedy_and_beam_are_search_strategies():
    """The decode loop's interface is a typed protocol (decode.search.SearchStrategy) that
    both strategies meet."""
    from navplan.decode.beam import BeamSearch
    from navplan.decode.greedy import GreedySearch
    from navplan.decode.mask import MapMask
    from navplan.decode.search import SearchStrategy
    assert isinstance(GreedySearch(MapMask()), SearchStrategy)
    assert isinstance(BeamSearch(3, 1.0, MapMask()), SearchStrategy)
    assert not isinstance(object(), SearchStrategy)
