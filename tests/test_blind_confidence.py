"""The confidence of drawn maps is fitted on the held-out floors sets' answers as they were
measured (scripts/replay_blind.py, scripts/fit_rerank.py): the replayed files are those
measurements, and the fit learns from answers that were too sure."""
import importlib.util
import json
import random
from pathlib import Path

import pytest

from navplan.decode.rerank import FEATURES

ROOT = Path(__file__).resolve().parent.parent


def _script(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


BLIND = sorted(ROOT.glob("results/floors-check*/answers.json"))


@pytest.mark.parametrize("path", BLIND, ids=[p.parent.name for p in BLIND])
def test_replayed_answers_are_the_measurement(path):
    """Every replayed answer is right where the measurement's routes.json says it was, and the
    replay covers every request the measurement answered."""
    replay = json.loads(path.read_text())
    measured = json.loads((path.parent / "routes.json").read_text())
    assert replay["replayed_commit"] == measured["commit"]
    assert replay["features_names"] == list(FEATURES)
    then = {i["id"]: i for i in measured["items"] if i["pred"]}
    rows = {r["id"]: r for r in replay["rows"]}
    assert set(rows) == set(then)
    for i, item in then.items():
        r = rows[i]
        assert r["exact"] == bool(r["gold"][r["chosen"]]) == item["exact"], i
        assert abs(sum(r["probs"]) - 1) < 1e-6 and r["chosen"] < len(r["gold"])


def _rows(n, rng, sure_but_wrong):
    """Answers whose reranker says 0.95; those with a small margin are right only half the
    time when ``sure_but_wrong``."""
    out = []
    g = {f: i for i, f in enumerate(FEATURES)}
    for k in range(n):
        small = k % 2 == 0
        probs = [0.95, 0.05]
        feats = [[0.0] * len(FEATURES) for _ in probs]
        feats[0][g["greedy"]] = 1.0 if not small else 0.0
        feats[0][g["route_top"]] = 1.0
        feats[1][g["greedy"]] = 1.0 if small else 0.0
        right = rng.random() < (0.5 if small and sure_but_wrong else 0.97)
        out.append({"id": f"x{k}", "group": f"b{k % 3}", "set": "blind", "destination": False,
                    "features": feats, "gold": [right, not right], "greedy": [not small, small],
                    "route_top": [True, False], "chosen": 0, "probs": probs})
    return out


class _AsMeasured:
    """Stands for fit_rerank.NewBuildings with the answers as they are given."""

    def __init__(self, blind):
        self.blind = blind

    def answered(self, target, without=frozenset()):
        return self.blind[target]

    def for_confidence(self, without=frozenset()):
        return [r for s, rs in self.blind.items() if s not in without for r in rs]


def test_the_confidence_model_learns_where_the_reranker_was_too_sure():
    fit = _script("fit_rerank")
    rng = random.Random(0)
    blind = {f"set{i}": _rows(120, rng, True) for i in range(3)}
    out = fit.blind_confidence(_AsMeasured(blind))
    assert out["kept"]
    assert out["log_loss"]["confidence_model"] < out["log_loss"]["reranker"]
    # the reranker said 95% throughout; the model, fitted set by set, says about what was right
    left_out = out["left_out"]
    assert abs(left_out["mean_confidence"] - left_out["accuracy"]) < 3
    assert out["reranker_alone"]["mean_confidence"] > 94
    model = fit.fit_confidence([r for rs in blind.values() for r in rs], out["l2"])
    sure = [fit.confident(r, model)[0] for r in blind["set0"]]
    disagreed = [c for c, r in zip(sure, blind["set0"]) if r["greedy"][1]]
    agreed = [c for c, r in zip(sure, blind["set0"]) if r["greedy"][0]]
    assert max(disagreed) < 0.7 < min(agreed)


def test_a_set_is_answered_by_weights_fitted_without_its_buildings(monkeypatch):
    """The held-out sets joined the floors dev set: their buildings' dev rows (the same
    instructions) and their own answers stay out of the weights that answer them."""
    fit = _script("fit_rerank")
    rng = random.Random(1)
    blind = {f"set{i}": [dict(r, group=f"s{i}-{r['group']}") for r in _rows(12, rng, False)]
             for i in range(3)}
    dev = [dict(r, set="floors") for rs in blind.values() for r in rs]
    seen = []
    real = fit.fit

    def recording(train, *a, **k):
        seen.append({r["group"] for r in train})
        return real(train, *a, **k)

    monkeypatch.setattr(fit, "fit", recording)
    new = fit.NewBuildings(dev, blind, 0.01, 1.0, 3.0)
    new.answered("set0")
    assert not any(g.startswith("s0-") for g in seen[-1])
    assert any(g.startswith("s1-") for g in seen[-1])
    new.answered("set1", frozenset({"set0"}))
    assert not any(g.startswith(("s0-", "s1-")) for g in seen[-1])
    assert 0 <= new.accuracy() <= 100
