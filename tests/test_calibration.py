"""What ``confidence`` means (navplan.translate.calibration): the fitting on synthetic samples whose
right answer is known, the record in a checkpoint, the answers that read it, and
`navplan calibrate` end to end on a tiny dataset."""
from __future__ import annotations

import json
import math
import random

import pytest

from navplan.api import MAX_ALTERNATIVES, Navigator
from navplan.core.errors import NavplanError
from navplan.translate.calibration import (Calibration, Sample, choose_margin, clarify_cases, ece,
                                           fit, fit_isotonic, fit_temperature, reliability, shares)

from conftest import EXAMPLES, tiny_checkpoint, write_tiny


def synthetic(n: int, t_true: float, seed: int = 0) -> list[Sample]:
    """Samples whose candidates are right with probability softmax(log p / t_true): a model
    overconfident by the temperature ``t_true``."""
    rng = random.Random(seed)
    out = []
    for _ in range(n):
        lps = sorted((rng.gauss(0, 3) for _ in range(4)), reverse=True)
        p = shares(lps, t_true)
        right = rng.choices(range(4), weights=p)[0]
        out.append(Sample(lps, [i == right for i in range(4)]))
    return out


def test_shares_are_a_softmax():
    assert shares([0.0, 0.0]) == [0.5, 0.5]
    assert shares([math.log(3), 0.0]) == pytest.approx([0.75, 0.25])
    assert sum(shares([-1.0, -5.0, -9.0], 2.5)) == pytest.approx(1.0)


def test_temperature_fit_recovers_the_temperature_and_calibrates():
    samples = synthetic(3000, 2.0)
    t = fit_temperature(samples)
    assert t == pytest.approx(2.0, rel=0.15)
    raw = [shares(s.log_probs)[0] for s in samples]
    y = [s.correct[0] for s in samples]
    cal = [shares(s.log_probs, t)[0] for s in samples]
    assert ece(cal, y) < 0.03 < ece(raw, y)


def test_isotonic_is_monotone_and_the_reliability_table_counts_every_sample():
    xs, ys = fit_isotonic([0.1, 0.2, 0.3, 0.4, 0.5], [True, False, True, False, True])
    assert ys == sorted(ys) and len(xs) == len(ys)
    rows = reliability([0.05, 0.95, 1.0, 0.5], [False, True, True, True])
    assert sum(r["n"] for r in rows) == 4 and rows[-1]["n"] == 2


def test_fit_chooses_on_dev_and_records_how():
    cal, cv = fit(synthetic(600, 2.0), "masked")
    assert cal.method in ("temperature", "isotonic") and cv[cal.method] <= cv["none"]
    assert 0 < cal.margin <= 1
    assert cal.fitted["split"] == "dev" and cal.fitted["examples"] == 600
    assert set(cal.fitted["cross_validated_ece"]) == {"none", "temperature", "isotonic"}
    with pytest.raises(NavplanError, match="at least 20 dev examples"):
        fit(synthetic(5, 2.0), "masked")


def test_the_margin_asks_where_the_second_plan_was_the_right_one():
    # the gold plan is second exactly where the two are close: a margin between separates
    close = [Sample([0.0, -0.1], [False, True]) for _ in range(10)]
    far = [Sample([0.0, -5.0], [True, False]) for _ in range(10)]
    cases = clarify_cases(close + far, Calibration())
    chosen = choose_margin(cases)
    assert chosen["f1"] == 1.0 and chosen["asked"] == 10


def test_a_corrupt_record_is_refused():
    with pytest.raises(NavplanError, match="corrupt calibration"):
        Calibration.of_checkpoint({"calibration": {"method": "temperature", "temperature": -1}})
    with pytest.raises(NavplanError, match="unknown calibration method"):
        Calibration.of_checkpoint({"calibration": {"method": "platt"}})
    assert Calibration.of_checkpoint({}).method == "none"


@pytest.fixture(scope="module")
def calibrated(tmp_path_factory):
    """A tiny checkpoint with a calibration record whose margin asks at every close call."""
    import torch
    path = tiny_checkpoint(tmp_path_factory.mktemp("cal") / "tiny.pt")
    ckpt = torch.load(path, weights_only=True)
    ckpt["calibration"] = Calibration("temperature", 2.0, margin=1.0).to_dict()
    torch.save(ckpt, path)
    return Navigator.load(path)


