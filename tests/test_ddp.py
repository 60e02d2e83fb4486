"""Data-parallel training on CPU: 2 processes (gloo) started the way torchrun starts them
(RANK / WORLD_SIZE / MASTER_ADDR / MASTER_PORT in the environment, so train.init_distributed()
joins the group) must end with the parameters of one process training on the same global
batch. Only rank 0 writes logs and checkpoints; early stopping must stop every rank.
"""
from __future__ import annotations

import multiprocessing as mp
import os
import traceback

import torch

from conftest import free_port, tiny_config, tiny_dataset

TIMEOUT_S = 90   # a hang (ranks disagreeing on a collective) fails the test instead of blocking


def _worker(rank, world, port, cfg_dict, out_dirs, dump_dir, errors):
    """One rank: the environment torchrun would give it, then navplan.experiments.train.train()."""
    try:
        os.environ.update(RANK=str(rank), LOCAL_RANK=str(rank), WORLD_SIZE=str(world),
                          MASTER_ADDR="127.0.0.1", MASTER_PORT=str(port))
        torch.set_num_threads(1)
        import navplan.experiments.train as train_mod
        from navplan.core.config import Config
        models = []
        real_new_model = train_mod.new_model

        def capture(*a, **kw):        # keep a handle on this rank's model, to compare ranks
            models.append(real_new_model(*a, **kw))
            return models[-1]
        train_mod.new_model = capture
        train_mod.train(tiny_dataset(), Config.from_dict(cfg_dict), out_dirs[rank],
                        progress=False)
        torch.save(models[-1].state_dict(), os.path.join(dump_dir, f"rank{rank}.pt"))
        import torch.distributed as dist
        assert not dist.is_initialized(), "train() should leave no process group behind"
    except BaseException:
        errors.put(f"rank {rank}:\n{traceback.format_exc()}")
        raise


def run_ranks(world, cfg, out_dirs, dump_dir):
    ctx = mp.get_context("spawn")
    errors = ctx.Queue()
    port = free_port()
    procs = [ctx.Process(target=_worker, args=(r, world, port, cfg.to_dict(), out_dirs,
                                                str(dump_dir), errors)) for r in range(world)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(TIMEOUT_S)
    hung = [p for p in procs if p.is_alive()]
    for p in hung:
        p.kill()
        p.join()
    msgs = []
    while not errors.empty():
        msgs.append(errors.get())
    assert not hung, f"{len(hung)} rank(s) hung (a collective one rank never reached)"
    assert all(p.exitcode == 0 for p in procs), "\n".join(msgs)


def test_two_ranks_match_one_process(glove, tmp_path, kind="multihead"):
    from navplan.experiments.train import train
    # 6 examples, global batch 4: batches of 4 and 2, so each rank gets 2 and 1 examples.
    cfg = tiny_config(glove, model=kind, dropout=0.0, batch_size=4, epochs=3, threads=1)
    train(tiny_dataset(), cfg, tmp_path / "single", progress=False)
    single = torch.load(tmp_path / "single" / "last.pt", weights_only=False)

    out_dirs = [str(tmp_path / "ddp"), str(tmp_path / "ddp-rank1")]
    run_ranks(2, cfg, out_dirs, tmp_path)
    assert not (tmp_path / "ddp-rank1").exists(), "rank 1 wrote a run directory"
    assert sorted(p.name for p in (tmp_path / "ddp").iterdir()) == ["best.pt", "last.pt",
                                                                   "log.csv"]
    ddp = torch.load(tmp_path / "ddp" / "last.pt", weights_only=False)
    assert ddp["epoch"] == single["epoch"] == 3
    rank1 = torch.load(tmp_path / "rank1.pt")
    for k, v in single["weights"].items():
        a = ddp["weights"][k]
        if k == "fusion.key_value.bias":
            # The key half of this bias adds q.b_k to every score of a row: softmax ignores it,
            # so its true gradient is 0 and Adam (eps 1e-8) turns ~1e-10 rounding noise into
            # updates that differ between runs. It has no effect on any output; compare the
            # value half only.
            a, v = a[a.shape[0] // 2:], v[v.shape[0] // 2:]
        assert torch.allclose(a, v, atol=1e-5, rtol=1e-4), k
        assert torch.equal(ddp["weights"][k], rank1[k]), k          # ranks stay in lock-step
    # the logged loss is rank 0's share only, so it is not compared; dev metrics are rank 0's
    assert "dev_M@0" in ddp["history"][-1]


def test_early_stop_stops_every_rank(glove, tmp_path):
    """Dev selection runs on rank 0 only; its early-stop decision must reach rank 1, or rank 1
    waits forever in the next epoch's gradient all-reduce."""
    # the baseline here: its fusion has no parameters, another shape of model for DDP
    cfg = tiny_config(glove, model="baseline", dropout=0.0, batch_size=4, epochs=50,
                      patience=1, lr=0.0)
    out_dirs = [str(tmp_path / "ddp"), str(tmp_path / "ddp-rank1")]
    run_ranks(2, cfg, out_dirs, tmp_path)
    ddp = torch.load(tmp_path / "ddp" / "last.pt", weights_only=False)
    assert ddp["epoch"] == 2     # lr 0: dev M@0 never improves after epoch 1
