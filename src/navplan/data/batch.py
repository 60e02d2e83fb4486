"""Examples -> tensors. The one place where strings become indices (the collate function).

Every example of a batch shares the batch's *unique* maps: a graph's encoding depends only on its
map, so the graph encoder runs once per distinct map (about 90 of them in a batch of 256) and
each example points at its map with ``graph_of``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple, Protocol, Sequence

import torch

from .dataset import Example, example_graph
from .landmarks import landmark_key
from .names import (LANDMARK_WORD, N_TRIPLET_CODES, OTHER_WORD, landmark_mentions, name_index,
                    triplet_codes, word_codes)
from .tokenize import lemmatize
from .vocab import EOS, PAD, Vocab
from ..core.cache import IdentityCache
from ..core.domain import BEHAVIORS
from ..core.gcpause import gc_paused
from ..maps.graph import Map, map_node_aliases, node_parts

_VOCAB_FIELDS = ("words", "nodes", "behaviors", "attributes")


@dataclass
class Vocabs:
    words: Vocab
    nodes: Vocab          # node parts: names, the places a position is next to, headings
    behaviors: Vocab      # <pad>, <eos>, then the 12 behaviors in BEHAVIORS order
    attributes: Vocab     # landmark / node-extra tokens of real graphs; just specials if rebuilt
    lemmatize: bool = False   # Config.lemmatize: words are looked up by their noun lemmas
    n_trained_words: int = 0  # words[:n] came from training; the rest only from GloVe (0: all)
    # Config.names: a place name the node vocabulary lacks is read as a known id of its kind
    # that its map does not use (see node_aliases), not as <unk>
    alias_names: bool = False

    def to_dict(self):
        d = {k: getattr(self, k).to_dict() for k in _VOCAB_FIELDS}
        if self.lemmatize or self.n_trained_words:  # old checkpoints have neither key
            d.update(lemmatize=self.lemmatize, n_trained_words=self.n_trained_words)
        if self.alias_names:
            d["alias_names"] = True
        return d

    @classmethod
    def from_dict(cls, d):
        return cls(**{k: Vocab.from_dict(d[k]) for k in _VOCAB_FIELDS},
                   lemmatize=bool(d.get("lemmatize", False)),
                   n_trained_words=int(d.get("n_trained_words", 0)),
                   alias_names=bool(d.get("alias_names", False)))

    @classmethod
    def build(cls, token_lists: Sequence[Sequence[str]], maps: Sequence[Map],
              lemmatize_words: bool = False, extra_words: Sequence[str] = ()) -> "Vocabs":
        """``extra_words`` (Config.vocab = "glove": every GloVe word) follow the training words,
        so the training words keep the ids they have without them."""
        if lemmatize_words:
            token_lists = [lemmatize(list(t)) for t in token_lists]
        words = Vocab.build(t for toks in token_lists for t in toks)
        n_trained = 0
        if extra_words:
            n_trained = len(words)
            words = Vocab(words.itos + [w for w in extra_words if w not in words.stoi])
        nodes = Vocab.build(p for m in maps for n in m.nodes for p in node_parts(n))
        attrs = Vocab.build(a for m in maps for t in m.triplets for a in t.attributes)
        behaviors = Vocab([PAD, EOS, *BEHAVIORS], unk=None)
        return cls(words, nodes, behaviors, attrs, lemmatize_words, n_trained)

    def knows(self, token: str) -> bool:
        """Whether ``token`` has its own id (not <unk>)."""
        return (lemmatize([token])[0] if self.lemmatize else token) in self.words

    def word_ids(self, tokens: Sequence[str]) -> list[int]:
        """An instruction's word ids, through the lemmatizer where the model was trained so."""
        return self.words.encode(lemmatize(list(tokens)) if self.lemmatize else tokens)

    @property
    def eos(self) -> int:
        return self.behaviors.stoi[EOS]


@dataclass
class Batch:
    words: torch.Tensor          # (B, T) word ids, 0-padded
    word_lens: torch.Tensor      # (B,)
    triplets: torch.Tensor       # (G, M, 3) src/behavior/dst ids of the batch's distinct maps
    triplet_lens: torch.Tensor   # (G,)
    node_parts: torch.Tensor     # (G, M, 2, P) src/dst parts after the name, 0-padded (P may be 0)
    attributes: torch.Tensor     # (G, M, A) attribute ids, 0-padded (A may be 0)
    graph_of: torch.Tensor       # (B,) which of the G maps each example is on
    start: torch.Tensor          # (B,) start node ids
    targets: torch.Tensor | None  # (B, L) behavior ids ending in <eos>, 0-padded
    maps: list[Map]              # per example, for masked decoding
    start_nodes: list[str]       # per example
    graph_maps: list[Map] | None = None   # the G distinct maps, in the order of `triplets`
    tokens: list[Sequence[str]] | None = None   # per example, as tokenized (name matching)

    def __len__(self):
        return self.words.shape[0]

    @property
    def gold(self) -> torch.Tensor:
        """``targets``, where a plan is needed (training, scoring): an error where none is."""
        if self.targets is None:
            raise ValueError("this batch has no plans: it was made to decode, not to train")
        return self.targets

    def encoded_maps(self) -> list[Map]:
        """Per example, the map whose triplets the encoder read: ``maps`` may have been swapped
        for the decoder's mask since (evaluate's ``mask_map``), ``graph_maps`` are not."""
        if self.graph_maps is None:
            return list(self.maps)
        return [self.graph_maps[g] for g in self.graph_of.tolist()]

    def to(self, device):
        for name in ("words", "word_lens", "triplets", "triplet_lens", "node_parts", "attributes",
                     "graph_of",
                     "start", "targets"):
            t = getattr(self, name)
            if t is not None:
                setattr(self, name, t.to(device))
        return self


