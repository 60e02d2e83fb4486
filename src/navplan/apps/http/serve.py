"""The HTTP service: ``create_app(navigator, maps)`` builds a FastAPI app around a loaded model.

    POST /translate  {"instruction": "...", "map": "<registered name>" | {map object}, "start":
                      "O-1" (or "start_pose": {x, y, yaw} on a layout map), "decoder":
                      "masked", "attention": false, "alternatives": 3, and for beam search
                      optionally "beam": 3, "alpha": 1.0, "require_room": false (left out:
                      the model's dev-chosen settings, GET /healthz model.decoding), "closed":
                      ["C-2@3-5", "O-4"] (closures every plan avoids)}
                      ->  the plan as JSON
    POST /route      {"map": ..., "to": "kitchen", "start": "O-1" | "start_pose": {...},
                      "closed": [...]} -> the shortest executable plan there, as /translate
                      answers (no model runs)
    GET  /healthz    liveness and what model is loaded
    GET  /maps       the registered map names
    GET  /           a web page over these (navplan.apps.http.webui: the page and the JSON it reads)
    /openapi.json, /docs

The model is loaded once, before the app is built. Requests that arrive together are decoded
together: a single worker task drains the queue into batches of up to ``max_batch`` examples
and runs each batch in a thread, so the event loop keeps accepting requests while torch works
and 200 concurrent clients cost a handful of forward passes, not 200.

Errors, each a JSON body ``{"detail": "<one line>"}`` (422s from validation add ``errors``:
``[{loc, msg, type}]``), all documented in the OpenAPI schema: a body that cannot be parsed at
all (not JSON, empty, nested past the parser) -> 400; an unknown registered map name -> 404; a body over
``max_body`` bytes -> 413; a body not all in within ``body_timeout_s`` -> 408 (and a Host
header that is not one of ``allowed_hosts`` -> 400); a body that breaks the schema, or a
:class:`~navplan.errors.NavplanError` (unknown start node, an instruction with no word the
model knows, a map whose edges name undeclared nodes: what no JSON schema can say) -> 422
(types are strict: no "yes" for true); a request in flight when the server is told to stop
(SIGTERM, SIGINT) -> 503, so that the server stops at once instead of waiting on it; a request
on a big inline map past the large lane's budget (``large_timeout_s``) -> 504.

Big maps: the attention part of an answer is bounded (``max_attention`` weights; the triplets
the heads attend to most are kept, and the answer says so), and requests on maps of more than
``large_triplets`` triplets are decoded in a lane of their own, so they never hold up the batches
of small requests: a registered one in a thread of its own, an inline one (read, checked and
decoded) in a process of its own (lane_worker.py), so that its seconds of Python do not hold
this process's interpreter lock (POST /route reads a big inline map there too). Smaller
inline maps are checked off the event loop.
"""
from __future__ import annotations

import asyncio
import json
import signal
import threading
from contextlib import asynccontextmanager
from typing import Annotated, Any, Literal, Union

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from fastapi.routing import APIRoute
from fastapi_offline import FastAPIOffline
from pydantic import BaseModel, ConfigDict, Field, WithJsonSchema, create_model

from ... import __version__
from ...api import (ALTERNATIVES, DEFAULT_ALTERNATIVES, MAX_ALTERNATIVES, MAX_CHARS,
                    MAX_TOKENS, MAX_WORD_CHARS, answer_types, as_map, instruction_tokens,
                    plan_json, route)
from ...config import DECODERS, DEFAULT_DECODER
from ...decode.dispatch import ALPHAS, BEAM_WIDTHS
from ...domain import BEHAVIORS, KINDS
from ...errors import NavplanError
from ...maps.closures import CLOSURE_HELP, MAX_CLOSURES, MAX_TOKEN_CHARS
from ...maps.mapfile import map_from_obj
from .check_worker import CHECK_BUDGET_S, MapChecker
from .guard import HostCheck
from .lane_worker import LARGE_TIMEOUT_S, LaneBudgetExceeded, LaneProcess
from .webui import add_web_routes

