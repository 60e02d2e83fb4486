"""Time each training step of one epoch's batches, with each batch's shape: which batches an
epoch's time goes to (the evidence for the length-chunked fusion of model/translator.py).

    python scripts/batch_times.py [--fusion-chunk N] [--threads 2]

--fusion-chunk: examples a length chunk of the training fusion holds (default the model's,
64); 256 or more runs every batch's fusion whole, padded to its longest instruction, as before.
Prints the steps slowest first: seconds, examples B, longest instruction T, largest map M
(triplets) and distinct maps G; then the share of the epoch the batches with T >= 148 took.
"""
from __future__ import annotations

import argparse
import time

import torch

from navplan.core.cache import IdentityCache
from navplan.core.config import Config
from navplan.data.batch import make_batch
from navplan.data.dataset import dataset_for
from navplan.experiments.train import DistInfo, batch_items, bucketed_batches, train_step
from navplan.model import translator
from navplan.model.factory import build_vocabs, new_model


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fusion-chunk", type=int, default=translator.FUSION_CHUNK)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--long", type=int, default=148, help="T from which a batch counts as long")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    translator.FUSION_CHUNK = args.fusion_chunk
    config = Config()
    dataset = dataset_for(config)
    train_ex, maps = dataset.examples["train"], dataset.maps
    vocabs = build_vocabs(dataset, config)
    model = new_model(config, vocabs, quiet=True)
    optimizer = torch.optim.Adam(model.parameters(), lr=config.lr)
    cache, rows = IdentityCache(), []
    for idx in bucketed_batches(train_ex, maps, config.batch_size, config.seed, epoch=1):
        batch = make_batch(batch_items(train_ex, maps, idx), vocabs, cache)
        tokens = sum(len(train_ex[j].behaviors) + 1 for j in idx)
        t0 = time.perf_counter()
        train_step(model, model, optimizer, batch, config, DistInfo(), tokens)
        rows.append((time.perf_counter() - t0, len(idx), batch.words.shape[1],
                     batch.triplets.shape[1], len(batch.graph_maps)))
    rows.sort(reverse=True)
    total = sum(r[0] for r in rows)
    print(f"multihead, batch {config.batch_size}, {args.threads} threads, fusion chunk "
          f"{args.fusion_chunk}: {len(rows)} steps, {total:.1f} s")
    for r in rows:
        print("  %.2f s  B %d  T %d  M %d  G %d" % r)
    long = [r for r in rows if r[2] >= args.long]
    print(f"{len(long)} of {len(rows)} batches have T >= {args.long}: "
          f"{sum(r[0] for r in long) / total:.0%} of the time")


if __name__ == "__main__":
    main()
