"""`navplan train`: train one model (baseline or multihead) on the train split, select on dev."""
from __future__ import annotations

import argparse
import dataclasses
import os
from pathlib import Path

from .common import add_data_arg, add_dataclass_args, add_device_arg, positive_int, writable_dir


def add_config_args(p, exclude=()) -> None:
    """--config and one flag per Config field (navplan.core.config.Config, its help text and range),
    less the ``exclude``d fields a command sets itself."""
    from ...core.config import CONFIG_GROUPS, Config
    p.add_argument("--config", metavar="JSON",
                   help="a JSON file of Config fields, flat or by group ({\"network\": "
                        "{\"hidden\": 64}}); each flag below overrides it and the paper's value")
    for name, about in CONFIG_GROUPS.items():   # one section of the help a concept
        others = [f.name for f in dataclasses.fields(Config) if f.metadata["group"] != name]
        add_dataclass_args(p.add_argument_group(f"Config {name}: {about}"), Config,
                           exclude=(*exclude, *others))


def given_config(args, **fixed) -> dict:
    """The Config fields this command line sets: --config file, then flags (None: not given)."""
    from ...core.config import Config
    d = Config.read_file(args.config) if getattr(args, "config", None) else {}
    d.update({f.name: v for f in dataclasses.fields(Config)
              if (v := getattr(args, f.name, None)) is not None})
    d.update({n: v for n, v in fixed.items() if v is not None})
    return d


def config_from_args(args, **fixed):
    """Config from defaults, --config and flags, validated once by Config (navplan.core.config);
    an error names the flag or the config file the bad value came from."""
    from ...core.config import Config, flag_of
    from ...core.errors import NavplanError
    d = given_config(args, **fixed)
    try:
        config = Config.from_dict(d)
        if config.lr == 0:   # Config allows it (a frozen model, for tests); a run would learn nothing
            raise NavplanError(f"invalid config value lr = {config.lr!r}: a training run needs "
                               f"a learning rate > 0 (0 would never change the weights)",
                               token="lr")
        return config
    except NavplanError as e:
        if fixed.get(e.token) is not None or getattr(args, str(e.token), None) is not None:
            e.message += f" (given as {flag_of(Config, e.token)})"
            e.token = None
        elif getattr(args, "config", None):
            e.file = args.config
        raise


class _ArchitectureNotModel(argparse.Action):
    """train's old --model ARCH: refused with the flag to use (--model is a checkpoint
    everywhere else)."""

    def __call__(self, parser, namespace, values, option_string=None):
        parser.error(f"--model {values}: the architecture is --arch {values} (--model names a "
                     f"checkpoint in the other commands)")


def register(sub) -> None:
    p = sub.add_parser("train", help="train a translator",
                       description="Train the baseline (Zang et al.) or the multi-head model.")
    p.add_argument("--model", action=_ArchitectureNotModel, dest="refused_model",
                   help=argparse.SUPPRESS)
    p.add_argument("--out", metavar="DIR", help="run directory (default runs/<arch>-s<seed>)")
    p.add_argument("--resume", action="store_true", help="continue from DIR/last.pt")
    p.add_argument("--init-from", metavar="CKPT",
                   help="start from a trained checkpoint's weights (fine-tuning, e.g. with "
                        "complete floors mixed in; the run records it)")
    p.add_argument("--force", action="store_true",
                   help="start afresh in a run directory that already holds a run (overwrites it)")
    p.add_argument("--train-limit", type=positive_int, help="use only the first N training examples")
    p.add_argument("--dev-limit", type=positive_int, help="select on the first N dev examples")
    add_device_arg(p)
    add_config_args(p)
    add_data_arg(p)
    p.set_defaults(func=run)


RUN_FILES = ("last.pt", "best.pt", "log.csv")
# What --resume may change: how long the run goes on and how fast it runs. Anything else would
# silently continue a different experiment than the one asked for.
RESUMABLE = ("epochs", "patience", "threads")


def check_run_dir(out: Path, resume: bool, force: bool, given: dict) -> None:
    """Refuse to overwrite a run without --force, and to resume one with flags it contradicts."""
    from ...core.errors import NavplanError
    held = [f for f in RUN_FILES if (out / f).exists()]
    if resume and force:
        raise NavplanError("--resume and --force contradict each other: --resume continues "
                           "the run, --force starts it again")
    if not resume:
        if held and not force:
            raise NavplanError(f"run directory {out} already holds a run ({', '.join(held)}): "
                               f"continue it with --resume, write elsewhere with --out DIR, or "
                               f"overwrite it with --force")
        return
    last = out / "last.pt"
    if not last.is_file():   # a typo in --out would otherwise start a fresh run silently
        what = ("does not exist" if not out.exists() else "is not a directory"
                if not out.is_dir() else "holds no last.pt")
        raise NavplanError(f"--resume: run directory {out} {what}, so there is no run to "
                           f"continue; check --out, or start a new run without --resume")
    from ...translate.checkpoint import load_checkpoint
    run_cfg = load_checkpoint(last)[0].config
    asked = run_cfg.replace(**{k: v for k, v in given.items() if k not in RESUMABLE})
    diffs = run_cfg.differences(asked, [k for k in given if k not in RESUMABLE])
    if diffs:
        raise NavplanError(f"--resume: these flags contradict the run in {out} "
                           f"(run -> flags): {'; '.join(diffs)}. A resumed run keeps its "
                           f"config; only {', '.join(RESUMABLE)} may change. Drop them, or "
                           f"train a new run with --out DIR")


def run(args) -> int:
    from ...core.errors import NavplanError
    config = config_from_args(args)
    from ...core.devices import resolve_device
    resolve_device(args.device)   # a missing GPU is said before the data is read
    out = Path(args.out or f"runs/{config.model}-s{config.seed}")
    main_rank = os.environ.get("RANK", "0") == "0"  # under torchrun only rank 0 reports
    check_run_dir(out, args.resume, args.force, given_config(args))
    writable_dir(out, "--out")
    # torch is imported only now: every argument is checked within a second, not after its 5 s
    from ...data.dataset import dataset_for
    from ...experiments.train import log, train
    dataset = dataset_for(config, args.data)
    if main_rank:
        log(f"data: {dataset.root} ({dataset.graph_label}); run directory {out}")
    if args.force and not args.resume:
        for f in RUN_FILES:      # a fresh run: no stale best.pt from the old one may survive
            (out / f).unlink(missing_ok=True)
    best = train(dataset, config, out, resume=args.resume, train_limit=args.train_limit,
                 dev_limit=args.dev_limit, device=args.device, init_from=args.init_from)
    if main_rank:
        if not best.is_file():
            raise NavplanError(f"no checkpoint was written in {out}: no epoch ran")
        print(f"best checkpoint: {best}")
    return 0