MAX_BODY = 1_000_000
MAX_ATTENTION = 50_000     # attention weights in one answer (~0.4 MB of JSON)
LARGE_TRIPLETS = 400       # maps above this are decoded in the large-request lane


def _map_schema() -> dict:
    """The inline map's JSON schema: what navplan.maps.mapfile accepts, as far as a schema can
    say it (that edges name declared nodes is checked by the server: 422)."""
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


# The runtime type stays a plain object so that navplan's own map checker gives the error
# messages (with JSON paths); the schema above documents the same shape.
InlineMap = Annotated[dict[str, Any], WithJsonSchema(_map_schema())]


class StartPose(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)
    x: float = Field(..., allow_inf_nan=False, description="metres, map frame")
    y: float = Field(..., allow_inf_nan=False, description="metres, map frame")
    yaw: float = Field(..., allow_inf_nan=False, description="radians, counter-clockwise "
                                                            "from +x")


# The closures of a request: tokens checked against its map by navplan.maps.closures (a token
# that names nothing there is a 422 naming it).
Closed = Annotated[list[Annotated[str, Field(max_length=MAX_TOKEN_CHARS)]] | None,
                   Field(max_length=MAX_CLOSURES)]


class RouteRequest(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)
    map: Union[str, InlineMap] = Field(..., description="a registered map name, or an inline "
                                                        "map object (as for /translate)")
    to: str = Field(..., max_length=200, description=(
        "where to go: a room (O-3), a named place (reception), 'office 3', or a kind of room "
        "(kitchen: the nearest)"))
    start: str | None = Field(None, max_length=200, description="start node (or start_pose)")
    start_pose: StartPose | None = Field(None, description="the robot's pose instead of start")
    closed: Closed = Field(None, description=CLOSURE_HELP + " (a bad token: 422 naming it)")


class TranslateRequest(BaseModel):
    # strict: "attention": "yes", 1 or "true" is a 422, not a guess that it means true
    model_config = ConfigDict(extra="forbid", strict=True)
    instruction: str = Field(..., max_length=MAX_CHARS, description=(
        f"the navigation instruction: at most {MAX_CHARS:,} characters, {MAX_TOKENS} tokens, "
        f"words of at most {MAX_WORD_CHARS} characters"))
    map: Union[str, InlineMap] = Field(
        ..., description="a registered map name, or an inline map object "
                         "{name, nodes: [{id, kind}], edges: [{from, behavior, to, landmarks?}]}"
                         " (a layout map document {name, rooms, corridors, ...} is read too: "
                         "what the page's POST /maps/check gives for a map with geometry)")
    start: str | None = Field(None, max_length=200, description=(
        "start node, e.g. O-1 (or give start_pose)"))
    start_pose: StartPose | None = Field(None, description=(
        "the robot's pose in the map frame of a layout map, instead of start: the start is "
        "the room or corridor slot it stands at or faces"))
    alternatives: int | None = Field(None, ge=ALTERNATIVES.lo, le=ALTERNATIVES.hi, description=(
        f"how many plans the answer lists, the plan itself first (default "
        f"{DEFAULT_ALTERNATIVES})"))
    decoder: Literal[DECODERS] = DEFAULT_DECODER  # type: ignore[valid-type]
    attention: bool = Field(False, description="include the fusion's attention weights")
    # Beam search's settings (decoder "beam" only); left out, the model's dev-chosen ones.
    beam: int | None = Field(None, ge=BEAM_WIDTHS.lo, le=BEAM_WIDTHS.hi, description=(
        "beam width, hypotheses kept per example (beam decoder only; default: the model's "
        "dev-chosen width, GET /healthz model.decoding)"))
    alpha: float | None = Field(None, ge=ALPHAS.lo, le=ALPHAS.hi, allow_inf_nan=False,
                                description=(
        "length normalisation: finished plans ranked by log p / len**alpha (beam decoder "
        "only; default: the model's dev-chosen alpha)"))
    require_room: bool | None = Field(None, description=(
        "a plan may only end where the robot can be in a room (beam decoder only; default: "
        "the model's dev-chosen setting)"))
    closed: Closed = Field(None, description=CLOSURE_HELP + " (a bad token: 422 naming it)")


