"""What does each attention head read? (the seed paper's stated future work)

For every example and every real triplet of its map, take each head's attention over the
instruction words and record (a) the class of its strongest word and (b) how its attention mass
splits over word classes. Classes: direction words (left, right, straight, ...), numbers and
ordinals (12, second, next, ...), place words (office, room, hall, ...), other content words
(landmarks: window, bike, plant, ...) and function words / punctuation. A second, sharper
probe: how often the strongest word is a number naming one of the triplet's own nodes
(the "12" of "office 12" for a triplet touching O-12).
"""
from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np

import torch

from ..core.cache import IdentityCache
from ..core.domain import KINDS
from ..core.files import write_atomic
from ..data.batch import example_items, make_batch
from ..data.dataset import example_graph

DIRECTION = {"left", "right", "straight", "turn", "ahead", "forward", "back", "around", "across",
             "opposite", "continue", "follow", "through", "end", "exit", "enter", "out", "into",
             "leave", "go", "take", "make", "pass", "past", "keep", "until", "towards", "toward"}
NUMBER = {"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth",
          "tenth", "one", "two", "three", "four", "five", "six", "next", "last",
          # "3rd" reaches here as 3, rd (data.tokenize splits digits from letters)
          "st", "nd", "rd", "th"}
# the words that name a place: every node kind's name, and more
PLACE = {*KINDS, "hallway", "lobby", "door", "doors", "intersection", "junction", "offices",
         "rooms", "halls", "hallways"}
FUNCTION = {"the", "a", "an", "and", "to", "of", "on", "in", "at", "your", "you", "is", "it", "then",
            "that", "will", "be", "with", "from", "by", "for", "this", "there", "which", "when",
            "after", "before", "down", "up", "its", "should", "as", "are", "way", "side", "s", "so",
            "just", "if", "or", "all", "get", "walk", "head", "proceed"}
CLASSES = ("direction", "number", "place", "landmark", "function")


def word_class(w: str) -> str:
    if w.isdigit() or w in NUMBER:
        return "number"
    if w in DIRECTION:
        return "direction"
    if w in PLACE:
        return "place"
    if not w.isalpha() or w in FUNCTION:
        return "function"
    return "landmark"


def _node_number(node: str) -> str | None:
    return node.split("-", 1)[1] if "-" in node else None


@torch.inference_mode()
def attention_statistics(model, examples, maps, batch_size: int = 128) -> dict:
    model.eval()
    heads = model.fusion.heads
    strongest: list[Counter[str]] = [Counter() for _ in range(heads)]
    mass: list[Counter[str]] = [Counter() for _ in range(heads)]
    own_number = [0] * heads
    with_number = 0
    triplets_seen = 0
    cache = IdentityCache()
    for b in range(0, len(examples), batch_size):
        exs = examples[b:b + batch_size]
        batch = make_batch(example_items(exs, maps), model.vocabs, cache)
        weights = model.encode(batch).fusion_weights          # (B, H, M, T)
        for i, e in enumerate(exs):
            m = example_graph(e, maps)
            T, M = len(e.tokens), len(m.triplets)
            classes = [word_class(w) for w in e.tokens]
            class_index = torch.tensor([CLASSES.index(c) for c in classes])
            w = weights[i, :, :M, :T]                          # (H, M, T)
            top = w.argmax(-1)                                 # (H, M)
            per_class = torch.zeros(heads, len(CLASSES))
            per_class.index_add_(1, class_index, w.sum(1))     # attention mass by class
            numbers_in = {tok for tok in e.tokens if tok.isdigit()}
            for h in range(heads):
                strongest[h].update(classes[j] for j in top[h].tolist())
                for c, v in zip(CLASSES, per_class[h].tolist()):
                    mass[h][c] += v
            for t_idx, t in enumerate(m.triplets):
                nums = {_node_number(t.src), _node_number(t.dst)} & numbers_in
                if not nums:
                    continue
                with_number += 1
                for h in range(heads):
                    if e.tokens[top[h, t_idx]] in nums:
                        own_number[h] += 1
            triplets_seen += M
    stats = {"heads": heads, "triplets": triplets_seen, "triplets_with_named_number": with_number,
             "per_head": []}
    for h in range(heads):
        total_top = sum(strongest[h].values()) or 1
        total_mass = sum(mass[h].values()) or 1
        stats["per_head"].append({
            "strongest_word_class_%": {c: 100 * strongest[h][c] / total_top for c in CLASSES},
            "attention_mass_%": {c: 100 * mass[h][c] / total_mass for c in CLASSES},
            "strongest_is_own_node_number_%": (100 * own_number[h] / with_number) if with_number else None,
        })
    # Base rate: the share of each class among the instruction tokens themselves.
    tokens = Counter(word_class(w) for e in examples for w in e.tokens)
    n = sum(tokens.values()) or 1
    stats["token_share_%"] = {c: 100 * tokens[c] / n for c in CLASSES}
    return stats


def render_attention(stats: dict, title: str) -> str:
    lines = [f"## What each attention head reads ({title})", "",
             f"{stats['triplets']} (example, triplet) pairs. Word classes: " + ", ".join(CLASSES)
             + " (see navplan/experiments/analysis.py for the word lists).", "",
             "Share of triplets whose strongest word is of each class, % (base rate: share of "
             "instruction tokens):", "",
             "| head | " + " | ".join(CLASSES) + " | own node number |",
             "|---|" + "---|" * (len(CLASSES) + 1)]
    for h, ph in enumerate(stats["per_head"]):
        own = ph["strongest_is_own_node_number_%"]
        own_text = f"{own:.1f}" if own is not None else "n/a"
        lines.append(f"| {h + 1} | " + " | ".join(f"{ph['strongest_word_class_%'][c]:.1f}" for c in CLASSES)
                     + f" | {own_text} |")
    lines.append("| tokens | " + " | ".join(f"{stats['token_share_%'][c]:.1f}" for c in CLASSES) + " | |")
    lines += ["", f"'own node number': among the {stats['triplets_with_named_number']} triplets "
              "touching a node whose number the instruction says (e.g. O-12 and \"office 12\"), how "
              "often the head's strongest word is that number.", ""]
    return "\n".join(lines)


def plot_attention_classes(stats: dict, path: str | Path, title: str) -> None:
    import matplotlib    # heavy: imported only where a picture is drawn
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt   # after use("Agg"): into files, no display needed
    H = stats["heads"]
    fig, ax = plt.subplots(figsize=(8, 4))
    x = np.arange(len(CLASSES))
    width = 0.8 / (H + 1)
    for h, ph in enumerate(stats["per_head"]):
        ax.bar(x + h * width, [ph["attention_mass_%"][c] for c in CLASSES], width, label=f"head {h + 1}")
    ax.bar(x + H * width, [stats["token_share_%"][c] for c in CLASSES], width, color="lightgray",
           label="share of tokens")
    ax.set_xticks(x + width * H / 2, CLASSES)
    ax.set_ylabel("% of attention mass")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    write_atomic(path, lambda f: fig.savefig(f, format="png", dpi=110))
    plt.close(fig)
