"""The routes decoder's candidates from one decode loop: per example its masked greedy walk,
its beam and its route candidates read back by teacher forcing, as the rows of one batch.

The candidates were four passes through the decoder (the greedy walk, the beam search, a
teacher-forced pass reading every candidate back and one more reading back the chosen plan),
and a step's cost is mostly per call, whatever its rows. Here one loop runs the three
strategies side by side, ``1 + beam + ROUTE_CANDIDATES`` rows per example, and every row
keeps the read-back score of the walk it follows (:meth:`Ensemble.forward_decoder` with
``read``: the unmasked log-softmax decode/score.py sums), so no candidate is read back after.
``tests/test_answer_equivalence.py`` compares the answers with those of the separate passes
(``routes_decode(..., one_pass=False)``).
"""
from __future__ import annotations

import torch

from ..data.batch import Batch
from ..model.decoder import Decoder
from .beam import BeamSearch
from .greedy import GreedySearch
from .mask import MapMask
from .plan import Plan
from .search import search


class ForcedSearch:
    """Teacher forcing as a decode strategy: each row feeds a given plan and then <eos>,
    summing its read-back score; ``width`` rows per example, a row without a plan idle."""
    reads_back = True

    def __init__(self, plans: list[list[tuple[str, ...]]], width: int):
        self.given, self.width = plans, width

    def start(self, batch: Batch, vocabs, device, follow_walks: bool) -> None:
        stoi, eos, W = vocabs.behaviors.stoi, vocabs.eos, self.width
        # per row its target ids (behaviors, then <eos>), None for an idle row
        self.targets: list[list[int] | None] = [None] * (len(batch) * W)
        for i, plans in enumerate(self.given):
            for r, p in enumerate(plans[:W]):
                self.targets[i * W + r] = [stoi[b] for b in p] + [eos]
        # walked on the maps the encoder read, as the read-back's location weights are
        # (translator.teacher_forced): a failed step leaves nowhere, a row of zeros
        self.maps = [m for m in batch.encoded_maps() for _ in range(W)]
        self.frontiers = [frozenset([s]) for s in batch.start_nodes for _ in range(W)]
        self.itos = vocabs.behaviors.itos
        self.reads = [0.0] * len(self.targets)
        # per row and step, as tensors made once: the id whose score it reads (<pad> where it
        # reads none) and the id it feeds (<pad> once finished or idle)
        steps = max((len(t) for t in self.targets if t is not None), default=0)
        reads, fed = [], []
        for t in self.targets:
            t = t or []
            reads += [t[s] if s < len(t) else 0 for s in range(steps)]
            fed += [t[s] if s + 1 < len(t) else 0 for s in range(steps)]
        rows = len(self.targets)
        self.read_ids = torch.tensor(reads, dtype=torch.long, device=device).view(rows, steps)
        self.fed_ids = torch.tensor(fed, dtype=torch.long, device=device).view(rows, steps)

    def advance(self, logp, step: int, read=None):
        live = [j for j, t in enumerate(self.targets) if t is not None and step < len(t)]
        if not live:
            return None
        got = read.gather(1, self.read_ids[:, step:step + 1])[:, 0].tolist()
        # each row's fed id, as ints too (CandidateSearch's loop of one example reads them)
        self.chosen_ids = [t[step] if t is not None and step + 1 < len(t) else 0
                           for t in self.targets]
        for j in live:
            self.reads[j] += got[j]
            t = self.targets[j]
            assert t is not None        # (live rows have a plan)
            if step + 1 < len(t):
                self.frontiers[j] = self.maps[j].step(self.frontiers[j], self.itos[t[step]])
            else:
                self.frontiers[j] = frozenset()
        return None, self.fed_ids[:, step]

    def walk_counters(self):
        return None

    def frontiers_now(self):
        return self.frontiers

    def scores(self) -> list[list[float]]:
        """Per example, its plans' read-back scores, in the order given."""
        W = self.width
        return [[self.reads[i * W + r] for r in range(min(len(plans), W))]
                for i, plans in enumerate(self.given)]