class Issue(BaseModel):
    loc: str
    msg: str
    type: str


class ErrorResponse(BaseModel):
    detail: str = Field(..., description="what is wrong, in one line")
    errors: list[Issue] | None = Field(None, description="each schema violation (422 only)")


class Attention(BaseModel):
    heads: list[list[list[float]]] = Field(..., description="[head][triplet][word] weights")
    words: list[str]
    triplets: list[str] = Field(..., description="the triplets shown, 'node behavior node'")
    total_triplets: int = Field(..., description="triplets of the map")
    truncated: bool = Field(..., description="only the most attended triplets are shown")
    triplet_index: list[int] | None = Field(
        None, description="when truncated: the shown triplets' positions in the map")


class NodePose(BaseModel):
    node: str
    id: int = Field(..., description="the node's id in the map's Route Server graph "
                                     "(`navplan map export --format nav2-route`)")
    x: float = Field(..., description="metres, map frame")
    y: float = Field(..., description="metres, map frame")
    yaw: float = Field(..., description="radians, counter-clockwise from +x")


class PlacePose(BaseModel):
    name: str
    step: int = Field(..., description="the index in nodes where the plan passes the place")
    node: str
    x: float
    y: float
    yaw: float


class Alternative(BaseModel):
    behaviors: list[str]
    end_nodes: list[str]
    end_room: str | None
    probability: float = Field(..., description="the calibrated chance this plan is the right "
                                                "one")
    log_prob: float
    in_words: str


class StartPoseAnswer(BaseModel):
    x: float
    y: float
    yaw: float
    node: str = Field(..., description="the start node the pose resolved to")
    distance_m: float = Field(..., description="from the pose to that node's pose")
    how: Literal["in room", "at slot", "facing slot"]


def _response_model() -> type[BaseModel]:
    """The answer's schema, built from the one list of answer fields (api.answer_types), so a
    field the Result gains is in the HTTP answer too (FastAPI drops keys its model lacks).
    Only the types JSON can say more precisely than the dataclass are refined here."""
    refined = {
        "nodes": (list[Union[str, list[str]]],
                  "per step the node, or the sorted candidates where the map is ambiguous"),
        "attention": (Attention | None, "the fusion's attention weights (with attention: true)"),
        "poses": (list[NodePose] | None,
                  "per node of the walk its pose in the map frame (layout maps only)"),
        "route": (list[int] | None, "the walk's node ids in the map's Route Server graph"),
        "places": (list[PlacePose], "the map's named places the walk passes"),
        "poses_note": (str | None, "why there are no poses, where there are none"),
        "in_words": (str, "the plan in words, step by step (for a person to check it)"),
        "confidence": (float, "the chance that the plan is exactly right, calibrated on dev "
                              "(GET /healthz model.calibration)"),
        "alternatives": (list[Alternative], "the plan and the next best distinct executable "
                                            "plans, the plan first"),
        "clarify": (str | None, "a question to ask where the best two plans are close "
                                "('Do you mean office 6 or office 7?'), else null"),
        "start_pose": (StartPoseAnswer | None, "where the start came from a pose: the node it "
                                               "resolved to and how far"),
        "destination": (str | None, "a route's destination as it was read (POST /route)"),
        "guess": (bool, "too few known words say where to go: the plan is mostly the model's "
                        "guess (warnings says which)"),
    }
    fields: dict[str, Any] = {}
    for name, (tp, doc) in answer_types().items():
        tp, doc = refined.get(name, (tp, doc))
        # every key is always sent, null where there is nothing
        fields[name] = (tp, Field(..., description=doc))
    return create_model("TranslateResponse", **fields)


TranslateResponse = _response_model()


class LaneBudgetResponse(ErrorResponse):
    budget_s: float = Field(description="the large lane's budget for one request, seconds")
    triplets: int = Field(description="the map's size: about how many triplets it makes")


