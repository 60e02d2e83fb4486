"""The training loop: epochs of bucketed batches, dev selection on M@0, atomic checkpoints,
exact resume, and data-parallel training on torch.distributed when started with torchrun.

Read top to bottom: train() builds the model from the train split (model/factory.py) and runs
epochs; each epoch shuffles length buckets with a generator seeded by (seed, epoch),
so a resumed run draws exactly the batches the uninterrupted one would have.
"""
from __future__ import annotations

import csv
import os
import random
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import torch
import torch.distributed as dist
from torch import nn

from .cache import IdentityCache
from .checkpoint import load_checkpoint, model_state, save_atomic
from .config import Config
from .data.batch import make_batch
from .data.dataset import Dataset, Example, example_graph
from .model.factory import build_vocabs, new_model


def log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def bucketed_batches(examples: list[Example], maps, batch_size: int, seed: int, epoch: int,
                     shuffle: bool = True, window_batches: int = 16) -> list[list[int]]:
    """Indices grouped into batches of examples on maps of similar size, the batch order
    shuffled; deterministic in (seed, epoch).

    Why by map: the per-example work is dominated by (triplets x words) tensors, padded to the
    batch's largest map, and the graph encoder runs once per distinct map in a batch. Sorting
    a shuffled window of ``window_batches`` batches by (map size, map, instruction length)
    gives batches of a few maps with little padding, while windows differ every epoch.
    """
    rng = random.Random(seed * 100003 + epoch)
    order = list(range(len(examples)))
    if shuffle:
        rng.shuffle(order)

    def key(i):  # coarse map size first, then instruction length: both paddings stay small
        ex = examples[i]
        return (len(example_graph(ex, maps).triplets) // 32, len(ex.tokens))

    window = batch_size * window_batches
    chunks = []
    for w in range(0, len(order), window):
        part = sorted(order[w:w + window], key=key)
        chunks.extend(part[b:b + batch_size] for b in range(0, len(part), batch_size))
    if shuffle:
        rng.shuffle(chunks)
    return chunks


def batch_items(examples, maps, idx, with_targets=True):
    return [(examples[i].tokens, example_graph(examples[i], maps), examples[i].start,
             examples[i].behaviors if with_targets else None) for i in idx]


@dataclass
class DistInfo:
    rank: int = 0
    world: int = 1

    @property
    def main(self) -> bool:
        return self.rank == 0


def init_distributed() -> DistInfo:
    """Join the process group when started by torchrun (gloo on CPU, nccl on GPU)."""
    if "RANK" not in os.environ or int(os.environ.get("WORLD_SIZE", "1")) < 2:
        return DistInfo()
    if not dist.is_initialized():
        # Tensors on the CPU (the model, as train() runs it today) go through gloo; CUDA
        # tensors, where a caller puts them there, through nccl.
        dist.init_process_group("cpu:gloo,cuda:nccl" if torch.cuda.is_available() else "gloo")
    return DistInfo(dist.get_rank(), dist.get_world_size())


def train_step(model, ddp_model, optimizer, batch, config, dist_info: DistInfo,
               global_tokens: int, mark=None) -> float:
    """One optimizer step. The loss is summed over this rank's tokens and divided by the GLOBAL
    token count, times the world size because DDP averages gradients: so N processes compute
    exactly the gradient one process would on the whole batch.

    ``mark(name)``, where given, is called as each phase ends (`navplan bench train --profile`
    times the phases with it)."""
    mark = mark or _no_mark
    model.train()
    logits = ddp_model(batch)
    mark("forward")
    loss_sum = nn.functional.cross_entropy(logits.reshape(-1, logits.shape[-1]),
                                           batch.targets.reshape(-1), ignore_index=0,
                                           reduction="sum")
    loss = loss_sum * (dist_info.world / global_tokens)
    optimizer.zero_grad(set_to_none=True)
    mark("loss")
    loss.backward()
    mark("backward")
    nn.utils.clip_grad_norm_(model.parameters(), config.clip)
    mark("clip")
    optimizer.step()
    mark("optimizer")
    return float(loss_sum.detach()) / max(1, int((batch.targets > 0).sum()))


def _no_mark(name: str) -> None:
    pass


def train(dataset: Dataset, config: Config, out_dir: str | Path, *, resume: bool = False,
          train_limit: int | None = None, dev_limit: int | None = None, progress: bool = True,
          max_steps: int | None = None) -> Path:
    """Train and return the path of the best checkpoint (by dev M@0)."""
    from .evaluate import evaluate_examples  # evaluation imports the decoders; keep train light

    owns_group = not dist.is_initialized()
    dist_info = init_distributed()
    out = Path(out_dir)
    if config.threads:
        torch.set_num_threads(config.threads)
    last_path, best_path, log_path = out / "last.pt", out / "best.pt", out / "log.csv"
    train_ex = dataset.examples["train"][:train_limit]
    dev_ex = dataset.examples["dev"][:dev_limit] if "dev" in dataset.examples else []
    vocabs = build_vocabs(dataset)
    model = new_model(config, vocabs, quiet=not dist_info.main)
    optimizer = torch.optim.Adam(model.parameters(), lr=config.lr)
    # -inf, not -1: without dev examples the score is -train_loss, which may well be below -1
    start_epoch, best, history, stale = 1, float("-inf"), [], 0
    if resume and last_path.is_file():
        model, ckpt = load_checkpoint(last_path)
        optimizer = torch.optim.Adam(model.parameters(), lr=config.lr)
        optimizer.load_state_dict(ckpt["optimizer"])
        torch.set_rng_state(ckpt["rng"])
        start_epoch, best, history, stale = (ckpt["epoch"] + 1, ckpt["best"], ckpt["history"],
                                             ckpt["stale"])
        # The run keeps its own hyper-parameters; only how long it may go on can change.
        config = model.config.replace(epochs=config.epochs, patience=config.patience,
                                      threads=config.threads)
        model.config = config
        if dist_info.main:
            log(f"resuming {last_path} after epoch {ckpt['epoch']}")
    elif resume and dist_info.main:
        log(f"--resume: no {last_path} yet, starting fresh")
    ddp_model = model
    if dist_info.world > 1:
        # find_unused_parameters: the attribute embedding gets no gradient on maps without
        # landmark attributes (all rebuilt graphs), and DDP would fail on the second step.
        ddp_model = nn.parallel.DistributedDataParallel(model, find_unused_parameters=True)
    if dist_info.main:
        out.mkdir(parents=True, exist_ok=True)
    cache = IdentityCache()   # each train map's index tensors, made once
    maps = dataset.maps
    steps = 0
    for epoch in range(start_epoch, config.epochs + 1):
        if config.patience and stale >= config.patience:
            break  # a resumed run that had already stopped early
        t0 = time.time()
        batches = bucketed_batches(train_ex, maps, config.batch_size, config.seed, epoch)
        bar = _progress(len(batches), f"epoch {epoch}/{config.epochs}",
                        progress and dist_info.main)
        total_loss, n_batches = 0.0, 0
        for idx in batches:
            # Each rank takes its contiguous share of the global batch (a distributed sampler
            # over our length buckets): every example is seen once per epoch across ranks.
            share = idx[dist_info.rank::dist_info.world]
            global_tokens = sum(len(train_ex[i].behaviors) + 1 for i in idx)
            batch = make_batch(batch_items(train_ex, maps, share), vocabs, cache)
            total_loss += train_step(model, ddp_model, optimizer, batch, config, dist_info,
                                     global_tokens)
            n_batches += 1
            steps += 1
            bar.update(1)
            if max_steps and steps >= max_steps:
                break
        bar.close()
        train_time = time.time() - t0
        row = {"epoch": epoch, "train_loss": round(total_loss / max(1, n_batches), 5),
               "epoch_seconds": round(train_time, 2)}
        if dev_ex and dist_info.main:
            metrics = evaluate_examples(model, dev_ex, maps, config.eval_decoder)[0]
            row.update({f"dev_{k}": round(v, 3) for k, v in metrics.items() if k != "n"})
        history.append(row)
        if dist_info.main:
            score = row.get("dev_M@0", -row["train_loss"])
            improved = score > best
            if improved:
                best, stale = score, 0
            else:
                stale += 1
            state = model_state(model, dataset.manifest, epoch=epoch, best=best, history=history,
                                stale=stale)
            if improved:
                save_atomic(state, best_path)
            state.update(optimizer=optimizer.state_dict(), rng=torch.get_rng_state())
            save_atomic(state, last_path)
            _write_log(log_path, history)
            log("epoch {epoch}: loss {train_loss} ({epoch_seconds}s)".format(**row)
                + (f", dev M@0 {row['dev_M@0']:.2f}" if "dev_M@0" in row else "")
                + (" *" if improved else ""))
        if dist_info.world > 1:
            # Only rank 0 selects on dev: every rank must follow its early-stop decision, or
            # the others wait forever in the next epoch's all-reduce.
            flag = torch.tensor([stale])
            dist.broadcast(flag, src=0)
            stale = int(flag)
        if max_steps and steps >= max_steps:
            break
        if config.patience and stale >= config.patience:
            if dist_info.main:
                log(f"early stop: no better dev M@0 for {config.patience} epochs")
            break
    if owns_group and dist.is_initialized():
        dist.destroy_process_group()
    return best_path


def _write_log(path: Path, history: list[dict]) -> None:
    keys = list(dict.fromkeys(k for row in history for k in row))
    tmp = path.with_name(path.name + ".tmp")
    with tmp.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(history)
    os.replace(tmp, path)


def _progress(total: int, desc: str, enabled: bool):
    from tqdm import tqdm
    return tqdm(total=total, desc=desc, disable=not enabled, leave=False, file=sys.stderr,
                mininterval=1.0)
