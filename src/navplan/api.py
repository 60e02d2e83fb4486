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
``route(floor, "kitchen", "O-0")`` plans to a named place without an instruction. Both take
``closed=["C-2@3-5", "O-4"]``, the parts of the building closed now
(:mod:`navplan.maps.closures`): every plan avoids them, and an answer whose words lead through
one says so.

``translate_many`` decodes many instructions as batches. Every bad input (an unknown start
node, an empty or overlong instruction, a map without triplets, a broken map file) raises
:class:`~navplan.core.errors.NavplanError` with a message that says what to fix; so does an
instruction that is not UTF-8 text or has no word the model knows (nothing to translate).
``translate_many(..., errors="return")`` instead puts each bad item's error in its place and
translates the others.
"""
from __future__ import annotations

import dataclasses
import threading
from pathlib import Path
from typing import Any, Sequence, cast

from .core.cache import BATCH_CACHE_BYTES, GRAPH_CACHE_BYTES, MAP_CHECKS_BYTES, IdentityCache
from .core.config import DEFAULT_DECODER, ROUTES
from .core.domain import ROOM_KINDS
from .core.errors import NavplanError
from .core.gcpause import loading_for_good
from .core.paths import BUNDLED_MODEL
from .data.names import name_index, node_places
from .data.tokenize import shown as shown_token
from .maps.building import Building
from .maps.closures import CLOSURE_HELP, Closures, parse_closures
from .maps.graph import map_node_aliases, node_name, node_parts
from .maps.poses import NO_GEOMETRY, plan_poses
from .maps.route import route_to, shortest_plan
from .routes.search import search_routes
from .translate.across_storeys import building_route, translate_across
from .translate.alternatives import (ALTERNATIVES, DEFAULT_ALTERNATIVES, MAX_ALTERNATIVES,
                                     alternative, check_alternatives, other_candidates, weigh,
                                     weigh_reranked)
from .translate.answer import ROUTE_DECODER, Result, answer_types, attention_dict, plan_json
from .translate.calibration import Calibration
from .translate.describe import plan_in_words
from .translate.request import (FUNCTION_WORDS, MAX_CHARS, MAX_TOKENS, MAX_WORD_CHARS,
                                MIN_KNOWN_WORDS, START_IN_CORRIDOR, UNKNOWN_NAMES, Prepared, as_map,
                                as_map_or_building, instruction_tokens, plan_warnings,
                                resolve_start, unknown_names_warning)

# What every app imports from here, a request's and an answer's pieces among them (their
# homes: navplan.translate.request, navplan.translate.answer, navplan.translate.alternatives).
__all__ = ["ALTERNATIVES", "CLOSURE_HELP", "DEFAULT_ALTERNATIVES", "MAX_ALTERNATIVES", "MAX_CHARS",
           "MAX_TOKENS", "MAX_WORD_CHARS", "BUNDLED_MODEL", "Navigator", "Prepared", "Result",
           "answer_types", "as_map", "attention_dict", "check_alternatives", "default_model_path",
           "instruction_tokens", "plan_json", "plan_warnings", "resolve_start", "route"]

# torch, and the modules that load it (checkpoint, devices, decode, data.batch), are imported
# where a model is loaded or run, so that every app can import this module cheaply.


def default_model_path() -> Path:
    if not BUNDLED_MODEL.is_file():
        raise NavplanError(f"no bundled model at {BUNDLED_MODEL}; pass --model CKPT (a "
                           "checkpoint written by `navplan train`)")
    return BUNDLED_MODEL


def route(map, to: str, start: str | None = None, *, start_pose: dict | None = None,
          closed=None) -> Result:
    """The shortest executable plan from ``start`` (or ``start_pose``) to the place ``to``
    (a room, a named place, a kind of room: :mod:`navplan.maps.route`), as an answer of the
    same shape as a translation's. Nothing is read from words, so ``confidence`` is 1 (the plan
    is certain to get there on this map), ``instruction`` is empty and ``decoder`` is
    ``"route"``; ``warnings`` say which room a kind of room was read as. ``closed``: closures
    the plan avoids (:mod:`navplan.maps.closures`); a warning names those the shortest plan
    without them would have gone through, and a NavplanError says where none gets there.
    On a building of several storeys, across them (:mod:`navplan.translate.across_storeys`)."""
    m = as_map_or_building(map)
    if isinstance(m, Building):     # several storeys: crossing by lifts and stairs
        return building_route(m, to, start, start_pose, closed)
    start, located = resolve_start(m, start, start_pose)
    closures = parse_closures(closed, m, start)
    if closures:
        behaviors, how, notes = route_around(closures, start, to)
    else:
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
        alternatives=[alternative(m, start, behaviors, 1.0, 0.0)], destination=how)



def route_around(closures: Closures, start: str, to: str) -> tuple[list[str], str, list[str]]:
    """:func:`~navplan.maps.route.route_to` on the map without the closed steps, with a note
    naming the closures the shortest plan would have gone through."""
    m = closures.map
    try:
        behaviors, how, notes = route_to(m, start, to, walk_on=closures.closed_map())
    except NavplanError as e:
        raise NavplanError(f"{e.message} with the closures ({closures.describe()})",
                           token=e.token) from None
    try:
        direct = route_to(m, start, to)[0]
    except NavplanError:
        direct = None
    hit = closures.crossed(start, direct) if direct is not None else []
    if hit:
        notes = notes + [f"the shortest way goes through {closures.describe(hit)}, which is "
                         f"closed: the plan goes around it"]
    return behaviors, how, notes


def closure_warning(closures: Closures, hit, goal: str | None, around: bool) -> str:
    """What an answer says where the words lead through closures: the plan goes around them
    (``around``), or no way around them reaches ``goal``."""
    said = closures.describe(hit)
    verb = "is" if len(hit) == 1 else "are"
    if around:
        return (f"the way the instruction describes goes through {said}, which {verb} "
                f"closed: the plan goes around it" + (f" to {goal}" if goal else ""))
    return (f"the way the instruction describes goes through {said}, which {verb} closed, "
            f"and no way around it reaches {goal or 'where the instruction leads'}: there is "
            f"no plan (the plan shown is the instruction's, not executable past the closure)")


def reading_warnings(reading: dict) -> list[str]:
    """What the route reader's account of a plan makes doubtful, in words."""
    out = []
    if reading.get("unread"):
        out.append("the route reader could not place these words: "
                   + ", ".join(repr(w) for w in reading["unread"]))
    if reading.get("broken") and reading.get("constraints"):
        out.append("the plan does not do all the words say (" + ", ".join(reading["broken"])
                   + "): check it")
    return out