ERROR_RESPONSES = {
    400: {"model": ErrorResponse, "description": "the body could not be parsed at all"},
    503: {"model": ErrorResponse, "description": "the server was told to stop while working on "
                                                 "the request"},
    504: {"model": LaneBudgetResponse,
          "description": "a big inline map's request ran past the large lane's time budget "
                         "(the server's --large-timeout) and was stopped"},
    404: {"model": ErrorResponse, "description": "no registered map of that name"},
    408: {"model": ErrorResponse, "description": "the body did not all arrive in time (the "
                                                 "server's --body-timeout); the connection "
                                                 "is closed"},
    413: {"model": ErrorResponse, "description": "the body is over the size limit"},
    415: {"model": ErrorResponse, "description": "the body is said to be something other than "
                                                 "JSON (its Content-Type)"},
    422: {"model": ErrorResponse,
          "description": "the body breaks the schema, or the request cannot be translated "
                         "(unknown start node, no known word, a map with undeclared nodes, ...)"},
}


class BodyLimit:
    """ASGI middleware: refuse bodies over ``limit`` bytes with 413 (Content-Length or counted),
    and a body that has not all arrived within ``timeout_s`` of its request's head with 408
    (and the connection closed): a client that sends its body a byte a minute would otherwise
    hold its connection, and a request slot, for as long as it likes. Either limit may be
    None (off)."""

    def __init__(self, app, limit: int | None, timeout_s: float | None = None):
        self.app, self.limit, self.timeout_s = app, limit, timeout_s

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        for k, v in scope.get("headers", ()):
            if k == b"content-length" and self.limit is not None:
                try:
                    too_big = int(v) > self.limit
                except ValueError:
                    too_big = False
                if too_big:
                    return await self._refuse(send)
        seen = 0
        state = {"started": False, "refused": False, "body_done": False}
        loop = asyncio.get_running_loop()
        deadline = loop.time() + self.timeout_s if self.timeout_s is not None else None

        async def refuse(status: int):
            # answer now; the app sees the client go away and its replies are dropped
            state["refused"] = True
            if not state["started"]:
                state["started"] = True
                await self._refuse(send, status)
            return {"type": "http.disconnect"}

        async def counting_receive():
            nonlocal seen
            if state["refused"]:
                return {"type": "http.disconnect"}
            if deadline is None or state["body_done"]:
                # once the body is in, a receive waits for the client to leave: no deadline
                msg = await receive()
            else:
                try:
                    msg = await asyncio.wait_for(receive(), max(0.0, deadline - loop.time()))
                except asyncio.TimeoutError:
                    return await refuse(408)
            if msg["type"] == "http.request":
                seen += len(msg.get("body", b""))
                state["body_done"] = not msg.get("more_body", False)
                if self.limit is not None and seen > self.limit:
                    return await refuse(413)
            return msg

        async def tracking_send(msg):
            if state["refused"]:
                return
            if msg["type"] == "http.response.start":
                state["started"] = True
            await send(msg)
        try:
            await self.app(scope, counting_receive, tracking_send)
        except Exception:
            if not state["refused"]:
                raise

    async def _refuse(self, send, status: int = 413):
        if status == 413:
            detail, extra = f"request body too large (limit {self.limit} bytes)", []
        else:
            # the rest of the body may still come: h11 must not read it as the next request
            detail = f"the request body did not arrive within {self.timeout_s:g} s"
            extra = [(b"connection", b"close")]
        body = json.dumps({"detail": detail}).encode()
        await send({"type": "http.response.start", "status": status,
                    "headers": [(b"content-type", b"application/json"),
                                (b"content-length", str(len(body)).encode()), *extra]})
        await send({"type": "http.response.body", "body": body})


