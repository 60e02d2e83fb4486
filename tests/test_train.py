"""The training loop on the tiny hand-made dataset of conftest.py: exact resume after an
interruption, resume to more epochs, checkpoints round-trip, and bad checkpoints are
NavplanErrors (never a pickle traceback)."""
from __future__ import annotations

import csv

import pytest
import torch

import navplan.experiments.train as train_mod
from navplan.core.errors import NavplanError
from navplan.experiments.evaluate import evaluate_examples
from navplan.experiments.train import bucketed_batches, train
from navplan.translate.checkpoint import load_checkpoint, save_atomic

from conftest import tiny_config, tiny_dataset


def weights(path):
    return torch.load(path, map_location="cpu", weights_only=False)["weights"]


def assert_same_state(a, b):
    assert a.keys() == b.keys()
    for k in a:
        assert torch.equal(a[k], b[k]), k


def strip_times(history):
    return [{k: v for k, v in row.items() if k != "epoch_seconds"} for row in history]


class Interrupted(Exception):
    pass


def interrupt_after(monkeypatch, n_steps):
    """Make train_step raise on step n_steps + 1, as if the run were killed there."""
    real = train_mod.train_step
    count = {"n": 0}

    def step(*args, **kw):
        if count["n"] == n_steps:
            raise Interrupted
        count["n"] += 1
        return real(*args, **kw)
    monkeypatch.setattr(train_mod, "train_step", step)


@pytest.mark.parametrize("kind", ["baseline", "multihead"])
def test_resume_after_interruption_is_exact(glove, tmp_path, monkeypatch, kind):
    ds = tiny_dataset()
    cfg = tiny_config(glove, model=kind, dropout=0.3, batch_size=2, epochs=4)
    per_epoch = len(bucketed_batches(ds.examples["train"], ds.maps, 2, cfg.seed, 1))
    assert per_epoch == 3

    train(ds, cfg, tmp_path / "full", progress=False)

    # Killed in the middle of epoch 3: last.pt is the end of epoch 2.
    with monkeypatch.context() as m:
        interrupt_after(m, 2 * per_epoch + 1)
        with pytest.raises(Interrupted):
            train(ds, cfg, tmp_path / "cut", progress=False)
    assert torch.load(tmp_path / "cut" / "last.pt", weights_only=False)["epoch"] == 2
    train(ds, cfg, tmp_path / "cut", resume=True, progress=False)

    full = torch.load(tmp_path / "full" / "last.pt", weights_only=False)
    cut = torch.load(tmp_path / "cut" / "last.pt", weights_only=False)
    assert full["epoch"] == cut["epoch"] == 4
    assert_same_state(full["weights"], cut["weights"])
    assert strip_times(full["history"]) == strip_times(cut["history"])
    assert_same_state(weights(tmp_path / "full" / "best.pt"), weights(tmp_path / "cut" / "best.pt"))
    # the optimizer moments too: a further resume would still agree
    for sa, sb in zip(full["optimizer"]["state"].values(), cut["optimizer"]["state"].values()):
        assert torch.equal(sa["exp_avg"], sb["exp_avg"]) and torch.equal(sa["step"], sb["step"])
    rows = list(csv.DictReader((tmp_path / "cut" / "log.csv").open()))
    assert [int(r["epoch"]) for r in rows] == [1, 2, 3, 4]


def test_train_k_epochs_then_resume_to_n(glove, tmp_path):
    ds = tiny_dataset()
    cfg = tiny_config(glove, dropout=0.3, batch_size=2, epochs=3)
    train(ds, cfg, tmp_path / "full", progress=False)
    train(ds, cfg.replace(epochs=1), tmp_path / "part", progress=False)
    train(ds, cfg, tmp_path / "part", resume=True, progress=False)
    assert_same_state(weights(tmp_path / "full" / "last.pt"), weights(tmp_path / "part" / "last.pt"))


def test_resume_without_checkpoint_starts_fresh(glove, tmp_path):
    ds = tiny_dataset()
    cfg = tiny_config(glove, epochs=1)
    train(ds, cfg, tmp_path / "a", progress=False)
    train(ds, cfg, tmp_path / "b", resume=True, progress=False)
    assert_same_state(weights(tmp_path / "a" / "last.pt"), weights(tmp_path / "b" / "last.pt"))


def test_checkpoint_round_trip_predicts_the_same(glove, tmp_path):
    ds = tiny_dataset()
    cfg = tiny_config(glove, epochs=2)
    best = train(ds, cfg, tmp_path / "run", progress=False)
    assert best == tmp_path / "run" / "best.pt" and best.is_file()
    model, ckpt = load_checkpoint(best)
    assert ckpt["config"] == cfg.to_dict() and ckpt["manifest"]["tiny"]
    assert not model.training
    metrics, plans = evaluate_examples(model, ds.examples["dev"], ds.maps)
    model2, _ = load_checkpoint(best)
    _, plans2 = evaluate_examples(model2, ds.examples["dev"], ds.maps)
    assert [p.behaviors for p in plans] == [p.behaviors for p in plans2]
    assert metrics["n"] == len(ds.examples["dev"])


def test_max_steps_stops_early(glove, tmp_path):
    ds = tiny_dataset()
    cfg = tiny_config(glove, batch_size=2, epochs=5)
    train(ds, cfg, tmp_path / "run", progress=False, max_steps=4)
    ckpt = torch.load(tmp_path / "run" / "last.pt", weights_only=False)
    assert len(ckpt["history"]) == 2   # 3 steps in epoch 1, the 4th in epoch 2, then stop


@pytest.mark.parametrize("content", [
    b"", b"garbage, not a checkpoint\n" * 10, bytes(range(256)) * 4, b"PK\x03\x04broken zip"])
