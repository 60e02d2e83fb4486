"""One request to translate, checked before any model reads it: what an instruction may be on
every interface (:data:`MAX_CHARS`, :data:`MAX_TOKENS`, :data:`MAX_WORD_CHARS`,
:func:`instruction_tokens`), the map it is given (:func:`as_map`), where it starts (a node or a
pose, never both: :func:`resolve_start`, :func:`start_problem`), the validated request
(:class:`Prepared`) and what its words say about a plan made from it (:func:`plan_warnings`).

:meth:`navplan.api.Navigator.prepare` makes a :class:`Prepared` from these with the model's
vocabulary.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..core.domain import ACROSS, DOOR_ENTRIES
from ..core.errors import NavplanError
from ..data.names import name_index, node_places
from ..data.tokenize import shown as shown_token, tokenize
from ..maps.building import Building
from ..maps.closures import Closures
from ..maps.graph import Map
from ..maps.mapfile import building_from_obj, load_building, load_map, map_from_obj
from ..maps.poses import locate

# What one instruction may be, on every interface (the service's schema and the ROS node's
# message limit read these too). Each is checked before the work whose cost grows with it:
# characters before tokenizing, then tokens and word length before the model's vocabulary.
MAX_CHARS = 20_000          # characters of one instruction
MAX_TOKENS = 300            # its tokens (the longest instruction of the dataset has 263)
MAX_WORD_CHARS = 100        # characters of one of its words (no English word has 50)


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
    # the map's places the model reads as <unk> (said on an answer only where they matter:
    # unknown_names_warning)
    unknown_places: tuple = ()
    # the parts of the map the plan must avoid (maps.closures.parse_closures); None: none given
    closures: Closures | None = None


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


def as_map_or_building(m) -> Map | Building:
    """:func:`as_map`, or the :class:`~navplan.maps.building.Building` a map of several
    storeys is (what the answers across storeys read)."""
    if isinstance(m, (Map, Building)):
        return m
    if isinstance(m, dict):
        return building_from_obj(m, source="<map>")
    if isinstance(m, (str, Path)):
        return load_building(m)
    return as_map(m)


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


def start_problem(start, start_pose, spelled: dict[str, str] | None = None, *,
                  needed: bool = True) -> str | None:
    """Why a request's start is not one of a node and a pose, or None: both given, or (where
    ``needed``) neither; the one rule of every interface. ``spelled`` says how an interface
    writes the two (``start``, ``start_pose``: the CLI's ``--start NODE``); left out, in words."""
    say = {"start": "a start node", "start_pose": "a start pose", **(spelled or {})}
    given = start not in (None, ""), start_pose is not None
    if all(given):
        return f"give {say['start']} or {say['start_pose']}, not both"
    if needed and not any(given):
        return f"give {say['start']} or {say['start_pose']} (where the robot starts)"
    return None


def resolve_start(m: Map, start, start_pose) -> tuple[str, dict | None]:
    """(the start node, the pose it came from as :func:`~navplan.maps.poses.locate` says it,
    or None): one of a node name and a pose, never both."""
    if start_pose is not None:
        if (why := start_problem(start, start_pose, needed=False)) is not None:
            raise NavplanError(why)
        located = locate(m, start_pose)
        return located["node"], located
    if start is None or start == "":
        raise NavplanError("the start node is missing (give a start node, or a start pose "
                           "{x, y, yaw} on a layout map)")
    if not isinstance(start, str):
        raise NavplanError(f"the start node must be text, a node id such as O-0, not the "
                           f"{type(start).__name__} {shown_token(repr(start))}")
    return start, None


# What the plan-doubt warnings read. Function words say nothing about the way; the words that
# say where a plan ends (a room is entered: "enter", "into", "door", "Office 9 is ...").
FUNCTION_WORDS = frozenset("the a an and of to then you your it is are on at in this that "
                           "will be there".split())
MIN_KNOWN_WORDS = 3         # distinct known words (not function words) below which we warn
NO_ENDING_WORD = ("the instruction does not say where to end (no word such as enter, into, "
                  "door or is): the end is the model's guess")
ENDING_WORDS = frozenset("enter enters entering into in inside door doors doorway entrance "
                         "entry reach reached arrive arrived destination across is be".split())


UNKNOWN_NAMES = "node name(s) unknown to the model, treated as <unk>: "


def unknown_names_warning(p: Prepared, walk) -> list[str]:
    """The places the model reads as <unk> that this answer touches: on its plan's way (a
    node it passes is one or stands next to one), or named by its words ("the lab"). A map's
    <unk> room that the plan never nears costs the answer nothing, so it is not said there
    (`navplan map check` lists every one)."""
    if not p.unknown_places:
        return []
    near = {q for f in walk.frontiers for n in f for q in node_places(n)}
    near.update(q for x in name_index(p.map).mentions(p.tokens) for q in x.nodes)
    hit = [t for t in p.unknown_places if t in near]
    if not hit:
        return []
    return [UNKNOWN_NAMES + ", ".join(shown_token(t) for t in hit[:10])
            + (" ..." if len(hit) > 10 else "")
            + " (on the plan's way or named by the instruction)"]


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
        out.append(NO_ENDING_WORD)
    if behaviors and behaviors[-1] not in DOOR_ENTRIES and behaviors[-1] != ACROSS:
        # the routes decoder prefers any plan it weighed that enters a room
        # (navplan.decode.rerank), so here none did: a walk along a corridor, maybe to the
        # step limit, not a destination
        out.append("the plan does not end by entering a room (it stops in a corridor, where "
                   "no plan the model learnt ends): check it before acting on it")
    if behaviors and walk.executable and set(walk.end_nodes) == {p.start}:
        out.append(f"the plan ends where it started ({p.start}): it leaves and comes back")
    return out
