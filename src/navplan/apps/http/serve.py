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
                      On a building of several storeys (registered or inline) both answer
                      across storeys (navplan.translate.across_storeys): link steps in the behaviors,
                      each pose with its level; a start pose {x, y, yaw, level}.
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
:class:`~navplan.core.errors.NavplanError` (unknown start node, an instruction with no word the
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
from contextlib import asynccontextmanager
from dataclasses import dataclass

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from fastapi_offline import FastAPIOffline

from .batcher import LARGE_TRIPLETS, MAX_ATTENTION, Batcher
from .bodies import MAX_BODY, BodyLimit, StrictJSONRoute, body_not_parsed
from .check_worker import CHECK_BUDGET_S, MapChecker
from .guard import HostCheck
from .lane_worker import LARGE_TIMEOUT_S, LaneBudgetExceeded, LaneProcess
from .responses import ERROR_RESPONSES, TranslateResponse
from .stopping import ServerStopping, tell_on_signal, unless_stopping
from .webui import add_web_routes
from ..request_models import request_model
from ..request_schema import ROUTE, TRANSLATE
from ... import __version__
from ...api import DEFAULT_ALTERNATIVES, as_map_or_building, instruction_tokens, plan_json, route
from ...core.errors import NavplanError
from ...maps.building import Building
from ...maps.mapfile import building_from_obj

# The request bodies: the request every interface takes (navplan.apps.request_schema), strict
TranslateRequest = request_model("TranslateRequest", TRANSLATE)
RouteRequest = request_model("RouteRequest", ROUTE)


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


def start_pose_of(req) -> dict | None:
    """A request's start pose as the API takes it: {x, y, yaw}, and its ``level`` where given
    (a building's storey)."""
    if req.start_pose is None:
        return None
    return req.start_pose.model_dump(exclude_none=True)


def map_summary(name: str, m) -> dict:
    """GET /maps's entry of a registered map; a building's adds its storeys' levels."""
    if isinstance(m, Building):
        maps = [s.map for s in m.storeys.values()]
        return {"name": name, "nodes": sum(len(x.nodes) for x in maps),
                "triplets": sum(len(x.triplets) for x in maps), "levels": sorted(m.storeys)}
    return {"name": name, "nodes": len(m.nodes), "triplets": len(m.triplets)}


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
               large_timeout_s: float | None = LARGE_TIMEOUT_S) -> FastAPI | BodyLimit | HostCheck:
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
    maps = {check_map_name(name): as_map_or_building(m) for name, m in (maps or {}).items()}
    model_path = getattr(navigator, "path", None)
    lane = None
    if isinstance(model_path, str):
        import torch   # loaded with the model: the worker runs on as many threads, there
        lane = LaneProcess(model_path, torch.get_num_threads(), str(navigator.device),
                           large_timeout_s)
    planner = Planner(navigator, maps, Batcher(navigator, max_batch,
                                               large_triplets=large_triplets,
                                               max_attention=max_attention),
                      lane, asyncio.Event(), large_triplets, max_attention)
    checker = MapChecker(getattr(navigator, "vocabs", None), check_budget_s)

    @asynccontextmanager
    async def lifespan(app):
        planner.batcher.start()
        checker.start()
        if lane is not None and warm_lane:
            lane.start()
        tell_on_signal(planner.stopping, asyncio.get_running_loop())
        yield
        checker.close()
        if lane is not None:
            lane.close()
        await planner.batcher.stop()

    # FastAPIOffline: /docs and /redoc from assets inside the fastapi-offline wheel, not a
    # CDN (a robot's network is often offline)
    app = FastAPIOffline(title="navplan", version=__version__, lifespan=lifespan,
                         swagger_ui_parameters={"validatorUrl": None},   # no swagger.io badge
                         description="Translate navigation instructions into behavior plans "
                                     "on a topological map.")
    app.router.route_class = StrictJSONRoute     # every route added from here on
    app.state.navigator = navigator
    app.state.maps = maps
    app.state.batcher = planner.batcher
    app.state.map_checker = checker     # POST /maps/check (navplan.apps.http.webui)
    app.state.large_lane = lane         # None: big inline maps are decoded in this process
    app.state.unless_stopping = lambda aw: unless_stopping(planner.stopping, aw)
    add_error_handlers(app)
    add_routes(app, planner)
    served: FastAPI | BodyLimit | HostCheck = app
    if max_body or body_timeout_s is not None:
        served = BodyLimit(served, max_body or None, body_timeout_s)
    if allowed_hosts is not None:   # outermost: a request for another name reads nothing
        served = HostCheck(served, allowed_hosts)
    return served


def add_error_handlers(app: FastAPI) -> None:
    """Every error in the API's one shape, ``{"detail": "<one line>"}`` (422s from validation
    add ``errors``), with its status (the module's list)."""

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