def test_garbage_checkpoint_is_a_navplan_error(tmp_path, content):
    path = tmp_path / "bad.pt"
    path.write_bytes(content)
    with pytest.raises(NavplanError) as e:
        load_checkpoint(path)
    assert str(path) in str(e.value)


def test_foreign_and_torn_checkpoints_are_navplan_errors(glove, tmp_path):
    with pytest.raises(NavplanError, match="not found"):
        load_checkpoint(tmp_path / "missing.pt")
    foreign = tmp_path / "foreign.pt"
    save_atomic({"state_dict": {"w": torch.zeros(2)}}, foreign)
    with pytest.raises(NavplanError, match="not a navplan checkpoint"):
        load_checkpoint(foreign)
    save_atomic([1, 2, 3], foreign)
    with pytest.raises(NavplanError, match="not a navplan checkpoint"):
        load_checkpoint(foreign)
    # a real checkpoint cut short (a copy interrupted half-way)
    ds = tiny_dataset()
    train(ds, tiny_config(glove, epochs=1), tmp_path / "run", progress=False)
    data = (tmp_path / "run" / "last.pt").read_bytes()
    torn = tmp_path / "torn.pt"
    torn.write_bytes(data[: len(data) // 2])
    with pytest.raises(NavplanError):
        load_checkpoint(torn)


def test_bench_functions_on_tiny_data(glove):
    """`navplan bench`'s measuring functions run and report sane figures (tiny data/model)."""
    from navplan.experiments.bench import bench_train, bench_translate, percentile
    from navplan.core.provenance import machine_info
    from navplan.model.factory import build_vocabs, new_model
    ds = tiny_dataset()
    r = bench_train(ds, tiny_config(glove, batch_size=2), steps=2)
    assert r["steps"] == 2 and r["examples"] == 4 and r["batches_per_epoch"] == 3
    assert r["examples_per_s"] > 0 and r["seconds_per_epoch"] > 0
    assert r["gflop_per_step_fwd_bwd"] > 0 and r["achieved_gflops"] > 0
    from navplan.experiments.bench import PROFILE_PARTS, profile_train
    prof = profile_train(ds, tiny_config(glove, batch_size=2), steps=1)
    assert set(prof["parts_seconds"]) >= {p for p, _ in PROFILE_PARTS}
    assert 0 < sum(prof["parts_seconds"].values()) <= prof["seconds_per_step"] * 1.01
    assert 0 < prof["kernel_share"] <= 1 and prof["ops_per_step"] > 0
    model = new_model(tiny_config(glove), build_vocabs(ds), quiet=True)
    t = bench_translate(ds, model, split="dev", n_single=4, warmup=1)
    assert t["single_n"] == 4 and t["batched_n"] == 6
    assert 0 < t["latency_ms_p50"] <= t["latency_ms_p99"] and t["cpu_ms_p50"] > 0
    # the answer a user gets, timed beside the plan
    assert t["answer_decoder"] == "routes"
    assert 0 < t["answer_latency_ms_p50"] <= t["answer_latency_ms_p99"]
    # two models side by side in one run: both timed, interleaved, and their ratios
    other = new_model(tiny_config(glove, names=True, location_input=True), build_vocabs(ds),
                      quiet=True)
    pair = bench_translate(ds, model, split="dev", n_single=4, warmup=1, against=other)
    assert pair["against"]["single_n"] == 4 and pair["against"]["batched_n"] == 6
    assert pair["ratio"]["cpu_ms_p50"] == pair["cpu_ms_p50"] / pair["against"]["cpu_ms_p50"]
    assert machine_info()["cores"] >= 1
    assert percentile([1.0, 2.0, 3.0, 4.0, 5.0], 50) == 3.0
    assert percentile([1.0, 2.0], 100) == 2.0 and percentile([7.0], 99) == 7.0
    with pytest.raises(ValueError, match="no timings"):
        percentile([], 50)


class _RunsCode:
    """Unpickling this would call os.system: a checkpoint must never get that far."""
    def __reduce__(self):
        import os
        return (os.system, ("touch pwned",))


def test_checkpoint_that_carries_code_is_refused_unrun(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    evil = tmp_path / "evil.pt"
    torch.save({"format": "navplan-1", "config": _RunsCode()}, evil)
    with pytest.raises(NavplanError, match="not a navplan checkpoint"):
        load_checkpoint(evil)
    assert not (tmp_path / "pwned").exists()


def test_a_run_may_start_from_a_trained_checkpoint(tmp_path, glove):
    """--init-from: the new run begins with the checkpoint's weights (its first dev score is
    the trained one's, not an untrained model's), records where it started, and refuses a
    checkpoint of another shape."""
    import pytest
    import torch
    from navplan.core.errors import NavplanError
    from navplan.experiments.train import train
    ds = tiny_dataset()
    first = train(ds, tiny_config(glove, epochs=20), tmp_path / "a", progress=False)
    trained = torch.load(first, weights_only=False)
    second = train(ds, tiny_config(glove, epochs=1, lr=1e-9), tmp_path / "b", progress=False,
                   init_from=first)
    tuned = torch.load(tmp_path / "b" / "last.pt", weights_only=False)
    assert tuned["history"][0]["dev_M@0"] == trained["history"][trained["epoch"] - 1]["dev_M@0"]
    assert tuned["trained_by"][0]["init_from"]["epoch"] == trained["epoch"]
    with pytest.raises(NavplanError, match="shape"):
        train(ds, tiny_config(glove, epochs=1, hidden=8), tmp_path / "c", progress=False,
              init_from=first)
