"""The complete-floor examples an epoch of training adds (Config.complete_floors):
counterfactual copies of train examples on maps made complete (navplan.data.complete), walks on
generated buildings (navplan.data.generate), or half of each; walks said in users' forms and
registers (navplan.data.forms) alone (``forms``) or added to one of those (``both+forms``: the
``both`` mix exactly as it is, plus as many forms examples as each of its halves).

Drawn afresh every epoch, seeded by (Config.seed, epoch), so a resumed run draws the same ones
and every rank of a distributed run the same. Each epoch's are
``round(complete_ratio * len(train))``; they are made as the epoch starts (a few milliseconds
each) and dropped after it. Renaming ids (Config.rename_ids) leaves the forms examples as
they are: their rooms are named by words their map's document gives, which a renamed map
drops.
"""
from __future__ import annotations

import random
from typing import Sequence

from .complete import counterfactual_examples, known_ids
from .dataset import Example, example_graph
from .forms import form_examples, take_forms
from .generate import generated_examples, take
from .names import random_renaming, renamed_example
from .phrases import PhraseBank


FORMS = "+forms"
FORMS_SEED = 500_009        # the forms stream's seed apart from the generated one's


class CompleteFloors:
    def __init__(self, kind: str, ratio: float, train: Sequence[Example], maps: dict,
                 seed: int, rename: float = 0.0):
        base, forms = (kind[:-len(FORMS)], True) if kind.endswith(FORMS) else \
            (None, True) if kind == "forms" else (kind, False)
        if base not in (None, "counterfactual", "generated", "both"):
            raise ValueError(f"unknown complete_floors {kind!r}")
        self.kind, self.ratio, self.train, self.maps, self.seed = kind, ratio, train, maps, seed
        self.base, self.forms = base, forms
        self.rename = rename
        self.known = known_ids({id(g): g for g in (example_graph(e, maps) for e in train)}.values())
        # the numbers of each id prefix the training maps use: what renamed places are drawn from
        self.pool: dict[str, list[int]] = {}
        for place in sorted(self.known):
            prefix, _, number = place.partition("-")
            self.pool.setdefault(prefix, []).append(int(number))
        self.bank = None
        if base in ("generated", "both"):
            self.bank = PhraseBank.mine(train)

    @classmethod
    def for_config(cls, config, train: Sequence[Example], maps: dict) -> "CompleteFloors | None":
        if config.complete_floors == "none" or config.complete_ratio <= 0:
            return None
        return cls(config.complete_floors, config.complete_ratio, train, maps, config.seed,
                   config.rename_ids)

    def sizes(self) -> tuple[int, int, int]:
        """(counterfactual, generated, forms) examples an epoch adds."""
        n = round(self.ratio * len(self.train))
        if self.base is None:
            return 0, 0, n
        n_forms = n // 2 if self.forms else 0
        if self.base == "counterfactual":
            return n, 0, n_forms
        if self.base == "generated":
            return 0, n, n_forms
        return n // 2, n - n // 2, n_forms

    def epoch(self, epoch: int) -> list[Example]:
        seed = self.seed * 1_000_003 + epoch
        n_cf, n_gen, n_forms = self.sizes()
        out = counterfactual_examples(self.train, self.maps, seed, n_cf, self.known)
        if n_gen:
            assert self.bank is not None        # a generated base has its phrase bank
            out += take(generated_examples(seed, self.bank, self.known), n_gen)
        if self.rename:   # each has a map of its own: renaming costs nothing more to encode
            rng = random.Random(seed)

            def renamed(ex):
                assert ex.graph is not None     # (these examples carry their own maps)
                return renamed_example(ex, ex.graph, random_renaming(ex.graph, self.pool, rng))
            out = [renamed(ex) if rng.random() < self.rename else ex for ex in out]
        if n_forms:
            out += [f.example for f in take_forms(form_examples(seed + FORMS_SEED, self.known),
                                                  n_forms)]
        return out