def map_encoding(m: Map, vocabs: Vocabs) -> "MapEncoding":
    with gc_paused():    # a few lists a triplet, none of them garbage (see navplan.core.gcpause)
        return MapEncoding(m, vocabs)


class MapEncoding:
    """A map's triplets as index tensors; cached per map object so each is built once."""

    def __init__(self, m: Map, vocabs: Vocabs):
        aliases = map_node_aliases(m, vocabs.nodes) if vocabs.alias_names else {}
        parts = {n: vocabs.nodes.encode([aliases.get(p, p) for p in node_parts(n)])
                 for n in m.nodes}
        self.node_ids = {n: ids[0] for n, ids in parts.items()}   # a node's own name
        self.triplets = torch.tensor(
            [[parts[t.src][0], vocabs.behaviors.index(t.behavior), parts[t.dst][0]]
             for t in m.triplets], dtype=torch.long).reshape(-1, 3)
        # A node is the sum of its parts' embeddings (Zang et al.'s multi-hot vector times a
        # matrix); the name is the first part, the rest ride in ``parts`` (n, 2, width),
        # 0-padded: made with one tensor call (a call per triplet was a third of the time of
        # batched translation on graphs seen once)
        extra = [(parts[t.src][1:], parts[t.dst][1:]) for t in m.triplets]
        width = max((len(p) for pair in extra for p in pair), default=0)
        self.parts = torch.tensor([[sp + [0] * (width - len(sp)), dp + [0] * (width - len(dp))]
                                   for sp, dp in extra], dtype=torch.long
                                  ).reshape(len(extra), 2, width)
        attributes = [known_attributes(t.attributes, vocabs.attributes) if t.attributes
                      else [] for t in m.triplets]
        # (n, most landmarks of a triplet) ids, 0-padded: one tensor per map, not one per
        # triplet with landmarks at every batch
        width = max(map(len, attributes), default=0)
        self.attributes = torch.tensor([a + [0] * (width - len(a)) for a in attributes],
                                       dtype=torch.long).reshape(len(attributes), width)


def known_attributes(attributes: Sequence[str], vocab: Vocab) -> list[int]:
    """A triplet's landmarks as the graph encoder reads them: each by its own token, else by its
    one spelling (data.landmarks.landmark_key: a user's ``couch`` is the dataset's ``sofa``);
    one the vocabulary lacks is left out rather than read as <unk>, whose row no training
    example ever reaches (a landmark the words name still counts through the name codes)."""
    out = []
    for a in attributes:
        key = a if a in vocab else landmark_key(a)
        if key in vocab:
            out.append(vocab.index(key))
    return out


class Item(Protocol):
    """What :func:`make_batch` reads of an example: a :class:`BatchItem`, or a request the API
    has checked (``navplan.translate.request.Prepared``: no plan yet). Read only (properties), so a
    NamedTuple's fields meet it."""
    @property
    def tokens(self) -> Sequence[str]: ...
    @property
    def map(self) -> Map: ...
    @property
    def start(self) -> str: ...


class BatchItem(NamedTuple):
    """One example of a batch."""
    tokens: Sequence[str]
    map: Map
    start: str                                 # the start node
    behaviors: Sequence[str] | None = None     # its plan, to train or score on; None: to decode


def example_items(examples: Sequence[Example], maps: dict[str, Map] | None,
                  with_plans: bool = False) -> list[BatchItem]:
    """Dataset examples as batch items, each on its graph (dataset.example_graph), with their
    plans where ``with_plans`` (training, scoring)."""
    return [BatchItem(ex.tokens, example_graph(ex, maps), ex.start,
                      ex.behaviors if with_plans else None) for ex in examples]


