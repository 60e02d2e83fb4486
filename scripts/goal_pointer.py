"""A goal pointer on dev: score the candidate walks, not the next behavior.

99.9% of dev plans (100% of train) are among the shortest walks from the start to one of the
map's rooms (about 25 candidates an example). So instead of decoding behavior by behavior, a
small model scores every candidate walk against the instruction and the best one is the plan.
What it adds over the seq2seq decoder is discriminative training: the gold walk is pushed up
against its neighbours (the door before, the door after) in the same softmax, which is exactly
the choice the decoder's per-step loss never sees whole.

The scorer: GloVe -> Bi-GRU over the instruction; each candidate walk as a sequence of steps
(its behavior plus the walk counters of navplan.data.walk_counters at that step: doors passed
on each side and junctions since the corridor began, doors and junction here) -> GRU; every
step attends over the instruction; max-pooled -> one score. Trained from scratch on train,
selected on dev M@0 (exact match), nothing else is read.

  python scripts/goal_pointer.py run --seed 1 --epochs 15 --json runs/pointer/s1.json \
      --save runs/pointer/s1.pt
  python scripts/goal_pointer.py evaluate runs/pointer/s1.pt --splits dev test test_diff_maps \
      [--dense] [--predictions DIR] [--json FILE]

``evaluate`` decodes splits with a saved (best-dev) scorer: the pointer as a decoder beside
masked greedy and beam, scored like them (navplan.experiments.metrics.score); ``--dense`` on the graphs
with a phantom door on every empty slot side, in the graph (scripts/dense_maps.py's
graph-sides: a map drawn with every door).
"""
from __future__ import annotations

import argparse
import collections
import json
import random
import sys
import time
from pathlib import Path

import torch
from torch import nn

from navplan.core.config import Config
from navplan.core.domain import BEHAVIORS, ROOM_KINDS, node_kind
from navplan.core.files import write_atomic
from navplan.core.provenance import command_line, git_commit, today
from navplan.data.dataset import dataset_for
from navplan.data.dense import densify
from navplan.data.glove import load_glove
from navplan.data.walk_counters import FEATURES, gold_features
from navplan.experiments.metrics import edit_distance, score as score_plans

MAX_WALKS_PER_ROOM = 4   # rooms with several shortest walks keep a few (88% have one)
NEGATIVES = 11           # training keeps the gold walk and this many others: the nearest first


def candidate_walks(m, start: str) -> list[list[str]]:
    """The behavior sequences of the shortest walks from ``start`` to every room of map ``m``."""
    dist, paths, queue = {start: 0}, {start: [[]]}, collections.deque([start])
    while queue:
        node = queue.popleft()
        for behavior, nexts in m.outgoing(node).items():
            for nxt in nexts:
                if nxt not in dist:
                    dist[nxt], paths[nxt] = dist[node] + 1, []
                    queue.append(nxt)
                if dist[nxt] == dist[node] + 1 and len(paths[nxt]) < MAX_WALKS_PER_ROOM:
                    room = MAX_WALKS_PER_ROOM - len(paths[nxt])
                    paths[nxt].extend([p + [behavior] for p in paths[node]][:room])
    walks = []
    for node, ps in paths.items():
        if node != start and node_kind(node) in ROOM_KINDS:
            walks += [list(w) for w in dict.fromkeys(tuple(p) for p in ps)]
    return walks


class Prepared:
    """One example as tensors: its words, its candidates' steps and features, the gold's index
    (-1 where the gold plan is not a candidate)."""

    def __init__(self, ex, word_index: dict[str, int]):
        self.example = ex
        self.words = torch.tensor([word_index.get(w, 1) for w in ex.tokens] or [1])
        self.walks = candidate_walks(ex.graph, ex.start)
        b_index = {b: i + 1 for i, b in enumerate(BEHAVIORS)}
        self.steps = [torch.tensor([b_index[b] for b in w]) for w in self.walks]
        # the counters where each behavior is taken (row t: before behavior t + 1)
        self.features = [torch.tensor(gold_features(ex.graph, ex.start, w)[:-1]) for w in self.walks]
        self.gold = next((i for i, w in enumerate(self.walks) if w == ex.behaviors), -1)

    def for_training(self, rng: random.Random) -> "Prepared":
        """The gold walk and its NEGATIVES nearest rivals (fewest steps changed), the hard
        cases the pointer must learn to tell apart, with a few drawn at random among them."""
        if self.gold < 0 or len(self.walks) <= NEGATIVES + 1:
            return self
        gold = self.walks[self.gold]
        others = sorted((i for i in range(len(self.walks)) if i != self.gold),
                        key=lambda i: (edit_distance(self.walks[i], gold), rng.random()))
        keep = [self.gold] + others[:NEGATIVES - 3] + rng.sample(others[NEGATIVES - 3:], 3)
        sub = object.__new__(Prepared)
        sub.example, sub.words = self.example, self.words
        sub.walks = [self.walks[i] for i in keep]
        sub.steps = [self.steps[i] for i in keep]
        sub.features = [self.features[i] for i in keep]
        sub.gold = 0
        return sub