class CandidateSearch:
    """Masked greedy, beam search (:class:`BeamSearch` with ``keep=n``) and
    :class:`ForcedSearch` as one strategy of ``1 + beam + forced`` rows per example: each
    step's rows split among them, their answers joined into the loop's ``(order, chosen)``.
    A strategy that has ended, or reached ``max_len`` (its own length limit: a forced plan may
    be longer), leaves its rows as they are and feeds them <pad>. An example's rows share its
    context (Ensemble.forward_encoder's ``share``)."""
    reads_back = True
    shares_context = True

    def __init__(self, beam: BeamSearch, forced: ForcedSearch, max_len: int):
        self.greedy, self.beam, self.forced = GreedySearch(MapMask()), beam, forced
        self.parts: list[GreedySearch | BeamSearch | ForcedSearch] = [self.greedy, beam, forced]
        self.widths = [1, beam.width, forced.width]
        self.width = sum(self.widths)
        self.max_len = max_len

    def start(self, batch: Batch, vocabs, device, follow_walks: bool) -> None:
        B, W = len(batch), self.width
        for p in self.parts:
            # every part follows its walks on the map (the masks, the forced plans); no walk
            # counters: the one loop runs for models that read none (one_pass_applies)
            p.start(batch, vocabs, device, follow_walks=False)
        self.live = [w > 0 for w in self.widths]     # (no route candidates: no forced rows)
        self.B, self.V = B, len(vocabs.behaviors)
        # each part's rows within the loop's: example i's rows are i*W + offset + k
        rows, self.offsets, o = torch.arange(B * W, device=device).view(B, W), [], 0
        for w in self.widths:
            self.offsets.append(o)
            o += w
        # the beam's row i*w + j is the loop's i*W + o + j (its reordering, in the loop's rows)
        o, w = self.offsets[1], self.widths[1]
        self.beam_rows = rows[:, o:o + w].reshape(-1)
        self.rows = rows.view(-1)
        self.idle = [torch.zeros(B, w, dtype=torch.long, device=device) for w in self.widths]
        self.device = device
        # One example (a user's request): the loop runs one row per distinct walk among the
        # rows that still walk (the greedy walk until <eos>, the beam's real hypotheses, a
        # forced plan until its end). Rows that took the same behaviors so far have the same
        # state and input, so they share one: at the first step every row is the start, and
        # the greedy walk, the beam's best and the route candidates mostly begin alike.
        # ``walks``: each logical row's behavior ids so far; ``runs``: each logical row's
        # row in the step's (the rows that walk), -1 for one that walks no more.
        self.walks: list[tuple[int, ...]] | None = None
        if B == 1:
            self.walks = [()] * W
            self.runs = [0 if r in set(self._walking(0)) else -1 for r in range(W)]
            self.first_rows = torch.zeros(1, dtype=torch.long, device=device)
            self.runs_t = torch.tensor([max(r, 0) for r in self.runs], dtype=torch.long,
                                       device=device)

    def _part(self, x, k):
        o, w = self.offsets[k], self.widths[k]
        return x.view(self.B, self.width, -1)[:, o:o + w].reshape(self.B * w, -1)

    def _walking(self, step: int) -> list[int]:
        """The logical rows (one example's) that walk at step ``step``: what the parts still
        read, as :meth:`advance` hands them their rows."""
        rows = []
        if self.live[0] and step < self.max_len and not self.greedy.done[0]:
            rows.append(0)
        o = self.offsets[1]
        if self.live[1] and step < self.max_len:
            rows += [o + k for k, h in enumerate(self.beam.hyps[0])
                     if h.log_prob > float("-inf")]
        o = self.offsets[2]
        if self.live[2]:
            rows += [o + j for j, t in enumerate(self.forced.targets)
                     if t is not None and step < len(t)]
        return rows

    def advance(self, logp, step: int, read=None):
        if self.walks is not None:
            return self._advance_one(logp, step, read)
        B = self.B
        chosen, reordered = [], None
        for k, part in enumerate(self.parts):
            fed = None
            # the model's own walks stop at max_len, as their own searches did
            if self.live[k] and (part is self.parts[2] or step < self.max_len):
                fed = part.advance(self._part(logp, k), step, self._part(read, k))
            if fed is None:
                self.live[k] = False
                chosen.append(self.idle[k])
                continue
            part_order, part_chosen = fed
            chosen.append(part_chosen.view(B, -1))
            if part_order is not None:     # the beam's origins, in its own rows
                reordered = part_order
        if not any(self.live):
            return None
        order = None
        if reordered is not None:     # only the beam reorders its rows
            order = self.rows.clone()
            order[self.beam_rows] = self.beam_rows[reordered]
        return order, torch.cat(chosen, dim=1).view(-1)

    def _advance_one(self, logp, step: int, read):
        """:meth:`advance` for one example whose loop runs one row per distinct walk: the
        step's rows are handed to the logical rows that share them (a row that walks no more
        is read by no part: a finished walk, or a beam slot without a hypothesis, whose base
        score is -inf), the parts advance as they do in a batch, and the walks they take next
        are handed on, each distinct one from the row it grew from."""
        W = self.width
        logp = logp.index_select(0, self.runs_t)
        read = read.index_select(0, self.runs_t)
        origin = list(range(W))           # each logical row's logical row of the step before
        chosen = [0] * W
        for k, part in enumerate(self.parts):
            if not self.live[k] or (k < 2 and step >= self.max_len):
                self.live[k] = False
                continue
            o, w = self.offsets[k], self.widths[k]
            if part.advance(logp[o:o + w], step, read[o:o + w]) is None:
                self.live[k] = False
                continue
            chosen[o:o + w] = part.chosen_ids
            if k == 1:
                origin[o:o + w] = [o + j for j in self.beam.origins]
        walking = self._walking(step + 1)
        if not walking:
            return None
        before = self.walks
        assert before is not None           # set in start for one example
        walks, runs = list(before), [-1] * W
        row_of: dict[tuple, int] = {}      # a walk -> its row in the next step
        order: list[int] = []
        fed: list[int] = []
        for r in walking:
            parent = origin[r]
            walk = walks[r] = before[parent] + (chosen[r],)
            row = row_of.get(walk)
            if row is None:
                row = row_of[walk] = len(order)
                order.append(self.runs[parent])
                fed.append(chosen[r])
            runs[r] = row
        self.walks, self.runs = walks, runs
        n, pad = len(order), [0] * (W - len(order))
        t = torch.tensor([order + pad, fed + pad, [max(r, 0) for r in runs]],
                         dtype=torch.long, device=self.device)      # one tensor a step
        self.runs_t = t[2]
        return t[0, :n], t[1, :n]

    def plans(self) -> list[Plan]:
        """The greedy plans (the beam's and the forced scores: read from the parts)."""
        return self.greedy.plans()

    def walk_counters(self):
        return None    # the one-pass loop is for models without walk counters (see below)

    def frontiers_now(self):
        per = [p.frontiers_now() for p in self.parts]
        if self.walks is not None:      # the rows the loop runs, one per distinct walk
            every = [f for fr in per for f in fr]
            rows = {}
            for r, row in enumerate(self.runs):
                if row >= 0:
                    rows.setdefault(row, every[r])
            return [rows[i] for i in range(len(rows))]
        return [f for i in range(self.B)
                for fr, w in zip(per, self.widths) for f in fr[i * w:(i + 1) * w]]


