"""Using the translator from Python.

    from navplan.api import Navigator
    nav = Navigator.load("runs/multihead-s1/best.pt")          # the model is loaded once
    r = nav.translate("go out of the office and turn left ...", "floor.json", "O-1")
    r.behaviors, r.nodes, r.executable, r.end_nodes, r.end_room, r.confidence

On a layout map (corridors as rows of doors, see docs/maps.md) every step leads to one node, so
an executable plan ends at one room: ``r.end_room``. Only maps without geometry may leave a
plan between several nodes (``r.end_nodes`` lists them, ``r.end_room`` is None).
Layout maps also give each node of the walk a pose in the map frame (``r.poses``: node, Route
Server id, x, y, yaw; see :mod:`navplan.maps.poses`), the ids alone (``r.route``) and the named
places passed (``r.places``); on a graph map they are None and ``r.poses_note`` says why.

Every answer also says how sure it is: ``r.confidence`` is the calibrated chance that the plan
is exactly right, ``r.alternatives`` the next best executable plans and ``r.clarify`` a question
where the best two are close (docs/confidence.md). The start may be a pose instead of a node,
``translate(text, floor, start_pose={"x": 2.8, "y": 0.0, "yaw": 0.0})`` on a layout map, and
``route(floor, "kitchen", "O-0")`` plans to a named place without an instruction.

``translate_many`` decodes many instructions as batches. Every bad input (an unknown start
node, an empty or overlong instruction, a map without triplets, a broken map file) raises
:class:`~navplan.errors.NavplanError` with a message that says what to fix; so does an
instruction that is not UTF-8 text or has no word the model knows (nothing to translate).
``translate_many(..., errors="return")`` instead puts each bad item's error in its place and
translates the others.
"""
from __future__ import annotations

import dataclasses
import threading
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

from .cache import BATCH_CACHE_BYTES, GRAPH_CACHE_BYTES, IdentityCache
from .calibration import CANDIDATES, Calibration
from .config import DEFAULT_DECODER
from .data.names import name_index
from .data.tokenize import shown as shown_token, tokenize
from .domain import ROOM_KINDS
from .errors import NavplanError
from .maps.graph import Map, node_aliases, node_name, node_parts
from .maps.mapfile import load_map, map_from_obj
from .maps.poses import NO_GEOMETRY, locate, plan_poses
from .maps.route import route_to
from .describe import clarify_question, plan_in_words
from .paths import BUNDLED_MODEL

# torch, and the modules that load it (checkpoint, devices, decode, data.batch), are imported
# where a model is loaded or run, so that every app can import this module cheaply.

# What one instruction may be, on every interface (the service's schema and the ROS node's
# message limit read these too). Each is checked before the work whose cost grows with it:
# characters before tokenizing, then tokens and word length before the model's vocabulary.
MAX_CHARS = 20_000          # characters of one instruction
MAX_TOKENS = 300            # its tokens (the longest instruction of the dataset has 263)
MAX_WORD_CHARS = 100        # characters of one of its words (no English word has 50)


def default_model_path() -> Path:
    if not BUNDLED_MODEL.is_file():
        raise NavplanError(f"no bundled model at {BUNDLED_MODEL}; pass --model CKPT (a "
                           "checkpoint written by `navplan train`)")
    return BUNDLED_MODEL