class GoalPointer(nn.Module):
    def __init__(self, glove: torch.Tensor, hidden: int = 64, dropout: float = 0.3):
        super().__init__()
        self.embed = nn.Embedding.from_pretrained(glove, freeze=False, padding_idx=0)
        self.words = nn.GRU(glove.shape[1], hidden, batch_first=True, bidirectional=True)
        self.behavior = nn.Embedding(len(BEHAVIORS) + 1, 2 * hidden, padding_idx=0)
        self.counters = nn.ModuleList(nn.Embedding(n, 2 * hidden) for _, n in FEATURES)
        self.steps = nn.GRU(2 * hidden, 2 * hidden, batch_first=True)
        self.query = nn.Linear(2 * hidden, 2 * hidden, bias=False)
        self.mix = nn.Sequential(nn.Linear(6 * hidden, 2 * hidden), nn.Tanh())
        self.out = nn.Linear(2 * hidden, 1)
        self.drop = nn.Dropout(dropout)

    def forward(self, batch: list[Prepared]) -> list[torch.Tensor]:
        """Each example's candidate scores."""
        words = nn.utils.rnn.pad_sequence([p.words for p in batch], batch_first=True)
        word_mask = words != 0
        h, _ = self.words(self.drop(self.embed(words)))                     # (B, T, 2h)
        owner = torch.tensor([i for i, p in enumerate(batch) for _ in p.walks])
        steps = nn.utils.rnn.pad_sequence([s for p in batch for s in p.steps], batch_first=True)
        feats = nn.utils.rnn.pad_sequence([f for p in batch for f in p.features], batch_first=True)
        x = self.behavior(steps) + sum(emb(feats[..., k]) for k, emb in enumerate(self.counters))
        s, _ = self.steps(self.drop(x))                                     # (N, L, 2h)
        keys, mask = h[owner], word_mask[owner]                             # (N, T, 2h)
        att = torch.einsum("nld,ntd->nlt", self.query(s), keys).masked_fill(~mask[:, None], -1e9)
        read = torch.einsum("nlt,ntd->nld", att.softmax(-1), keys)
        z = self.mix(self.drop(torch.cat([s, read, s * read], -1)))
        z = z.masked_fill((steps == 0)[..., None], -1e9).max(1).values
        scores = self.out(z).squeeze(-1)
        return list(scores.split([len(p.walks) for p in batch]))


def best_walks(model: GoalPointer, data: list[Prepared], batch_size: int = 64) -> list[list[str]]:
    """Each example's best-scored candidate walk ([] where the map offers none)."""
    model.eval()
    out: list[list[str]] = [[] for _ in data]
    scored = [i for i, p in enumerate(data) if p.walks]
    with torch.no_grad():
        for k in range(0, len(scored), batch_size):
            idx = scored[k:k + batch_size]
            for i, sc in zip(idx, model([data[i] for i in idx])):
                out[i] = data[i].walks[int(sc.argmax())]
    return out


def exact_match(model: GoalPointer, data: list[Prepared], batch_size: int = 64) -> float:
    plans = best_walks(model, data, batch_size)
    return 100.0 * sum(w == p.example.behaviors for w, p in zip(plans, data)) / len(data)


def evaluate(args) -> dict:
    """Decode ``args.splits`` with the saved scorer ``args.scorer``; M@0 and the rest."""
    torch.set_num_threads(args.threads)
    saved = torch.load(args.scorer, weights_only=True)
    words = saved["words"]
    word_index = {w: i for i, w in enumerate(words)}
    dim = saved["state"]["embed.weight"].shape[1]
    model = GoalPointer(torch.zeros(len(words), dim), saved["hidden"])
    model.load_state_dict(saved["state"])
    config = Config.from_dict(json.loads(Path(args.config).read_text()))
    dataset = dataset_for(config)
    dense: dict[int, tuple] = {}

    def graph_of(ex):   # every example sharing a graph shares its dense version
        if not args.dense:
            return ex.graph
        hit = dense.get(id(ex.graph))
        if hit is None:
            hit = dense[id(ex.graph)] = (ex.graph, densify(ex.graph, "sides", rename=True))
        return hit[1]

    result = {"scorer": args.scorer, "epoch": saved.get("epoch"),
              "commit": git_commit(short=True), "date": today(), "config": args.config,
              "dev_M@0_at_save": saved.get("dev_M@0"), "dense": bool(args.dense),
              "graphs": dataset.graph_label, "splits": {},
              "command": command_line("python scripts/goal_pointer.py")}
    for split in args.splits:
        examples = [ex.__class__(**{**ex.__dict__, "graph": graph_of(ex)})
                    for ex in dataset.examples[split]]
        data = [Prepared(ex, word_index) for ex in examples]
        plans = best_walks(model, data)
        metrics = score_plans(plans, [ex.behaviors for ex in examples])
        result["splits"][split] = {k: round(v, 2) for k, v in metrics.items()}
        print(f"{split}{' (every door)' if args.dense else ''}: "
              + ", ".join(f"{k} {v:.2f}" for k, v in metrics.items() if k != "n"),
              file=sys.stderr, flush=True)
        if args.predictions:
            d = Path(args.predictions)
            d.mkdir(parents=True, exist_ok=True)
            name = f"layout-pointer{'-dense' if args.dense else ''}-{split}.txt"
            write_atomic(d / name, "".join(" ".join(w) + "\n" for w in plans))
    if args.json:
        write_atomic(args.json, json.dumps(result, indent=1) + "\n")
    return result


