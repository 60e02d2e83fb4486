"""Landmarks read as names are (Config.name_landmarks, data/names.py): a landmark the words
name is found on the map by its one spelling whatever the vocabulary, the words and the
triplets carrying it get codes of their own, a checkpoint without the lever grows into one that
has it without changing what it computes, and a model that reads them counts doors from a
landmark it never saw in training."""
from __future__ import annotations

import random

import pytest
import torch

from conftest import overfit, tiny_config, tiny_dataset
from navplan.core.config import Config
from navplan.core.errors import NavplanError
from navplan.data.batch import BatchItem, Vocabs, known_attributes, make_batch, name_codes
from navplan.data.landmarks import landmark_key
from navplan.data.names import LANDMARK_WORD, N_TRIPLET_CODES, landmark_mentions
from navplan.data.tokenize import tokenize
from navplan.data.vocab import Vocab
from navplan.decode.dispatch import decode
from navplan.maps.graph import Map, Triplet
from navplan.model.factory import new_model
from navplan.model.translator import grown_table


def corridor(n_doors: int, landmark: str | None = None, at: int = 0) -> Map:
    """O-0's corridor to the east, doors O-1..O-n on the left, ``landmark`` on the cf step that
    arrives at slot ``at`` (as a user's layout map puts a slot's landmarks)."""
    doors = [f"O-{k}" for k in range(n_doors + 1)]
    pos = [f"C-1 nt {d} E" for d in doors]
    t = [Triplet("O-0", "ool", pos[0])]
    for i, d in enumerate(doors):
        t.append(Triplet(pos[i], "iol", d))
        if i + 1 < len(pos):
            lm = (landmark,) if landmark and i + 1 == at else ()
            t.append(Triplet(pos[i], "cf", pos[i + 1], lm))
    return Map(t, name="corridor")


def test_a_landmark_is_matched_by_its_one_spelling():
    assert landmark_key("Windows") == "window" and landmark_key("1shelf-l") == "shelf"
    assert landmark_key("couch") == "sofa" and landmark_key("stairs") == "stair"
    m = corridor(3, "window", at=2)
    toks = tokenize("Exit, turn left, pass the windows and enter the first door.")
    found = landmark_mentions(m, toks)
    assert [toks[i] for i, _ in found] == ["windows"]
    assert [m.triplets[j].dst for j in found[0][1]] == ["C-1 nt O-2 E"]
    assert landmark_mentions(m, tokenize("enter the first door")) == []
    assert landmark_mentions(corridor(3), toks) == []          # a map without that landmark


def test_landmark_codes_ride_on_the_name_codes_only_with_the_lever():
    m = corridor(3, "printer", at=2)
    toks = tokenize("Exit office 0 and turn left; office 3 is the first door after the printer.")
    words = Vocab.build(toks)
    nodes = Vocab.build(p for n in m.nodes for p in n.split() if p != "nt")
    vocabs = Vocabs(words, nodes, Vocabs.build([], []).behaviors,
                    Vocab(["<pad>", "<unk>", "printer"]))
    batch = make_batch([BatchItem(toks, m, "O-0", None)], vocabs)
    plain_w, plain_t = name_codes(batch)
    w, t = name_codes(batch, landmarks=True)
    assert [toks[i] for i in range(len(toks)) if w[0, i] == LANDMARK_WORD] == ["printer"]
    carrying = {j for j, tr in enumerate(m.triplets) if tr.attributes}
    assert {j for j in range(len(m.triplets)) if t[0, j] >= N_TRIPLET_CODES} == carrying
    # everything else is the names' code as it was: office 3 is still the goal named
    assert torch.equal(torch.where(w == LANDMARK_WORD, 0, w), plain_w)
    assert torch.equal(t % N_TRIPLET_CODES, plain_t) and int(plain_t.max()) > 0
    assert int(plain_w.max()) < LANDMARK_WORD and int(plain_t.max()) < N_TRIPLET_CODES