@dataclass
class Result:
    """One translation. ``confidence`` is the chance that the plan is exactly right, as the
    checkpoint's calibration (navplan.calibration, fitted on dev by ``navplan calibrate``) reads
    the plan's share of probability among its candidates; a checkpoint without a calibration
    gives the raw share. ``alternatives`` lists the plan and the next best distinct executable
    plans (the plan first), each with its end and its own such probability; ``clarify`` asks
    which one is meant where the best two are closer than the calibration's margin.

    ``step_confidence`` is the same number whichever decoder found the plan: the plan's
    per-step geometric-mean probability under the model, each behavior and the final <eos>
    read back by teacher forcing on the model's unmasked distribution (so a map-masked
    decoder's renormalised choices do not inflate it); ``log_prob`` is that plan's total
    log-probability, ``step_confidence = exp(log_prob / (len(behaviors) + 1))``. ``warnings``
    say what makes the plan doubtful: unknown words or node names, too few known words, no
    word naming where to end, a plan that ends where it started."""
    instruction: str
    start: str
    behaviors: list[str]
    nodes: list[Any]            # per step: the node, or a sorted list where the step is ambiguous
    executable: bool
    failed_at: int | None       # index of the first behavior that cannot be executed
    end_nodes: list[str]
    confidence: float           # calibrated chance that the plan is exactly right (see above)
    log_prob: float             # its total log-probability under the model, <eos> included
    decoder: str
    tokens: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    # Fewer than MIN_KNOWN_WORDS known words say where to go ("left", "go there"): the plan is
    # mostly the model's guess (a warning says which words). The ROS node sends no such plan
    # to a robot unless its publish_guesses parameter is set.
    guess: bool = False
    attention: dict | None = None   # {"heads": [[[w]*T]*M]*H, "words": [...], "triplets": [...]}
    # On a layout map, per node of ``nodes`` its pose in the map frame {node, id, x, y, yaw}
    # (navplan.maps.poses), the Route Server node ids of the walk, and the named places it
    # passes; on a map without geometry None, None, [] and ``poses_note`` says why.
    poses: list[dict] | None = None
    route: list[int] | None = None
    places: list[dict] = field(default_factory=list)
    poses_note: str | None = None
    # The plan in words, step by step (navplan.describe): "Leave office 12 and turn left; ..."
    in_words: str = ""
    step_confidence: float = 0.0     # per-step geometric-mean probability (see above)
    # The plan and the next best distinct executable plans, the plan first: {behaviors,
    # end_nodes, end_room, probability, log_prob, in_words} each (see above).
    alternatives: list[dict] = field(default_factory=list)
    # A question in words where the best two plans are close ("Do you mean office 6 or
    # office 7?"), else None. Not ``ambiguous``, which is about one plan's steps on a graph map.
    clarify: str | None = None
    # Where the start came from a pose {x, y, yaw}: the pose, the node it was resolved to and
    # how far that node's pose is (navplan.maps.poses.locate); None for a start node.
    start_pose: dict | None = None
    # A route's destination as it was read ("the nearest kitchen (K-0)", "place reception
    # (O-3)"); None for a translation.
    destination: str | None = None

    @property
    def ambiguous(self) -> bool:
        """Whether a step of the plan may lead to more than one node (a map without geometry)."""
        return any(isinstance(n, list) for n in self.nodes)

    @property
    def end(self) -> str | None:
        return self.end_nodes[0] if len(self.end_nodes) == 1 else None

    @property
    def end_room(self) -> str | None:
        """The place the plan ends in: the room, or for a corridor position (``C-1 nt O-4 N``)
        its corridor; None where the plan fails or the map cannot tell which node it reached."""
        return node_name(self.end) if self.end is not None else None

    # What an answer holds besides the dataclass fields: these properties (``end`` is left
    # out: ``end_nodes`` and ``end_room`` say it). answer_types() reads the same two lists.
    ANSWER_PROPERTIES = ("ambiguous", "end_room")

    def to_dict(self) -> dict:
        """The answer's fields, as every interface sends them: each key always (``attention``
        is null unless asked for), the big attention last."""
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
             if f.name != "attention"}
        d.update({k: getattr(self, k) for k in self.ANSWER_PROPERTIES})
        d["attention"] = self.attention
        return d

    def plan_line(self) -> str:
        """``O-1 ool C-1 ...`` with ambiguous steps written {C-1|C-2}, '?' after a failure."""
        parts = [_node_str(self.start)]
        for i, b in enumerate(self.behaviors):
            parts += [b, _node_str(self.nodes[i + 1]) if i + 1 < len(self.nodes) else "?"]
        return " ".join(parts)


def plan_json(map_name: str | None, result: Result) -> dict:
    """The answer for one translation, as `navplan translate --json`, the HTTP service and the
    ROS 2 node all send it."""
    return {"map": map_name, **result.to_dict()}


DEFAULT_ALTERNATIVES = 3
MAX_ALTERNATIVES = CANDIDATES + 1    # the plan and every candidate the confidence reads


