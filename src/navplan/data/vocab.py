"""Vocabularies (string <-> index), saved inside checkpoints so a model carries its own."""
from __future__ import annotations

from collections import Counter
from typing import Iterable

PAD, UNK, EOS = "<pad>", "<unk>", "<eos>"


class Vocab:
    def __init__(self, itos: list[str], unk: str | None = UNK):
        self.itos = list(itos)
        self.stoi = {s: i for i, s in enumerate(self.itos)}
        self.unk = unk

    @classmethod
    def build(cls, items: Iterable[str], specials: Iterable[str] = (PAD, UNK), min_count: int = 1,
              unk: str | None = UNK) -> "Vocab":
        counts = Counter(items)
        specials = list(specials)
        # Most frequent first, ties alphabetical: deterministic across runs.
        words = sorted((w for w, c in counts.items() if c >= min_count and w not in specials),
                       key=lambda w: (-counts[w], w))
        return cls(specials + words, unk=unk)

    def __len__(self) -> int:
        return len(self.itos)

    def __contains__(self, s: str) -> bool:
        return s in self.stoi

    def index(self, s: str) -> int:
        i = self.stoi.get(s)
        if i is None:
            if self.unk is None:
                raise KeyError(s)
            return self.stoi[self.unk]
        return i

    def encode(self, items: Iterable[str]) -> list[int]:
        return [self.index(s) for s in items]

    def to_dict(self) -> dict:
        return {"itos": self.itos, "unk": self.unk}

    @classmethod
    def from_dict(cls, d: dict) -> "Vocab":
        return cls(d["itos"], unk=d.get("unk"))
