"""The request every interface takes, declared once: each field's name, what it must be, its
limits and its description, and the requests made of them (:data:`TRANSLATE`, :data:`ROUTE`,
:data:`MESSAGE`).

Plain Python, no pydantic: the ROS node checks its JSON messages with :func:`field_problem`
and :func:`unknown_keys`, the CLI and the node say a missing or doubled start with
:func:`start_problem`; the HTTP service's bodies and the MCP tools' arguments are pydantic
models made from the same fields (:mod:`navplan.apps.request_models`). What no schema can say
(a start node the map lacks, a closure that names nothing, an instruction's tokens) is checked
by :meth:`navplan.api.Navigator.prepare`, the same on every interface.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from ..translate.alternatives import ALTERNATIVES as PLANS_LISTED, DEFAULT_ALTERNATIVES
from ..core.config import ALPHAS, BEAM_WIDTHS, DECODERS, DEFAULT_DECODER, Range
from ..data.tokenize import shown as shown_token
from ..core.domain import BEHAVIORS, KINDS
from ..maps.closures import CLOSURE_HELP, MAX_CLOSURES, MAX_TOKEN_CHARS
from ..maps.poses import pose_problem
from ..translate.request import MAX_CHARS, MAX_TOKENS, MAX_WORD_CHARS
from ..translate.request import start_problem as request_start_problem   # the rule's one home

NAME_CHARS = 200            # characters of a node's, a place's or a registered map's name


class Kind:
    """What a field's value is (RequestField.kind)."""
    TEXT, INTEGER, NUMBER, BOOLEAN, CHOICE = "text", "integer", "number", "boolean", "choice"
    POSE = "pose"               # {x, y, yaw}: maps.poses.pose_problem's rule
    MAP = "map"                 # a registered map's name or an inline map object
    MAP_NAME = "map name"       # a registered map's name only
    TOKENS = "tokens"           # a list of texts
    ANY = "any"                 # any JSON value (a message's id)


@dataclass(frozen=True)
class RequestField:
    """One field of a request. ``default`` is what leaving it out means (None: nothing, or the
    model's dev-chosen setting); ``max_length`` bounds a text's characters or a list's items,
    ``item_length`` the characters of each item of a list; ``expected`` is what a value must
    be, in words, for the plain checks' messages."""
    name: str
    kind: str
    description: str
    expected: str
    required: bool = False
    default: Any = None
    max_length: int | None = None
    item_length: int | None = None
    range: Range | None = None
    choices: tuple | None = None


def inline_map_schema() -> dict:
    """An inline map's JSON schema: what navplan.maps.mapfile accepts, as far as a schema can
    say it (that edges name declared nodes is the map checker's to say)."""
    word = {"type": "string", "minLength": 1, "pattern": r"^[^\s;()]+$"}
    node = {"anyOf": [word, {"type": "object", "required": ["id"],
                             "properties": {"id": word, "kind": {"enum": list(KINDS)}}}]}
    edge = {"type": "object", "required": ["from", "behavior", "to"],
            "properties": {"from": word, "to": word, "behavior": {"enum": list(BEHAVIORS)},
                           "landmarks": {"type": "array", "items": word}}}
    return {"type": "object", "title": "MapObject", "required": ["nodes", "edges"],
            "description": "an inline map: nodes {id, kind} (kind may be left out where the id's "
                           "prefix says it: O- office, C- corridor, ...) and edges {from, "
                           "behavior, to, landmarks?} between declared nodes",
            "properties": {"name": {"anyOf": [{"type": "string"}, {"type": "integer"}]},
                           "nodes": {"type": "array", "items": node, "minItems": 1},
                           "edges": {"type": "array", "items": edge, "minItems": 1}}}


INSTRUCTION = RequestField(
    "instruction", Kind.TEXT, required=True, max_length=MAX_CHARS, expected="the instruction text",
    description=f"the navigation instruction: at most {MAX_CHARS:,} characters, {MAX_TOKENS} "
                f"tokens, words of at most {MAX_WORD_CHARS} characters")
MAP = RequestField(
    "map", Kind.MAP, required=True, expected="a registered map name or an inline map object",
    description="a registered map name, or an inline map object {name, nodes: [{id, kind}], "
                "edges: [{from, behavior, to, landmarks?}]} (a layout map document {name, "
                "rooms, corridors, ...} is read too: what the page's POST /maps/check gives for "
                "a map with geometry)")
# the MCP tools take only the maps the server was started with: they never open what an
# agent names
REGISTERED_MAP = replace(
    MAP, kind=Kind.MAP_NAME, max_length=NAME_CHARS, expected="the name of a map of the server",
    description="the name of a map the server was started with (list_places lists its rooms)")
START = RequestField(
    "start", Kind.TEXT, max_length=NAME_CHARS, expected='a node name such as "O-0"',
    description="start node, e.g. O-1 (or give start_pose)")
START_POSE = RequestField(
    "start_pose", Kind.POSE, expected="an object {x, y, yaw}: metres and radians in the map frame",
    description="the robot's pose in the map frame of a layout map, instead of start: the "
                "start is the room or corridor slot it stands at or faces; on a building of "
                "several storeys {x, y, yaw, level}, in the frame of that storey")
TO = RequestField(
    "to", Kind.TEXT, required=True, max_length=NAME_CHARS,
    expected='a place to route to (a room, a named place, "kitchen")',
    description="where to go: a room (O-3), a named place (reception), 'office 3', or a kind "
                "of room (kitchen: the nearest)")