def check_alternatives(k) -> int:
    """``k`` as how many plans an answer lists, else a NavplanError saying the range."""
    if isinstance(k, bool) or not isinstance(k, int) or not 1 <= k <= MAX_ALTERNATIVES:
        raise NavplanError(f"alternatives must be an integer from 1 to {MAX_ALTERNATIVES} "
                           "(how many plans to list, the plan itself first)", token=str(k))
    return k


def _alternative(m: Map, start: str, behaviors, probability: float, log_prob: float) -> dict:
    """One entry of ``Result.alternatives``."""
    ends = sorted(m.walk(start, behaviors).end_nodes)
    return {"behaviors": list(behaviors), "end_nodes": ends,
            "end_room": node_name(ends[0]) if len(ends) == 1 else None,
            "probability": probability, "log_prob": log_prob,
            "in_words": plan_in_words(m, start, behaviors)}


def answer_types() -> dict[str, tuple[Any, str | None]]:
    """Each key of :func:`plan_json`'s answer, in order, with its type and (for the properties)
    its docstring: what the HTTP service's response model is built from, so a new field of
    :class:`Result` is in every interface's answer."""
    hints = typing.get_type_hints(Result)
    out: dict[str, tuple[Any, str | None]] = {"map": (str | None, "the map's name")}
    out.update({f.name: (hints[f.name], None) for f in dataclasses.fields(Result)
                if f.name != "attention"})
    for name in Result.ANSWER_PROPERTIES:
        fget = getattr(Result, name).fget
        doc = " ".join((fget.__doc__ or "").split()) or None
        out[name] = (typing.get_type_hints(fget)["return"], doc)
    out["attention"] = (hints["attention"], None)
    return out


ROUTE_DECODER = "route"     # Result.decoder of a route: searched on the map, not decoded


def route(map, to: str, start: str | None = None, *, start_pose: dict | None = None) -> Result:
    """The shortest executable plan from ``start`` (or ``start_pose``) to the place ``to``
    (a room, a named place, a kind of room: :mod:`navplan.maps.route`), as an answer of the
    same shape as a translation's. Nothing is read from words, so ``confidence`` is 1 (the plan
    is certain to get there on this map), ``instruction`` is empty and ``decoder`` is
    ``"route"``; ``warnings`` say which room a kind of room was read as."""
    m = as_map(map)
    start, located = resolve_start(m, start, start_pose)
    behaviors, how, notes = route_to(m, start, to)
    walk = m.walk(start, behaviors)
    nodes = [sorted(f) if len(f) > 1 else next(iter(f)) for f in walk.frontiers]
    poses, route_ids, places = plan_poses(m, nodes)
    in_words = plan_in_words(m, start, behaviors)
    ends = sorted(walk.end_nodes)
    warnings = notes      # no model reads the start, so a corridor start costs nothing
    return Result(
        instruction="", start=start, behaviors=behaviors, nodes=nodes, executable=True,
        failed_at=None, end_nodes=ends, confidence=1.0, log_prob=0.0, decoder=ROUTE_DECODER,
        warnings=warnings, poses=poses, route=route_ids, places=places,
        poses_note=None if poses is not None else NO_GEOMETRY, in_words=in_words,
        step_confidence=1.0, start_pose=located,
        alternatives=[_alternative(m, start, behaviors, 1.0, 0.0)], destination=how)


def _node_str(n) -> str:
    if isinstance(n, str):
        n = shown_token(n, limit=10**6)         # right-to-left or invisible: escaped
        return f"[{n}]" if " " in n else n      # a corridor position: C-1 nt O-4 K-0 N
    return "{" + "|".join(_node_str(x) for x in n) + "}"


@dataclass
class Prepared:
    """One validated request: tokens, the map and the start node."""
    instruction: str
    tokens: list[str]
    map: Map
    start: str
    warnings: list[str]
    known_words: frozenset = frozenset()   # distinct known tokens that are not function words
    start_pose: dict | None = None         # where the start came from a pose (maps.poses.locate)


