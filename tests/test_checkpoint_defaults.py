"""What a user runs is what the results measured: a checkpoint is scored on its own graphs, and
beam search decodes with the settings the checkpoint records as chosen on dev, on every
interface."""
from __future__ import annotations

import contextlib
import io
import json
import math
from pathlib import Path

import pytest
import torch
from hypothesis import given, settings, strategies as st

from conftest import EXAMPLES, tiny_checkpoint, write_tiny
from navplan.api import Navigator
from navplan.apps import cli
from navplan.apps.http.serve import create_app
from navplan.core.errors import NavplanError
from navplan.decode import DecodeSpec

ROOT = Path(__file__).resolve().parent.parent
# the reproduction the bundled model was taken from (scripts/bundle_model.py --results)
BUNDLED_FROM = ROOT / "results" / "names-landmarks"
TEXT = "go out of the office and turn left"


def run_cli(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = cli.main([str(a) for a in argv])
        except SystemExit as e:   # argparse's own errors (usage, exit 2)
            rc = e.code
    return rc, out.getvalue(), err.getvalue()


def with_decoding(path: Path, **decoding) -> Path:
    ckpt = torch.load(path, weights_only=True)
    ckpt["decoding"] = decoding
    torch.save(ckpt, path)
    return path


# ----------------------------------------------------------- item 1: the checkpoint's graphs

@pytest.mark.parametrize("graphs, other", [("coarse", "layout"), ("layout", "coarse")])
def test_evaluate_model_scores_on_the_graphs_training_logged(glove, tmp_path, monkeypatch,
                                                             graphs, other):
    """A tiny model trained on each kind of graph: `navplan evaluate --model` gives the dev
    figures its training logged for its best epoch, on its own graphs, and refuses a --graphs
    that contradicts them unless --force-graphs."""
    from navplan.data.dataset import GRAPH_LABEL
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    data = write_tiny(tmp_path / "data")
    run = tmp_path / "run"
    rc, _, err = run_cli(["train", "--data", data, "--out", run, "--glove", glove, "--hidden", 16,
                          "--heads", 2, "--batch-size", 4, "--dropout", 0, "--lr", 0.01,
                          "--threads", 1, "--epochs", 3, "--graphs", graphs, "--seed", 3])
    assert rc == 0, err
    ckpt = torch.load(run / "best.pt", weights_only=True)
    logged = ckpt["history"][ckpt["epoch"] - 1]
    rc, out, err = run_cli(["evaluate", "--model", run / "best.pt", "--split", "dev", "--data",
                            data, "--out", tmp_path / "pred", "--json"])
    assert rc == 0, err
    scored = json.loads(out)
    assert scored["graphs"] == GRAPH_LABEL[(graphs, "leak-free")]
    for k in ("F1", "M@0", "M@1", "M@2", "ED", "goal"):
        assert scored["metrics"][k] == pytest.approx(logged[f"dev_{k}"], abs=1e-3), k

    rc, _, err = run_cli(["evaluate", "--model", run / "best.pt", "--split", "dev", "--data",
                          data, "--graphs", other, "--out", tmp_path / "pred"])
    assert rc == 2
    assert f"--graphs {other}" in err and f"graphs {graphs}" in err and "--force-graphs" in err
    rc, out, err = run_cli(["evaluate", "--model", run / "best.pt", "--split", "dev", "--data",
                            data, "--graphs", other, "--force-graphs", "--json",
                            "--out", tmp_path / "pred"])
    assert rc == 0, err
    assert json.loads(out)["graphs"] == GRAPH_LABEL[(other, "leak-free")]


def test_dataset_for_follows_the_config_and_names_both_sides(tmp_path, monkeypatch):
    from navplan.core.config import Config
    from navplan.data.dataset import dataset_for
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    data = write_tiny(tmp_path / "data")
    cfg = Config(graphs="coarse", protocol="all-plans", start_first=True)
    ds = dataset_for(cfg, data)
    assert (ds.manifest["rebuild"], ds.manifest["protocol"]) == ("coarse", "all-plans")
    assert ds.manifest["start_first"] is True
    with pytest.raises(NavplanError, match="--protocol leak-free contradicts the model's "
                                           "protocol all-plans"):
        dataset_for(cfg, data, protocol="leak-free")
    assert dataset_for(cfg, data, protocol="leak-free", force=True).manifest["protocol"] == \
        "leak-free"
    # a landmarks model is scored with the landmarks it was trained with
    assert "landmarks" not in dataset_for(Config(), data).manifest
    assert "landmarks" in dataset_for(Config(landmarks=True), data).manifest


def test_bench_translate_times_a_checkpoint_on_its_own_graphs(tmp_path, monkeypatch):
    import navplan.data.dataset as dataset_module
    from navplan.core.config import Config
    seen = []

    def record_and_stop(data=None, **kw):
        seen.append(kw)
        raise NavplanError("stop here")
    monkeypatch.setattr(dataset_module, "load_dataset", record_and_stop)
    ckpt = torch.load(tiny_checkpoint(tmp_path / "t.pt"), weights_only=True)
    ckpt["config"] = Config(hidden=8, heads=2, graphs="coarse", start_first=True).to_dict()
    torch.save(ckpt, tmp_path / "t.pt")
    rc, _, err = run_cli(["bench", "translate", "--model", tmp_path / "t.pt"])
    assert rc == 2 and "stop here" in err
    assert seen[0]["graphs"] == "coarse" and seen[0]["start_first"] is True


# ----------------------------------------------------------- item 2: decoder settings

def test_resolve_takes_given_then_recorded_then_default_settings():
    from navplan.core.config import DEFAULT_ALPHA, DEFAULT_BEAM
    recorded = {"beam": 3, "alpha": 1.0}
    assert DecodeSpec.resolve("beam", recorded) == DecodeSpec("beam", beam=3, alpha=1.0)
    assert DecodeSpec.resolve("beam", recorded, beam=7, alpha=None) == \
        DecodeSpec("beam", beam=7, alpha=1.0)
    assert DecodeSpec.resolve("beam", {}) == DecodeSpec("beam", beam=DEFAULT_BEAM,
                                                         alpha=DEFAULT_ALPHA)
    assert DecodeSpec.resolve("masked", recorded) == DecodeSpec("masked")
    with pytest.raises(NavplanError, match="choose the beam decoder"):
        DecodeSpec.resolve("masked", recorded, beam=3)
    for bad in (-1.0, math.inf, "1", True):
        with pytest.raises(NavplanError, match="alpha"):
            DecodeSpec("beam", alpha=bad)
    with pytest.raises(NavplanError, match="require_room"):
        DecodeSpec("beam", require_room="yes")


def test_navigator_decodes_beam_with_the_checkpoints_settings(tmp_path, monkeypatch):
    from navplan.api import Navigator
    import navplan.decode.dispatch as dispatch
    nav = Navigator.load(with_decoding(tiny_checkpoint(tmp_path / "t.pt"), beam=2, alpha=0.5,
                                       require_room=True))
    assert nav.info["decoding"] == {"beam": 2, "alpha": 0.5, "require_room": True}
    seen = []
    real = dispatch.beam_decode
    monkeypatch.setattr(dispatch, "beam_decode",
                        lambda *a, **kw: seen.append(kw) or real(*a, **kw))
    nav.translate(TEXT, EXAMPLES / "floor.json", "O-0", "beam")
    nav.translate(TEXT, EXAMPLES / "floor.json", "O-0", "beam", beam=4)
    assert [(k["beam"], k["alpha"], k["require_room"]) for k in seen] == \
        [(2, 0.5, True), (4, 0.5, True)]
    # a checkpoint without a record decodes with the config defaults
    assert Navigator.load(tiny_checkpoint(tmp_path / "u.pt")).decode_spec("beam") == \
        DecodeSpec("beam")


def test_a_corrupt_decoding_record_is_a_navplan_error(tmp_path):
    from navplan.api import Navigator
    with pytest.raises(NavplanError, match="beam width"):
        Navigator.load(with_decoding(tiny_checkpoint(tmp_path / "t.pt"), beam=0))


def test_translate_cli_exposes_the_beam_settings(tmp_path, monkeypatch):
    import navplan.decode.dispatch as dispatch
    ckpt = with_decoding(tiny_checkpoint(tmp_path / "t.pt"), beam=2, alpha=0.5)
    seen = []
    real = dispatch.beam_decode
    monkeypatch.setattr(dispatch, "beam_decode",
                        lambda *a, **kw: seen.append(kw) or real(*a, **kw))
    base = ["translate", "--model", ckpt, "--map", EXAMPLES / "floor.json", "--start", "O-0",
            TEXT, "--json"]
    assert run_cli([*base, "--decoder", "beam"])[0] == 0
    assert run_cli([*base, "--decoder", "beam", "--beam", 5, "--alpha", 0,
                    "--require-room"])[0] == 0
    assert [(k["beam"], k["alpha"], k["require_room"]) for k in seen] == \
        [(2, 0.5, False), (5, 0.0, True)]
    rc, _, err = run_cli([*base, "--beam", 3])           # the masked decoder reads no beam
    assert rc == 2 and "choose the beam decoder" in err
    rc, _, err = run_cli([*base, "--decoder", "beam", "--alpha", "-1"])
    assert rc == 2 and "--alpha" in err


def test_http_request_fields_and_schema(tmp_path, monkeypatch):
    from fastapi.testclient import TestClient
    from navplan.api import Navigator
    from navplan.apps.http.serve import create_app
    import navplan.decode.dispatch as dispatch
    nav = Navigator.load(with_decoding(tiny_checkpoint(tmp_path / "t.pt"), beam=2, alpha=0.5))
    seen = []
    real = dispatch.beam_decode
    monkeypatch.setattr(dispatch, "beam_decode",
                        lambda *a, **kw: seen.append(kw) or real(*a, **kw))
    with TestClient(create_app(nav, {"floor": EXAMPLES / "floor.json"})) as c:
        schema = c.get("/openapi.json").json()["components"]["schemas"]["TranslateRequest"]
        assert {"beam", "alpha", "require_room"} <= set(schema["properties"])
        assert c.get("/healthz").json()["model"]["decoding"] == \
            {"beam": 2, "alpha": 0.5, "require_room": False}
        body = {"instruction": TEXT, "map": "floor", "start": "O-0", "decoder": "beam"}
        assert c.post("/translate", json=body).status_code == 200
        r = c.post("/translate", json={**body, "beam": 4, "alpha": 0, "require_room": True})
        assert r.status_code == 200, r.text
        assert [(k["beam"], k["alpha"], k["require_room"]) for k in seen] == \
            [(2, 0.5, False), (4, 0, True)]
        for bad in ({"beam": 0}, {"alpha": -1}, {"beam": 1000}):
            assert c.post("/translate", json={**body, **bad}).status_code == 422
        r = c.post("/translate", json={**body, "decoder": "masked", "beam": 3})
        assert r.status_code == 422 and "choose the beam decoder" in r.json()["detail"]


# ----------------------------------------------------------- the bundled model and results/

def _real_dataset():
    from navplan.data.dataset import dataset_for, find_data_dir
    from navplan.api import Navigator
    try:
        find_data_dir(None)
    except NavplanError:
        pytest.skip("Zang et al.'s dataset is not here (NAVPLAN_DATA)")
    nav = Navigator.load()
    return nav, dataset_for(nav.model.config)


@pytest.fixture(scope="module")
def bundled_on_test():
    """The bundled model, its test split (its own graphs) and the committed beam plans of its
    seed, for the first examples whose start node their graph has (the API refuses others)."""
    from navplan.data.dataset import example_graph
    nav, ds = _real_dataset()
    name = f"layout-multihead-s{nav.model.config.seed}-beam-test.txt"
    committed = (BUNDLED_FROM / "predictions" / name).read_text().split("\n")
    exs = [e for e in ds.examples["test"][:40] if e.start in example_graph(e).nodes]
    return nav, exs, committed


def test_bundled_model_beam_defaults_give_the_committed_beam_plans(bundled_on_test):
    from navplan.data.dataset import example_graph
    nav, exs, committed = bundled_on_test
    results = nav.translate_many([(e.instruction, example_graph(e), e.start) for e in exs],
                                 "beam")
    assert len(exs) >= 30
    assert [" ".join(r.behaviors) for r in results] == [committed[e.index] for e in exs]
    # "beam" means the card's settings, not the generic ones (for this model the two may give
    # the same plans on these examples, so the settings themselves are compared)
    from navplan.translate.checkpoint import decode_settings
    spec = nav.decode_spec("beam")
    assert {k: getattr(spec, k) for k in ("beam", "alpha", "require_room")} == \
        decode_settings(nav.ckpt)


def test_translate_cli_beam_without_flags_gives_the_committed_plans(bundled_on_test, tmp_path):
    from navplan.data.dataset import example_graph
    nav, exs, committed = bundled_on_test
    for e in exs[:2]:
        graph = tmp_path / f"ex{e.index}.graph"
        graph.write_text(example_graph(e).to_line() + "\n")
        rc, out, err = run_cli(["translate", "--map", graph, "--start", e.start,
                                "--decoder", "beam", "--json", e.instruction])
        assert rc == 0, err
        assert " ".join(json.loads(out)["behaviors"]) == committed[e.index]


def test_bundled_checkpoint_records_the_dev_chosen_settings_of_its_run():
    results = json.loads((BUNDLED_FROM / "results.json").read_text())
    from navplan.translate.checkpoint import decode_settings, read_checkpoint
    from navplan.api import BUNDLED_MODEL
    ckpt = read_checkpoint(BUNDLED_MODEL)
    chosen = results["figures"][f"multihead-s{ckpt['config']['seed']}"]["beam_settings"]
    assert decode_settings(ckpt) == {k: chosen[k] for k in ("beam", "alpha", "require_room")}


# ----------------------------------------------------------- item 6: "best" is chosen on dev

def test_best_decoder_is_chosen_on_dev_not_on_a_test_split():
    from navplan.experiments.report import best_on_dev, render_table

    def cell(dev, rep, new):
        return {s: {"M@0": [v, 0.5]} for s, v in (("dev", dev), ("test", rep),
                                                  ("test_diff_maps", new))}
    results = {"summary": {"multihead": {"greedy": cell(36.47, 37.25, 23.10),
                                         "beam": cell(37.85, 38.27, 16.68)}},
               "figures": {}, "runs": {}, "config": {"heads": 4}}
    [(title, decoder, cells, _)] = best_on_dev(results, ["multihead"])
    assert decoder == "beam" and cells["test_diff_maps"] == [16.68, 0.5]
    coarse = json.loads((ROOT / "results" / "coarse-dev-chosen" / "results.json").read_text())
    line = render_table(coarse, ["baseline", "multihead"], coarse["seeds"],
                        ["greedy", "masked", "masked-zang", "beam"]).strip().split("\n")[-1]
    assert "chosen on dev" in line
    assert "Multi-head (4 heads): beam, M@0 dev 37.85 ± 1.41, Test-Repeated 38.27 ± 1.09, " \
           "Test-New 16.68 ± 1.09" in line


# ----------------------------------------------------------- item 7: what trained a checkpoint

def test_checkpoint_records_each_training_call(glove, tmp_path, monkeypatch):
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    data = write_tiny(tmp_path / "data")
    run = tmp_path / "run"
    base = ["train", "--data", data, "--out", run, "--glove", glove, "--hidden", 16, "--heads", 2,
            "--batch-size", 4, "--dropout", 0, "--threads", 1, "--patience", 0]
    monkeypatch.setattr("sys.argv", ["navplan", "train", "--epochs", "1"])
    assert run_cli([*base, "--epochs", 1])[0] == 0
    monkeypatch.setattr("sys.argv", ["navplan", "train", "--epochs", "2", "--resume"])
    assert run_cli([*base, "--epochs", 2, "--resume"])[0] == 0
    assert run_cli([*base, "--epochs", 2, "--resume"])[0] == 0   # nothing left to train
    record = torch.load(run / "last.pt", weights_only=True)["trained_by"]
    assert [(t["command"], t["first_epoch"]) for t in record] == \
        [("navplan train --epochs 1", 1), ("navplan train --epochs 2 --resume", 2)]
    assert all(t["commit"] and t["date"] for t in record)


# ---------------------------------------------------------------- the bounds, on every interface

@settings(max_examples=40, deadline=None)
@given(beam=st.one_of(st.integers(-10**12, 10**12), st.just(10**9), st.just(33)),
       alpha=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.just(1e308),
                       st.just(500.0)))
