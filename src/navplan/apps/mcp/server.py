"""navplan for LLM agents: a Model Context Protocol server (the official ``mcp`` SDK) with a
few narrow, typed tools over the same :class:`~navplan.api.Navigator` every interface calls.

    translate      instruction, map, start or start_pose, closed -> the answer of POST /translate
    route          map, to, start or start_pose, closed   -> the same answer, without words
    describe_plan  map, start, behaviors                  -> the plan in words, and where it ends
    list_places    map                                    -> its rooms and named places, poses
    check_map      text, format                           -> `navplan map check`'s problems

``map`` is always the name of a map the server was started with (``navplan mcp --map
NAME=FILE``; the tools never open a path an agent names). Every bad input is a tool error
(``isError: true``) whose text is the one line the CLI, the service and the ROS node say for
it; arguments of the wrong type are the SDK's own validation error; nothing ever answers with
a traceback. Over stdio (``navplan mcp``); :func:`build_server` gives the server for the SDK's
in-process client (the tests).
"""
from __future__ import annotations

import io
import json
import sys
from typing import Annotated, Literal, Union

import anyio
from mcp.server import MCPServer
from mcp.server.mcpserver.exceptions import ToolError
from mcp.server.stdio import stdio_server
from mcp.shared.message import SessionMessage
from mcp.types import INVALID_REQUEST, PARSE_ERROR, ErrorData, JSONRPCError
from pydantic import BaseModel, ConfigDict, Field, create_model

from ..request_models import field_type
from ..request_schema import (ALTERNATIVES, CLOSED, DECODER, INSTRUCTION, NAME_CHARS,
                              REGISTERED_MAP, START, START_POSE, TO)
from ... import __version__
from ...api import (DEFAULT_ALTERNATIVES, MAX_TOKENS, Navigator, answer_types, as_map_or_building,
                    plan_json)
from ...core.config import DEFAULT_DECODER
from ...core.domain import BEHAVIORS, LINK_KINDS
from ...core.errors import NavplanError
from ...maps.building import Building
from ...maps.graph import natural_key, node_name
from ...maps.mapfile import FORMATS, check_text
from ...maps.poses import geometry_of
from ...maps.route import named_places, room_kinds
from ...translate.across_storeys import plan_answer
from ...translate.answer import ROUTE_DECODER
from ...translate.describe import plan_in_words

MAX_MAP_TEXT = 1_000_000        # characters of a map document check_map reads


# The answer's schema: one key per key of plan_json's answer (api.answer_types), so the tool
# answers what `translate --json`, POST /translate and ~/plan answer. The nested values keep
# the API's plain types here (the HTTP service's OpenAPI schema spells them out).
# (fields given at run time: pydantic's overloads of create_model cannot see them)
Answer = create_model("Answer", __config__=ConfigDict(extra="forbid"),  # type: ignore[call-overload]
                      **{name: (tp, Field(..., description=doc))
                         for name, (tp, doc) in answer_types().items()})


class Problem(BaseModel):
    severity: Literal["error", "warning"]
    message: str
    path: str = Field(..., description="the JSON path in the document")
    line: int | None
    token: str | None


class CheckAnswer(BaseModel):
    errors: int
    warnings: int
    problems: list[Problem]


class Room(BaseModel):
    id: str
    kind: str
    x: float | None = Field(..., description="its pose in the map frame (layout maps), metres")
    y: float | None
    yaw: float | None


class Place(BaseModel):
    name: str
    target: str = Field(..., description="its room, or CORRIDOR@SLOT")
    x: float | None
    y: float | None
    yaw: float | None


class PlacesAnswer(BaseModel):
    map: str
    geometry: bool = Field(..., description="whether the map has poses (a layout map)")
    rooms: list[Room]
    places: list[Place]


class PlanWords(BaseModel):
    in_words: str
    executable: bool
    failed_at: int | None = Field(..., description="the first behavior that cannot be done")
    end_nodes: list[str]
    end_room: str | None