def as_map(m) -> Map:
    """A Map, a path to a map file, or an inline map document (dict) -> Map."""
    if isinstance(m, Map):
        return m
    if isinstance(m, dict):
        return map_from_obj(m, source="<map>")
    if isinstance(m, (str, Path)):
        return load_map(m)
    raise NavplanError(f"a map must be a Map, a map file path or a map object, not "
                       f"{type(m).__name__}")


def instruction_tokens(instruction) -> list[str]:
    """The tokens of an instruction that is text and not empty, else a NavplanError: what
    every interface checks first (the CLI before it loads the model)."""
    if not isinstance(instruction, str):
        raise NavplanError("the instruction must be text")
    if len(instruction) > MAX_CHARS:
        raise NavplanError(f"the instruction is too long: {len(instruction):,} characters (at "
                           f"most {MAX_CHARS:,})")
    try:
        instruction.encode("utf-8")
    except UnicodeEncodeError as e:
        # Bytes that were not UTF-8 reach Python as lone surrogates (command-line
        # arguments, a surrogateescape stdin, a JSON "\udc80"): refuse them as --file does
        # rather than translate a replacement character.
        raise NavplanError(f"the instruction is not UTF-8 text (undecodable character at "
                           f"position {e.start + 1})") from None
    tokens = tokenize(instruction)
    if not tokens:
        raise NavplanError("the instruction is empty: nothing to translate")
    if len(tokens) > MAX_TOKENS:
        raise NavplanError(f"the instruction is too long: {len(tokens)} tokens (at most "
                           f"{MAX_TOKENS})")
    longest = max(tokens, key=len)
    if len(longest) > MAX_WORD_CHARS:
        raise NavplanError(f"a word of the instruction is too long: {len(longest):,} characters "
                           f"(at most {MAX_WORD_CHARS}): {shown_token(longest)}")
    return tokens


START_IN_CORRIDOR = ("the start is a corridor position, not a room: the model learned plans "
                     "that start in a room, so the first steps are less sure")


def resolve_start(m: Map, start, start_pose) -> tuple[str, dict | None]:
    """(the start node, the pose it came from as :func:`~navplan.maps.poses.locate` says it,
    or None): one of a node name and a pose, never both."""
    if start_pose is not None:
        if start not in (None, ""):
            raise NavplanError("give a start node or a start pose, not both")
        located = locate(m, start_pose)
        return located["node"], located
    if start is None or start == "":
        raise NavplanError("the start node is missing (give a start node, or a start pose "
                           "{x, y, yaw} on a layout map)")
    if not isinstance(start, str):
        raise NavplanError(f"the start node must be text, a node id such as O-0, not the "
                           f"{type(start).__name__} {shown_token(repr(start))}")
    return start, None


