"""Metrics on hand-worked cases (behavior sequences; start and goal nodes excluded)."""
import pytest

from navplan.core.errors import NavplanError
from navplan.experiments.metrics import edit_distance, f1, paired_gap, plan_behaviors, score


@pytest.mark.parametrize("a, b, d", [
    ([], [], 0),
    (["cf"], [], 1),
    ([], ["cf", "lt"], 2),
    (["cf", "lt"], ["cf", "lt"], 0),
    (["cf", "lt"], ["cf", "rt", "lt"], 1),           # one insertion
    (["cf", "lt", "rt"], ["cf", "rt"], 1),           # one deletion
    (["ool", "cf", "lt"], ["oor", "cf", "lt"], 1),   # one substitution
    (["lt", "rt"], ["rt", "lt"], 2),                 # no transpositions in Levenshtein
    (list("kitten"), list("sitting"), 3),
])
def test_edit_distance(a, b, d):
    assert edit_distance(a, b) == d
    assert edit_distance(b, a) == d


def test_f1_hand_worked():
    # overlap: cf once, lt once -> 2; precision 2/3, recall 2/4; F1 = 2PR/(P+R) = 4/7
    assert f1(["cf", "cf", "lt"], ["cf", "lt", "lt", "rt"]) == pytest.approx(4 / 7)
    assert f1(["cf", "lt"], ["lt", "cf"]) == 1.0                 # a bag: order does not matter
    assert f1(["cf"], ["lt"]) == 0.0
    assert f1(["cf", "cf"], ["cf"]) == pytest.approx(2 / 3)      # P 1/2, R 1


def test_f1_empty():
    assert f1([], []) == 1.0
    assert f1([], ["cf"]) == 0.0
    assert f1(["cf"], []) == 0.0


def test_score_corpus_percentages():
    preds = [["ool", "cf", "ior"], [], ["cf", "lt", "rt"], ["sp"]]
    golds = [["ool", "cf", "ior"], ["rt"], ["cf", "rt"], []]
    # EDs 0, 1, 1, 1; F1s 1, 0, 0.8, 0
    s = score(preds, golds, goal_reached=[True, False, True, False])
    assert s["n"] == 4
    assert s["F1"] == pytest.approx(100 * 1.8 / 4)
    assert (s["M@0"], s["M@1"], s["M@2"]) == (25.0, 100.0, 100.0)
    assert s["ED"] == pytest.approx(0.75)
    assert s["goal"] == 50.0
    assert "goal" not in score(preds, golds)


def test_score_empty_predictions_and_gold():
    s = score([[], []], [[], ["cf", "lt", "rt"]])
    assert s["F1"] == 50.0 and s["M@0"] == 50.0 and s["M@2"] == 50.0
    assert s["ED"] == pytest.approx(1.5)


def test_score_rejects_misaligned_and_empty():
    with pytest.raises(NavplanError):
        score([["cf"]], [])
    with pytest.raises(NavplanError):
        score([], [])
    with pytest.raises(NavplanError):
        score([["cf"]], [["cf"]], goal_reached=[True, False])


def test_plan_behaviors_formats():
    assert plan_behaviors("O-3 ool C-2 cf R-0") == (["ool", "cf"], ["O-3", "C-2", "R-0"])
    assert plan_behaviors(["O-3", "ool", "C-2"]) == (["ool"], ["O-3", "C-2"])
    assert plan_behaviors("R-0") == ([], ["R-0"])
    assert plan_behaviors("ool cf  ior\n") == (["ool", "cf", "ior"], None)
    assert plan_behaviors("") == ([], None)
    assert plan_behaviors("   ") == ([], None)


@pytest.mark.parametrize("line, token", [
    ("ool xyz cf", "xyz"),           # behaviors-only with an unknown token
    ("ool C-2", "C-2"),              # starts like behaviors-only, then a node
    ("O-3 ool", "ool"),              # node format with even length
    ("O-3 xyz C-2", "xyz"),          # node format, unknown behavior
    ("O-3 ool cf", "cf"),            # node format, behavior where the goal node goes
])
def test_plan_behaviors_errors(line, token):
    with pytest.raises(NavplanError) as ei:
        plan_behaviors(line, file="p.txt", line=4)
    assert (ei.value.file, ei.value.line, ei.value.token) == ("p.txt", 4, token)


def test_paired_gap_no_difference_is_not_significant():
    same = [[1.0, 0.0, 1.0, 0.0] * 25]
    t = paired_gap(same, same, rounds=2000)
    assert t["gap"] == 0.0 and t["p"] == 1.0 and t["ci95"] == [0.0, 0.0] and t["n"] == 100


def test_paired_gap_finds_a_real_difference_and_averages_seeds():
    rng = [i % 10 for i in range(200)]
    worse = [[float(r < 3) for r in rng], [float(r < 4) for r in rng]]   # 30% and 40% exact
    better = [[float(r < 6) for r in rng], [float(r < 6) for r in rng]]  # 60% on both seeds
    t = paired_gap(better, worse, rounds=2000)
    assert t["gap"] == pytest.approx(25.0)  # 60 - mean(30, 40)
    assert 0 < t["ci95"][0] < 25.0 < t["ci95"][1]
    assert t["p"] < 0.01
    # swapping the systems flips the sign, not the evidence
    flipped = paired_gap(worse, better, rounds=2000)
    assert flipped["gap"] == pytest.approx(-25.0) and flipped["p"] < 0.01


def test_paired_gap_a_few_lucky_examples_are_noise():
    worse = [[0.0] * 100]
    better = [[1.0, 0.0] + [0.0] * 98]  # one example of a hundred
    assert paired_gap(better, worse, rounds=2000)["p"] > 0.3


def test_paired_gap_rejects_different_examples():
    with pytest.raises(NavplanError, match="same examples"):
        paired_gap([[1.0, 0.0]], [[1.0, 0.0, 1.0]])
