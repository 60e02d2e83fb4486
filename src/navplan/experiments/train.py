"""The training loop: epochs of bucketed batches, dev selection on M@0, atomic checkpoints,
exact resume, and data-parallel training on torch.distributed when started with torchrun.

Read top to bottom: train() builds the model from the train split (model/factory.py) and runs
epochs; each epoch shuffles length buckets with a generator seeded by (seed, epoch),
so a resumed run draws exactly the batches the uninterrupted one would have.
"""
from __future__ import annotations

import csv
import hashlib
import io
import os
import random
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import torch
import torch.distributed as dist
from torch import nn

from ..core.cache import IdentityCache
from ..core.config import Config
from ..core.devices import resolve_device, set_threads
from ..core.errors import NavplanError
from ..core.files import write_atomic
from ..core.provenance import command_line, git_commit, utc_now
from ..data.batch import BatchItem, Vocabs, example_items, make_batch
from ..data.dataset import Dataset, Example, example_graph
from ..data.dense import densify_examples
from ..data.landmarks import add_landmarks
from ..data.mix import CompleteFloors
from ..model.factory import build_vocabs, new_model
from ..model.translator import GROWN_TABLES, Translator, grown_table, sampling_probability
from ..translate.checkpoint import load_checkpoint, model_state, save_atomic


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
    chunks: list = []
    for w in range(0, len(order), window):
        part = sorted(order[w:w + window], key=key)
        chunks.extend(part[b:b + batch_size] for b in range(0, len(part), batch_size))
    if shuffle:
        rng.shuffle(chunks)
    return chunks


def batch_items(examples, maps, idx, with_targets=True) -> list[BatchItem]:
    """The examples at ``idx`` as batch items, with their plans where ``with_targets``."""
    return example_items([examples[i] for i in idx], maps, with_targets)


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
        # Tensors on the CPU (a model on --device cpu, the early-stop flag) go through gloo;
        # CUDA tensors (a model on --device cuda) through nccl.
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


@dataclass
class RunState:
    """Where a run stands after an epoch: what resuming needs besides weights and optimizer."""
    epoch: int = 0                      # the last finished epoch
    # -inf, not -1: without dev examples the score is -train_loss, which may well be below -1
    best: float = float("-inf")
    history: list[dict] = field(default_factory=list)   # one row per epoch
    stale: int = 0                      # epochs since the best
    # What trained it: one {command, commit, date, first_epoch} per train() call that ran
    # epochs, so a shipped checkpoint can say what made it (scripts/bundle_model.py).
    trained_by: list[dict] = field(default_factory=list)


@dataclass
class EpochSetup:
    """What every epoch of a run steps with: the model (and ``ddp_model``, DDP around it where
    there are several ranks), its optimizer, the training examples with their maps and
    vocabularies, the config and the ranks."""
    model: Translator
    ddp_model: nn.Module
    optimizer: torch.optim.Optimizer
    examples: list[Example]
    maps: dict
    vocabs: Vocabs
    config: Config
    dist_info: DistInfo
    max_steps: int | None = None     # the run's optimizer steps, counted across epochs
    progress: bool = True            # a progress bar (on the main rank)
    cache: IdentityCache = field(default_factory=IdentityCache)  # each train map's tensors
    complete: CompleteFloors | None = None   # complete-floor examples added to each epoch

    def epoch_examples(self, epoch: int) -> list[Example]:
        """The examples epoch ``epoch`` steps through: the train examples, and the epoch's
        complete-floor examples after them (Config.complete_floors)."""
        if self.complete is None:
            return self.examples
        return list(self.examples) + self.complete.epoch(epoch)


@dataclass
class RunFiles:
    dir: Path

    @property
    def last(self) -> Path:             # every epoch, with optimizer and RNG state: resume
        return self.dir / "last.pt"

    @property
    def best(self) -> Path:             # the best epoch by dev M@0: what train() returns
        return self.dir / "best.pt"

    @property
    def log(self) -> Path:
        return self.dir / "log.csv"