def add_routes(app: FastAPI, planner: "Planner") -> None:
    """GET /healthz and /maps, the page's routes (webui.py), POST /translate and /route."""
    navigator, maps, batcher, lane = (planner.navigator, planner.maps, planner.batcher,
                                      planner.lane)

    @app.get("/healthz")
    async def healthz():
        return {"status": "ok", "model": navigator.info, "maps": sorted(maps),
                "batches": batcher.batches,
                "translated": batcher.items + (lane.translated if lane is not None else 0)}

    @app.get("/maps")
    async def list_maps():
        return {"maps": [map_summary(n, m) for n, m in sorted(maps.items())]}

    add_web_routes(app, navigator, maps)

    # (the request models are made at run time by create_model: mypy cannot read them as types)
    @app.post("/translate", response_model=TranslateResponse, responses=ERROR_RESPONSES)
    async def translate(req: TranslateRequest):  # type: ignore[valid-type]
        return await planner.translate(req)

    @app.post("/route", response_model=TranslateResponse, responses=ERROR_RESPONSES)
    async def route_to(req: RouteRequest):  # type: ignore[valid-type]
        """The shortest executable plan to a named place, without an instruction (no model
        runs): the answer of /translate, decoder "route"."""
        return await planner.route(req)


@dataclass
class Planner:
    """What answers POST /translate and /route: the model, the registered maps, the batches,
    the big inline maps' process (None: decoded here) and the stop event (SIGTERM, SIGINT:
    requests in flight answer 503)."""
    navigator: object
    maps: dict
    batcher: Batcher
    lane: LaneProcess | None
    stopping: asyncio.Event
    large_triplets: int
    max_attention: int | None

    def unknown_map(self, name: str, hint: str = "") -> JSONResponse:
        return JSONResponse(status_code=404, content={
            "detail": f"no map named {name!r} (registered: "
                      f"{', '.join(sorted(self.maps)) or 'none'}{hint})"})

    def in_lane(self, doc) -> bool:
        """Whether an inline map is big enough for the lane's own process."""
        return self.lane is not None and estimated_triplets(doc) > self.large_triplets

    async def translate(self, req):
        nav, stopping = self.navigator, self.stopping
        pose = start_pose_of(req)

        def spec():     # after the request's own checks, as the errors have always come
            return nav.decode_spec(req.decoder, beam=req.beam, alpha=req.alpha,
                                   require_room=req.require_room)
        if isinstance(req.map, str):
            if req.map not in self.maps:
                return self.unknown_map(req.map, "; or send a map object")
            m = self.maps[req.map]
            if isinstance(m, Building):
                return await self.translate_across(req, m, pose, spec)
            prepared = nav.prepare(req.instruction, m, req.start, pose, req.decoder,
                                   req.closed)
        elif self.in_lane(req.map):
            # a big inline map: read and decoded in the lane's own process, off this one's
            # interpreter lock (the instruction is checked here first: no trip for a bad one)
            instruction_tokens(req.instruction)
            return await unless_stopping(stopping, self.lane.translate({
                "instruction": req.instruction, "map": req.map, "start": req.start,
                "start_pose": pose, "alternatives": req.alternatives or DEFAULT_ALTERNATIVES,
                "decoder": spec(), "attention": req.attention,
                "attention_limit": self.max_attention, "closed": req.closed},
                estimated_triplets(req.map)))
        else:

            def prepare_inline():   # a big map takes a while to check: not on the event loop
                m = building_from_obj(req.map, source="map")
                if isinstance(m, Building):
                    return m
                return nav.prepare(req.instruction, m, req.start, pose, req.decoder,
                                   req.closed)
            prepared = await unless_stopping(stopping, asyncio.to_thread(prepare_inline))
            if isinstance(prepared, Building):
                return await self.translate_across(req, prepared, pose, spec)
        result = await unless_stopping(stopping,
                                       self.batcher.submit(prepared, spec(), req.attention))
        # batches decode with every alternative (the confidence reads them all): list k
        result.alternatives = result.alternatives[:req.alternatives or DEFAULT_ALTERNATIVES]
        return plan_json(prepared.map.name, result)

    async def translate_across(self, req, b: Building, pose, spec):
        """A translation on a building of several storeys: each part of the words on its
        storey's map (navplan.translate.across_storeys), in a thread of its own (the parts are decoded
        one after another, not in the batches)."""
        def answer():
            return plan_json(b.name, self.navigator.translate(
                req.instruction, b, req.start, spec(), req.attention, start_pose=pose,
                alternatives=req.alternatives or DEFAULT_ALTERNATIVES, closed=req.closed))
        return await unless_stopping(self.stopping, asyncio.to_thread(answer))

    async def route(self, req):
        if isinstance(req.map, str) and req.map not in self.maps:
            return self.unknown_map(req.map)
        pose = start_pose_of(req)
        if not isinstance(req.map, str) and self.in_lane(req.map):
            # reading a big inline map is seconds of Python: in the lane's process, as for
            # /translate, off this one's interpreter lock
            return await unless_stopping(self.stopping, self.lane.route({
                "map": req.map, "to": req.to, "start": req.start, "start_pose": pose,
                "closed": req.closed}, estimated_triplets(req.map)))

        def plan():
            m = self.maps[req.map] if isinstance(req.map, str) else \
                building_from_obj(req.map, source="map")
            return plan_json(m.name, route(m, req.to, req.start, start_pose=pose,
                                           closed=req.closed))
        return await unless_stopping(self.stopping, asyncio.to_thread(plan))
