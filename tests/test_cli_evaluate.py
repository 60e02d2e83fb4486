"""`navplan evaluate` (files mode) and `navplan data report`, through navplan.apps.cli.main.

The evaluate scores are checked against an independent implementation written here: edit
distance by memoized recursion (not the DP table), F1 from explicit per-token minimum counts and
the harmonic-mean identity F1 = 2*overlap / (|pred| + |gold|).
"""
import contextlib
import io
import json
import tempfile
from functools import lru_cache
from pathlib import Path
from unittest import mock

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from navplan.apps import cli
from navplan.core.domain import BEHAVIORS

# Only the commands under test: keeps these tests independent of other commands' imports.
MODULES = ["navplan.apps.cli.cmd_data", "navplan.apps.cli.cmd_evaluate"]


def run_cli(argv):
    out, err = io.StringIO(), io.StringIO()
    with mock.patch.object(cli, "COMMAND_MODULES", MODULES), \
            contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


# ------------------------------------------------------------------ independent reference

def ref_ed(a, b):
    @lru_cache(maxsize=None)
    def d(i, j):   # distance between a[i:] and b[j:]
        if i == len(a):
            return len(b) - j
        if j == len(b):
            return len(a) - i
        if a[i] == b[j]:
            return d(i + 1, j + 1)
        return 1 + min(d(i + 1, j), d(i, j + 1), d(i + 1, j + 1))
    return d(0, 0)


def ref_f1(p, g):
    if not p and not g:
        return 1.0
    overlap = sum(min(p.count(t), g.count(t)) for t in set(p))
    return 2 * overlap / (len(p) + len(g))


NODES = ["O-1", "O-2", "C-1", "C-2", "R-0"]
behaviors = st.lists(st.sampled_from(BEHAVIORS[:5]), max_size=7)  # few labels: overlaps happen


@st.composite
def plan_with_nodes(draw, min_size=0):
    bs = draw(st.lists(st.sampled_from(BEHAVIORS[:5]), min_size=min_size, max_size=7))
    ns = draw(st.lists(st.sampled_from(NODES), min_size=len(bs) + 1, max_size=len(bs) + 1))
    toks = [ns[0]]
    for b, n in zip(bs, ns[1:]):
        toks += [b, n]
    return toks


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(golds=st.lists(plan_with_nodes(min_size=1), min_size=1, max_size=8), data=st.data(),
       with_nodes=st.booleans())
def test_evaluate_agrees_with_reference(golds, data, with_nodes):
    preds = [data.draw(plan_with_nodes()) for _ in golds] if with_nodes else \
        [data.draw(behaviors) for _ in golds]
    with tempfile.TemporaryDirectory() as d:
        gp, pp = Path(d, "gold.answer"), Path(d, "pred.txt")
        gp.write_text("".join(" ".join(g) + "\n" for g in golds))
        pp.write_text("".join(" ".join(p) + "\n" for p in preds))
        rc, out, err = run_cli(["evaluate", "--gold", gp, "--pred", pp, "--json"])
    assert rc == 0 and err == ""
    got = json.loads(out)
    pb = [p[1::2] for p in preds] if with_nodes else preds
    gb = [g[1::2] for g in golds]
    n = len(golds)
    eds = [ref_ed(p, g) for p, g in zip(pb, gb)]
    assert got["n"] == n and got["failed"] == 0
    assert got["F1"] == pytest.approx(100 * sum(ref_f1(p, g) for p, g in zip(pb, gb)) / n)
    for k in (0, 1, 2):
        assert got[f"M@{k}"] == pytest.approx(100 * len([e for e in eds if e <= k]) / n)
    assert got["ED"] == pytest.approx(sum(eds) / n)
    # goal reached needs nodes; an all-empty behaviors-only file has none to compare either
    if with_nodes:
        assert got["goal"] == pytest.approx(100 * sum(p[-1] == g[-1] for p, g in zip(preds, golds)) / n)
    else:
        assert got["goal"] is None