def train(dataset: Dataset, config: Config, out_dir: str | Path, *, resume: bool = False,
          train_limit: int | None = None, dev_limit: int | None = None, progress: bool = True,
          max_steps: int | None = None, device: str | None = None,
          init_from: str | Path | None = None) -> Path:
    """Train and return the path of the best checkpoint (by dev M@0). ``device``: cpu, cuda or
    auto (navplan.core.devices; default cpu); under torchrun on CUDA each rank takes the GPU of
    its LOCAL_RANK. Not part of the config: a run may resume on another device.
    ``init_from``: a trained checkpoint whose weights the new run starts from (fine-tuning,
    e.g. with complete floors mixed in: ``config`` may differ in what it trains on, not in
    the model's shape or vocabularies); the run records it."""
    target = resolve_device(device)   # before anything is built: a missing GPU is said first
    owns_group = not dist.is_initialized()
    dist_info = init_distributed()
    if target.type == "cuda" and dist_info.world > 1 and target.index is None:
        target = torch.device("cuda", int(os.environ.get("LOCAL_RANK", "0")))
    if target.type == "cuda":
        torch.cuda.set_device(target)   # nccl's collectives run on the current device
    files = RunFiles(Path(out_dir))
    set_threads(config.threads or None)   # Config.threads 0: torch's own choice
    if config.landmarks and "landmarks" not in dataset.manifest:
        dataset.manifest["landmarks"] = add_landmarks(dataset.examples, dataset.maps)
    train_ex = dataset.examples["train"][:train_limit]
    # made from the train examples as they are (not densified: phantoms are no floor's doors)
    complete = CompleteFloors.for_config(config, train_ex, dataset.maps)
    if config.dense_train != "none":
        train_ex = densify_examples(train_ex, dataset.maps, config.dense_train)
    dev_ex = dataset.examples["dev"][:dev_limit] if "dev" in dataset.examples else []
    vocabs = build_vocabs(dataset, config)
    model = new_model(config, vocabs, quiet=not dist_info.main).to(target)
    started_from = None
    if init_from is not None and not (resume and files.last.is_file()):
        started_from = start_from(model, init_from)
    optimizer = torch.optim.Adam(model.parameters(), lr=config.lr)
    run = RunState()
    if resume and files.last.is_file():
        model, optimizer, config, run = resume_run(files.last, config, dist_info, target)
    elif resume and dist_info.main:
        log(f"--resume: no {files.last} yet, starting fresh")
    ddp_model = wrap_for_ranks(model, dist_info)
    if dist_info.main:
        files.dir.mkdir(parents=True, exist_ok=True)
    maps = dataset.maps
    setup = EpochSetup(model, ddp_model, optimizer, train_ex, maps, vocabs, config, dist_info,
                       max_steps, progress, complete=complete)
    steps = 0
    segment = training_segment(run.epoch + 1)
    if started_from is not None:
        segment["init_from"] = started_from
    for epoch in range(run.epoch + 1, config.epochs + 1):
        if config.patience and run.stale >= config.patience:
            break  # a resumed run that had already stopped early
        if segment not in run.trained_by:   # recorded once this call trains an epoch
            run.trained_by.append(segment)
        row, steps = train_epoch(setup, epoch, steps)
        if dev_ex and dist_info.main:
            row.update(dev_scores(model, dev_ex, maps, config))
        run.epoch = epoch
        run.history.append(row)
        if dist_info.main:
            improved = select(run, row)
            save_epoch(files, run, model, optimizer, dataset.manifest, improved)
        run.stale = follow_rank0(run.stale, dist_info)
        if max_steps and steps >= max_steps:
            break
        if config.patience and run.stale >= config.patience:
            if dist_info.main:
                log(f"early stop: no better dev M@0 for {config.patience} epochs")
            break
    if owns_group and dist.is_initialized():
        # every rank reaches the teardown before any closes its connections: a rank that
        # exits while its peer's gloo threads still talk to it dies in C++ ("terminate called
        # without an active exception") after its work is done
        dist.barrier()
        dist.destroy_process_group()
    return files.best


def training_segment(first_epoch: int) -> dict:
    """This process as a trainer of a run: its command line, the code's commit, the date."""
    return {"command": command_line(), "commit": git_commit(), "first_epoch": first_epoch,
            "date": utc_now()}


