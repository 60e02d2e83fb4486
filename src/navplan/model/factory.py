"""A fresh model for a dataset: vocabularies from its train split, GloVe vectors, the Translator.

Training and the benchmarks build models here; a trained one comes back from a checkpoint
(navplan.translate.checkpoint.load_checkpoint).
"""
from __future__ import annotations

import sys

import torch

from .translator import Translator
from ..core.config import Config
from ..data.batch import Vocabs
from ..data.dataset import Dataset, example_graph
from ..data.glove import glove_words, load_glove


def build_vocabs(dataset: Dataset, config: Config | None = None) -> Vocabs:
    """Words of the train instructions; node parts and attributes of the train graphs.
    ``config`` says whether words are lemmatized and whether every GloVe word joins them
    (Config.lemmatize, Config.vocab; the defaults where it is not given)."""
    config = config or Config()
    train = dataset.examples["train"]
    graphs = list({id(g): g for g in (example_graph(ex, dataset.maps) for ex in train)}.values())
    extra = glove_words(config.glove) if config.vocab == "glove" else ()
    vocabs = Vocabs.build([ex.tokens for ex in train], graphs, lemmatize_words=config.lemmatize,
                          extra_words=extra)
    vocabs.alias_names = config.names
    return vocabs


def new_model(config: Config, vocabs: Vocabs, quiet: bool = False) -> Translator:
    """A Translator with GloVe rows for the words GloVe has; seeded by ``config.seed``."""
    torch.manual_seed(config.seed)
    vectors, found = load_glove(config.glove, vocabs.words.itos)
    if not quiet:
        print(f"glove: {int(found.sum())}/{len(found)} vocabulary words have GloVe vectors "
              f"({vectors.shape[1]}-d); {int((~found).sum())} get trained vectors",
              file=sys.stderr, flush=True)
    return Translator(config, vocabs, torch.from_numpy(vectors), torch.from_numpy(found))