def make_batch(items: Sequence[Item], vocabs: Vocabs, cache: IdentityCache | None = None,
               device=None) -> Batch:
    """``items``: :class:`BatchItem` (or :class:`Item`) each; the targets where every one has
    its ``behaviors``. ``cache``: each map's :class:`MapEncoding`, kept across batches by the
    caller (one vocabulary per cache). ``device``: the model's (``navplan.core.devices.device_of``);
    the tensors are built on the CPU and moved there once, here."""
    cache = IdentityCache() if cache is None else cache
    B = len(items)
    T = max(len(it.tokens) for it in items)
    plans = [getattr(it, "behaviors", None) for it in items]   # an Item may have no plan
    graph_index: dict[int, int] = {}
    encodings: list[MapEncoding] = []
    graph_maps: list[Map] = []
    graph_of = torch.zeros(B, dtype=torch.long)
    start = torch.zeros(B, dtype=torch.long)
    gold = [b for b in plans if b is not None]
    has_targets = len(gold) == len(plans)
    L = max(len(b) for b in gold) + 1 if has_targets else 0
    targets = torch.zeros(B, L, dtype=torch.long) if has_targets else None
    word_ids = [vocabs.word_ids(it.tokens) for it in items]
    words = torch.tensor([ids + [0] * (T - len(ids)) for ids in word_ids], dtype=torch.long
                         ).reshape(B, T)
    word_lens = torch.tensor([len(ids) for ids in word_ids], dtype=torch.long)
    for i, (it, behaviors) in enumerate(zip(items, plans)):
        m, s = it.map, it.start
        key = id(m)   # m is alive for the whole call: its id names it here
        if key not in graph_index:
            graph_index[key] = len(encodings)
            encodings.append(cache.get_or_make(m, lambda m: map_encoding(m, vocabs)))
            graph_maps.append(m)
        graph_of[i] = graph_index[key]
        start[i] = encodings[graph_index[key]].node_ids.get(s, vocabs.nodes.index(s))
        if targets is not None and behaviors is not None:
            t = vocabs.behaviors.encode(behaviors) + [vocabs.eos]
            targets[i, :len(t)] = torch.tensor(t)
    G = len(encodings)
    # A graph with no triplets (leave-one-out on a map with one plan) keeps one padding row, so
    # every tensor has a length; the model reads zeros there and the mask allows nothing.
    M = max(1, max(e.triplets.shape[0] for e in encodings))
    A = max(e.attributes.shape[-1] for e in encodings)
    P = max(e.parts.shape[-1] for e in encodings)
    triplets = torch.zeros(G, M, 3, dtype=torch.long)
    triplet_lens = torch.zeros(G, dtype=torch.long)
    attributes = torch.zeros(G, M, A, dtype=torch.long)
    parts = torch.zeros(G, M, 2, P, dtype=torch.long)
    for g, e in enumerate(encodings):
        n = e.triplets.shape[0]
        triplets[g, :n] = e.triplets
        triplet_lens[g] = max(n, 1)
        if P:
            p = e.parts.shape[-1]
            parts[g, :n, :, :p] = e.parts
        if A:
            attributes[g, :n, :e.attributes.shape[-1]] = e.attributes
    batch = Batch(words, word_lens, triplets, triplet_lens, parts, attributes, graph_of, start,
                  targets,
                  [it.map for it in items], [it.start for it in items], graph_maps,
                  [it.tokens for it in items])
    return batch if device is None else batch.to(device)


def name_codes(batch: Batch, landmarks: bool = False) -> tuple[torch.Tensor, torch.Tensor]:
    """What the instruction names, as the model reads it (Config.names; data/names.py): per
    word (B, T) its word code, per triplet of the example's encoded graph (B, M) its triplet
    code. A name is matched in the map by kind and number or by the map's own names, never by
    vocabulary, so names never seen in training match as well as known ones. ``landmarks``
    (Config.name_landmarks): the landmarks it names too, matched the same way."""
    B, T = batch.words.shape
    M = batch.triplets.shape[1]
    words = torch.zeros(B, T, dtype=torch.long)
    triplets = torch.zeros(B, M, dtype=torch.long)
    if batch.tokens is None:
        raise ValueError("name_codes reads the batch's tokens: this batch was made without them")
    for i, (m, tokens, start) in enumerate(zip(batch.encoded_maps(), batch.tokens,
                                                batch.start_nodes)):
        mentions = name_index(m).mentions(tokens)
        if mentions:
            words[i, :len(tokens)] = torch.tensor(word_codes(len(tokens), mentions, start))
            codes = triplet_codes(m, mentions, start)
            if codes:
                triplets[i, :len(codes)] = torch.tensor(codes)
        if landmarks:
            carried = set()
            for pos, rows in landmark_mentions(m, tokens):
                if words[i, pos] == OTHER_WORD:      # a room's name stays a name
                    words[i, pos] = LANDMARK_WORD
                carried.update(rows)
            if carried:
                triplets[i, sorted(carried)] += N_TRIPLET_CODES
    device = batch.words.device
    return words.to(device), triplets.to(device)