def start_from(model, path: str | Path) -> dict:
    """Load a trained checkpoint's weights into ``model`` (a new run's, fine-tuning from it):
    the same vocabularies and shapes, else a NavplanError naming the file. A run that adds a
    lever reading more (Config.landmarks' attribute words, Config.name_landmarks' codes) starts
    from a model without it: its grown tables begin neutral (translator.GROWN_TABLES), so the
    run starts from the checkpoint's own function. What the run records of it: the path, the
    file's SHA-256, the epoch it was saved at and the tables grown."""
    source, ckpt = load_checkpoint(path)
    # the vocabularies' tables, not how a run reads them (alias_names follows the new config)
    mine_v = {k: v for k, v in model.vocabs.to_dict().items() if k != "alias_names"}
    theirs_v = {k: v for k, v in source.vocabs.to_dict().items() if k != "alias_names"}
    attrs_grown = (mine_v.get("attributes", {}).get("itos", [])[:len(theirs_v.get(
        "attributes", {}).get("itos", []))] == theirs_v.get("attributes", {}).get("itos"))
    if {k: v for k, v in mine_v.items() if k != "attributes"} != \
            {k: v for k, v in theirs_v.items() if k != "attributes"} or not attrs_grown:
        raise NavplanError("--init-from: the checkpoint's vocabularies are not those this run "
                           "builds (another dataset, graphs or vocabulary settings)",
                           file=str(path))
    mine, theirs = model.state_dict(), source.state_dict()
    wrong = sorted(set(mine) ^ set(theirs)) + sorted(
        k for k in set(mine) & set(theirs) if mine[k].shape != theirs[k].shape
        and not (k in GROWN_TABLES and mine[k].shape[1:] == theirs[k].shape[1:]
                 and mine[k].shape[0] > theirs[k].shape[0]))
    if wrong:
        raise NavplanError(f"--init-from: the checkpoint is not a model of this run's shape "
                           f"(first difference: {wrong[0]})", file=str(path))
    grown = sorted(k for k in mine if mine[k].shape != theirs[k].shape)
    for k in grown:
        theirs[k] = grown_table(theirs[k], mine[k].shape[0], GROWN_TABLES[k])
    model.load_state_dict(theirs)
    return {"path": str(path), "sha256": hashlib.sha256(Path(path).read_bytes()).hexdigest(),
            "epoch": ckpt.get("epoch"), **({"grown": grown} if grown else {})}


def resume_run(last_path: Path, config: Config, dist_info: DistInfo, device=None):
    """(model, optimizer, config, RunState) of a run's last.pt on ``device``, torch's RNG as
    it was then."""
    model, ckpt = load_checkpoint(last_path)
    model.to(device or "cpu")
    optimizer = torch.optim.Adam(model.parameters(), lr=config.lr)
    optimizer.load_state_dict(ckpt["optimizer"])   # its state moves to the weights' device
    torch.set_rng_state(ckpt["rng"])
    if "cuda_rng" in ckpt and torch.cuda.is_available() and model_on_cuda(model):
        torch.cuda.set_rng_state(ckpt["cuda_rng"])   # dropout and sampling draw from it
    run = RunState(ckpt["epoch"], ckpt["best"], ckpt["history"], ckpt["stale"],
                   list(ckpt.get("trained_by", [])))
    # The run keeps its own hyper-parameters; only how long it may go on can change.
    config = model.config.replace(epochs=config.epochs, patience=config.patience,
                                  threads=config.threads)
    model.config = config
    if dist_info.main:
        log(f"resuming {last_path} after epoch {ckpt['epoch']}")
    return model, optimizer, config, run


def wrap_for_ranks(model, dist_info: DistInfo):
    """The module the steps run: the model, or DDP around it when there are several ranks."""
    if dist_info.world == 1:
        return model
    # find_unused_parameters: the attribute embedding gets no gradient on maps without
    # landmark attributes (all rebuilt graphs), and DDP would fail on the second step.
    on_gpu = model_on_cuda(model)
    return nn.parallel.DistributedDataParallel(
        model, device_ids=[next(model.parameters()).device] if on_gpu else None,
        find_unused_parameters=True)


def model_on_cuda(model) -> bool:
    return next(model.parameters()).device.type == "cuda"


