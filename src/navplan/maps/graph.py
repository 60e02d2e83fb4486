"""The map: a behavioral navigation graph of ``(node, behavior, node)`` triplets.

A :class:`Map` answers the questions the decoders and metrics ask: which behaviors leave a node,
where a behavior leads, and whether a behavior sequence is executable from a start node.

Rebuilt graphs (see :func:`rebuild_maps`) are coarse: a corridor is one node, so ``C-2 cf C-2``
and ``C-2 cf C-3`` both exist and "follow the corridor" from C-2 is *ambiguous*. Walks therefore
track a *frontier* — the set of nodes the robot may be at — instead of guessing one successor.

The ``.graph`` line format (Zang et al.): triplets ``node behavior node`` separated by ``;``. A
node may be a compound string: a corridor position is ``C-1 nt O-4 K-0 N`` (corridor, "next to",
the places at that position, a heading), and its identity is the whole string, so ``cf`` moves
from one position to the next. A triplet may carry a parenthesised landmark list
(``O-3 ool C-2 ( 1shelf l )``), read as fused tokens (``1shelf-l``).
"""
from __future__ import annotations

import re
from collections import defaultdict
from dataclasses import dataclass, field
from typing import Iterable, Sequence

from .position import NEXT_TO
from ..core.domain import BEHAVIOR_SET, BEHAVIORS, NODE_KINDS
from ..core.errors import NavplanError


def natural_key(node: str):
    """Sort 'C-10' after 'C-2'."""
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", node)]


@dataclass(frozen=True)
class Triplet:
    src: str
    behavior: str
    dst: str
    attributes: tuple[str, ...] = ()

    def key(self):
        return (natural_key(self.src), BEHAVIORS.index(self.behavior) if self.behavior in BEHAVIOR_SET else 99,
                natural_key(self.dst))


@dataclass
class Walk:
    """The result of executing behaviors from a start node on a map.

    ``frontiers[i]`` is the set of nodes the robot may be at after ``i`` behaviors. If a behavior
    cannot be executed from any frontier node, ``failed_at`` is its index and the walk stops.
    """
    frontiers: list[frozenset[str]]
    failed_at: int | None = None

    @property
    def executable(self) -> bool:
        return self.failed_at is None

    @property
    def end_nodes(self) -> frozenset[str]:
        return self.frontiers[-1] if self.executable else frozenset()

    @property
    def ambiguous(self) -> bool:
        return any(len(f) > 1 for f in self.frontiers)


BYTES_PER_TRIPLET = 2_500   # Map.approx_nbytes
STEPS_KEPT = 2_048          # a map's steps kept (Map.step), ~0.5 MB at most