def one_pass_applies(ensemble, batch: Batch) -> bool:
    """Whether :func:`candidates_in_one_pass` reads the candidates as the separate passes do:
    no member reads walk counters (a forced row keeps none) or decodes Zang's way (its step
    reads a context per row), and every example's mask is the map its encoder read (the
    read-back walks that one, the decoder's rows the mask's)."""
    if ensemble.counting or not all(isinstance(m.decoder, Decoder) for m in ensemble.models):
        return False
    return batch.graph_maps is None or all(a is b for a, b in zip(batch.maps,
                                                                    batch.encoded_maps()))


def candidates_in_one_pass(ensemble, batch: Batch, memories, forced: list[list[tuple]],
                           n: int, beam: int, alpha: float, require_room: bool
                           ) -> tuple[list[Plan], list[list[Plan]], list[list[float]]]:
    """(the masked greedy plans, each example's ``n`` best beam plans, the read-back scores of
    the ``forced`` plans) from one decode loop; a plan that ended has its read-back score
    (Plan.read_back), one cut at the length limit has none."""
    max_len = ensemble.config.max_decode_len
    beams = BeamSearch(max(beam, n), alpha, MapMask(require_room=require_room), keep=n,
                       max_len=max_len)
    width = max(map(len, forced), default=0)
    forcing = ForcedSearch(forced, width)
    strategy = CandidateSearch(beams, forcing, max_len)
    longest = max((len(p) + 1 for ps in forced for p in ps), default=0)
    greedy = search(ensemble, batch, strategy, max(max_len, longest), memories)
    return greedy, beams.ranked(n), forcing.scores()