def train_epoch(setup: EpochSetup, epoch: int, steps: int) -> tuple[dict, int]:
    """One epoch of optimizer steps: the epoch's log row (loss, seconds) and the run's step
    count so far (``steps`` before it)."""
    model, maps, config = setup.model, setup.maps, setup.config
    train_ex = setup.epoch_examples(epoch)
    dist_info, max_steps = setup.dist_info, setup.max_steps
    t0 = time.time()
    batches = bucketed_batches(train_ex, maps, config.batch_size, config.seed, epoch)
    bar = _progress(len(batches), f"epoch {epoch}/{config.epochs}",
                    setup.progress and dist_info.main)
    total_loss, n_batches = 0.0, 0
    for idx in batches:
        # Each rank takes its contiguous share of the global batch (a distributed sampler
        # over our length buckets): every example is seen once per epoch across ranks.
        share = idx[dist_info.rank::dist_info.world]
        global_tokens = sum(len(train_ex[i].behaviors) + 1 for i in idx)
        batch = make_batch(batch_items(train_ex, maps, share), setup.vocabs, setup.cache,
                           device=next(model.parameters()).device)
        # scheduled sampling's rate by optimizer steps so far (the same on resume)
        model.sampling_prob = sampling_probability((epoch - 1) * len(batches) + n_batches)
        total_loss += train_step(model, setup.ddp_model, setup.optimizer, batch, config,
                                 dist_info, global_tokens)
        n_batches += 1
        steps += 1
        bar.update(1)
        if max_steps and steps >= max_steps:
            break
    bar.close()
    train_time = time.time() - t0
    row = {"epoch": epoch, "train_loss": round(total_loss / max(1, n_batches), 5),
           "epoch_seconds": round(train_time, 2)}
    return row, steps


def dev_scores(model, dev_ex, maps, config: Config) -> dict:
    """The epoch's dev metrics with ``config.eval_decoder``, as log columns (dev_M@0, ...)."""
    from .evaluate import evaluate_examples  # evaluation imports the decoders; keep train light
    metrics = evaluate_examples(model, dev_ex, maps, config.eval_decoder)[0]
    return {f"dev_{k}": round(v, 3) for k, v in metrics.items() if k != "n"}


def select(run: RunState, row: dict) -> bool:
    """Dev selection: is this epoch the best so far? By dev M@0, or without dev examples by
    -train loss; keeps ``run.best`` and ``run.stale`` (rank 0 only)."""
    score = row.get("dev_M@0", -row["train_loss"])
    improved = score > run.best
    if improved:
        run.best, run.stale = score, 0
    else:
        run.stale += 1
    return improved


def save_epoch(files: RunFiles, run: RunState, model, optimizer, manifest: dict,
               improved: bool) -> None:
    """Checkpoints after an epoch (rank 0): best.pt when it improved, last.pt always (with
    what resuming needs), log.csv, and the epoch's log line."""
    row = run.history[-1]
    state = model_state(model, manifest, epoch=run.epoch, best=run.best, history=run.history,
                        stale=run.stale, trained_by=run.trained_by)
    if improved:
        save_atomic(state, files.best)
    state.update(optimizer=optimizer.state_dict(), rng=torch.get_rng_state())
    if model_on_cuda(model):
        state["cuda_rng"] = torch.cuda.get_rng_state()
    save_atomic(state, files.last)
    _write_log(files.log, run.history)
    log("epoch {epoch}: loss {train_loss} ({epoch_seconds}s)".format(**row)
        + (f", dev M@0 {row['dev_M@0']:.2f}" if "dev_M@0" in row else "")
        + (" *" if improved else ""))


def follow_rank0(stale: int, dist_info: DistInfo) -> int:
    """Only rank 0 selects on dev: every rank must follow its early-stop decision, or the
    others wait forever in the next epoch's all-reduce."""
    if dist_info.world == 1:
        return stale
    flag = torch.tensor([stale])   # a CPU tensor: through gloo (init_distributed)
    dist.broadcast(flag, src=0)
    return int(flag)


def _write_log(path: Path, history: list[dict]) -> None:
    keys = list(dict.fromkeys(k for row in history for k in row))
    text = io.StringIO(newline="")
    w = csv.DictWriter(text, fieldnames=keys)
    w.writeheader()
    w.writerows(history)
    write_atomic(path, text.getvalue())


def _progress(total: int, desc: str, enabled: bool):
    from tqdm import tqdm   # ~70 ms to import: only once a run trains (not on `--help`)
    return tqdm(total=total, desc=desc, disable=not enabled, leave=False, file=sys.stderr,
                mininterval=1.0)
