"""The translator: instruction + map + start node -> behavior logits.

    words ──GloVe──▶ Bi-GRU ──▶ U (B,T,2h) ─┐
                                            ├─ fusion (soft / multi-head) ─▶ FC ─▶ C (B,M,h)
    triplets ──emb──▶ Bi-GRU ──▶ G (B,M,2h) ─┘                                    │
    start node ──emb──▶ GRU decoder, attending C at each step ──▶ behaviors ◀─────┘
"""
from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from .layers import Dropout, bf16_autocast

from .decoder import Decoder, ZangDecoder
from .encoders import GraphEncoder, InstructionEncoder, chunk_bounds
from .fusion import add_code_rows, make_fusion
from ..core.cache import IdentityCache
from ..core.config import Config
from ..data.batch import Batch, Vocabs, name_codes
from ..data.location import (NODE_READS_TRIPLETS, SparseWeights, node_weights,
                             gold_weights as gold_location_weights, sparse_weights_at,
                             weights_at as location_weights)
from ..data.names import code_counts
from ..data.walk_counters import FEATURES as WALK_FEATURES, WalkCount, gold_features


FUSION_CHUNK = 64   # examples a length chunk of the training fusion holds (see _fuse_by_length)
# Translating a map of more triplets than this, its context is made a slice of this many
# triplets at a time (see _context_by_rows); smaller maps, the dataset's among them, whole.
CONTEXT_CHUNK = 8192


@dataclass
class Memory:
    """What the decoder reads: the context C, its mask, the initial state, and the fusion's
    attention weights (B, heads, M, T) kept for analysis and pictures."""
    context: torch.Tensor
    context_mask: torch.Tensor
    state: tuple[torch.Tensor, torch.Tensor]
    start: torch.Tensor
    fusion_weights: torch.Tensor | None   # None in training with the length-chunked fusion
    prepared: tuple | None = None   # (grad enabled?, what decoder.prepare made) at the first step
    # decoding with Config.location_input: C times the location projection, made at the first
    # step (the mean of projected rows is the projection of the mean: one product per plan);
    # on a big map a dict of the chunks projected so far (see Translator._location_rows)
    location_rows: torch.Tensor | dict | None = None
    # decoding: each walk's location read (before the bias), made once per (context row,
    # frontier), as rows of one table: a decode's walks come back to the same few places step
    # after step. ({(row, frontier): its row of the table}, the table)
    location_reads: tuple[dict, torch.Tensor] | None = None