# The tools' arguments: the request every interface takes (navplan.apps.request_schema). Made
# at run time from the schema, so mypy cannot read them as types: the tools' signatures silence
# its valid-type error.
MapName = field_type(REGISTERED_MAP)
StartNode = field_type(START)
StartPoseArg = field_type(START_POSE)
Closed = field_type(CLOSED)
Instruction = field_type(INSTRUCTION, "the person's instruction")
Decoder = field_type(DECODER)
Alternatives = field_type(ALTERNATIVES)
To = field_type(TO)
# a behavior, or on a building a link step KIND:LEVEL (lift:1: ride the lift to level 1)
Behavior = Union[Literal[BEHAVIORS],  # type: ignore[valid-type]
                 Annotated[str, Field(pattern=rf"^({'|'.join(LINK_KINDS)}):-?[0-9]{{1,3}}$")]]
Level = Annotated[int | None, Field(description="on a building of several storeys: the storey "
                                                "(its level); left out on a map of one storey")]


def build_server(navigator: Navigator, maps: dict) -> MCPServer:
    """The server around a loaded model and named maps (Map objects or map file paths)."""
    maps = {name: as_map_or_building(m) for name, m in maps.items()}
    server = MCPServer("navplan", version=__version__, log_level="WARNING", instructions=(
        "Translate a person's navigation instruction into a robot's plan on a known map: "
        "call list_places to see a map's rooms, translate for an instruction (ask the person "
        "the answer's clarify question when it has one), route to go to a named place, "
        "describe_plan to say a plan in words."))

    def the_map(name: str):
        if name not in maps:
            raise ToolError(f"no map named {name!r} (this server has: "
                            f"{', '.join(sorted(maps)) or 'none'})")
        return maps[name]

    add_plan_tools(server, navigator, the_map)
    add_map_tools(server, navigator, the_map)
    return server


def pose_of(start_pose) -> dict | None:
    """A start pose argument as the API takes it: {x, y, yaw}, with its level where given."""
    return start_pose.model_dump(exclude_none=True) if start_pose is not None else None


def add_plan_tools(server: MCPServer, navigator: Navigator, the_map) -> None:
    """translate, route and describe_plan: a plan for a request, and a plan in words;
    ``the_map(name)``: the registered map of that name, else a ToolError."""

    def answer_of(name, result) -> dict:
        return plan_json(name, result)

    @server.tool(description="Translate a navigation instruction into a plan of behaviors on a "
                             "map, from a start node or a start pose. The answer holds the plan, "
                             "its calibrated confidence (the chance it is exactly right), the "
                             "alternatives, a clarify question where the best two are close, "
                             "and on layout maps the poses to send a robot.")
    def translate(instruction: Instruction, map: MapName, start: StartNode = None,  # type: ignore[valid-type]
                  start_pose: StartPoseArg = None, decoder: Decoder = DEFAULT_DECODER,  # type: ignore[valid-type]
                  alternatives: Alternatives = None, closed: Closed = None) -> Answer:  # type: ignore[valid-type]
        m = the_map(map)
        try:
            r = navigator.translate(instruction, m, start, decoder,
                                    start_pose=pose_of(start_pose),
                                    alternatives=alternatives or DEFAULT_ALTERNATIVES,
                                    closed=closed)
        except NavplanError as e:
            raise ToolError(str(e)) from None
        return Answer(**answer_of(map, r))

    @server.tool(description="The shortest executable plan from a start to a place, without an "
                             "instruction: a room (O-3), a named place of the map (reception), "
                             "'office 3', or a kind of room (kitchen: the nearest).")
    def route(map: MapName, to: To, start: StartNode = None, start_pose: StartPoseArg = None,  # type: ignore[valid-type]
              closed: Closed = None) -> Answer:  # type: ignore[valid-type]
        m = the_map(map)
        try:
            r = navigator.route(m, to, start,
                                start_pose=pose_of(start_pose),
                                closed=closed)
        except NavplanError as e:
            raise ToolError(str(e)) from None
        return Answer(**answer_of(map, r))

    @server.tool(description="A plan in words (for a person to check), whether it can be done on "
                             "the map and where it ends. On a building of several storeys the "
                             "plan may hold link steps (lift:1); level: the start's storey where "
                             "the start is a lift or stairs.")
    def describe_plan(map: MapName, start: Annotated[str, Field(max_length=NAME_CHARS)],  # type: ignore[valid-type]
                      behaviors: Annotated[list[Behavior], Field(max_length=MAX_TOKENS)],
                      level: Level = None) -> PlanWords:
        m = the_map(map)
        if isinstance(m, Building):
            return building_plan_words(m, start, list(behaviors), level)
        if level is not None:
            raise ToolError(f"map {m.name or map} has one storey: leave level out")
        if start not in m.nodes:
            raise ToolError(str(NavplanError(f"start node is not in map {m.name or map}",
                                             token=start)))
        walk = m.walk(start, list(behaviors))
        ends = sorted(walk.end_nodes)
        return PlanWords(in_words=plan_in_words(m, start, list(behaviors)),
                         executable=walk.executable, failed_at=walk.failed_at, end_nodes=ends,
                         end_room=node_name(ends[0]) if len(ends) == 1 else None)