class Navigator:
    """A loaded model ready to translate. Thread-safe: decoding runs under a lock."""

    def __init__(self, model, ckpt: dict | None = None, path: str | None = None):
        self.model = model
        self.ckpt = ckpt or {}
        self.path = path
        self.vocabs = model.vocabs
        self._lock = threading.Lock()
        from .translate.checkpoint import decode_settings    # checkpoint loads torch: not at import
        # beam settings the checkpoint's own figures were measured with (chosen on dev)
        self.decoding = decode_settings(self.ckpt)
        # what confidence means and when to ask (fitted on dev by `navplan calibrate`)
        self.calibration = Calibration.of_checkpoint(self.ckpt)
        # Per map, kept across requests (maps recur; inline ones are new objects each time,
        # and the caches' byte budgets drop the old ones): its graph encoding and its index
        # tensors.
        self._graph_cache = IdentityCache(max_bytes=GRAPH_CACHE_BYTES)
        self._batch_cache = IdentityCache(max_bytes=BATCH_CACHE_BYTES)
        # per map, the names of its nodes the model does not know (prepare's warnings)
        self._unknown_names = IdentityCache(max_bytes=MAP_CHECKS_BYTES)
        # the routes decoder's candidates and scores from one decode loop; False: the separate
        # passes it replaced (decode.routes_decode), which tests/test_answer_equivalence.py
        # compares it with
        self.one_pass = True

    def fork(self) -> "Navigator":
        """Another Navigator on the same (read-only) model with its own caches and lock, so
        two threads can decode at once (the service's small- and large-request lanes)."""
        return Navigator(self.model, self.ckpt, self.path)

    @classmethod
    def load(cls, path: str | Path | None = None, threads: int | None = None,
             device: str | None = None) -> "Navigator":
        """Load a checkpoint (default: the bundled model) once, onto ``device`` (cpu, cuda,
        auto or cuda:N; default cpu, see navplan.core.devices). ``threads``: torch's thread count
        (navplan.core.devices.set_threads; None leaves it)."""
        # torch's imports and the model's objects, without the collector walking them at
        # every collection meanwhile and after (navplan.core.gcpause: 0.4 s of a start, and a
        # half-second pause every few hundred answers)
        with loading_for_good():
            # checkpoint and devices load torch: only where a model is loaded
            from .translate.checkpoint import load_checkpoint
            from .core.devices import resolve_device, set_threads
            set_threads(threads)
            target = resolve_device(device)   # before the load: a missing GPU is said first
            path = Path(path) if path else default_model_path()
            model, ckpt = load_checkpoint(path)
            model = model.to(target)
        return cls(model, ckpt, str(path))

    @property
    def device(self):
        from .core.devices import device_of    # devices loads torch: only for a loaded model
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
        from .decode import DecodeSpec    # decode loads torch: only where a model decodes
        return DecodeSpec.resolve(decoder, self.decoding, **settings)

    # ------------------------------------------------------------------ validation

    def prepare(self, instruction: str, map, start: str | None = None,
                start_pose: dict | None = None, decoder=DEFAULT_DECODER,
                closed=None) -> Prepared:
        """Validate one request. The start is a node name, or ``start_pose`` {x, y, yaw}
        (metres and radians in the map frame of a layout map: the node the robot stands at or
        faces, :func:`navplan.maps.poses.locate`). ``decoder``: the one that will answer it
        (a name or a DecodeSpec), which decides what an instruction the model cannot read
        at all may still get. ``closed``: closure tokens (:data:`CLOSURE_HELP`) every plan
        must avoid."""
        tokens = instruction_tokens(instruction)
        # An instruction without one word the model knows (emoji, another language, only
        # digits and punctuation: "[1,2,3]") would still decode to a confident-looking plan
        # made from nothing: refuse it. Numbers say which door only beside a word. The routes
        # decoder still answers one that names a place of the map ("laundry, thx", "735
        # pls"): that is a route there, and the model's words are not needed.
        blind = not any(self.vocabs.knows(t) and t.isalpha() for t in tokens)
        routed = getattr(decoder, "name", decoder) == ROUTES
        if blind and not routed:
            raise self._unreadable(tokens)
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
        closures = parse_closures(closed, m, start)
        warnings = []
        unknown, unknown_places = self._unknown_names.get_or_make(m, self._names_unknown_in)
        if unknown:
            warnings.append(UNKNOWN_NAMES + ", ".join(shown_token(t) for t in unknown[:10])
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
        if blind:
            search = search_routes(" ".join(tokens), m, start, 1)
            if search is None or search.destination is None:
                raise self._unreadable(tokens)
            warnings.append("no word of the instruction is known to the model: the plan is "
                            "the route to the place it names")
        known = frozenset(t for t in tokens if self.vocabs.knows(t) and t.isalpha()
                          and t not in FUNCTION_WORDS)
        return Prepared(instruction, tokens, m, start, warnings, known, located,
                        unknown_places, closures or None)

    def _names_unknown_in(self, m) -> tuple[list[str], tuple[str, ...]]:
        """The parts of ``m``'s node names the model reads as <unk>: (those that are no
        place, which touch every plan; the places, which matter only where a plan goes by one
        or the words name it). The same for every request on the map: made once per map."""
        nodes = m.nodes
        # the encoder reads a node as its parts (C-1 nt O-4 N -> C-1, O-4, N)
        unknown = list(dict.fromkeys(p for n in nodes for p in node_parts(n)
                                     if p not in self.vocabs.nodes))
        if unknown and self.vocabs.alias_names:
            # read as free known ids of their kind (the names match by kind and number), so
            # only a name left without one is a cost
            aliases = map_node_aliases(m, self.vocabs.nodes)
            unknown = [p for p in unknown if p not in aliases]
        # A place the model reads as <unk> matters to an answer only where its plan goes by
        # it or its words name it (unknown_names_warning, after decoding); map check lists
        # every one. Other parts (a heading a coarse model never saw) touch every plan.
        places = {q for n in nodes for q in node_places(n) if not q.startswith("@")}  # no slot
        return ([t for t in unknown if t not in places],
                tuple(t for t in unknown if t in places))

    @staticmethod
    def _unreadable(tokens: list[str]) -> NavplanError:
        listed = (" ".join(shown_token(t) for t in tokens[:8])
                  + (" ..." if len(tokens) > 8 else ""))
        return NavplanError(f"no word of the instruction is known to the model (numbers and "
                            f"punctuation alone do not say where to go), so there is nothing "
                            f"to translate (tokens: {listed})")

    # ------------------------------------------------------------------ decoding

    def translate(self, instruction: str, map, start: str | None = None,
                  decoder=DEFAULT_DECODER, attention: bool = False, *,
                  start_pose: dict | None = None, alternatives: int = DEFAULT_ALTERNATIVES,
                  closed=None, **settings) -> Result:
        """One instruction from ``start`` (a node) or ``start_pose`` ({x, y, yaw} on a layout
        map); ``alternatives``: how many plans the answer lists, the plan first; ``closed``:
        closures every plan avoids (``["C-2@3-5", "O-4"]``, :mod:`navplan.maps.closures`).
        On a building of several storeys, each part of the words on its storey
        (:func:`navplan.translate.across_storeys.translate_across`)."""
        map = as_map_or_building(map)
        if isinstance(map, Building):   # several storeys: each part on its storey's map
            return translate_across(self, map, instruction, start, decoder=decoder,
                                    start_pose=start_pose, alternatives=alternatives,
                                    closed=closed, attention=attention, **settings)
        return self.run([self.prepare(instruction, map, start, start_pose, decoder, closed)],
                        decoder, attention, alternatives=alternatives, **settings)[0]

    def route(self, map, to: str, start: str | None = None, *,
              start_pose: dict | None = None, closed=None) -> Result:
        """:func:`route`: the shortest executable plan to a named place (no model needed)."""
        return route(map, to, start, start_pose=start_pose, closed=closed)

    def translate_many(self, items: Sequence[tuple[str, Any, str]], decoder=DEFAULT_DECODER,
                       attention: bool = False, batch_size: int = 64, errors: str = "raise",
                       closed=None, **settings) -> list:
        """Translate ``(instruction, map, start)`` triples as batches; maps given as paths or
        objects are loaded once each. ``decoder``: a name (``config.DECODERS``) or a
        :class:`~navplan.decode.DecodeSpec`; ``settings``: beam search's (``beam=3``,
        ``alpha=1.0``, ``require_room=True``); those not given are the checkpoint's.

        A bad item (not a triple, an unknown start, an empty instruction, a broken map file)
        is a NavplanError that names it (``item 3: ...``). ``errors="raise"`` (the default)
        raises the first one and translates nothing; ``errors="return"`` translates the other
        items and puts each bad item's NavplanError in its place of the returned list, as
        ``navplan translate --file`` reports a bad line and translates the rest. ``closed``:
        closures every item's plan avoids (each item's map reads them)."""
        if errors not in ("raise", "return"):
            raise NavplanError(f"errors must be 'raise' or 'return', not {errors!r}")
        if isinstance(items, (str, bytes, dict)) or not hasattr(items, "__iter__"):
            raise NavplanError("translate_many takes a list of (instruction, map, start) "
                               f"triples, not a {type(items).__name__}")
        loaded: dict = {}
        prepared: list[Prepared] = []
        slots: list[int] = []
        out: list[Result | NavplanError | None] = []    # None: a slot run() fills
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
                                             None if pose else start, pose, decoder, closed))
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
        if any(p.closures for p in prepared):
            self._around_closures(prepared, out, spec, attention, attention_limit, k,
                                  batch_size)
        return out

    def _around_closures(self, prepared, out, spec, attention, attention_limit, k,
                         batch_size) -> None:
        """Answers that avoid the requests' closures, in place. A plan the words lead to
        without closures that avoids them all is the answer as it was (its alternatives that
        run into one are dropped); one that runs into a closure is decoded again on the map
        without the closed steps (the mask and the route search avoid them), and that plan
        is the answer where it ends where the words led, else the shortest plan there that
        avoids them, else none: the answer says which closures were in the way."""
        blocked = []
        for i, (p, r) in enumerate(zip(prepared, out)):
            if not p.closures:
                continue
            if p.closures.crossed(p.start, r.behaviors):
                blocked.append(i)
            else:
                kept = [a for a in r.alternatives
                        if not p.closures.crossed(p.start, a["behaviors"])]
                if len(r.alternatives) > 1 and kept[1:2] != r.alternatives[1:2]:
                    r.clarify = None    # it asked about a plan through a closure
                r.alternatives = kept
        for b in range(0, len(blocked), batch_size):
            chunk = blocked[b:b + batch_size]
            again = self._run_batch([prepared[i] for i in chunk], spec, attention,
                                    attention_limit, k,
                                    [prepared[i].closures.closed_map() for i in chunk])
            for i, around in zip(chunk, again):
                out[i] = self._closed_answer(prepared[i], out[i], around)

    def _closed_answer(self, p: Prepared, words: Result, around: Result) -> Result:
        """The answer to ``p`` whose words' plan (``words``) runs into a closure, from the
        plan decoded on the map without the closed steps (``around``)."""
        closures = p.closures
        assert closures is not None         # (only answers on a map with closures come here)
        hit = closures.crossed(p.start, words.behaviors)
        goal = words.end if words.executable and words.end_room is not None else None
        if goal is None or around.end_nodes == [goal]:
            around.warnings.append(closure_warning(closures, hit, goal and node_name(goal),
                                                   True))
            return around
        detour = shortest_plan(closures.closed_map(), p.start, [goal])
        if detour is not None:
            return self._detour_answer(p, words, detour, closure_warning(
                closures, hit, node_name(goal), True))
        # no way around: the words' plan, walked on the closed map (it stops at the closure),
        # so that no interface takes it for an executable plan
        walk = closures.closed_map().walk(p.start, words.behaviors)
        nodes = [sorted(f) if len(f) > 1 else next(iter(f)) for f in walk.frontiers]
        poses, route_ids, places = plan_poses(p.map, nodes)
        words.nodes, words.executable, words.failed_at = nodes, False, walk.failed_at
        words.end_nodes, words.poses, words.route, words.places = [], poses, route_ids, places
        words.confidence, words.alternatives, words.clarify = 0.0, [], None
        words.warnings.append(closure_warning(closures, hit, node_name(goal), False))
        return words

    def _detour_answer(self, p: Prepared, words: Result, behaviors: list[str],
                       warning: str) -> Result:
        """The shortest plan around the closures to where the words led, as an answer: its
        score read back by the model; its confidence the words' answer's (how sure it is of
        where they lead), since the way there is the map's, not the words'."""
        # torch, and the modules that load it: only where a model is run
        import torch
        from .data.batch import make_batch
        from .decode import encode
        from .decode.plan import Plan
        from .decode.score import confidence, plan_step_log_probs
        batch = make_batch([p], self.vocabs, self._batch_cache, device=self.device)
        with self._lock, torch.inference_mode():
            memory = encode(self.model, batch, self._graph_cache)
            steps = plan_step_log_probs(self.model, batch, [Plan(list(behaviors))], memory)[0]
        log_prob = float(sum(steps))
        walk = p.map.walk(p.start, behaviors)
        nodes = [sorted(f) if len(f) > 1 else next(iter(f)) for f in walk.frontiers]
        poses, route_ids, places = plan_poses(p.map, nodes)
        return dataclasses.replace(
            words, behaviors=list(behaviors), nodes=nodes, executable=walk.executable,
            failed_at=walk.failed_at, end_nodes=sorted(walk.end_nodes), log_prob=log_prob,
            step_confidence=confidence(log_prob, len(steps)), poses=poses, route=route_ids,
            places=places, in_words=plan_in_words(p.map, p.start, behaviors),
            warnings=list(words.warnings) + [warning], clarify=None, reading=None,
            alternatives=[alternative(p.map, p.start, behaviors, words.confidence, log_prob)])

    def _run_batch(self, prepared, spec, attention, attention_limit=None,
                   k: int = DEFAULT_ALTERNATIVES, mask_maps=None) -> list[Result]:
        # torch, and the modules that load it: only where a model is run
        import torch
        from .data.batch import make_batch
        from .decode import decode, encode
        from .decode.score import confidence, plan_step_log_probs
        batch = make_batch(prepared, self.vocabs, self._batch_cache, device=self.device)
        if mask_maps is not None:
            # the maps without the closed steps: what the mask and the route search walk (the
            # encoder reads the map as built)
            batch.maps = list(mask_maps)
        with self._lock, torch.inference_mode():
            # encoded once: the decoder reads this memory, the answer its attention weights
            memory = encode(self.model, batch, self._graph_cache)
            plans = decode(self.model, batch, spec, memory=memory, one_pass=self.one_pass)
            # each plan's read-back score: the routes decoder's plans carry theirs (a candidate
            # read back, decode/rerank.py), the others are read back here
            if self.one_pass and all(p.read_back is not None for p in plans):
                # (every plan has its read-back score: the condition above)
                scores = [(cast(float, p.read_back), len(p.behaviors) + 1) for p in plans]
            else:
                scores = [(float(sum(st)), len(st))
                          for st in plan_step_log_probs(self.model, batch, plans, memory)]
            # the candidates the confidence is read from (navplan.translate.alternatives); the routes
            # decoder has weighed its own (each plan's reading lists them with their
            # probabilities), so only a plan without a reading needs a second search
            if all(p.reading is not None for p in plans):
                others: list[list] = [[] for _ in plans]
                other_scores: list[list] = [[] for _ in plans]
            else:
                others, other_scores = other_candidates(self.model, batch,
                                                        self.decode_spec("beam"), plans, memory)
            weights = memory.fusion_weights.float().cpu() if attention else None
        results = []
        for i, (p, plan, (log_prob, steps)) in enumerate(zip(prepared, plans, scores)):
            walk = p.map.walk(p.start, plan.behaviors)
            routed = plan.reading is not None and plan.reading.get("destination") is not None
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
                end_nodes=sorted(walk.end_nodes), confidence=confidence(log_prob, steps),
                log_prob=log_prob, decoder=spec.name, tokens=list(p.tokens),
                # a route to the place the words name is the route reader's, not the
                # model's guess: the model's doubts about its own words do not apply
                warnings=p.warnings + unknown_names_warning(p, walk)
                + ([] if routed else plan_warnings(p, plan.behaviors, walk)),
                guess=not routed and len(p.known_words) < MIN_KNOWN_WORDS, attention=att,
                poses=poses, route=route, places=places,
                poses_note=None if poses is not None else NO_GEOMETRY,
                in_words=plan_in_words(p.map, p.start, plan.behaviors),
                step_confidence=confidence(log_prob, steps), start_pose=p.start_pose,
                reading=plan.reading))
            if plan.reading is not None:
                results[-1].warnings += reading_warnings(plan.reading)
            r = results[-1]
            if plan.reading is not None:
                margin = plan.reading.pop("clarify_margin", None)   # (r.reading is plan.reading)
                r.confidence, r.alternatives, r.clarify = weigh_reranked(
                    self.calibration, p.map, p.start, plan.reading.pop("candidates"), k,
                    margin)
            else:
                r.confidence, r.alternatives, r.clarify = weigh(
                    self.calibration, p.map, p.start, r.behaviors, r.log_prob, others[i],
                    other_scores[i], k)
        return results