class Translator(nn.Module):
    walk_offsets: torch.Tensor      # a buffer, with Config.walk_counters

    def __init__(self, config: Config, vocabs: Vocabs, glove: torch.Tensor, glove_found: torch.Tensor):
        super().__init__()
        h = config.hidden
        self.config = config
        self.vocabs = vocabs
        self.instruction_encoder = InstructionEncoder(glove, glove_found, h, config.dropout,
                                                      config.freeze_glove, vocabs.n_trained_words)
        self.graph_encoder = GraphEncoder(len(vocabs.nodes), len(vocabs.behaviors),
                                          len(vocabs.attributes), h, config.dropout)
        self.fusion = make_fusion(config.model, 2 * h, config.heads, config.dropout,
                                  config.attention_score)
        # The FC layer, fused [G; read] (4h) -> context C (h), held as its two halves so the
        # graph half runs once per map: W [G; r] + b = W_g G + (W_r r + b).
        self.reduce_graph = nn.Linear(2 * h, h, bias=False)
        self.reduce_read = nn.Linear(2 * h, h)
        self.init_state = nn.Linear(2 * h, h)        # instruction summary -> decoder's first state
        self.dropout = Dropout(config.dropout)
        self.decoder: Decoder | ZangDecoder
        if config.decoder == "zang":
            self.decoder = ZangDecoder(len(vocabs.behaviors), len(vocabs.nodes), h, config.dropout)
        else:
            self.decoder = Decoder(len(vocabs.behaviors), h, config.dropout)
        self.walk_counters = config.walk_counters
        if config.walk_counters:
            # one table for all the counters, each feature's values at its own offset
            sizes = [n for _, n in WALK_FEATURES]
            self.walk_embed = nn.Embedding(sum(sizes), h)
            self.register_buffer("walk_offsets", torch.tensor([0] + sizes[:-1]).cumsum(0),
                                 persistent=False)
        self.names = config.names
        if config.names:
            # what the instruction names (data/names.py): a vector per word code, added to the
            # word's GloVe vector, and one per triplet code, added to the example's triplet
            # encodings (so it both queries the words and reaches the context C)
            # (Config.name_landmarks: the landmarks it names too, codes of their own)
            n_words, n_triplets = code_counts(config.name_landmarks)
            self.name_words = nn.Embedding(n_words, glove.shape[1])
            self.name_triplets = nn.Embedding(n_triplets, 2 * h)
            for table in (self.name_words, self.name_triplets):
                nn.init.normal_(table.weight, std=0.1)
        self.location_input = config.location_input
        if config.location_input:
            # mean context row (h) of the triplets leaving where the walk is -> decoder input
            self.location_proj = nn.Linear(h, h)
        self.sampling_prob = 0.0   # scheduled sampling's rate now; the training loop sets it
        self.decoder.bf16 = self.instruction_encoder.gru.bf16 = self.graph_encoder.gru.bf16 = \
            config.bf16

    def encode_graphs(self, batch: Batch, cache: IdentityCache | None = None) -> torch.Tensor:
        """Graph encodings (G, M, 2h) of the batch's distinct maps.

        At inference a map's encoding depends only on the map, so ``cache`` (owned by the
        caller, e.g. a service) keeps it across calls: a request on a known map skips the graph
        Bi-GRU. Padding cannot change an encoding (see BiGRU), so cached rows are exact."""
        if cache is None or self.training or batch.graph_maps is None:
            return self.graph_encoder(batch.triplets, batch.triplet_lens, batch.attributes,
                                      batch.node_parts)[0]
        # Rows are held here, not re-read from the cache: a bounded cache may drop one of this
        # batch's maps while storing another.
        rows = [cache.get(m) for m in batch.graph_maps]
        missing = [g for g, r in enumerate(rows) if r is None]
        if missing:
            idx = torch.tensor(missing, device=batch.triplets.device)
            lens = batch.triplet_lens[idx]
            top = int(lens.max())
            G, _ = self.graph_encoder(batch.triplets[idx, :top], lens, batch.attributes[idx, :top],
                                      batch.node_parts[idx, :top])
            for j, g in enumerate(missing):
                # (a map whose encoding alone is over the cache's budget is encoded again
                # when it comes back, rather than kept through its decoding and after)
                rows[g] = cache.put_unless_over(batch.graph_maps[g], G[j, :int(lens[j])])
        if len(rows) == 1 and rows[0].shape[0] == batch.triplets.shape[1]:
            return rows[0].unsqueeze(0)    # one map, unpadded: its rows as they are (no copy)
        out = rows[0].new_zeros(len(rows), batch.triplets.shape[1], rows[0].shape[-1])
        for g, r in enumerate(rows):
            out[g, :r.shape[0]] = r
        return out

    def encode(self, batch: Batch, graph_cache: IdentityCache | None = None) -> Memory:
        words, word_lens = batch.words, batch.word_lens
        if self.config.max_words and words.shape[1] > self.config.max_words:
            # Zang et al.'s cut: only the first max_words tokens of an instruction are read
            words = words[:, :self.config.max_words]
            word_lens = word_lens.clamp(max=self.config.max_words)
        word_names = named = None
        if self.names:
            word_codes, triplet_codes = name_codes(batch, self.config.name_landmarks)
            word_names = self.name_words(word_codes[:, :words.shape[1]])
            named = (triplet_codes, self.name_triplets.weight)             # see add_code_rows
        U, u_final = self.instruction_encoder(words, word_lens, word_names)
        U = self.dropout(U)
        T = words.shape[1]
        word_mask = torch.arange(T, device=U.device)[None, :] < word_lens[:, None]
        M = batch.triplets.shape[1]
        lens = batch.triplet_lens[batch.graph_of]
        graph_mask = torch.arange(M, device=U.device)[None, :] < lens[:, None]
        if self._streams(batch, graph_cache):
            context, weights = self._context_streamed(batch, U, word_lens, word_mask, named)
        else:
            G_maps = self.dropout(self.encode_graphs(batch, graph_cache))
            if torch.is_grad_enabled() or M <= CONTEXT_CHUNK:
                context, weights = self._context(G_maps, batch.graph_of, U, word_lens,
                                                 word_mask, named,
                                                 self._map_products(batch, G_maps, graph_cache,
                                                                    named))
            else:
                context, weights = self._context_by_rows(G_maps, batch.graph_of, U, word_lens,
                                                         word_mask, named)
            del G_maps    # (a cached encoding stays in its cache)
        if self.config.init_state == "zang":
            # Their code: a ReLU layer on the encoder output at the LAST PADDED position, which
            # is zero for every instruction shorter than the batch's longest (the bug their
            # comment notes), so the first state is nearly constant.
            h0 = torch.relu(self.init_state(U[:, -1]))
        else:
            h0 = torch.tanh(self.init_state(u_final))
        if isinstance(self.decoder, ZangDecoder):   # the decoder's first input: the start node
            start = self.decoder.embed_node(batch.start)
        else:
            start = self.graph_encoder.node(batch.start)
        if self.walk_counters:
            start = start + self.walk_input(torch.tensor(
                [WalkCount().features(m, (s,)) for m, s in zip(batch.maps, batch.start_nodes)],
                dtype=torch.long, device=start.device))
        if self.location_input:
            here = location_weights(((m, (s,)) for m, s in zip(batch.encoded_maps(),
                                                                  batch.start_nodes)),
                                    context.shape[1], context.device)
            start = start + self.location_read(here, context)
        return Memory(context, graph_mask, (h0, torch.zeros_like(h0)), start, weights)

    def _map_products(self, batch: Batch, G_maps, cache: IdentityCache | None, named=None
                      ) -> dict | None:
        """Translating one map whose graph encoding ``cache`` keeps: what :meth:`_context`
        makes of that encoding and the weights alone, kept beside it (an answer on a known map
        then starts from its words): the graph half of the FC layer and the fusion's scaled
        queries, as the same products of the same (1, M, 2h) rows make them. None elsewhere
        (training, a batch of several maps or padded rows: made per batch, as before)."""
        if cache is None or self.training or torch.is_grad_enabled() \
                or batch.graph_maps is None or len(batch.graph_maps) != 1 \
                or not hasattr(self.fusion, "map_queries") \
                or batch.triplet_lens.tolist() != [G_maps.shape[1]]:
            return None
        # kept with the cache that holds the encoding, so both live and go together
        kept = cache.__dict__.setdefault("map_products", IdentityCache(
            maxsize=cache.maxsize, max_bytes=None if cache.max_bytes is None
            else cache.max_bytes // 2))

        def make(_):
            base = G_maps if named is None else G_maps + named[1][0]
            return {"reduced graph": self.reduce_graph(base),
                    "queries": self.fusion.map_queries(base)}
        return kept.get_or_make(batch.graph_maps[0], make)

    def _context(self, G_maps, graph_of, U, word_lens, word_mask, named=None, kept=None):
        """The context C (B, M, h): each triplet's encoding fused with what it read of its
        example's instruction; and the fusion's attention weights (B, heads, M, T) or None.
        ``kept``: the map's own products (:meth:`_map_products`), None: made here."""
        with bf16_autocast(self.config.bf16 and self.training and torch.is_grad_enabled(), U):
            if self.training and torch.is_grad_enabled() and U.shape[0] > FUSION_CHUNK:
                reduced_read, weights = self._fuse_by_length(G_maps, graph_of, U,
                                                             word_lens, word_mask, named)
            else:
                reduced_read, weights = self.fusion(
                    G_maps, graph_of, U, word_mask, project=self.reduce_read, extra=named,
                    **({} if kept is None else {"queries": kept["queries"]}))
            # with names, W_g (G + e) = W_g G + W_g e (as the fusion's queries read it);
            # index_select: its backward is much cheaper than indexing's
            if kept is None:
                base = G_maps if named is None else G_maps + named[1][0]
                graph_half = self.reduce_graph(base)
            else:
                graph_half = kept["reduced graph"]
            fused = torch.index_select(graph_half, 0, graph_of) + reduced_read
            if named is not None:   # e_0 once per map above, the rest where codes differ
                add_code_rows(fused, named, self.reduce_graph.weight.t())
            context = (torch.relu(fused) if self.config.context_activation == "relu"
                       else torch.tanh(fused)).float()
        return context, weights

    def _streams(self, batch: Batch, cache: IdentityCache | None) -> bool:
        """Whether the batch's one big map is encoded straight into its context, a chunk of
        triplets at a time (:meth:`_context_streamed`): translating, on a map of more than
        CONTEXT_CHUNK triplets whose encoding the cache does not hold and would not keep
        (over its budget alone: 100,000 rooms, ~600 MB)."""
        M = batch.triplets.shape[1]
        if self.training or torch.is_grad_enabled() or batch.triplets.shape[0] != 1 \
                or M <= CONTEXT_CHUNK:
            return False
        if cache is None or batch.graph_maps is None:
            return True
        encoding_bytes = M * 2 * self.config.hidden * 4
        return batch.graph_maps[0] not in cache and cache.max_bytes is not None \
            and encoding_bytes > cache.max_bytes

    def _context_streamed(self, batch: Batch, U, word_lens, word_mask, named=None):
        """:meth:`_context_by_rows` on each chunk of the graph encoding as the graph encoder
        makes it (GraphEncoder.run_long), so the encoding is never held whole (100,000 rooms:
        600 MB); the chunks are the same, so are the rows, bit for bit."""
        context = weights = None

        def fuse(i, j, rows):
            nonlocal context, weights
            part = None if named is None else (named[0][:, i:j], named[1])
            c, w = self._context(rows.unsqueeze(0), batch.graph_of, U, word_lens, word_mask,
                                 part)
            if context is None:
                context = c.new_empty(c.shape[0], M, c.shape[2])
                weights = w.new_empty(*w.shape[:2], M, w.shape[3])
            context[:, i:j] = c
            weights[:, :, i:j] = w
        M = batch.triplets.shape[1]
        self.graph_encoder.run_long(batch.triplets, batch.attributes, batch.node_parts, M,
                                    fuse, CONTEXT_CHUNK)
        return context, weights

    def _context_by_rows(self, G_maps, graph_of, U, word_lens, word_mask, named=None):
        """:meth:`_context` a slice of CONTEXT_CHUNK triplets at a time, written into the
        whole C and weights: each triplet's row is computed from that triplet alone, so
        this is the same function, without the fusion's (B, M, 2h)-sized intermediates of a
        big map whole (100,000 rooms: ~3 KB a triplet). Translating only."""
        M = G_maps.shape[1]
        context = weights = None
        for i, j in chunk_bounds(M, CONTEXT_CHUNK):
            part = None if named is None else (named[0][:, i:j], named[1])
            c, w = self._context(G_maps[:, i:j], graph_of, U, word_lens, word_mask, part)
            if context is None:
                context = c.new_empty(c.shape[0], M, c.shape[2])
                weights = w.new_empty(*w.shape[:2], M, w.shape[3])
            context[:, i:j] = c
            weights[:, :, i:j] = w
        return context, weights

    def _fuse_by_length(self, G_maps, graph_of, U, word_lens, word_mask, named=None):
        """The fusion in chunks of FUSION_CHUNK examples of similar length, each over its own
        longest instruction: the (examples x heads x triplets x words) tensors are padded to
        a chunk's longest instruction, not the batch's (batches are grouped by map size first,
        so one long instruction would pad 255 short ones). Padded words get exactly zero
        weight, so this is the same function. Training only: the weights are not kept (None),
        since nothing reads them there."""
        order = torch.argsort(word_lens, descending=True, stable=True)
        parts = []
        for s in range(0, len(order), FUSION_CHUNK):
            idx = order[s:s + FUSION_CHUNK]
            t = int(word_lens[idx[0]])
            # index_select, not indexing: its backward (index_add) is far cheaper on CPU
            read, _ = self.fusion(G_maps, torch.index_select(graph_of, 0, idx),
                                  torch.index_select(U, 0, idx)[:, :t],
                                  torch.index_select(word_mask, 0, idx)[:, :t],
                                  project=self.reduce_read,
                                  extra=None if named is None else
                                  (torch.index_select(named[0], 0, idx), named[1]))
            parts.append(read)
        inverse = torch.empty_like(order)
        inverse[order] = torch.arange(len(order), device=order.device)
        return torch.index_select(torch.cat(parts), 0, inverse), None

    def step(self, memory: Memory, x, state):
        grad = torch.is_grad_enabled()
        if memory.prepared is None or memory.prepared[0] != grad:  # once per plan, not per step
            memory.prepared = (grad, self.decoder.prepare(memory.context, decoding=not grad))
        return self.decoder.step(x, state, memory.context, memory.context_mask,
                                 memory.prepared[1])

    def embed_behaviors(self, ids, walk: torch.Tensor | None = None,
                        where: torch.Tensor | None = None, memory: Memory | None = None):
        """The decoder's input for behaviors ``ids``; with Config.walk_counters, plus the walk
        counters ``walk`` (..., len(WALK_FEATURES)) of where each walk is now; with
        Config.location_input, plus the read of ``memory``'s context (B, M, h) by the location
        weights ``where`` (B, [L,] M) (data/location.py)."""
        x = self.decoder.embed(ids)
        if self.walk_counters and walk is not None:
            x = x + self.walk_input(walk)
        if self.location_input and where is not None:
            assert memory is not None       # (the location read reads its context)
            if isinstance(where, SparseWeights):
                # a decoder's step: the context projected once per plan, and each walk reads
                # the few rows it leaves by (the same sum the dense product makes)
                # (where the walks share their example's context, walk r is example r // k's)
                k = where.n // memory.context.shape[0]
                picked = self._location_rows(memory, where.rows // k if k > 1 else where.rows,
                                             where.cols) * where.vals[:, None]
                read = picked.new_zeros(where.n, picked.shape[-1]).index_add_(0, where.rows,
                                                                               picked)
                x = x + read + self.location_proj.bias
            else:   # dense weights: training's teacher forcing
                x = x + self.location_read(where, memory.context)
        return x

    def embed_walks(self, ids, memory: Memory, walks) -> torch.Tensor:
        """A decoder's step input (Config.location_input, no walk counters): the behaviors
        ``ids`` and the location read of ``walks``, (encoded map, frontier) pairs, one per row
        (rows ``k`` per context row where they share it). Each (context row, frontier)'s read is
        made once a decode, as the sparse weights' read makes it (:func:`sparse_weights_at`,
        the same products summed in the same order), and reused at every later step and by
        every row that stands there."""
        if memory.location_reads is None:
            memory.location_reads = self._node_reads(memory, walks)
        where, table = memory.location_reads
        k = len(walks) // memory.context.shape[0]
        keys = [(j // k, frontier) for j, (_, frontier) in enumerate(walks)]
        new = {key: m for key, (m, _) in zip(keys, walks) if key not in where}
        if new:
            device = memory.context.device
            sparse = sparse_weights_at(((m, f) for (_, f), m in new.items()), device)
            rows = torch.tensor([row for row, _ in new], dtype=torch.long, device=device)
            picked = self._location_rows(memory, rows[sparse.rows], sparse.cols) \
                * sparse.vals[:, None]
            read = picked.new_zeros(sparse.n, picked.shape[-1]).index_add_(0, sparse.rows,
                                                                           picked)
            first = len(where)
            where.update((key, first + i) for i, key in enumerate(new))
            table = torch.cat([table, read])
            memory.location_reads = (where, table)
        read = table.index_select(0, torch.tensor([where[key] for key in keys],
                                                  dtype=torch.long, device=table.device))
        return self.decoder.embed(ids) + read + self.location_proj.bias

    def _node_reads(self, memory: Memory, walks) -> tuple[dict, torch.Tensor]:
        """:meth:`embed_walks`' reads before a decode's first step: none, or where one example
        decodes on a small map (NODE_READS_TRIPLETS), each of its nodes' (the frontiers most
        walks stand on), all in one product as each would be made alone (the same rows summed
        in the same order: the same bits)."""
        h = memory.context.shape[-1]
        M = memory.context.shape[1]
        if memory.context.shape[0] != 1 or M > NODE_READS_TRIPLETS or not walks:
            return {}, memory.context.new_empty(0, h)
        rows, sparse = node_weights(walks[0][0])
        device = memory.context.device
        cols = sparse.cols.to(device)
        picked = self._location_rows(memory, torch.zeros_like(cols), cols) \
            * sparse.vals.to(device)[:, None]
        read = picked.new_zeros(sparse.n, h).index_add_(0, sparse.rows.to(device), picked)
        return {(0, f): i for f, i in rows.items()}, read

    def _location_rows(self, memory: Memory, examples: torch.Tensor, cols: torch.Tensor):
        """Rows ``cols`` of examples ``examples`` of C times the location projection, (n, h).
        Projected once per plan: the whole C (B, M, h), or on a map of more than
        CONTEXT_CHUNK triplets only the chunks (chunk_bounds) a walk has read from so far,
        each once, as a chunk's product is the whole product's rows (a 100,000-room map's
        whole projection: 300 MB for a few rows a step)."""
        weight_t = self.location_proj.weight.t()
        M = memory.context.shape[1]
        if M <= CONTEXT_CHUNK:
            if memory.location_rows is None:
                memory.location_rows = memory.context @ weight_t
            return memory.location_rows[examples, cols]
        if memory.location_rows is None:
            memory.location_rows = {}
        bounds = chunk_bounds(M, CONTEXT_CHUNK)
        starts = torch.tensor([i for i, _ in bounds], device=cols.device)
        which = torch.searchsorted(starts, cols, right=True) - 1
        out = memory.context.new_empty(len(cols), weight_t.shape[1])
        for c in which.unique().tolist():
            i, j = bounds[c]
            if c not in memory.location_rows:
                memory.location_rows[c] = memory.context[:, i:j] @ weight_t
            here = which == c
            out[here] = memory.location_rows[c][examples[here], cols[here] - i]
        return out

    def location_read(self, where: torch.Tensor, context: torch.Tensor) -> torch.Tensor:
        """The projected mean context row of the triplets leaving each walk's place:
        (B, h) for weights (B, M), (B, L, h) for (B, L, M)."""
        read = torch.bmm(where.unsqueeze(1) if where.dim() == 2 else where, context)
        read = self.location_proj(self.dropout(read))
        return read.squeeze(1) if where.dim() == 2 else read

    def walk_input(self, walk: torch.Tensor) -> torch.Tensor:
        """The sum of the counters' embeddings, (..., h) for (..., len(WALK_FEATURES))."""
        return self.walk_embed(walk + self.walk_offsets).sum(-2)

    def gold_plans(self, batch: Batch) -> list[list[str]]:
        """Each example's target behaviors (past <pad> and <eos>)."""
        itos, eos = self.vocabs.behaviors.itos, self.vocabs.eos
        return [[itos[b] for b in row if b > eos] for row in batch.gold.tolist()]

    def gold_walk(self, batch: Batch) -> torch.Tensor:
        """(B, L, len(WALK_FEATURES)) counters along each gold plan, row t after t behaviors
        (teacher forcing reads rows 1..L-1; row 0 is the start, read in encode)."""
        L = batch.gold.shape[1]
        out = torch.zeros(len(batch), L, len(WALK_FEATURES), dtype=torch.long)
        for i, (m, s, behaviors) in enumerate(zip(batch.maps, batch.start_nodes,
                                                  self.gold_plans(batch))):
            feats = gold_features(m, s, behaviors)
            out[i, :len(feats)] = torch.tensor(feats, dtype=torch.long)
        return out.to(batch.gold.device)

    def forward(self, batch: Batch) -> torch.Tensor:
        """Teacher-forced logits (B, L, n_behaviors) for ``batch.targets``; with scheduled
        sampling (Config.scheduled_sampling, training), each later input is, with probability
        ``self.sampling_prob``, a behavior drawn from the model's own distribution at the
        step before instead of the gold one."""
        memory = self.encode(batch)
        sample = None
        if self.training and self.config.scheduled_sampling and self.sampling_prob > 0:
            sample = self._sampler(len(batch), self.sampling_prob)
        return self.teacher_forced(memory, batch, sample)

    def teacher_forced(self, memory: Memory, batch: Batch, sample=None) -> torch.Tensor:
        """Logits (B, L, n_behaviors) of ``batch.targets`` read on an encoding ``memory`` of the
        batch: what training learns from, and what scores a decoded plan (decode/score.py)."""
        walk = self.gold_walk(batch)[:, 1:] if self.walk_counters else None
        where = None
        if self.location_input:
            where = gold_location_weights(batch.encoded_maps(), batch.start_nodes,
                                          self.gold_plans(batch), batch.gold.shape[1],
                                          memory.context.shape[1],
                                          memory.context.device)[:, 1:]
        inputs = self.embed_behaviors(batch.gold[:, :-1], walk, where,   # previous gold
                                      memory)
        return self.decoder(memory.start, inputs, memory.state, memory.context,
                            memory.context_mask, sample=sample)

    @staticmethod
    def _sampler(batch_size: int, prob: float):
        def sample(t, logits):
            use = torch.rand(batch_size, device=logits.device) < prob
            if not bool(use.any()):
                return None, None
            ids = torch.multinomial(torch.softmax(logits.detach().float(), dim=-1), 1)
            return use, ids.squeeze(1)
        return sample


# The tables a lever grows (train.start_from): a model fine-tuned with more landmark words or
# codes than its checkpoint starts from the checkpoint's function. "zero": a new attribute word
# adds nothing (exact where the checkpoint's graphs had no attributes, as rebuilt ones have not);
# "repeat": new code c + k * n reads as the old code c until training tells them apart.
GROWN_TABLES = {"graph_encoder.attribute.weight": "zero", "name_words.weight": "repeat",
                "name_triplets.weight": "repeat"}


def grown_table(old: torch.Tensor, rows: int, how: str) -> torch.Tensor:
    """``old`` (n, dim) grown to ``rows`` rows the way ``how`` (GROWN_TABLES) says."""
    if how == "zero":
        return torch.cat([old, old.new_zeros(rows - len(old), *old.shape[1:])])
    return old[torch.arange(rows) % len(old)].clone()


def sampling_probability(step: int) -> float:
    """Zang et al.'s schedule: 1 - 0.99 ** (step // 100), ``step`` counting optimizer steps
    from 0 (0 for the first 100 steps, 0.01 for the next 100, ... 0.5 after 6,900)."""
    return 1.0 - 0.99 ** (step // 100)