class Navigator:
    """A loaded model ready to translate. Thread-safe: decoding runs under a lock."""

    def __init__(self, model, ckpt: dict | None = None, path: str | None = None):
        self.model = model
        self.ckpt = ckpt or {}
        self.path = path
        self.vocabs = model.vocabs
        self._lock = threading.Lock()
        from .checkpoint import decode_settings
        # beam settings the checkpoint's own figures were measured with (chosen on dev)
        self.decoding = decode_settings(self.ckpt)
        # what confidence means and when to ask (fitted on dev by `navplan calibrate`)
        self.calibration = Calibration.of_checkpoint(self.ckpt)
        # Per map, kept across requests (maps recur; inline ones are new objects each time,
        # and the caches' byte budgets drop the old ones): its graph encoding and its index
        # tensors.
        self._graph_cache = IdentityCache(max_bytes=GRAPH_CACHE_BYTES)
        self._batch_cache = IdentityCache(max_bytes=BATCH_CACHE_BYTES)

    def fork(self) -> "Navigator":
        """Another Navigator on the same (read-only) model with its own caches and lock, so
        two threads can decode at once (the service's small- and large-request lanes)."""
        return Navigator(self.model, self.ckpt, self.path)

    @classmethod
    def load(cls, path: str | Path | None = None, threads: int | None = None,
             device: str | None = None) -> "Navigator":
        """Load a checkpoint (default: the bundled model) once, onto ``device`` (cpu, cuda,
        auto or cuda:N; default cpu, see navplan.devices). ``threads``: torch's thread count
        (navplan.devices.set_threads; None leaves it)."""
        from .checkpoint import load_checkpoint
        from .devices import resolve_device, set_threads
        set_threads(threads)
        target = resolve_device(device)   # before the load: a missing GPU is said first
        path = Path(path) if path else default_model_path()
        model, ckpt = load_checkpoint(path)
        return cls(model.to(target), ckpt, str(path))

    @property
    def device(self):
        from .devices import device_of
        return device_of(self.model)

    @property
    def info(self) -> dict:
        c = self.model.config
        return {"model": c.model, "hidden": c.hidden, "heads": c.heads if c.model == "multihead"
                else 1, "path": self.path, "graphs": self.ckpt.get("manifest", {}).get("graphs"),
                "epoch": self.ckpt.get("epoch"), "device": str(self.device),
                "decoding": self.decode_spec("beam").settings(),
                "calibration": self.calibration.summary()}

    def decode_spec(self, decoder=DEFAULT_DECODER, **settings):
        """The :class:`~navplan.decode.DecodeSpec` a request asks for: ``decoder`` with the
        beam ``settings`` it gives (None: not given) and, for the rest, the checkpoint's own
        (``decoding``). NavplanError for a bad value or a setting the decoder does not read."""
        from .decode import DecodeSpec
        return DecodeSpec.resolve(decoder, self.decoding, **settings)

    # ------------------------------------------------------------------ validation

    def prepare(self, instruction: str, map, start: str | None = None,
                start_pose: dict | None = None) -> Prepared:
        """Validate one request. The start is a node name, or ``start_pose`` {x, y, yaw}
        (metres and radians in the map frame of a layout map: the node the robot stands at or
        faces, :func:`navplan.maps.poses.locate`)."""
        tokens = instruction_tokens(instruction)
        # An instruction without one word the model knows (emoji, another language, only
        # digits and punctuation: "[1,2,3]") would still decode to a confident-looking plan
        # made from nothing: refuse it. Numbers say which door only beside a word.
        if not any(self.vocabs.knows(t) and t.isalpha() for t in tokens):
            listed = (" ".join(shown_token(t) for t in tokens[:8])
                      + (" ..." if len(tokens) > 8 else ""))
            raise NavplanError(f"no word of the instruction is known to the model (numbers and "
                               f"punctuation alone do not say where to go), so there is nothing "
                               f"to translate (tokens: {listed})")
        m = as_map(map)
        if not m.triplets:
            raise NavplanError(f"map {shown_token(str(m.name or '?'))} has no triplets: the model "
                               "cannot encode an empty map")
        start, located = resolve_start(m, start, start_pose)
        nodes = m.nodes
        if start not in nodes:
            # rooms first: on a layout map the corridor positions are long compound names
            named = [n for n in nodes if " " not in n] + [n for n in nodes if " " in n]
            # names as every message shows them: escaped where they would hide or reorder
            shown = ", ".join(shown_token(n) for n in named[:12]) + \
                (" ..." if len(named) > 12 else "")
            raise NavplanError(f"start node is not in map {shown_token(str(m.name or '?'))} "
                               f"(its nodes: {shown})", token=start)
        warnings = []
        # the encoder reads a node as its parts (C-1 nt O-4 N -> C-1, O-4, N)
        unknown = list(dict.fromkeys(p for n in nodes for p in node_parts(n)
                                     if p not in self.vocabs.nodes))
        if unknown and self.vocabs.alias_names:
            # read as free known ids of their kind (the names match by kind and number), so
            # only a name left without one is a cost
            aliases = node_aliases(nodes, self.vocabs.nodes, getattr(m.layout, "kinds", None))
            unknown = [p for p in unknown if p not in aliases]
        if unknown:
            warnings.append("node name(s) unknown to the model, treated as <unk>: "
                            + ", ".join(shown_token(t) for t in unknown[:10])
                            + (" ..." if len(unknown) > 10 else ""))
        # a room the instruction names that the map lacks: the plan cannot end there (halls and
        # corridors are often unnamed on a map, so only rooms are said)
        missing = [" ".join(tokens[x.start:x.end]) for x in name_index(m).mentions(tokens)
                   if not x.nodes and x.kind in ROOM_KINDS]
        if missing:
            warnings.append("the instruction names place(s) the map does not have: "
                            + ", ".join(shown_token(t) for t in dict.fromkeys(missing[:10])))
        unk_words = sorted({t for t in tokens if not self.vocabs.knows(t)})
        if unk_words:
            warnings.append("word(s) unknown to the model: "
                            + ", ".join(shown_token(t) for t in unk_words[:10])
                            + (" ..." if len(unk_words) > 10 else ""))
        if located is not None and located["how"] != "in room":
            warnings.append(START_IN_CORRIDOR)
        known = frozenset(t for t in tokens if self.vocabs.knows(t) and t.isalpha()
                          and t not in FUNCTION_WORDS)
        return Prepared(instruction, tokens, m, start, warnings, known, located)

    # ------------------------------------------------------------------ decoding

    def translate(self, instruction: str, map, start: str | None = None,
                  decoder=DEFAULT_DECODER, attention: bool = False, *,
                  start_pose: dict | None = None, alternatives: int = DEFAULT_ALTERNATIVES,
                  **settings) -> Result:
        """One instruction from ``start`` (a node) or ``start_pose`` ({x, y, yaw} on a layout
        map); ``alternatives``: how many plans the answer lists, the plan first."""
        return self.run([self.prepare(instruction, map, start, start_pose)], decoder,
                        attention, alternatives=alternatives, **settings)[0]

    def route(self, map, to: str, start: str | None = None, *,
              start_pose: dict | None = None) -> Result:
        """:func:`route`: the shortest executable plan to a named place (no model needed)."""
        return route(map, to, start, start_pose=start_pose)

    def translate_many(self, items: Sequence[tuple[str, Any, str]], decoder=DEFAULT_DECODER,
                       attention: bool = False, batch_size: int = 64, errors: str = "raise",
                       **settings) -> list:
        """Translate ``(instruction, map, start)`` triples as batches; maps given as paths or
        objects are loaded once each. ``decoder``: a name (``config.DECODERS``) or a
        :class:`~navplan.decode.DecodeSpec`; ``settings``: beam search's (``beam=3``,
        ``alpha=1.0``, ``require_room=True``); those not given are the checkpoint's.

        A bad item (not a triple, an unknown start, an empty instruction, a broken map file)
        is a NavplanError that names it (``item 3: ...``). ``errors="raise"`` (the default)
        raises the first one and translates nothing; ``errors="return"`` translates the other
        items and puts each bad item's NavplanError in its place of the returned list, as
        ``navplan translate --file`` reports a bad line and translates the rest."""
        if errors not in ("raise", "return"):
            raise NavplanError(f"errors must be 'raise' or 'return', not {errors!r}")
        if isinstance(items, (str, bytes, dict)) or not hasattr(items, "__iter__"):
            raise NavplanError("translate_many takes a list of (instruction, map, start) "
                               f"triples, not a {type(items).__name__}")
        loaded: dict = {}
        prepared, slots, out = [], [], []
        for i, item in enumerate(items):
            try:
                if isinstance(item, (str, bytes)) or not isinstance(item, Sequence) \
                        or len(item) != 3:
                    got = (f"a {type(item).__name__} of {len(item)}"
                           if isinstance(item, (tuple, list)) else f"a {type(item).__name__}")
                    raise NavplanError(f"expected an (instruction, map, start) triple, got {got}")
                instruction, m, start = item
                key = str(m) if isinstance(m, (str, Path)) else id(m)
                if key not in loaded:
                    try:
                        loaded[key] = as_map(m)
                    except NavplanError as e:
                        loaded[key] = e        # the same broken map fails each item that uses it
                if isinstance(loaded[key], NavplanError):
                    raise loaded[key]
                # a start is a node name, or a pose {x, y, yaw} on a layout map
                pose = start if isinstance(start, dict) else None
                prepared.append(self.prepare(instruction, loaded[key],
                                             None if pose else start, pose))
                slots.append(i)
                out.append(None)
            except NavplanError as e:
                where = NavplanError(f"item {i + 1}: {e.message}", file=e.file, line=e.line,
                                     token=e.token)
                if errors == "raise":
                    raise where from None
                out.append(where)
        for i, r in zip(slots, self.run(prepared, decoder, attention, batch_size=batch_size,
                                        **settings)):
            out[i] = r
        return out

    def run(self, prepared: Sequence[Prepared], decoder=DEFAULT_DECODER, attention: bool = False,
            batch_size: int = 64, attention_limit: int | None = None,
            alternatives: int = DEFAULT_ALTERNATIVES, **settings) -> list[Result]:
        """Decode prepared requests. ``attention_limit`` bounds the attention weights of one
        result (heads x triplets x words): past it only the triplets attended to most are kept
        (see :func:`attention_dict`). ``alternatives``: how many plans ``Result.alternatives``
        lists, the plan itself first (1 to :data:`MAX_ALTERNATIVES`)."""
        spec = self.decode_spec(decoder, **settings)   # an unknown decoder: NavplanError
        k = check_alternatives(alternatives)
        out: list[Result] = []
        for b in range(0, len(prepared), batch_size):
            out.extend(self._run_batch(prepared[b:b + batch_size], spec, attention,
                                       attention_limit, k))
        return out

    def _run_batch(self, prepared, spec, attention, attention_limit=None,
                   k: int = DEFAULT_ALTERNATIVES) -> list[Result]:
        import torch
        from .data.batch import make_batch
        from .decode import decode, encode, nbest
        from .decode.score import confidence, plan_step_log_probs
        batch = make_batch([(p.tokens, p.map, p.start, None) for p in prepared], self.vocabs,
                           self._batch_cache, device=self.device)
        with self._lock, torch.inference_mode():
            # encoded once: the decoder reads this memory, the answer its attention weights
            memory = encode(self.model, batch, self._graph_cache)
            plans = decode(self.model, batch, spec, memory=memory)
            scores = plan_step_log_probs(self.model, batch, plans, memory)
            # the candidates the confidence is read from: the same beam search whatever the
            # decoder (the checkpoint's beam settings, CANDIDATES wide), so the same plan gets
            # the same confidence from every decoder
            others = [[c for c in cs if c.behaviors != p.behaviors] for cs, p in
                      zip(nbest(self.model, batch, self.decode_spec("beam"), CANDIDATES,
                                memory=memory), plans)]
            other_scores = self._score_others(batch, plans, others, memory)
            weights = memory.fusion_weights.float().cpu() if attention else None
        results = []
        for i, (p, plan, steps) in enumerate(zip(prepared, plans, scores)):
            walk = p.map.walk(p.start, plan.behaviors)
            nodes = [sorted(f) if len(f) > 1 else next(iter(f)) for f in walk.frontiers]
            att = None
            if weights is not None:
                n_trip, n_words = len(p.map.triplets), len(p.tokens)
                att = attention_dict(weights[i, :, :n_trip, :n_words], p.tokens, p.map.triplets,
                                     attention_limit)
            poses, route, places = plan_poses(p.map, nodes)
            results.append(Result(
                instruction=p.instruction, start=p.start, behaviors=list(plan.behaviors),
                nodes=nodes, executable=walk.executable, failed_at=walk.failed_at,
                end_nodes=sorted(walk.end_nodes), confidence=confidence(steps),
                log_prob=float(sum(steps)), decoder=spec.name, tokens=list(p.tokens),
                warnings=p.warnings + plan_warnings(p, plan.behaviors, walk),
                guess=len(p.known_words) < MIN_KNOWN_WORDS, attention=att,
                poses=poses, route=route, places=places,
                poses_note=None if poses is not None else NO_GEOMETRY,
                in_words=plan_in_words(p.map, p.start, plan.behaviors),
                step_confidence=confidence(steps), start_pose=p.start_pose))
            self._add_alternatives(results[-1], p, others[i], other_scores[i], k)
        return results

    def _score_others(self, batch, plans, others, memory) -> list[list[float]]:
        """Each example's other candidates' total log-probabilities, read back as the chosen
        plan's are (one teacher-forced pass per rank, each on the batch's own encoding: one
        pass over a row per candidate saved 2 ms of a single translation's 16 but cost 1 ms of
        each batched one's 6.5, copying the encoding's rows)."""
        import torch
        from .decode.score import plan_step_log_probs
        out: list[list[float]] = [[] for _ in plans]
        for r in range(max(map(len, others), default=0)):
            ranked = [o[r] if r < len(o) else p for o, p in zip(others, plans)]
            with torch.inference_mode():
                steps = plan_step_log_probs(self.model, batch, ranked, memory)
            for i, o in enumerate(others):
                if r < len(o):
                    out[i].append(float(sum(steps[i])))
        return out

    def _add_alternatives(self, r: Result, p: Prepared, others, other_lps, k: int) -> None:
        """Fill ``r.confidence``, ``r.alternatives`` and ``r.clarify`` from its candidates."""
        probs = self.calibration.probabilities([r.log_prob] + other_lps)
        r.confidence = probs[0]
        ranked = sorted(zip(probs[1:], other_lps, others), key=lambda t: -t[0])
        alts = [_alternative(p.map, p.start, r.behaviors, probs[0], r.log_prob)]
        alts += [_alternative(p.map, p.start, o.behaviors, q, lp) for q, lp, o in ranked]
        r.alternatives = alts[:k]
        if len(alts) > 1 and alts[0]["probability"] - alts[1]["probability"] < \
                self.calibration.margin:
            r.clarify = clarify_question(p.map, p.start, r.behaviors, alts[1]["behaviors"])