class Batcher:
    """Collects prepared requests and decodes them in batches, one batch at a time per lane.

    Two lanes, each a queue, a worker task and its own Navigator (same model, own caches and
    lock): requests on maps of more than ``large_triplets`` triplets go to the "large" lane,
    one at a time; all others to the "small" lane, batched. A 5,000-triplet map then costs the
    small requests a share of the CPU, not a place in the queue behind it."""

    def __init__(self, navigator, max_batch: int = 32, gather_s: float = 0.005,
                 large_triplets: int = LARGE_TRIPLETS, max_attention: int | None = MAX_ATTENTION):
        self.navigator = navigator
        self.gather_s = gather_s
        self.max_batch = max_batch
        self.large_triplets = large_triplets
        self.max_attention = max_attention
        self.lanes: dict = {}
        self.tasks: list[asyncio.Task] = []
        self.batches = 0
        self.items = 0

    def start(self):
        fork = getattr(self.navigator, "fork", None)
        for name, nav, size in (("small", self.navigator, self.max_batch),
                                ("large", fork() if fork else self.navigator, 1)):
            q: asyncio.Queue = asyncio.Queue()
            self.lanes[name] = q
            self.tasks.append(asyncio.get_running_loop().create_task(self._worker(q, nav, size)))

    async def stop(self):
        for task in self.tasks:
            task.cancel()
            try:
                await task
            except (asyncio.CancelledError, Exception):
                pass

    def lane_of(self, prepared) -> str:
        return "large" if len(prepared.map.triplets) > self.large_triplets else "small"

    async def submit(self, prepared, decoder, attention: bool):
        if not self.lanes:
            self.start()
        fut = asyncio.get_running_loop().create_future()
        await self.lanes[self.lane_of(prepared)].put((prepared, decoder, attention, fut))
        return await fut

    async def _worker(self, queue: asyncio.Queue, navigator, max_batch: int):
        while True:
            first = await queue.get()
            items = [first]
            # let requests that arrive together join, waiting at most ``gather_s``
            deadline = asyncio.get_running_loop().time() + self.gather_s
            while len(items) < max_batch:
                if not queue.empty():
                    items.append(queue.get_nowait())
                    continue
                left = deadline - asyncio.get_running_loop().time()
                if left <= 0:
                    break
                try:
                    items.append(await asyncio.wait_for(queue.get(), left))
                except asyncio.TimeoutError:
                    break
            groups: dict = {}
            for it in items:
                groups.setdefault((it[1], it[2]), []).append(it)
            for (decoder, attention), group in groups.items():
                live = [g for g in group if not g[3].done()]
                if not live:
                    continue
                try:
                    results = await asyncio.to_thread(
                        navigator.run, [g[0] for g in live], decoder, attention,
                        attention_limit=self.max_attention, alternatives=MAX_ALTERNATIVES)
                except Exception as e:   # a NavplanError or a bug: every waiter hears it
                    for g in live:
                        if not g[3].done():
                            g[3].set_exception(e)
                    continue
                self.batches += 1
                self.items += len(live)
                for g, r in zip(live, results):
                    if not g[3].done():
                        g[3].set_result(r)


class _Repeated(ValueError):
    def __init__(self, key):
        self.key = key


def repeated_key(body: bytes) -> str | None:
    """A key some object of the JSON ``body`` gives twice, or None (also for a body that is no
    JSON: the schema's check says that). JSON readers keep the last value silently; map files
    refuse a repeated key, and so does the service."""
    def pairs(items):
        seen = set()
        for k, _ in items:
            if k in seen:
                raise _Repeated(k)
            seen.add(k)
        return dict(items)
    try:
        json.loads(body, object_pairs_hook=pairs)
    except _Repeated as e:
        return e.key
    except (ValueError, RecursionError):
        pass
    return None


class StrictJSONRoute(APIRoute):
    """A route whose JSON body may not repeat a key (422, before the schema's check)."""

    def get_route_handler(self):
        handler = super().get_route_handler()

        async def strict(request: Request):
            if request.method == "POST":
                kind = not_json_content_type(request.headers.get("content-type"))
                if kind is not None:
                    return JSONResponse(status_code=415, content={
                        "detail": f"unsupported media type {kind[:80]!r}: the body must be "
                                  "JSON (Content-Type: application/json)"})
                key = repeated_key(await request.body())   # read once: the handler reuses it
                if key is not None:
                    return JSONResponse(status_code=422, content={
                        "detail": f"invalid request: the body gives the key {key[:80]!r} "
                                  "twice (each key once)"})
            return await handler(request)
        return strict


def not_json_content_type(value: str | None) -> str | None:
    """The media type of a Content-Type that says the body is not JSON, else None (no header,
    ``application/json``, or a ``+json`` type: the body is read as JSON)."""
    if not value:
        return None
    media = value.split(";", 1)[0].strip().lower()
    if media in ("application/json", "") or media.endswith("+json"):
        return None
    return media


