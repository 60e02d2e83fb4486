"""Predictions and metrics for a list of examples or a whole split."""
from __future__ import annotations

import json
from pathlib import Path

import torch

from .cache import IdentityCache
from .data.batch import make_batch
from .data.dataset import example_graph
from .decode.greedy import greedy_decode
from .decode.plan import Plan
from .metrics import score

DECODERS = ("greedy", "masked", "beam")


def predict(model, examples, maps, decoder: str = "masked", batch_size: int = 256,
            cache: IdentityCache | None = None, **decode_opts) -> list[Plan]:
    """Plans for ``examples``, decoded in batches sorted by length (less padding)."""
    order = sorted(range(len(examples)), key=lambda i: len(examples[i].tokens))
    plans: list[Plan | None] = [None] * len(examples)
    cache = IdentityCache() if cache is None else cache
    graph_cache = IdentityCache()  # each map's graph encoding, made once across batches
    vocabs = (model[0] if isinstance(model, (list, tuple)) else model).vocabs  # an ensemble: shared
    for b in range(0, len(order), batch_size):
        idx = order[b:b + batch_size]
        items = [(examples[i].tokens, example_graph(examples[i], maps), examples[i].start, None)
                 for i in idx]
        batch = make_batch(items, vocabs, cache)
        with torch.inference_mode():
            if decoder == "beam":
                from .decode.beam import beam_decode
                out = beam_decode(model, batch, **decode_opts)
            elif isinstance(model, (list, tuple)):
                raise ValueError("an ensemble decodes with decoder='beam' (beam=1 is greedy)")
            else:
                model.eval()  # before encoding: no dropout, and the cache is for eval only
                out = greedy_decode(model, batch, masked=(decoder == "masked"),
                                    memory=model.encode(batch, graph_cache=graph_cache.by_id()))
        for i, p in zip(idx, out):
            plans[i] = p
    return plans  # type: ignore[return-value]


def goal_reached(plans, examples, maps) -> list[bool]:
    """The plan is executable from the start and ends at the goal and nowhere else. (A walk on a
    coarse graph often may end at several doors; counting those as reached inflated the figure.)"""
    out = []
    for p, ex in zip(plans, examples):
        walk = example_graph(ex, maps).walk(ex.start, p.behaviors)
        out.append(walk.executable and walk.end_nodes == frozenset([ex.goal]))
    return out


def evaluate_examples(model, examples, maps, decoder="masked", **opts):
    plans = predict(model, examples, maps, decoder, **opts)
    metrics = score([p.behaviors for p in plans], [ex.behaviors for ex in examples],
                    goal_reached=goal_reached(plans, examples, maps))
    return metrics, plans


def write_predictions(path: str | Path, plans) -> None:
    """One plan a line (behaviors only), aligned with the split's .answer file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("".join(" ".join(p.behaviors) + "\n" for p in plans))


def evaluate_command(args) -> int:
    """`navplan evaluate --model CKPT --split NAME`: predictions and metrics for a split."""
    from .checkpoint import load_checkpoint
    from .data.dataset import SPLITS, load_dataset
    from .errors import NavplanError

    if args.split not in SPLITS:
        raise NavplanError(f"unknown split {args.split!r} (one of {', '.join(SPLITS)})")
    model, ckpt = load_checkpoint(args.model)
    dataset = load_dataset(args.data)
    if args.split not in dataset.examples:
        raise NavplanError(f"split {args.split!r} is not in {dataset.root}")
    examples = dataset.examples[args.split]
    metrics, plans = evaluate_examples(model, examples, dataset.maps, args.decoder)
    out = Path(args.out or "predictions")
    name = f"{ckpt['config']['model']}-{args.decoder}-{args.split}"
    write_predictions(out / f"{name}.txt", plans)
    result = {"model": str(args.model), "split": args.split, "decoder": args.decoder,
              "graphs": dataset.graph_label, "metrics": metrics}
    (out / f"{name}.json").write_text(json.dumps(result, indent=2) + "\n")
    if getattr(args, "json", False):
        print(json.dumps(result, indent=2))
    else:
        print(f"{args.split} ({dataset.graph_label}), decoder {args.decoder}: " +
              "  ".join(f"{k} {v:.2f}" for k, v in metrics.items() if k != "n") +
              f"  (n={metrics['n']})")
        print(f"predictions: {out / (name + '.txt')}")
    return 0