def test_answers_read_the_checkpoints_calibration(calibrated):
    """The model's own decoders' answers (the routes decoder's carry its reranker's
    probabilities instead: test_routes.py)."""
    nav = calibrated
    assert nav.info["calibration"]["method"] == "temperature"
    r = nav.translate("go out of the office and turn left", EXAMPLES / "floor.json", "O-0",
                      alternatives=MAX_ALTERNATIVES, decoder="masked")
    lps = [a["log_prob"] for a in r.alternatives]
    assert r.confidence == pytest.approx(shares(lps, 2.0)[0])
    assert r.alternatives[0]["behaviors"] == r.behaviors
    assert r.alternatives[0]["probability"] == r.confidence
    # distinct, executable, each with its end; the others best first
    plans = [tuple(a["behaviors"]) for a in r.alternatives]
    assert len(set(plans)) == len(plans) >= 2
    floor = nav.prepare("go", EXAMPLES / "floor.json", "O-0").map
    for a in r.alternatives:
        walk = floor.walk("O-0", a["behaviors"])
        assert walk.executable and sorted(walk.end_nodes) == a["end_nodes"]
    others = [a["probability"] for a in r.alternatives[1:]]
    assert others == sorted(others, reverse=True)
    assert r.clarify and r.clarify.startswith("Do you mean")      # margin 1: always asks
    assert len(nav.translate("go out", EXAMPLES / "floor.json", "O-0",
                             alternatives=1).alternatives) == 1
    with pytest.raises(NavplanError, match="alternatives must be an integer from 1"):
        nav.translate("go out", EXAMPLES / "floor.json", "O-0", alternatives=0)


def test_navplan_calibrate_writes_the_checkpoint_the_report_and_the_picture(tmp_path):
    """End to end on a tiny dataset: the calibrated checkpoint loads with its record, the
    report says the command, commit and date, and the test splits are only measured."""
    from conftest import TINY
    from navplan.apps.cli import main
    data = {**TINY, "dev": TINY["dev"] * 24}          # 24 dev examples: enough for 5 folds
    root = write_tiny(tmp_path / "data", data)
    model = tiny_checkpoint(tmp_path / "tiny.pt")
    out, report, png = tmp_path / "cal.pt", tmp_path / "cal", tmp_path / "cal.png"
    assert main(["calibrate", "--model", str(model), "--out", str(out), "--data", str(root),
                 "--report", str(report), "--picture", str(png)]) == 0
    nav = Navigator.load(out)
    assert nav.calibration.method in ("temperature", "isotonic")
    info = json.loads((tmp_path / "cal.json").read_text())
    assert "calibrate" in info["command"] and info["commit"] and info["date"]
    assert set(info["splits"]) == {"dev", "test", "test_diff_maps"}
    assert info["calibration"]["fitted"]["split"] == "dev"
    assert "Expected calibration error" in (tmp_path / "cal.md").read_text()
    assert png.stat().st_size > 1000
    # the output exists now: not overwritten without --force
    assert main(["calibrate", "--model", str(model), "--out", str(out), "--data",
                 str(root)]) == 2


def test_listed_probabilities_never_add_past_one():
    """Each candidate's share is mapped on its own; where the map lifts small shares the
    listed chances would add past 1: the others share what the plan leaves instead, in order,
    and clarify is still asked on the calibrated chances."""
    from types import SimpleNamespace

    from navplan.translate.alternatives import weigh
    from navplan.translate.calibration import Calibration
    from navplan.maps.mapfile import load_map
    from navplan.core.paths import EXAMPLE_FLOOR
    m = load_map(EXAMPLE_FLOOR)
    # a map that lifts every share: 0 -> 0.3, 1 -> 1
    cal = Calibration("isotonic", knots_x=[0.0, 1.0], knots_y=[0.3, 1.0], margin=0.2)
    others = [SimpleNamespace(behaviors=b) for b in (["ool", "ior"], ["oor", "iol"])]
    conf, alts, clarify = weigh(cal, m, "O-0", ["ool", "cf", "iol"], -0.5, others,
                                [-1.0, -3.0], 3)
    probs = [a["probability"] for a in alts]
    assert probs[0] == conf and sum(probs) <= 1.0 + 1e-9
    assert probs == sorted(probs, reverse=True)
    raw = cal.probabilities([-0.5, -1.0, -3.0])
    assert sum(raw) > 1                          # what was listed before
    assert (clarify is not None) == (raw[0] - raw[1] < cal.margin)