def body_not_parsed(errors: list[dict]) -> str | None:
    """The 400 detail where FastAPI's validation errors say the body is no JSON at all (it
    reports that as a 422 "JSON decode error" at ``body.<character>``), else None."""
    for e in errors:
        loc = tuple(e.get("loc", ()))
        if e.get("type") == "json_invalid":
            at = f" (at character {loc[1]})" if len(loc) > 1 else ""
            return f"the body is not valid JSON{at}"
        if e.get("type") == "missing" and loc == ("body",):
            return "the body is empty (expected a JSON object)"
    return None


class ServerStopping(Exception):
    """The server was told to stop (SIGTERM, SIGINT) while this request was being worked on."""

    def __init__(self):
        super().__init__("the server is shutting down; send the request again once it is back")


async def unless_stopping(stopping: asyncio.Event, aw):
    """``aw``'s result, or :class:`ServerStopping` as soon as ``stopping`` is set (``aw`` is
    then cancelled). uvicorn waits for the requests in flight before it stops; a decode on a
    big map or a map check can take a minute, and SIGTERM must stop the server in 2 s."""
    work = asyncio.ensure_future(aw)
    stop = asyncio.ensure_future(stopping.wait())
    try:
        await asyncio.wait({work, stop}, return_when=asyncio.FIRST_COMPLETED)
    finally:
        stop.cancel()
        if not work.done():
            work.cancel()
    if not work.done() or work.cancelled():
        raise ServerStopping()
    return work.result()


def _tell_on_signal(stopping: asyncio.Event, loop) -> None:
    """Set ``stopping`` on SIGTERM and SIGINT, then call the handler in force (uvicorn's: it
    begins the graceful shutdown and restores the handlers afterwards). Only the main thread
    can set handlers; elsewhere (a test client) nothing changes."""
    if threading.current_thread() is not threading.main_thread():
        return
    for sig in (signal.SIGTERM, signal.SIGINT):
        before = signal.getsignal(sig)
        if not callable(before):
            continue

        def handler(signum, frame, before=before):
            loop.call_soon_threadsafe(stopping.set)   # the one loop call safe in a handler
            before(signum, frame)
        signal.signal(sig, handler)


def estimated_triplets(doc) -> int:
    """About how many triplets an inline map document makes, read off its shape without
    checking it (errs high): a graph's edges; a layout's slots and doors (a 2,000-room floor
    estimates 14,000 and makes 12,036). 0 for a shape it does not know (the check says why)."""
    if not isinstance(doc, dict):
        return 0
    if isinstance(doc.get("edges"), list):
        return len(doc["edges"])
    corridors = doc.get("corridors")
    if not isinstance(corridors, dict):
        return 0
    slots = doors = 0
    for spec in corridors.values():
        rows = spec.get("slots") if isinstance(spec, dict) else None
        if isinstance(rows, list):
            slots += len(rows)
            doors += sum(isinstance(r, dict) and (("left" in r) + ("right" in r)) for r in rows)
    return 4 * slots + 5 * doors


def check_map_name(name) -> str:
    """A registered map's name, which the page puts in a URL path (URL-encoded, so any text
    will do) except "." and "..": a browser resolves those away before sending the request."""
    if not isinstance(name, str) or not name.strip() or name in (".", ".."):
        raise NavplanError("a map name must be text other than '.' or '..' (the page puts it "
                           "in a URL)", token=str(name))
    return name


