"""What the sparsity of rebuilt maps is worth to a model (dense maps).

Rebuilt layout graphs hold only the doors some plan used; a user's map has every door. This
scores checkpoints on one split (dev by default: levers are chosen there) with each
decoder on the example graphs as rebuilt and densified (navplan.data.dense):

- ``sparse``: the graphs as rebuilt (what the tables report);
- ``mask-sides`` / ``mask-slots``: the encoder reads the rebuilt graph, the decoder's mask may
  also enter a phantom door on every empty slot side / at every slot with no door;
- ``graph-sides``: the phantom doors are in the graph too, as real rooms (encoder and mask),
  the positions naming them among their places, as a map drawn with every door would.

    python scripts/dense_maps.py runs/counting/reference-s1/best.pt [CKPT ...] \
        [--split dev] [--decoders masked beam] [--json results/dense-maps.json]

Each checkpoint is scored on the graphs it was trained for (navplan.data.dataset.dataset_for:
its config's graphs, protocol and rebuilt landmarks).
"""
from __future__ import annotations

import argparse
import json
import sys

import torch

from navplan.core.cache import IdentityCache
from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, today
from navplan.data.dataset import dataset_for, example_graph
from navplan.data.dense import densify
from navplan.decode import DecodeSpec
from navplan.experiments.evaluate import evaluate_examples
from navplan.translate.checkpoint import load_checkpoint

VARIANTS = ("sparse", "mask-sides", "mask-slots", "graph-sides")


def memo(fn):
    """Per map object: every example sharing a graph shares its dense version (the package's
    identity cache, sized for every map of the dataset)."""
    cache = IdentityCache(maxsize=100_000)
    return lambda m: cache.get_or_make(m, fn)


def score(model, examples, maps, spec, variant: str) -> dict:
    if variant == "sparse":
        return evaluate_examples(model, examples, maps, spec)[0]
    mode = variant.split("-", 1)[1]
    if variant.startswith("mask-"):
        return evaluate_examples(model, examples, maps, spec,
                                 mask_map=memo(lambda m: densify(m, mode)))[0]
    dense = memo(lambda m: densify(m, mode, rename=True))
    moved = [ex.__class__(**{**ex.__dict__, "graph": dense(example_graph(ex, maps))})
             for ex in examples]
    return evaluate_examples(model, moved, maps, spec)[0]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("checkpoints", nargs="+")
    ap.add_argument("--split", default="dev")
    ap.add_argument("--decoders", nargs="+", default=["masked"])
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=VARIANTS)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--limit", type=int, help="only the first N examples of the split")
    ap.add_argument("--data", help="dataset directory (default: as for navplan train)")
    ap.add_argument("--json", help="write the table and its provenance here")
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    rows = []
    datasets: dict = {}
    for path in args.checkpoints:
        model, ckpt = load_checkpoint(path)
        cfg = model.config
        key = (cfg.graphs, cfg.protocol, cfg.start_first, cfg.landmarks)
        if key not in datasets:
            datasets[key] = dataset_for(cfg, args.data)
        ds = datasets[key]
        examples = ds.examples[args.split][:args.limit]
        for decoder in args.decoders:
            spec = DecodeSpec.of(decoder)
            row = {"checkpoint": path, "decoder": decoder, "graphs": ds.graph_label}
            for variant in args.variants:
                row[variant] = round(score(model, examples, ds.maps, spec, variant)["M@0"], 2)
                print(f"{path} {decoder} {variant}: M@0 {row[variant]:.2f}", file=sys.stderr,
                      flush=True)
            rows.append(row)
    print(f"| checkpoint | decoder | {' | '.join(args.variants)} |")
    print("|---|---|" + "---|" * len(args.variants))
    for r in rows:
        print(f"| {r['checkpoint']} | {r['decoder']} | "
              + " | ".join(f"{r[v]:.2f}" for v in args.variants) + " |")
    if args.json:
        write_atomic(args.json, json.dumps({
            "command": command_line("python scripts/dense_maps.py", argv),
            "commit": git_commit(short=True), "date": today(), "split": args.split,
            "rows": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