def building_plan_words(b: Building, start: str, steps: list[str], level: int | None
                        ) -> PlanWords:
    """describe_plan on a building: the plan walked across storeys; in words as far as it
    can be walked."""
    try:
        if level is not None and level not in b.storeys:
            raise NavplanError(f"building {b.name or '?'} has no level {level} (its storeys: "
                               f"{b.describe_storeys()})")
        walk = b.walk(start, steps, level)
        walked = steps if walk.executable else steps[:walk.failed_at]
        said = plan_answer(b, start, walked, instruction="", decoder=ROUTE_DECODER,
                           confidence=1.0, warnings=[], level=level)
    except NavplanError as e:
        raise ToolError(str(e)) from None
    ends = walk.end_nodes
    return PlanWords(in_words=said.in_words, executable=walk.executable,
                     failed_at=walk.failed_at, end_nodes=ends,
                     end_room=node_name(ends[0]) if len(ends) == 1 else None)


def add_map_tools(server: MCPServer, navigator: Navigator, the_map) -> None:
    """list_places and check_map: what a map holds, and what is wrong with a map document."""

    @server.tool(description="A map's rooms (with kind and, on a layout map, pose) and its named "
                             "places: what a person may name as a destination. On a building "
                             "of several storeys, one storey's (level), poses in its frame.")
    def list_places(map: MapName, level: Level = None) -> PlacesAnswer:  # type: ignore[valid-type]
        m = storey_of(the_map(map), map, level)
        geo = geometry_of(m)
        rooms = []
        for r, kind in sorted(room_kinds(m).items(), key=lambda kv: natural_key(kv[0])):
            pose = geo.pose(r) if geo is not None else None
            p = pose.to_dict() if pose is not None else {}
            rooms.append(Room(id=r, kind=kind, x=p.get("x"), y=p.get("y"), yaw=p.get("yaw")))
        poses = geo.places() if geo is not None else {}
        places = [Place(name=n, target=t, x=poses.get(n, {}).get("x"),
                        y=poses.get(n, {}).get("y"), yaw=poses.get(n, {}).get("yaw"))
                  for n, t in named_places(m).items()]
        return PlacesAnswer(map=map, geometry=geo is not None, rooms=rooms, places=places)

    @server.tool(description="Check a map document before using it: every error and warning of "
                             "`navplan map check`, with its line and JSON path.")
    def check_map(text: Annotated[str, Field(max_length=MAX_MAP_TEXT,
                                             description="the map file's content")],
                  format: Literal[tuple(FORMATS)] = "yaml"  # type: ignore[valid-type]
                  ) -> CheckAnswer:
        filename = "map" + FORMATS[format].suffixes[0]
        try:
            _, problems = check_text(text, filename, navigator.vocabs)
        except NavplanError as e:
            raise ToolError(str(e)) from None
        errors = sum(p.severity == "error" for p in problems)
        return CheckAnswer(errors=errors, warnings=len(problems) - errors,
                           problems=[Problem(severity=p.severity, message=p.message,
                                             path=p.path or "", line=p.line, token=p.token)
                                     for p in problems])



