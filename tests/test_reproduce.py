"""`navplan reproduce` end to end on a tiny dataset: every file it promises, and predictions
that `navplan evaluate` scores to the same figures as results.json."""
import json

from navplan.apps.cli import main
from navplan.config import Config
from navplan.reproduce import run_reproduction
from test_dataset import write_tiny
from test_model import write_glove


def test_reproduce_writes_table_results_predictions_and_plots(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))
    data = write_tiny(tmp_path / "data")
    glove = write_glove(tmp_path / "glove.txt")
    cfg = Config(hidden=8, heads=2, epochs=2, batch_size=2, glove=str(glove), threads=1)
    out = tmp_path / "results"
    results = run_reproduction(data, out, tmp_path / "runs", seeds=(1, 2), base_config=cfg,
                               command="test")
    for name in ("table.md", "results.json", "curves.png", "bars.png", "attention.md"):
        assert (out / name).is_file(), name
    table = (out / "table.md").read_text()
    assert "REBUILT" in table and "Multi-head (4 heads), ours" in table and "ensemble" in table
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
    pred = out / "predictions" / "multihead-s1-masked-test.txt"
    assert main(["evaluate", "--gold", str(data / "test.answer"), "--pred", str(pred),
                 "--json"]) == 0
    scored = json.loads(capsys.readouterr().out)
    recorded = saved["figures"]["multihead-s1"]["masked"]["test"]
    for key in ("F1", "M@0", "M@1", "M@2", "ED"):
        assert abs(scored[key] - recorded[key]) < 1e-6
    # a second call resumes the finished runs instead of training again
    again = run_reproduction(data, out, tmp_path / "runs", seeds=(1,), base_config=cfg,
                             decoders=("masked",), command="test")
    assert again["runs"]["baseline-s1"]["epochs_run"] == 2
