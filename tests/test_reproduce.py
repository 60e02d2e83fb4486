"""`navplan reproduce` end to end on a tiny dataset: every file it promises, and predictions
that `navplan evaluate` scores to the same figures as results.json."""
import json
from pathlib import Path

import pytest

from navplan.apps.cli import main
from navplan.core.config import Config
from navplan.experiments.reproduce import Reproduction, run_reproduction
from conftest import write_glove, write_tiny


def test_reproduce_writes_table_results_predictions_and_plots(tmp_path, monkeypatch, capsys):
    import navplan.experiments.evaluate as ev
    import navplan.experiments.reproduce as rp
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(rp, "git_commit", lambda: "0" * 40)  # a clean tree: evaluations are cached
    data = write_tiny(tmp_path / "data")
    glove = write_glove(tmp_path / "glove.txt")
    cfg = Config(hidden=8, heads=2, epochs=2, batch_size=2, glove=str(glove), threads=1)
    out = tmp_path / "results"
    earlier = tmp_path / "earlier.json"
    earlier.write_text(json.dumps({"graphs": "COARSE REBUILT graphs, all plans (x)", "seeds": [1],
                                   "summary": {"baseline": {"masked": {
                                       s: {c: [12.5, 0.0] for c in ("F1", "M@0", "M@1", "M@2", "ED")}
                                       for s in ("test", "test_diff_maps")}}}}))
    results = run_reproduction(Reproduction(data=data, out=out, runs=tmp_path / "runs",
                                            seeds=(1, 2), config=cfg, command="test",
                                            compare=(earlier,), all_plans_too=True))
    for name in ("table.md", "results.json", "curves.png", "bars.png", "attention.md"):
        assert (out / name).is_file(), name
    table = (out / "table.md").read_text()
    # the multi-head rows say how many heads the runs trained with (cfg: 2)
    assert "REBUILT" in table and "Multi-head (2 heads), ours" in table and "ensemble" in table
    assert "4 heads), ours" not in table
    saved = json.loads((out / "results.json").read_text())
    assert saved["graphs"] == results["graphs"] and saved["commit"] and saved["date"]
    assert set(saved["runs"]) == {"baseline-s1", "baseline-s2", "multihead-s1", "multihead-s2"}
    assert saved["runs"]["multihead-s1"]["epochs_run"] == 2
    # mean ± std over the two seeds
    assert saved["summary"]["multihead"]["masked"]["test"]["seeds"] == 2
    # the paired multi-head vs baseline test, with both seeds' M@0 beside it
    sig = saved["significance"]["masked"]["test"]
    assert 0 < sig["p"] <= 1 and sig["ci95"][0] <= sig["gap"] <= sig["ci95"][1]
    assert sig["multihead_M@0_per_seed"] == [saved["figures"][f"multihead-s{s}"]["masked"]["test"]["M@0"]
                                             for s in (1, 2)]
    assert "Multi-head minus baseline" in table
    # the committed predictions recompute the recorded figures
    # layout runs say so in every prediction file's name
    assert saved["graph_tag"] == "layout" and "LAYOUT" in table
    # the earlier coarse rows beside ours, and the all-plans variant of the same checkpoints
    assert "Baseline (Zang et al.), ours, coarse, all plans, 1 seed(s) | greedy, masked to the map | 12.50" in table
    assert "layout, all plans |" in table
    assert (out / "predictions" / "layout-all-plans-multihead-s1-masked-test.txt").is_file()
    assert saved["all_plans"]["multihead-s1"]["masked"]["test"]["n"] == 1
    pred = out / "predictions" / "layout-multihead-s1-masked-test.txt"
    assert main(["evaluate", "--gold", str(data / "test.answer"), "--pred", str(pred),
                 "--json"]) == 0
    scored = json.loads(capsys.readouterr().out)
    recorded = saved["figures"]["multihead-s1"]["masked"]["test"]
    for key in ("F1", "M@0", "M@1", "M@2", "ED"):
        assert abs(scored[key] - recorded[key]) < 1e-6
    # a second call resumes the finished runs instead of training again, and reads the
    # evaluations it already made from the cache instead of decoding again
    def no_decoding(*args, **kwargs):
        raise AssertionError("decoded although the evaluation is cached")
    monkeypatch.setattr(ev, "evaluate_examples", no_decoding)
    again = run_reproduction(Reproduction(data=data, out=out, runs=tmp_path / "runs", seeds=(1,),
                                          config=cfg, decoders=("masked",), command="test"))
    assert again["runs"]["baseline-s1"]["epochs_run"] == 2
    assert again["figures"]["multihead-s1"]["masked"] == saved["figures"]["multihead-s1"]["masked"]