def test_a_landmark_the_vocabulary_lacks_is_left_out_not_read_as_unk():
    vocab = Vocab(["<pad>", "<unk>", "sofa", "window"])
    assert known_attributes(("couch", "Windows", "stairs"), vocab) == [2, 3]


def test_the_lever_needs_names():
    with pytest.raises(NavplanError, match="name_landmarks"):
        Config(name_landmarks=True)


def test_grown_tables_begin_neutral():
    old = torch.randn(4, 3)
    grown = grown_table(old, 6, "repeat")
    assert torch.equal(grown[:4], old) and torch.equal(grown[4:], old[:2])
    zero = grown_table(old, 6, "zero")
    assert torch.equal(zero[:4], old) and not zero[4:].any()


def test_a_run_with_the_lever_starts_from_a_checkpoint_without_it(tmp_path, glove):
    """--init-from a names model: the landmark codes' rows begin as the codes they extend, so
    the new run's first dev score is the checkpoint's, and the run records the grown tables."""
    from navplan.experiments.train import train
    ds = tiny_dataset()
    first = train(ds, tiny_config(glove, epochs=10, names=True), tmp_path / "a", progress=False)
    trained = torch.load(first, weights_only=False)
    train(ds, tiny_config(glove, epochs=1, lr=1e-9, names=True, name_landmarks=True),
          tmp_path / "b", progress=False, init_from=first)
    tuned = torch.load(tmp_path / "b" / "last.pt", weights_only=False)
    assert tuned["history"][0]["dev_M@0"] == trained["history"][trained["epoch"] - 1]["dev_M@0"]
    assert tuned["trained_by"][0]["init_from"]["grown"] == ["name_triplets.weight",
                                                            "name_words.weight"]


def _examples(rng: random.Random, landmarks: list[str], n: int) -> list[BatchItem]:
    """Leave O-0 to the left and enter the first door after the landmark: nothing else says
    which door (no room is named), and the landmark's slot is drawn at random."""
    out = []
    for _ in range(n):
        at = rng.randrange(1, 5)
        lm = rng.choice(landmarks)
        m = corridor(5, lm, at=at)
        words = tokenize(f"exit the office and turn left . pass the {lm} and enter the "
                         f"first door after it .")
        out.append(BatchItem(words, m, "O-0", ["ool"] + ["cf"] * at + ["iol"]))
    return out


def test_a_model_that_reads_landmarks_counts_from_one_it_never_saw(glove):
    """Trained with printers, sofas and clocks, asked with stairs and fountains, words its
    vocabulary does not hold. Its attribute vocabulary is empty, so the landmark codes alone
    say where a landmark is (given the attribute words too, this tiny model learns those by
    heart and gets 5 of 24 new ones)."""
    rng = random.Random(0)
    train = _examples(rng, ["printer", "sofa", "clock"], 48)
    words = Vocab.build(t for ex in train for t in ex[0])
    nodes = Vocab.build(p for _, m, _, _ in train for n in m.nodes for p in n.split()
                        if p != "nt")
    vocabs = Vocabs(words, nodes, Vocabs.build([], []).behaviors,
                    Vocab(["<pad>", "<unk>"]))
    torch.manual_seed(0)
    model = new_model(tiny_config(glove, names=True, name_landmarks=True, location_input=True,
                                  hidden=32), vocabs, quiet=True)
    overfit(model, make_batch(train, vocabs), steps=400)
    test = _examples(random.Random(1), ["stairs", "fountain"], 24)
    assert "stairs" not in vocabs.words and "stairs" not in vocabs.attributes
    plans = decode(model, make_batch([t._replace(behaviors=None) for t in test], vocabs), "masked")
    right = sum(p.behaviors == gold for p, (_, _, _, gold) in zip(plans, test))
    assert right >= 22, f"{right} of {len(test)}"
