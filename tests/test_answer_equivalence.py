"""The default answer from one decode loop (decode/candidates.py) is the answer of the separate
passes it replaced (greedy, beam, a teacher-forced read-back): the same plans, alternatives and
clarify, the numbers within scripts/answer_equivalence.py's tolerances. Here on a fixed
subset of the floors dev set, one request at a time and as one batch; the script runs every
floors dev item and 500 of the dataset's dev split."""
import importlib.util
from pathlib import Path

import pytest

from navplan.api import Navigator

SCRIPT = Path(__file__).resolve().parent.parent / "scripts" / "answer_equivalence.py"


def _script():
    spec = importlib.util.spec_from_file_location("answer_equivalence", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def both():
    new = Navigator.load()
    old = new.fork()
    old.one_pass = False
    return new, old


def test_one_pass_answers_are_the_separate_passes_answers(both):
    eq = _script()
    new, old = both
    items = eq.requests(every=12, dev=0)          # 39 items, every building
    assert len(items) > 30
    for rid, text, m, start in items:
        a = new.run([new.prepare(text, m, start)])[0]
        b = old.run([old.prepare(text, m, start)])[0]
        assert not eq.differences(a, b), (rid, eq.differences(a, b))


def test_one_pass_answers_as_a_batch(both):
    """Several requests, on several maps, in one batch: each example's rows stay its own."""
    eq = _script()
    new, old = both
    items = eq.requests(every=37, dev=0)
    a = new.run([new.prepare(text, m, start) for _, text, m, start in items])
    b = old.run([old.prepare(text, m, start) for _, text, m, start in items])
    for (rid, *_), x, y in zip(items, a, b):
        assert not eq.differences(x, y), (rid, eq.differences(x, y))


def test_the_loop_keeps_each_candidates_read_back_score(both):
    """The numbers the loop keeps are the read-back's: the greedy plan's, the beam's and the
    route walks' (an unfinished plan, cut at the length limit, has none and is read back)."""
    import torch
    from navplan.data.batch import make_batch
    from navplan.decode import encode
    from navplan.decode.candidates import candidates_in_one_pass
    from navplan.decode.ensemble import Ensemble
    from navplan.decode.plan import Plan
    from navplan.decode.rerank import route_plans, route_searches
    from navplan.decode.score import plan_step_log_probs
    eq = _script()
    new, _ = both
    _, text, m, start = eq.requests(every=1, dev=0)[5]
    batch = make_batch([new.prepare(text, m, start)], new.vocabs)
    with torch.inference_mode():
        memory = encode(new.model, batch)
        forced = route_plans(route_searches(batch))
        greedy, beams, routes = candidates_in_one_pass(Ensemble.of(new.model), batch, [memory],
                                                       forced, 5, 5, 0.0, False)
        plans = greedy + beams[0] + [Plan(list(p)) for p in forced[0]]
        kept = [greedy[0].read_back] + [p.read_back for p in beams[0]] + routes[0]
        for p, lp in zip(plans, kept):
            st = plan_step_log_probs(new.model, batch, [p], memory)[0]
            assert lp == pytest.approx(float(sum(st)), abs=1e-5)


def test_one_requests_loop_runs_one_row_per_distinct_walk(both, monkeypatch):
    """One request's loop runs a row per distinct walk among its rows that still walk (rows
    that took the same behaviors share a state): one row at the first step, then fewer than
    the 1 + beam + route candidates of a batch's example, as many as their distinct walks."""
    import torch
    from navplan.data.batch import make_batch
    from navplan.decode import encode
    from navplan.decode import candidates as cand
    from navplan.decode.ensemble import Ensemble
    from navplan.decode.rerank import route_plans, route_searches
    eq = _script()
    new, _ = both
    _, text, m, start = eq.requests(every=1, dev=0)[5]
    batch = make_batch([new.prepare(text, m, start)], new.vocabs)
    rows, walks = [], []
    real = cand.CandidateSearch._advance_one

    def counted(self, logp, step, read):
        rows.append(logp.shape[0])
        walks.append(len({self.walks[r] for r in range(self.width) if self.runs[r] >= 0}))
        return real(self, logp, step, read)

    monkeypatch.setattr(cand.CandidateSearch, "_advance_one", counted)
    with torch.inference_mode():
        memory = encode(new.model, batch)
        forced = route_plans(route_searches(batch))
        cand.candidates_in_one_pass(Ensemble.of(new.model), batch, [memory], forced, 5, 5,
                                    1.0, False)
    width = 1 + 5 + len(forced[0])
    assert rows[0] == 1 and rows == walks, (rows, walks)
    assert max(rows) < width and sum(rows) < width * len(rows) / 2, (rows, width)