# What the plan-doubt warnings read. Function words say nothing about the way; the words that
# say where a plan ends (a room is entered: "enter", "into", "door", "Office 9 is ...").
FUNCTION_WORDS = frozenset("the a an and of to then you your it is are on at in this that "
                           "will be there".split())
MIN_KNOWN_WORDS = 3         # distinct known words (not function words) below which we warn
ENDING_WORDS = frozenset("enter enters entering into in inside door doors doorway entrance "
                         "entry reach reached arrive arrived destination across is be".split())


def plan_warnings(p: Prepared, behaviors: list[str], walk) -> list[str]:
    """Why a plan that looks fine may go nowhere: too few words the model knows, an instruction
    that never says where to end, a plan that ends where it started."""
    out = []
    vocabs_known = p.known_words
    if len(vocabs_known) < MIN_KNOWN_WORDS:
        listed = ", ".join(shown_token(t) for t in sorted(vocabs_known)) or "none"
        out.append(f"only {len(vocabs_known)} word(s) of the instruction that say where to go "
                   f"are known to the model ({listed}): too few to plan from, so the plan is "
                   f"mostly a guess")
    if behaviors and not ENDING_WORDS & set(p.tokens):
        out.append("the instruction does not say where to end (no word such as enter, into, "
                   "door or is): the end is the model's guess")
    if behaviors and walk.executable and set(walk.end_nodes) == {p.start}:
        out.append(f"the plan ends where it started ({p.start}): it leaves and comes back")
    return out


def attention_dict(w, tokens, triplets, limit: int | None = None) -> dict:
    """(heads, triplets, words) weights -> the JSON-ready attention of a Result.

    With ``limit`` (weights in all), a map too big for it keeps only the triplets with the
    highest weight in any head, in map order, and says so (``truncated``, ``triplet_index``):
    a 5,000-triplet map would otherwise answer with megabytes of weights nobody reads."""
    import torch
    n_heads, n_trip, n_words = w.shape
    index = None
    if limit is not None and n_heads * n_trip * n_words > limit:
        keep = max(1, limit // max(1, n_heads * n_words))
        top = torch.topk(w.amax(dim=(0, 2)), keep).indices
        index = sorted(int(k) for k in top)
        w = w[:, index, :]
    shown = range(n_trip) if index is None else index
    return {"heads": torch.round(w.double(), decimals=5).tolist(), "words": list(tokens),
            "triplets": [f"{triplets[k].src} {triplets[k].behavior} {triplets[k].dst}"
                         for k in shown],
            "total_triplets": n_trip, "truncated": index is not None,
            **({"triplet_index": index} if index is not None else {})}