@dataclass
class Map:
    """A topological map. Build one from triplets; the adjacency is derived once."""
    triplets: list[Triplet]
    name: str = ""
    # the layout document a layout map was loaded from (layoutdoc.LayoutDoc: its frame and named
    # places, which the triplets do not hold); None for graphs. Not part of the map's identity.
    layout: object = field(default=None, repr=False, compare=False)
    # a graph document's declared node kinds ({"Q-7": "kitchen"}: an id whose prefix says no
    # kind); None for a bare .graph line, whose kinds are its prefixes. See declared_kinds.
    kinds: dict | None = field(default=None, repr=False, compare=False)
    _out: dict[str, dict[str, list[str]]] = field(init=False, repr=False)
    _rows: dict[str, list[int]] = field(init=False, repr=False, compare=False)
    _nodes: tuple[str, ...] = field(init=False, repr=False, compare=False)
    _steps: dict = field(init=False, repr=False, compare=False)   # (frontier, behavior) -> step

    def __post_init__(self):
        out: dict[str, dict[str, list[str]]] = defaultdict(dict)
        rows: dict[str, list[int]] = defaultdict(list)
        for j, t in enumerate(self.triplets):
            if t.behavior not in BEHAVIOR_SET:
                raise NavplanError(f"unknown behavior in map {self.name or '?'}", token=t.behavior)
            dsts = out[t.src].setdefault(t.behavior, [])
            if t.dst not in dsts:
                dsts.append(t.dst)
            rows[t.src].append(j)
        self._out = dict(out)
        self._rows = dict(rows)
        # the nodes in the order the triplets name them, made once with the adjacency (an
        # answer asked for them ~6 times, each a walk over every triplet)
        seen: dict[str, None] = {}
        for t in self.triplets:
            seen.setdefault(t.src)
            seen.setdefault(t.dst)
        self._nodes = tuple(seen)
        self._steps = {}

    @property
    def nodes(self) -> list[str]:
        return list(self._nodes)

    def approx_nbytes(self) -> int:
        """About the bytes the map and what is kept with it hold (its adjacency, the name index
        and rows that data.names keeps with it), as cache.approx_bytes weighs it, errs high:
        walked, a map weighs ~1,000 bytes a triplet alone and up to ~2,100 with every index
        built. A fixed weight a triplet, since walking it took a few ms a new map, a tenth of
        a translation."""
        return 1_000 + BYTES_PER_TRIPLET * len(self.triplets)

    def outgoing(self, node: str) -> dict[str, list[str]]:
        """Behavior -> possible next nodes (more than one where the step is ambiguous)."""
        return self._out.get(node, {})

    def rows_leaving(self, frontier: Iterable[str]) -> list[int]:
        """Indices into ``triplets`` of the triplets that leave the nodes of ``frontier``."""
        return [j for n in frontier for j in self._rows.get(n, ())]

    def allowed_behaviors(self, frontier: Iterable[str]) -> set[str]:
        allowed: set[str] = set()
        for n in frontier:
            allowed.update(self.outgoing(n))
        return allowed

    def step(self, frontier: Iterable[str], behavior: str) -> frozenset[str]:
        # a frozenset frontier's steps are kept (a few hundred an answer): a decode's walks
        # take the same few steps again and again, row after row
        key = (frontier, behavior) if isinstance(frontier, frozenset) else None
        if key is not None:
            known = self._steps.get(key)
            if known is not None:
                return known
        nxt: set[str] = set()
        for n in frontier:
            nxt.update(self.outgoing(n).get(behavior, ()))
        out = frozenset(nxt)
        if key is not None:
            if len(self._steps) >= STEPS_KEPT:
                self._steps.clear()
            self._steps[key] = out       # one store: atomic for two threads
        return out

    def walk(self, start: str, behaviors: Sequence[str]) -> Walk:
        frontier = frozenset([start])
        frontiers = [frontier]
        for i, b in enumerate(behaviors):
            frontier = self.step(frontier, b)
            if not frontier:
                return Walk(frontiers, failed_at=i)
            frontiers.append(frontier)
        return Walk(frontiers)

    def ambiguous_steps(self) -> list[tuple[str, str, list[str]]]:
        return [(n, b, d) for n, bs in self._out.items() for b, d in bs.items() if len(d) > 1]

    def to_line(self) -> str:
        return format_graph_line(self.triplets)


# ---------------------------------------------------------------------------------- the format

def parse_graph_line(line: str, *, file: str | None = None, lineno: int | None = None,
                     name: str = "") -> Map:
    """Parse one ``.graph`` line into a :class:`Map`; errors name the file, line and token."""
    def fail(msg, token=None):
        raise NavplanError(msg, file=file, line=lineno, token=token)

    triplets: list[Triplet] = []
    for chunk in line.split(";"):
        tokens = chunk.split()
        if not tokens:
            continue  # tolerate a trailing ';' and blank separators
        attrs: list[str] = []
        plain: list[str] = []
        depth = 0
        for tok in tokens:
            if tok == "(":
                if depth:
                    fail("nested '(' in a triplet's attribute list", tok)
                depth = 1
            elif tok == ")":
                if not depth:
                    fail("')' without a matching '('", tok)
                depth = 0
            elif depth:
                attrs.append(tok)
            else:
                plain.append(tok)
        if depth:
            fail("attribute list '(' is not closed", chunk.strip())
        where = [i for i, tok in enumerate(plain) if tok in BEHAVIOR_SET]
        if not where:
            bad = plain[1] if len(plain) > 1 else chunk.strip()
            fail("triplet has no known behavior (expected one of " + " ".join(BEHAVIORS) + ")", bad)
        if len(where) > 1:
            fail("triplet has more than one behavior", plain[where[1]])
        b = where[0]
        if b == 0 or b == len(plain) - 1:
            fail("triplet needs a node on each side of its behavior", chunk.strip())
        # A node is its whole string (``C-1 nt O-4 K-0 N`` is one corridor position); the
        # encoder reads its parts (node_parts).
        triplets.append(Triplet(" ".join(plain[:b]), plain[b], " ".join(plain[b + 1:]),
                                fuse_attributes(attrs)))
    if not triplets:
        fail("graph line has no triplets", line.strip()[:40] or "<empty>")
    return Map(triplets, name=name)