def test_beam_bounds_are_one_rule_everywhere(beam, alpha):
    """Whatever width and alpha a caller asks for, DecodeSpec (the API, the service, the ROS
    node) and the CLI flags agree: inside the bounds it decodes, outside it is a one-line
    error; never an OverflowError or a 72 GB allocation."""
    import argparse
    from navplan.apps.cli.common import add_beam_args
    from navplan.decode.dispatch import ALPHAS, BEAM_WIDTHS
    from navplan.core.errors import NavplanError
    ok = BEAM_WIDTHS.problem(beam) is None and ALPHAS.problem(alpha) is None
    try:
        DecodeSpec("beam", beam=beam, alpha=alpha)
        spec_ok = True
    except NavplanError as e:
        spec_ok = False
        assert "\n" not in str(e) and ("beam width" in str(e) or "alpha" in str(e))
    assert spec_ok == ok
    p = argparse.ArgumentParser(exit_on_error=False)
    add_beam_args(p)
    try:
        p.parse_args(["--beam", str(beam), "--alpha", repr(alpha)])
        flags_ok = True
    except (argparse.ArgumentError, SystemExit):
        flags_ok = False
    assert flags_ok == ok


@pytest.mark.parametrize("body, says", [
    ({"beam": 1_000_000}, "beam"), ({"alpha": 500}, "alpha"), ({"alpha": 1e308}, "alpha"),
    ({"beam": 33}, "beam"),
])
def test_extreme_beam_settings_are_a_422_not_a_500(tmp_path, body, says):
    from fastapi.testclient import TestClient
    nav = Navigator.load(tiny_checkpoint(tmp_path / "t.pt"))
    with TestClient(create_app(nav, {"floor": EXAMPLES / "floor.json"})) as c:
        r = c.post("/translate", json={"instruction": TEXT, "map": "floor", "start": "O-0",
                                       "decoder": "beam", **body})
        assert r.status_code == 422 and says in r.json()["detail"], r.text


@pytest.mark.parametrize("flags", [["--alpha", "1e308"], ["--beam", "1000000"],
                                   ["--alpha", "500"]])
def test_extreme_beam_flags_are_one_line(tmp_path, flags):
    rc, out, err = run_cli(["translate", "--map", str(EXAMPLES / "floor.json"), "--start",
                            "O-0", "--decoder", "beam", *flags, TEXT])
    assert rc == 2 and err.count("\n") == 1 and "out of range" in err, err


def test_extreme_beam_settings_in_the_api_are_navplan_errors(tmp_path):
    from navplan.core.errors import NavplanError
    nav = Navigator.load(tiny_checkpoint(tmp_path / "t.pt"))
    for kw in ({"alpha": 1e308}, {"beam": 10**6}, {"alpha": 500}):
        with pytest.raises(NavplanError):
            nav.translate(TEXT, EXAMPLES / "floor.json", "O-0", "beam", **kw)
