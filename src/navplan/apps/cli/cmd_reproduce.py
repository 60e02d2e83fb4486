"""`navplan reproduce`: train both models, evaluate every decoder on both test sets, write results/."""
from __future__ import annotations

import argparse
import shlex
import sys

from .cmd_train import add_config_args, config_from_args
from .common import add_data_arg, positive_int, seed_int, writable_dir
from ...core.config import DECODERS, MODELS


def register(sub) -> None:
    p = sub.add_parser("reproduce", help="reproduce Table 1 (baseline vs multi-head)",
                       description="Train the baseline and the multi-head model with the same "
                       "seeds and data, evaluate greedy, map-masked and beam decoding on "
                       "Test-Repeated and Test-New, and write results/ (table.md, results.json, "
                       "predictions, PNG plots). Interrupted runs resume.")
    p.add_argument("--seeds", type=seed_int, nargs="+", default=[1], help="seeds (default: 1)")
    p.add_argument("--models", nargs="+", choices=MODELS, default=list(MODELS))
    p.add_argument("--decoders", nargs="+", choices=DECODERS, default=list(DECODERS))
    p.add_argument("--no-ensemble", action="store_true", help="skip the ensemble of the seeds")
    p.add_argument("--out", metavar="DIR", help="default results/<graphs>, e.g. results/layout")
    p.add_argument("--compare", nargs="+", default=[], metavar="RESULTS_JSON",
                   help="earlier results.json files whose rows the table shows beside these")
    p.add_argument("--all-plans-too", action="store_true",
                   help="with leak-free graphs, also evaluate each seed on the all-plans variant")
    p.add_argument("--runs", default="runs/reproduce", metavar="DIR",
                   help="run directories (checkpoints, logs); existing runs are resumed")
    p.add_argument("--epochs-of", nargs="+", default=[], metavar="MODEL=N", type=model_epochs,
                   help="a model's own epoch budget, e.g. baseline=30 beside --epochs 60 "
                        "(recorded in results.json and the table)")
    p.add_argument("--quick", action="store_true",
                   help="a look in minutes: 600 training examples, 3 epochs, 100 dev/test examples")
    p.add_argument("--train-limit", type=positive_int)
    p.add_argument("--dev-limit", type=positive_int)
    p.add_argument("--test-limit", type=positive_int)
    add_config_args(p, exclude=("model", "seed"))   # --models, --seeds
    add_data_arg(p)
    p.set_defaults(func=run)


def model_epochs(text: str) -> tuple[str, int]:
    """MODEL=N for --epochs-of: a known architecture and a positive epoch count."""
    name, sep, n = text.partition("=")
    if not sep or name not in MODELS or not n.isdigit() or int(n) < 1:
        raise argparse.ArgumentTypeError(
            f"{text!r}: expected MODEL=N with MODEL one of {', '.join(MODELS)} and N a "
            f"positive number of epochs, e.g. baseline=30")
    return name, int(n)


def run(args) -> int:
    from ...experiments.reproduce import Reproduction, load_comparison, run_reproduction
    config = config_from_args(args)
    # Every input and output is checked before hours of training: the runs, the results
    # directory (results/<graphs> when not given) and the earlier results to compare with.
    for path in args.compare:
        load_comparison(path)
    writable_dir(args.runs, "--runs")
    writable_dir(args.out or "results", "--out")
    limits = dict(train_limit=args.train_limit, dev_limit=args.dev_limit, test_limit=args.test_limit)
    if args.quick:
        config = config.replace(epochs=args.epochs or 3)
        limits = {k: v or d for (k, v), d in zip(limits.items(), (600, 100, 100))}
    command = "navplan " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    run_reproduction(Reproduction(
        config=config, models=tuple(args.models), seeds=tuple(args.seeds),
        decoders=tuple(args.decoders), ensemble=not args.no_ensemble, data=args.data,
        out=args.out, runs=args.runs, command=command, compare=tuple(args.compare),
        all_plans_too=args.all_plans_too, epochs_of=dict(args.epochs_of), **limits))
    print("wrote table.md, results.json, predictions/ and plots")
    return 0