# ------------------------------------------------------------------ evaluate: files mode

def _files(tmp_path, gold, pred):
    gp, pp = tmp_path / "gold.answer", tmp_path / "pred.txt"
    gp.write_text("".join(l + "\n" for l in gold))
    pp.write_text("".join(l + "\n" for l in pred))
    return gp, pp


GOLD = ["O-3 ool C-2 cf C-3 ior R-0", "R-1 oio O-4", "O-1 oor C-1 rt L-2"]


def test_text_output_with_nodes(tmp_path):
    gp, pp = _files(tmp_path, GOLD, ["O-3 ool C-2 cf C-3 ior R-0", "R-1 oio O-4", "O-1 oor C-1 lt K-2"])
    rc, out, err = run_cli(["evaluate", "--gold", gp, "--pred", pp])
    assert rc == 0 and err == ""
    for key, val in [("F1", "83.33"), ("M@0", "66.67"), ("M@1", "100.00"), ("M@2", "100.00"),
                     ("ED", "0.33")]:
        assert any(l.split() == [key, val] for l in out.splitlines()), (key, out)
    assert "goal reached: 66.67%" in out


def test_behaviors_only_goal_not_computable(tmp_path):
    gp, pp = _files(tmp_path, GOLD, ["ool cf ior", "oio", "oor rt"])
    rc, out, _ = run_cli(["evaluate", "--gold", gp, "--pred", pp])
    assert rc == 0 and "M@0" in out and "not computable" in out
    rc, out, _ = run_cli(["evaluate", "--gold", gp, "--pred", pp, "--json"])
    got = json.loads(out)
    assert got["M@0"] == 100.0 and got["goal"] is None


def test_mixed_formats_goal_not_computable(tmp_path):
    gp, pp = _files(tmp_path, GOLD, ["ool cf ior", "R-1 oio O-4", ""])
    rc, out, _ = run_cli(["evaluate", "--gold", gp, "--pred", pp, "--json"])
    assert rc == 0 and json.loads(out)["goal"] is None


def test_bad_prediction_lines_reported_and_counted(tmp_path):
    gp, pp = _files(tmp_path, GOLD, ["O-3 ool C-2 cf C-3 ior R-0", "R-1 fly O-4", "O-1 oor"])
    rc, out, err = run_cli(["evaluate", "--gold", gp, "--pred", pp, "--json"])
    assert rc == 1                                   # scored, but not every line parsed
    lines = err.splitlines()
    assert lines[0].startswith(f"{pp}:2: ") and "'fly'" in lines[0]
    assert lines[1].startswith(f"{pp}:3: ")
    got = json.loads(out)
    assert got["n"] == 3 and got["failed"] == 2     # failures stay in the denominator
    assert [f["line"] for f in got["failures"]] == [2, 3]
    assert got["M@0"] == pytest.approx(100 / 3) and got["F1"] == pytest.approx(100 / 3)
    assert got["goal"] == pytest.approx(100 / 3)    # unparsable lines do not reach the goal


def test_empty_prediction_line_is_a_valid_empty_plan(tmp_path):
    gp, pp = _files(tmp_path, GOLD, ["", "oio", "oor rt"])
    rc, out, err = run_cli(["evaluate", "--gold", gp, "--pred", pp, "--json"])
    assert rc == 0 and err == ""
    assert json.loads(out)["M@0"] == pytest.approx(200 / 3)


def test_line_count_mismatch_names_both_files(tmp_path):
    gp, pp = _files(tmp_path, GOLD, ["ool cf ior", "oio"])
    rc, out, err = run_cli(["evaluate", "--gold", gp, "--pred", pp])
    assert rc == 2 and out == ""
    assert str(gp) in err and str(pp) in err and err.startswith("navplan: error: ")
    assert len(err.strip().splitlines()) == 1