def fuse_attributes(tokens: Sequence[str]) -> tuple[str, ...]:
    """``1shelf l`` -> ``1shelf-l``: a landmark and the side it is on, read as one token (as Zang
    et al.'s vocabulary does); other tokens stay as they are."""
    out: list[str] = []
    for tok in tokens:
        if tok in ("l", "r") and out and not out[-1].endswith(("-l", "-r")):
            out[-1] = f"{out[-1]}-{tok}"
        else:
            out.append(tok)
    return tuple(out)


def node_parts(node: str) -> list[str]:
    """What the graph encoder sees of a node: its name, the places next to it and its heading
    (``C-1 nt O-4 K-0 N`` -> C-1, O-4, K-0, N); ``nt`` only separates them."""
    return [p for p in node.split() if p != NEXT_TO]


_PLACE_ID = re.compile(r"^([A-Z])-(\d+)$")


def known_id_ranges(known) -> str:
    """The place ids a node vocabulary holds, as ranges: ``B-0..B-6, C-0..C-9, O-0..O-27``."""
    by_prefix: dict[str, list[int]] = {}
    for tok in getattr(known, "itos", known):
        if m := _PLACE_ID.match(tok):
            by_prefix.setdefault(m.group(1), []).append(int(m.group(2)))
    parts = []
    for prefix, ids in sorted(by_prefix.items()):
        ids.sort()
        start = prev = ids[0]
        for k in ids[1:] + [None]:
            if k is not None and k == prev + 1:
                prev = k
                continue
            parts.append(f"{prefix}-{start}" if start == prev else f"{prefix}-{start}..{prefix}-{prev}")
            if k is not None:
                start = prev = k
    return ", ".join(parts)


# A room kind the vocabulary has no id of at all (the dataset has no labs, so no L- id) is read
# as a free id of the generic room kind: to the model a lab is a room, and the name codes
# (data/names.py) still say which one "the lab" or "lab 3" means. Without it every lab is <unk>.
BORROWED_PREFIX = {"L": "R"}


def node_aliases(nodes: Iterable[str], known, kind_of: dict[str, str] | None = None
                 ) -> dict[str, str]:
    """For each place name of the map of ``nodes`` that ``known`` (a node vocabulary: its
    ``itos`` and ``in``) lacks, a known id of the same kind that the map does not use:
    ``O-107`` -> ``O-5`` where the map has no O-5. A model trained with Config.names meets ids it never saw as ids it knows, each still distinct, and
    reads what the instruction calls them through the name codes (data/names.py), which match
    the real names. ``kind_of``: a layout map's room kinds, for names without a known prefix
    (``lab-3b``, kind lab, is read as an L- id, or an R- one where the vocabulary has no L- id:
    :data:`BORROWED_PREFIX`). Names of a kind with no free id stay <unk>."""
    used: set[str] = set()
    unknown: dict[str, None] = {}   # ordered, and a hash lookup: a list scan was quadratic
    for node in nodes:
        for part in node_parts(node):
            if part in known:
                used.add(part)
            else:
                unknown.setdefault(part)
    if not unknown:
        return {}
    letters = {kind: letter for letter, kind in NODE_KINDS.items()}
    free: dict[str, list[str]] = {}
    has_ids: set[str] = set()      # prefixes the vocabulary has any id of
    for tok in known.itos:
        prefix, dash, number = tok.partition("-")
        if dash and number.isdigit() and prefix in NODE_KINDS:
            has_ids.add(prefix)
            if tok not in used:
                free.setdefault(prefix, []).append(tok)
    for ids in free.values():
        ids.sort(key=natural_key, reverse=True)     # pop() gives the lowest first
    aliases = {}
    for part in sorted(unknown, key=natural_key):
        prefix = part.split("-", 1)[0]
        if prefix not in NODE_KINDS:
            prefix = letters.get((kind_of or {}).get(part, ""), "")
        if prefix not in has_ids:
            prefix = BORROWED_PREFIX.get(prefix, prefix)
        if free.get(prefix):
            aliases[part] = free[prefix].pop()
    return aliases