def create_app(navigator, maps: dict | None = None, *, max_body: int = MAX_BODY,
               max_batch: int = 32, max_attention: int | None = MAX_ATTENTION,
               large_triplets: int = LARGE_TRIPLETS, check_budget_s: float = CHECK_BUDGET_S,
               warm_lane: bool = False, body_timeout_s: float | None = None,
               allowed_hosts: list[str] | None = None,
               large_timeout_s: float | None = LARGE_TIMEOUT_S) -> FastAPI:
    """The app around an already loaded :class:`~navplan.api.Navigator` and named maps.
    Inline maps of more than ``large_triplets`` triplets (estimated) are read and decoded in
    a process of their own (navplan.apps.http.lane_worker), started with the app where
    ``warm_lane`` (`navplan serve`), else at the first such request; a Navigator that was not
    loaded from a file decodes them in the in-process large lane. ``body_timeout_s``: a body
    not all in within that many seconds of its request's head is a 408 (None: no limit);
    ``allowed_hosts``: the Host names answered (navplan.apps.http.guard.HostCheck; None: any).
    ``large_timeout_s``: one request's budget in that process (None: none); past it the
    request is a 504 and the process is started again (the in-process lane has no budget: a
    thread cannot be stopped).
    """

    maps = {check_map_name(name): as_map(m) for name, m in (maps or {}).items()}
    batcher = Batcher(navigator, max_batch, large_triplets=large_triplets,
                      max_attention=max_attention)
    checker = MapChecker(getattr(navigator, "vocabs", None), check_budget_s)
    model_path = getattr(navigator, "path", None)
    lane = None
    if isinstance(model_path, str):
        import torch   # loaded with the model: the worker runs on as many threads, there
        lane = LaneProcess(model_path, torch.get_num_threads(), str(navigator.device),
                           large_timeout_s)

    stopping = asyncio.Event()   # set by SIGTERM / SIGINT: requests in flight answer 503

    @asynccontextmanager
    async def lifespan(app):
        batcher.start()
        checker.start()
        if lane is not None and warm_lane:
            lane.start()
        _tell_on_signal(stopping, asyncio.get_running_loop())
        yield
        checker.close()
        if lane is not None:
            lane.close()
        await batcher.stop()

    # FastAPIOffline: /docs and /redoc from assets inside the fastapi-offline wheel, not a
    # CDN (a robot's network is often offline)
    app = FastAPIOffline(title="navplan", version=__version__, lifespan=lifespan,
                         swagger_ui_parameters={"validatorUrl": None},   # no swagger.io badge
                  description="Translate navigation instructions into behavior plans on a "
                              "topological map.")
    app.router.route_class = StrictJSONRoute     # every route added from here on
    app.state.navigator = navigator
    app.state.maps = maps
    app.state.batcher = batcher
    app.state.map_checker = checker     # POST /maps/check (navplan.apps.http.webui)
    app.state.large_lane = lane         # None: big inline maps are decoded in this process
    app.state.unless_stopping = lambda aw: unless_stopping(stopping, aw)

    @app.exception_handler(NavplanError)
    async def _navplan_error(request: Request, exc: NavplanError):
        return JSONResponse(status_code=422, content={"detail": str(exc)})

    @app.exception_handler(Exception)
    async def _bug(request: Request, exc: Exception):
        # A bug of ours still answers in the API's one shape (uvicorn logs the traceback),
        # not as a plain-text "Internal Server Error".
        return JSONResponse(status_code=500, content={
            "detail": f"internal error ({type(exc).__name__}): the server's log has the "
                      "details; please report it"})

    @app.exception_handler(ServerStopping)
    async def _stopping(request: Request, exc: ServerStopping):
        return JSONResponse(status_code=503, content={"detail": str(exc)})

    @app.exception_handler(LaneBudgetExceeded)
    async def _lane_budget(request: Request, exc: LaneBudgetExceeded):
        return JSONResponse(status_code=504, content={
            "detail": str(exc), "budget_s": exc.budget_s, "triplets": exc.triplets})

    @app.exception_handler(RequestValidationError)
    async def _validation_error(request: Request, exc: RequestValidationError):
        unparsed = body_not_parsed(exc.errors())
        if unparsed:
            return JSONResponse(status_code=400, content={"detail": unparsed})
        errors = []
        for e in exc.errors():
            loc = ".".join(str(x) for x in e.get("loc", ()))
            errors.append({"loc": loc, "msg": e.get("msg", ""), "type": e.get("type", "")})
        reason = "; ".join(f"{e['loc']}: {e['msg']}" for e in errors[:5])
        return JSONResponse(status_code=422,
                            content={"detail": f"invalid request: {reason}", "errors": errors})

    @app.get("/healthz")
    async def healthz():
        return {"status": "ok", "model": navigator.info, "maps": sorted(maps),
                "batches": batcher.batches,
                "translated": batcher.items + (lane.translated if lane is not None else 0)}

    @app.get("/maps")
    async def list_maps():
        return {"maps": [{"name": n, "nodes": len(m.nodes), "triplets": len(m.triplets)}
                         for n, m in sorted(maps.items())]}

    add_web_routes(app, navigator, maps)

    @app.post("/translate", response_model=TranslateResponse, responses=ERROR_RESPONSES)
    async def translate(req: TranslateRequest):
        pose = req.start_pose.model_dump() if req.start_pose is not None else None
        if isinstance(req.map, str):
            if req.map not in maps:
                return JSONResponse(status_code=404, content={
                    "detail": f"no map named {req.map!r} (registered: "
                              f"{', '.join(sorted(maps)) or 'none'}; or send a map object)"})
            prepared = navigator.prepare(req.instruction, maps[req.map], req.start, pose,
                                         req.decoder, req.closed)
        elif lane is not None and estimated_triplets(req.map) > large_triplets:
            # a big inline map: read and decoded in the lane's own process, off this one's
            # interpreter lock (the instruction is checked here first: no trip for a bad one)
            instruction_tokens(req.instruction)
            spec = navigator.decode_spec(req.decoder, beam=req.beam, alpha=req.alpha,
                                         require_room=req.require_room)
            return await unless_stopping(stopping, lane.translate({
                "instruction": req.instruction, "map": req.map, "start": req.start,
                "start_pose": pose, "alternatives": req.alternatives or DEFAULT_ALTERNATIVES,
                "decoder": spec, "attention": req.attention, "attention_limit": max_attention,
                "closed": req.closed}, estimated_triplets(req.map)))
        else:

            def prepare_inline():   # a big map takes a while to check: not on the event loop
                return navigator.prepare(req.instruction, map_from_obj(req.map, source="map"),
                                         req.start, pose, req.decoder, req.closed)
            prepared = await unless_stopping(stopping, asyncio.to_thread(prepare_inline))
        spec = navigator.decode_spec(req.decoder, beam=req.beam, alpha=req.alpha,
                                     require_room=req.require_room)
        result = await unless_stopping(stopping, batcher.submit(prepared, spec, req.attention))
        # batches decode with every alternative (the confidence reads them all): list k
        result.alternatives = result.alternatives[:req.alternatives or DEFAULT_ALTERNATIVES]
        return plan_json(prepared.map.name, result)

    @app.post("/route", response_model=TranslateResponse, responses=ERROR_RESPONSES)
    async def route_to(req: RouteRequest):
        """The shortest executable plan to a named place, without an instruction (no model
        runs): the answer of /translate, decoder "route"."""
        if isinstance(req.map, str) and req.map not in maps:
            return JSONResponse(status_code=404, content={
                "detail": f"no map named {req.map!r} (registered: "
                          f"{', '.join(sorted(maps)) or 'none'})"})
        pose = req.start_pose.model_dump() if req.start_pose is not None else None
        if not isinstance(req.map, str) and lane is not None and \
                estimated_triplets(req.map) > large_triplets:
            # reading a big inline map is seconds of Python: in the lane's process, as for
            # /translate, off this one's interpreter lock
            return await unless_stopping(stopping, lane.route({
                "map": req.map, "to": req.to, "start": req.start, "start_pose": pose,
                "closed": req.closed}, estimated_triplets(req.map)))

        def plan():
            m = maps[req.map] if isinstance(req.map, str) else map_from_obj(req.map,
                                                                             source="map")
            return plan_json(m.name, route(m, req.to, req.start, start_pose=pose,
                                           closed=req.closed))
        return await unless_stopping(stopping, asyncio.to_thread(plan))

    if max_body or body_timeout_s is not None:
        app = BodyLimit(app, max_body or None, body_timeout_s)
    if allowed_hosts is not None:   # outermost: a request for another name reads nothing
        app = HostCheck(app, allowed_hosts)
    return app