DECODER = RequestField(
    "decoder", Kind.CHOICE, default=DEFAULT_DECODER, choices=DECODERS,
    expected=f"one of {', '.join(DECODERS)}", description="the decoding strategy")
ALTERNATIVES = RequestField(
    "alternatives", Kind.INTEGER, range=PLANS_LISTED,
    expected=f"an integer from {PLANS_LISTED.lo} to {PLANS_LISTED.hi} (how many plans to list, "
             "the plan itself first)",
    description=f"how many plans the answer lists, the plan itself first (default "
                f"{DEFAULT_ALTERNATIVES})")
ATTENTION = RequestField(
    "attention", Kind.BOOLEAN, default=False, expected="true or false",
    description="include the fusion's attention weights")
# Beam search's settings (decoder "beam" only); left out, the model's dev-chosen ones.
BEAM = RequestField(
    "beam", Kind.INTEGER, range=BEAM_WIDTHS, expected=f"an integer {BEAM_WIDTHS}",
    description="beam width, hypotheses kept per example (beam decoder only; default: the "
                "model's dev-chosen width, GET /healthz model.decoding)")
ALPHA = RequestField(
    "alpha", Kind.NUMBER, range=ALPHAS, expected=f"a number {ALPHAS}",
    description="length normalisation: finished plans ranked by log p / len**alpha (beam "
                "decoder only; default: the model's dev-chosen alpha)")
REQUIRE_ROOM = RequestField(
    "require_room", Kind.BOOLEAN, expected="true or false",
    description="a plan may only end where the robot can be in a room (beam decoder only; "
                "default: the model's dev-chosen setting)")
CLOSED = RequestField(
    "closed", Kind.TOKENS, max_length=MAX_CLOSURES, item_length=MAX_TOKEN_CHARS,
    expected=f"a list of at most {MAX_CLOSURES} closure tokens",
    description=CLOSURE_HELP + " (a token that names nothing on the map is an error naming it)")
ID = RequestField("id", Kind.ANY, expected="any JSON value",
                  description="echoed back in the answer, to match it to its request")

# The requests: their fields in the order the interfaces list them.
TRANSLATE = (INSTRUCTION, MAP, START, START_POSE, ALTERNATIVES, DECODER, ATTENTION, BEAM,
             ALPHA, REQUIRE_ROOM, CLOSED)
ROUTE = (MAP, TO, START, START_POSE, CLOSED)
# a ROS ~/instruction message in JSON: the map and the decoder are the node's parameters, and
# "to" replaces "instruction" for a route
MESSAGE = (INSTRUCTION, TO, START, START_POSE, ALTERNATIVES, ID)


def names(fields) -> tuple[str, ...]:
    return tuple(f.name for f in fields)


def field_problem(field: RequestField, value) -> str | None:
    """Why ``value`` may not be ``field``'s, naming the field and the value, or None. Types
    are strict: no "yes" for true, no 1 for true, no "3" for 3."""
    if field.kind == Kind.POSE:
        return start_pose_problem(value)
    if field.kind == Kind.ANY:
        return None
    bad = f'"{field.name}" must be {field.expected}, not {shown_token(repr(value))}'
    number = not isinstance(value, bool) and isinstance(value, (int, float) if field.kind ==
                                                        Kind.NUMBER else int)
    ok = {Kind.TEXT: isinstance(value, str), Kind.MAP_NAME: isinstance(value, str),
          Kind.MAP: isinstance(value, (str, dict)), Kind.BOOLEAN: isinstance(value, bool),
          Kind.INTEGER: number, Kind.NUMBER: number,
          Kind.CHOICE: value in (field.choices or ()),
          Kind.TOKENS: isinstance(value, list) and all(isinstance(t, str) for t in value),
          }[field.kind]
    if not ok or (field.range is not None and field.range.problem(value)):
        return bad
    if field.max_length is not None and isinstance(value, (str, list)) and \
            len(value) > field.max_length:
        unit = "items" if isinstance(value, list) else "characters"
        return f'"{field.name}" is too long: {len(value):,} {unit} (at most {field.max_length:,})'
    if field.item_length is not None and any(len(t) > field.item_length for t in value):
        return f'"{field.name}": a token is over {field.item_length} characters'
    return None


def start_pose_problem(pose) -> str | None:
    """Why ``pose`` is not a start pose {x, y, yaw} with an optional ``level`` (a whole
    number: its storey, on a building), or None. Whether the map wants a level is the API's
    to say (a map of one storey refuses one, a building needs one)."""
    if isinstance(pose, dict) and "level" in pose:
        level = pose["level"]
        if isinstance(level, bool) or not isinstance(level, int):
            return f"start pose level must be a whole number (a storey), not {level!r}"
        pose = {k: v for k, v in pose.items() if k != "level"}
    return pose_problem(pose)


def unknown_keys(obj: dict, fields) -> str | None:
    """Why ``obj`` has keys no field of ``fields`` has, naming them, or None."""
    unknown = sorted(set(obj) - set(names(fields)), key=str)
    if not unknown:
        return None
    return (f"unknown key(s) {', '.join(map(repr, unknown))} (expected "
            f"{', '.join(names(fields))})")


def start_problem(start, start_pose, spelled: dict[str, str] | None = None, *,
                  needed: bool = True) -> str | None:
    """The start's rule (navplan.translate.request.start_problem, which the Navigator holds to as well)
    with the fields spelled as the JSON keys, or as ``spelled`` says (the CLI's flags)."""
    keys = {START.name: f'"{START.name}"', START_POSE.name: f'"{START_POSE.name}"'}
    return request_start_problem(start, start_pose, spelled or keys, needed=needed)
