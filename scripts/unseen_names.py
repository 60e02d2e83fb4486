"""What room names outside the dataset's ranges cost.

The model embeds each node name (O-3, C-1, ...) as a token of its training vocabulary; a name it
has never seen (O-28 and up, C-10 and up, ...) is read as <unk>. This scores the dev split with
a model (default: the bundled one, masked greedy) three times, on the same graphs:

- original: the dataset's own ids;
- unseen: every id of every dev graph renamed past the largest index the model knows for its
  prefix (O-3 -> O-31 when the model knows O-0..O-27), start, goal and corridor positions alike;
- shuffled known: each graph's ids relabelled at random among the ids the model knows (a
  building whose names are in range but mean nothing to the model).

The instructions are left as written ("office 12" still says 12) in those two, so they also
break the link between a named room and its id. A user's building keeps that link: its words
name its own ids ("office 107" for O-107). So two more variants rename the words too, wherever
the instruction names one room of the map (navplan.data.names): "unseen, words too" (the
headline: what a building with ids the model never saw costs) and "shuffled known, words too".

    python scripts/unseen_names.py [--model CKPT] [--data DIR] [--limit N] [--out FILE]
"""
from __future__ import annotations

import argparse
import json
import random
import re
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))
from navplan.core.files import write_atomic  # noqa: E402
from navplan.core.provenance import command_line, git_commit  # noqa: E402

NAME = re.compile(r"^([A-Z])-(\d+)$")


def known_ids(vocabs) -> dict[str, list[int]]:
    """Prefix -> the indices the model's node vocabulary holds (O -> [0, ..., 27])."""
    out: dict[str, list[int]] = {}
    for tok in vocabs.nodes.itos:
        if m := NAME.match(tok):
            out.setdefault(m.group(1), []).append(int(m.group(2)))
    return {p: sorted(v) for p, v in out.items()}


def names_of(graph) -> list[str]:
    seen: dict[str, None] = {}
    for n in graph.nodes:
        for p in n.split(" "):
            if NAME.match(p):
                seen.setdefault(p)
    return list(seen)


def unseen_table(names, known) -> dict[str, str]:
    table = {}
    for n in names:
        prefix, k = NAME.match(n).groups()
        table[n] = f"{prefix}-{int(k) + max(known.get(prefix, [-1])) + 1}"
    return table


def shuffled_table(names, known, rng) -> dict[str, str]:
    """Per prefix, a random one-to-one relabelling among the known ids (unseen ids only where a
    graph has more names of a prefix than the model knows)."""
    table, by_prefix = {}, {}
    for n in names:
        by_prefix.setdefault(NAME.match(n).group(1), []).append(n)
    for prefix, group in by_prefix.items():
        pool = list(known.get(prefix, []))
        rng.shuffle(pool)
        extra = max(pool, default=-1) + 1
        for i, n in enumerate(group):
            table[n] = f"{prefix}-{pool[i] if i < len(pool) else extra + i}"
    return table


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", help="checkpoint (default: the bundled model)")
    ap.add_argument("--data", help="dataset (default: $NAVPLAN_DATA, then ../shared/zang2018)")
    ap.add_argument("--decoder", default="masked")
    ap.add_argument("--limit", type=int, help="only the first N dev examples")
    ap.add_argument("--seed", type=int, default=0, help="of the shuffled relabelling")
    ap.add_argument("--out", help="also write the figures as JSON here")
    args = ap.parse_args(argv)

    import torch
    from navplan.api import default_model_path
    from navplan.translate.checkpoint import load_checkpoint
    from navplan.data.dataset import dataset_for, example_graph
    from navplan.data.names import renamed_example
    from navplan.experiments.evaluate import evaluate_examples
    torch.set_num_threads(1)
    model_path = args.model or default_model_path()
    model, ckpt = load_checkpoint(model_path)
    graphs = ckpt.get("manifest", {}).get("graphs")
    config = model.config
    # the graphs the model is scored on (with its rebuilt landmarks, where it has them)
    dataset = dataset_for(config, args.data)
    dev = dataset.examples["dev"][:args.limit]
    known = known_ids(model.vocabs)
    rng = random.Random(args.seed)
    variants = {"original": dev, "unseen": [], "shuffled known": [], "unseen, words too": [],
                "shuffled, words too": []}
    for ex in dev:
        g = example_graph(ex, dataset.maps)
        names = names_of(g)
        t_unseen = unseen_table(names, known)
        t_shuffled = shuffled_table(names, known, rng)
        variants["unseen"].append(renamed_example(ex, g, t_unseen, words=False))
        variants["shuffled known"].append(renamed_example(ex, g, t_shuffled, words=False))
        variants["unseen, words too"].append(renamed_example(ex, g, t_unseen))
        variants["shuffled, words too"].append(renamed_example(ex, g, t_shuffled))
    figures = {}
    shown_path = Path(model_path).resolve()
    if shown_path.is_relative_to(ROOT):
        shown_path = shown_path.relative_to(ROOT)
    commit = git_commit(short=True)
    print("command: " + command_line("python scripts/unseen_names.py", argv))
    print(f"commit {commit}, torch {torch.__version__}, 1 thread")
    print(f"model {shown_path} ({config.model}, trained on {graphs}); dev of {dataset.root} "
          f"({dataset.graph_label}), {len(dev)} examples, decoder {args.decoder}")
    print(f"known ids: " + ", ".join(f"{p}-{min(v)}..{p}-{max(v)}" for p, v in sorted(known.items())))
    for name, examples in variants.items():
        t = time.time()
        metrics, _ = evaluate_examples(model, examples, dataset.maps, args.decoder)
        figures[name] = metrics
        print(f"{name:>19}: M@0 {metrics['M@0']:6.2f}  M@1 {metrics['M@1']:6.2f}  "
              f"F1 {metrics['F1']:6.2f}  ED {metrics['ED']:5.2f}  goal {metrics.get('goal', 0):6.2f}"
              f"  ({time.time() - t:.0f} s)")
    gap = figures["original"]["M@0"] - figures["unseen, words too"]["M@0"]
    words_kept = figures["original"]["M@0"] - figures["unseen"]["M@0"]
    print(f"unseen ids (the words naming them too) cost {gap:.2f} M@0 points on dev "
          f"({figures['original']['M@0']:.2f} -> {figures['unseen, words too']['M@0']:.2f}); "
          f"with the words left as written {words_kept:.2f}")
    if args.out:
        write_atomic(args.out, json.dumps({
            "model": str(shown_path), "commit": commit, "graphs": dataset.graph_label, "decoder": args.decoder,
            "examples": len(dev), "seed": args.seed, "known_ids": known,
            "figures": figures, "m0_cost_unseen": round(gap, 2),
            "m0_cost_unseen_words_unchanged": round(words_kept, 2)}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