def test_bad_gold_is_fatal(tmp_path):
    gp, pp = _files(tmp_path, ["O-3 ool C-2", "R-1 oio"], ["ool", "oio"])
    rc, _, err = run_cli(["evaluate", "--gold", gp, "--pred", pp])
    assert rc == 2 and f"{gp}:2:" in err


def test_missing_file(tmp_path):
    rc, _, err = run_cli(["evaluate", "--gold", tmp_path / "nope", "--pred", tmp_path / "nope2"])
    assert rc == 2 and "cannot read" in err


@pytest.mark.parametrize("argv, msg", [
    ([], "--gold FILE --pred FILE"),
    (["--gold", "g"], "--gold FILE --pred FILE"),
    (["--split", "dev"], "--model"),
    (["--gold", "g", "--pred", "p", "--model", "m", "--split", "dev"], "not both"),
])
def test_mode_errors(argv, msg):
    rc, _, err = run_cli(["evaluate", *argv])
    assert rc == 2 and msg in err


def test_model_mode_calls_evaluate_model(monkeypatch):
    from navplan.apps.cli import cmd_evaluate
    seen = {}
    monkeypatch.setattr(cmd_evaluate, "evaluate_model",
                        lambda *a, **kw: seen.update(args=a, kw=kw) or 3)
    rc, _, _ = run_cli(["evaluate", "--model", "ck.pt", "--split", "test", "--data", "D",
                        "--decoder", "beam", "--out", "o"])
    assert rc == 3   # its return value is the exit code
    assert seen["args"] == ("ck.pt", "test")
    assert seen["kw"] == dict(data="D", decoder="beam", out="o", as_json=False,
                              settings=dict(beam=None, alpha=None, require_room=None),
                              graphs=None, protocol=None, force_graphs=False, device="cpu")


def test_model_mode_defaults(monkeypatch):
    from navplan.apps.cli import cmd_evaluate
    got = []
    monkeypatch.setattr(cmd_evaluate, "evaluate_model", lambda *a, **kw: got.append(kw) or 0)
    rc, _, _ = run_cli(["evaluate", "--model", "ck.pt", "--split", "dev"])
    assert rc == 0 and got[0]["decoder"] == "masked" and got[0]["out"] is None
    assert got[0]["data"] is None


def test_model_mode_writes_plans_and_scores(tmp_path, monkeypatch):
    from conftest import tiny_checkpoint, write_tiny
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    data = write_tiny(tmp_path / "data")
    ckpt = tiny_checkpoint(tmp_path / "tiny.pt")
    rc, out, _ = run_cli(["evaluate", "--model", str(ckpt), "--split", "dev", "--data", str(data),
                          "--out", str(tmp_path / "o"), "--json"])
    assert rc == 0
    printed = json.loads(out)
    saved = json.loads((tmp_path / "o" / "multihead-masked-dev.json").read_text())
    assert printed == saved and saved["split"] == "dev" and saved["decoder"] == "masked"
    assert saved["metrics"]["n"] == 1 and "goal" in saved["metrics"]
    plans = (tmp_path / "o" / "multihead-masked-dev.txt").read_text().splitlines()
    assert len(plans) == 1


# ------------------------------------------------------------------ data report

TINY = {
    "train": [("Go out, turn left now.", "O-3 ool C-2 cf C-3 ior R-0", "map1_O-3_R-0_huge.png"),
              ("Leave office-3 and go.", "O-3 ool C-2 ior R-0", "map1_O-3_R-0_huge.png")],
    "dev": [("Go out and turn left.", "O-3 ool C-2", "map1_O-3_C-2_huge.png")],
    "test": [("Exit and turn.", "O-3 ool C-2 cf C-3", "map1_O-3_C-3_huge.png")],
    "test_diff_maps": [("Turn right then enter the lab.", "O-1 oor C-1 rt C-4 iol L-2",
                        "map9_O-1_L-2_huge.png")],
}