def run(args) -> dict:
    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    random.seed(args.seed)
    rng = random.Random(args.seed)
    config = Config.from_dict(json.loads(Path(args.config).read_text()))
    dataset = dataset_for(config)
    train_ex, dev_ex = dataset.examples["train"], dataset.examples["dev"]
    counts = collections.Counter(w for ex in train_ex for w in ex.tokens)
    words = ["<pad>", "<unk>"] + sorted(counts)
    vectors, _ = load_glove(config.glove, words)
    word_index = {w: i for i, w in enumerate(words)}
    t0 = time.time()
    train = [p for p in (Prepared(ex, word_index) for ex in train_ex) if p.gold >= 0]
    dev = [Prepared(ex, word_index) for ex in dev_ex]
    print(f"prepared {len(train)} train / {len(dev)} dev examples in {time.time() - t0:.0f}s; "
          f"{sum(len(p.walks) for p in dev) / len(dev):.1f} candidates a dev example; gold a "
          f"candidate for {100 * sum(p.gold >= 0 for p in dev) / len(dev):.1f}% of dev",
          file=sys.stderr)
    model = GoalPointer(torch.tensor(vectors, dtype=torch.float32), args.hidden, args.dropout)
    optimizer = torch.optim.Adam(model.parameters(), lr=args.lr)
    history, best = [], (-1.0, 0)
    for epoch in range(1, args.epochs + 1):
        model.train()
        random.shuffle(train)
        t0, total = time.time(), 0.0
        for i in range(0, len(train), args.batch_size):
            chunk = [p.for_training(rng) for p in train[i:i + args.batch_size]]
            losses = [nn.functional.cross_entropy(sc[None], torch.tensor([p.gold]))
                      for p, sc in zip(chunk, model(chunk))]
            loss = torch.stack(losses).mean()
            optimizer.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(model.parameters(), 5.0)
            optimizer.step()
            total += loss.item() * len(chunk)
        dev_m0 = exact_match(model, dev)
        history.append({"epoch": epoch, "loss": total / len(train), "dev_M@0": dev_m0,
                        "seconds": round(time.time() - t0, 1)})
        if dev_m0 > best[0] and args.save:   # the best-dev scorer, to decode test with later
            Path(args.save).parent.mkdir(parents=True, exist_ok=True)
            torch.save({"words": words, "state": model.state_dict(), "hidden": args.hidden,
                        "epoch": epoch, "dev_M@0": dev_m0}, args.save)
        best = max(best, (dev_m0, epoch))
        print(f"epoch {epoch}: loss {total / len(train):.4f} dev M@0 {dev_m0:.2f} "
              f"({time.time() - t0:.0f}s)", file=sys.stderr)
        result = {"seed": args.seed, "config": args.config, "epochs": args.epochs,
                  "hidden": args.hidden, "dropout": args.dropout, "lr": args.lr,
                  "batch_size": args.batch_size, "best_dev_M@0": best[0], "best_epoch": best[1],
                  "last5_dev_M@0": sum(h["dev_M@0"] for h in history[-5:]) / len(history[-5:]),
                  "history": history,
                  "command": command_line("python scripts/goal_pointer.py")}
        if args.json:   # after every epoch: a run cut short still says how far it got
            write_atomic(args.json, json.dumps(result, indent=1))
    return result


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="train the pointer on train, report dev M@0 each epoch")
    r.add_argument("--config", default="configs/dev-chosen.json",
                   help="the graphs, protocol and GloVe of this Config (default the dev-chosen one)")
    r.add_argument("--seed", type=int, default=1)
    r.add_argument("--epochs", type=int, default=15)
    r.add_argument("--hidden", type=int, default=64)
    r.add_argument("--dropout", type=float, default=0.3)
    r.add_argument("--lr", type=float, default=1e-3)
    r.add_argument("--batch-size", type=int, default=32)
    r.add_argument("--threads", type=int, default=1)
    r.add_argument("--json", help="write the run's history and best dev figure here")
    r.add_argument("--save", help="write the best-dev scorer's weights here")
    e = sub.add_parser("evaluate", help="decode splits with a saved scorer (run --save)")
    e.add_argument("scorer")
    e.add_argument("--config", default="configs/dev-chosen.json",
                   help="the graphs and protocol to decode on (default the dev-chosen ones)")
    e.add_argument("--splits", nargs="+", default=["dev"])
    e.add_argument("--dense", action="store_true",
                   help="a phantom door on every empty slot side, in the graph")
    e.add_argument("--predictions", help="write each split's plans to DIR/layout-pointer-SPLIT.txt")
    e.add_argument("--json", help="write the figures and their provenance here")
    e.add_argument("--threads", type=int, default=1)
    args = ap.parse_args(argv)
    if args.cmd == "evaluate":
        evaluate(args)
    else:
        run(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