def unknown_names_message(unknown: list[str], total: int, known, aliased: bool = False) -> str:
    """One warning for every place name a model has never seen (a big building has thousands;
    one line a name would bury the other problems). ``aliased``: the model reads such a name
    as a free known id of its kind (a model trained with Config.names), so only those left
    without one are a cost."""
    shown = ", ".join(unknown[:8]) + (f" and {len(unknown) - 8} more" if len(unknown) > 8 else "")
    if aliased:
        return (f"{len(unknown)} of {total} place name(s) have no known id of their kind left "
                f"for the model to read them as, so it reads each as <unk> ({shown}); it "
                f"knows {known_id_ranges(known) or 'none'}")
    return (f"{len(unknown)} of {total} place name(s) are not in the model's vocabulary, so it "
            f"reads each as <unk> ({shown}); it knows {known_id_ranges(known) or 'none'}. "
            f"Unseen names cost exact match: rename to known ids where you can (docs/maps.md, "
            f"'Names the model knows')")


def map_node_aliases(m: Map, known) -> dict[str, str]:
    """:func:`node_aliases` of ``m``'s nodes and declared kinds for the node vocabulary
    ``known``, made once per map and vocabulary and kept with the map (maps do not change):
    a request's checks and the map's index tensors both read them. Shared: not to be changed."""
    kept = m.__dict__.setdefault("_node_aliases", {})
    hit = kept.get(id(known))
    if hit is None or hit[0] is not known:
        hit = kept[id(known)] = (known, node_aliases(m.nodes, known, declared_kinds(m)))
    return hit[1]


def declared_kinds(m: Map) -> dict[str, str]:
    """The kinds a map's file gives its places: a layout's rooms (``Q-7: kitchen``), a graph
    document's nodes; {} for a bare .graph line. Where an id's prefix says no kind (or another
    one) this is what the user meant, and what words about the place must say."""
    doc = getattr(m, "layout", None)
    if doc is not None:
        return getattr(doc, "kinds", None) or {}
    return getattr(m, "kinds", None) or {}


def place_kind(m: Map, place: str) -> str:
    """A place's kind: the one its map declares, else its id prefix's ('unknown' for none)."""
    return declared_kinds(m).get(place) or NODE_KINDS.get(place.split("-", 1)[0], "unknown")


def node_name(node: str) -> str:
    """The place a node is in: ``C-1 nt O-4 K-0 N`` -> ``C-1``."""
    return node.split(" ", 1)[0]


def format_graph_line(triplets: Iterable[Triplet]) -> str:
    parts = []
    for t in triplets:
        s = f"{t.src} {t.behavior} {t.dst}"
        if t.attributes:
            s += " ( " + " ".join(t.attributes) + " )"
        parts.append(s)
    return " ; ".join(parts)


def rebuild_maps(plans: Iterable[tuple[str, Sequence[str]]]) -> dict[str, Map]:
    """Rebuild each map's graph as the union of the triplets its plans traverse.

    ``plans`` yields ``(map_id, [n0, b1, n1, b2, ..., nk])``. Triplets are sorted (natural node
    order, then behavior order) so the same data always gives the same graph.
    """
    seen: dict[str, set[tuple[str, str, str]]] = defaultdict(set)
    for map_id, plan in plans:
        for i in range(0, len(plan) - 2, 2):
            seen[map_id].add((plan[i], plan[i + 1], plan[i + 2]))
    maps = {}
    for map_id in sorted(seen, key=natural_key):
        trips = sorted((Triplet(*t) for t in seen[map_id]), key=Triplet.key)
        maps[map_id] = Map(trips, name=map_id)
    return maps