def storey_of(m, name: str, level: int | None):
    """The map of one storey the map tools read: ``m`` itself, or a building's storey
    ``level`` (a ToolError where it is missing, or given for a map of one storey)."""
    if not isinstance(m, Building):
        if level is not None:
            raise ToolError(f"map {name} has one storey: leave level out")
        return m
    if level not in m.storeys:
        raise ToolError(f"map {name} is a building of {len(m.storeys)} storeys: give level, one "
                        f"of {m.describe_storeys()}")
    return m.storeys[level].map


def jsonrpc_problem(line: str) -> tuple[int, str] | None:
    """The JSON-RPC error a line of standard input gets before the SDK sees it, or None to
    pass it on. The SDK answers a malformed request that has an id, but drops a line that is
    not JSON at all and a batch (an array), so a client would wait forever; JSON-RPC asks for
    -32700 (parse error) and -32600 (invalid request) with ``id: null``."""
    if not line.strip():
        return None                        # a blank line is no message
    try:
        obj = json.loads(line)
    except json.JSONDecodeError:
        return PARSE_ERROR, "Parse error: the line is not JSON"
    except (ValueError, RecursionError):
        return None                        # past Python's number or nesting limits: the SDK's
    if isinstance(obj, list):
        return INVALID_REQUEST, "Invalid request: batches (JSON arrays) are not supported"
    if not isinstance(obj, dict):
        return INVALID_REQUEST, "Invalid request: a message is a JSON object"
    return None


class CheckedLines:
    """Standard input's lines for the SDK's stdio transport, each malformed one answered on
    its write stream (given once the transport is up) instead of passed on."""

    def __init__(self, lines):
        self.lines = lines
        self.write_stream = None
        self.ready = anyio.Event()

    def __aiter__(self):
        return self._checked()

    async def _checked(self):
        await self.ready.wait()
        async for line in self.lines:
            problem = jsonrpc_problem(line)
            if problem is None:
                yield line
                continue
            code, message = problem
            print(f"navplan mcp: {message}", file=sys.stderr, flush=True)
            await self.write_stream.send(SessionMessage(JSONRPCError(
                jsonrpc="2.0", id=None, error=ErrorData(code=code, message=message))))


async def serve_streams(server: MCPServer, lines) -> None:
    """Serve ``server`` over the SDK's stdio transport, reading ``lines`` (an async iterable
    of text lines) through :class:`CheckedLines`; standard output is the SDK's own."""
    checked = CheckedLines(lines)
    # (CheckedLines reads as the SDK's AsyncFile does: the lines it iterates)
    async with stdio_server(stdin=checked) as (  # type: ignore[arg-type]
            read_stream, write_stream):
        checked.write_stream = write_stream
        checked.ready.set()
        low = server._lowlevel_server
        await low.run(read_stream, write_stream, low.create_initialization_options())


def serve_stdio(model: str | None, maps: dict, threads: int | None = 1,
                device: str | None = None) -> int:
    """Load the model once, then serve the tools on standard input and output until it
    closes. Standard output belongs to the protocol: every word of ours goes to stderr."""
    navigator = Navigator.load(model, threads=threads, device=device)
    server = build_server(navigator, maps)
    print(f"navplan mcp: ready on stdio (model {navigator.path}; maps {', '.join(maps)})",
          file=sys.stderr, flush=True)
    run_stdio(server)
    return 0


def run_stdio(server: MCPServer) -> None:
    """Serve until standard input closes (its bytes read as UTF-8, undecodable ones
    replaced, so a binary line is a parse error, not a crash)."""
    raw = getattr(sys.stdin, "buffer", None)
    text = io.TextIOWrapper(raw, encoding="utf-8", errors="replace") if raw else sys.stdin
    anyio.run(serve_streams, server, anyio.wrap_file(text))