def test_evaluation_cache_reuses_only_what_the_same_code_and_checkpoint_made(tmp_path, monkeypatch):
    import navplan.experiments.evaluate as ev
    from navplan.data.dataset import load_dataset
    from navplan.decode import DecodeSpec, Plan

    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    ds = load_dataset(write_tiny(tmp_path / "data"))
    dev = ds.examples["dev"]
    calls = []

    def fake_evaluate(model, examples, maps, spec, **opts):   # opts: e.g. its progress bar
        calls.append((model, spec))
        plans = [Plan(behaviors=list(ex.behaviors) if i == 0 else []) for i, ex in enumerate(examples)]
        return {"M@0": 100.0 / len(examples), "n": len(examples)}, plans

    monkeypatch.setattr(ev, "evaluate_examples", fake_evaluate)
    ckpt = tmp_path / "a.pt"
    ckpt.write_bytes(b"weights A")
    cache = ev.EvaluationCache(tmp_path / "eval-cache", "abc123")
    beam3 = DecodeSpec("beam", beam=3, alpha=1.0)
    first = cache.evaluate("m", [ckpt], dev, ds.maps, beam3)
    again = ev.EvaluationCache(tmp_path / "eval-cache", "abc123").evaluate(
        "m", [ckpt], dev, ds.maps, DecodeSpec("beam", alpha=1.0, beam=3))
    assert len(calls) == 1 and again[0] == first[0]
    assert [p.behaviors for p in again[1]] == [p.behaviors for p in first[1]]
    # anything the figures depend on misses: options, code, checkpoint bytes, examples
    cache.evaluate("m", [ckpt], dev, ds.maps, DecodeSpec("beam", beam=5, alpha=1.0))
    ev.EvaluationCache(tmp_path / "eval-cache", "def456").evaluate("m", [ckpt], dev, ds.maps,
                                                                   DecodeSpec("masked"))
    cache.evaluate("m", [ckpt], dev * 2, ds.maps, beam3)
    ckpt.write_bytes(b"weights B")
    ev.EvaluationCache(tmp_path / "eval-cache", "abc123").evaluate("m", [ckpt], dev, ds.maps, beam3)
    assert len(calls) == 5
    # uncommitted code is never cached
    dirty = ev.EvaluationCache(tmp_path / "dirty-cache", "abc123-dirty")
    dirty.evaluate("m", [ckpt], dev, ds.maps, DecodeSpec("masked"))
    dirty.evaluate("m", [ckpt], dev, ds.maps, DecodeSpec("masked"))
    assert len(calls) == 7 and not (tmp_path / "dirty-cache").exists()


def test_rows_name_the_settings_that_differ_from_the_defaults():
    from navplan.experiments.report import settings_label
    assert settings_label(Config().to_dict()) == ""
    # seeds, epochs and graphs are named elsewhere in a row or the table, not as settings
    assert settings_label(Config(seed=3, epochs=30, graphs="coarse").to_dict()) == ""
    chosen = Config(batch_size=128, freeze_glove=False, context_activation="relu").to_dict()
    assert settings_label(chosen) == "batch 128, trainable GloVe, ReLU context"
    assert settings_label({"max_words": 150, "unknown_old_field": 1}) == "cut at 150 words"


def test_a_model_keeps_its_own_epoch_budget_and_the_table_says_so(tmp_path, monkeypatch, capsys):
    """--epochs-of baseline=1 beside --epochs 2: the baseline trains 1 epoch, the multi-head
    model 2, and table.md names both budgets."""
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    data = write_tiny(tmp_path / "data")
    cfg = Config(hidden=8, heads=2, epochs=2, batch_size=2,
                 glove=str(write_glove(tmp_path / "glove.txt")), threads=1)
    out = tmp_path / "results"
    saved = run_reproduction(Reproduction(data=data, out=out, runs=tmp_path / "runs", seeds=(1,),
                                          config=cfg, decoders=("masked",), ensemble=False,
                                          command="test", epochs_of={"baseline": 1}))
    assert saved["runs"]["baseline-s1"]["epochs_run"] == 1
    assert saved["runs"]["multihead-s1"]["epochs_run"] == 2
    assert saved["epochs_of"] == {"baseline": 1, "multihead": 2}
    assert "2 epochs (baseline: 1) at most" in (out / "table.md").read_text()
    # a malformed budget is refused by name before anything trains
    for bad in ("baseline", "transformer=3", "baseline=0"):
        with pytest.raises(SystemExit) as exit_:
            main(["reproduce", "--epochs-of", bad, "--runs", str(tmp_path / "r2")])
        assert exit_.value.code == 2 and repr(bad) in capsys.readouterr().err
    assert not (tmp_path / "r2").exists()


def test_results_written_since_the_commit_do_not_make_a_record_dirty(tmp_path):
    """A chain of evaluation steps writes results one after another in one checkout: those do
    not change the code that ran, any other tracked file does."""
    import subprocess
    from navplan.core.provenance import worktree_dirty

    def git(*args):
        subprocess.run(["git", *args], cwd=tmp_path, check=True, capture_output=True)
    (tmp_path / "results").mkdir()
    (tmp_path / "src").mkdir()
    (tmp_path / "results" / "table.md").write_text("old\n")
    (tmp_path / "src" / "code.py").write_text("x = 1\n")
    git("init", "-q")
    git("-c", "user.name=t", "-c", "user.email=t@t", "add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "c")
    assert not worktree_dirty(tmp_path / "src")
    (tmp_path / "results" / "table.md").write_text("new\n")
    assert not worktree_dirty(tmp_path / "src")
    (tmp_path / "src" / "code.py").write_text("x = 2\n")
    assert worktree_dirty(tmp_path / "src")


def test_results_files_record_paths_that_do_not_name_the_machine():
    from navplan.core.provenance import recorded_manifest, repo_path
    root = Path(__file__).resolve().parents[1]
    assert repo_path(root / "data" / "floors") == "data/floors"
    assert repo_path(root.parent / "shared" / "zang2018") == "../shared/zang2018"
    assert repo_path("/elsewhere/run-a/runs/names/layout/multihead-s1/best.pt") == \
        "runs/names/layout/multihead-s1/best.pt"
    assert recorded_manifest({"data_dir": str(root.parent / "shared" / "zang2018"),
                              "splits": ["dev"]}) == {"data_dir": "../shared/zang2018",
                                                      "splits": ["dev"]}