def _tiny(root):
    root.mkdir()
    for split, rows in TINY.items():
        for ext, col in (("instruction", 0), ("answer", 1), ("mapname", 2)):
            (root / f"{split}.{ext}").write_text("".join(r[col] + "\n" for r in rows))
    return root


def test_data_report_json(tmp_path, monkeypatch):
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    rc, out, _ = run_cli(["data", "report", "--data", _tiny(tmp_path / "d"), "--json",
                          "--graphs", "coarse", "--protocol", "all-plans"])
    assert rc == 0
    rep = json.loads(out)
    assert rep["graphs"] == "rebuilt" and rep["manifest"]["graphs"] == "rebuilt"
    s = rep["splits"]
    assert [s[k]["examples"] for k in ("train", "dev", "test", "test_diff_maps")] == [2, 1, 1, 1]
    assert s["train"]["maps"] == 1 and s["test_diff_maps"]["maps_seen_in_train"] == 0
    assert s["train"]["behaviors_per_plan"] == {"min": 2, "mean": 2.5, "max": 3}
    # 7 and 6 tokens (punctuation and the split "office 3" count)
    assert s["train"]["tokens_per_instruction"] == {"median": 6.5, "p99": pytest.approx(6.99),
                                                    "max": 7}
    # map1's rebuilt graph: O-3 ool C-2, C-2 cf C-3, C-3 ior R-0, C-2 ior R-0
    assert s["dev"]["triplets_per_map"] == {"min": 4, "median": 4, "max": 4}
    assert rep["all"]["maps"] == 2 and rep["all"]["triplets_max"] == 4
    assert s["train"]["executable"] == 1.0 and "layout" not in rep


def test_data_report_layout_says_why_a_plan_does_not_run(tmp_path, monkeypatch):
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    walk = "O-1 ool C-1 cf C-1 iol O-2"
    data = {"train": [("Go out left, second door left.", walk, "map1_O-1_O-2_huge.png")] * 2,
            "dev": [("Out, left, the next left.", walk, "map1_O-1_O-2_huge.png")],
            "test": [("Out right, the door on the left.", "O-1 oor C-1 iol O-3",
                      "map1_O-1_O-3_huge.png")],
            "test_diff_maps": [("Out left, left.", "O-5 ool C-2 ior O-6", "map9_O-5_O-6_huge.png")] * 2}
    root = tmp_path / "d"
    root.mkdir()
    for split, rows in data.items():
        for ext, col in (("instruction", 0), ("answer", 1), ("mapname", 2)):
            (root / f"{split}.{ext}").write_text("".join(r[col] + "\n" for r in rows))
    rc, out, _ = run_cli(["data", "report", "--data", root, "--json"])
    assert rc == 0
    rep = json.loads(out)
    assert rep["manifest"]["rebuild"] == "layout" and rep["manifest"]["protocol"] == "leak-free"
    assert rep["layout"]["conflicts"] == 0 and rep["layout"]["corridors"] == 2
    s = rep["splits"]
    assert s["dev"]["executable"] == 1.0 and s["test_diff_maps"]["executable"] == 1.0
    # the test example is the only plan to O-3's door: leak-free, its graph cannot have it
    assert s["test"]["executable"] == 0.0
    assert s["test"]["not_executable_because"] == {"a door no other plan visits": 1}


def test_data_report_text(tmp_path, monkeypatch):
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    rc, out, _ = run_cli(["data", "report", "--data", _tiny(tmp_path / "d")])
    assert rc == 0 and "REBUILT graphs" in out
    assert "test_diff_maps (Test-New)" in out and "test (Test-Repeated)" in out


def test_data_report_missing_dataset(tmp_path):
    rc, out, err = run_cli(["data", "report", "--data", tmp_path / "none"])
    assert rc == 2 and "StanfordVL" in err and out == ""
