"""The HTTP service: ``create_app(navigator, maps)`` builds a FastAPI app around a loaded model.

    POST /translate  {"instruction": "...", "map": "<registered name>" | {map object}, "start":
                      "O-1", "decoder": "masked", "attention": false}  ->  the plan as JSON
    GET  /healthz    liveness and what model is loaded
    GET  /maps       the registered map names
    /openapi.json, /docs

The model is loaded once, before the app is built. Requests that arrive together are decoded
together: a single worker task drains the queue into batches of up to ``max_batch`` examples
and runs each batch in a thread, so the event loop keeps accepting requests while torch works
and 200 concurrent clients cost a handful of forward passes, not 200.

Errors: a body over ``max_body`` bytes -> 413; a malformed body -> 422 with the reason; a
:class:`~navplan.errors.NavplanError` (unknown start node, empty instruction, bad map) -> 422
with its message; an unknown registered map name -> 404.
"""
from __future__ import annotations

import asyncio
import json
from typing import Any, Literal, Union

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import BaseModel, ConfigDict, Field

from ..errors import NavplanError

MAX_BODY = 1_000_000


class TranslateRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    instruction: str = Field(..., max_length=20_000, description="the navigation instruction")
    map: Union[str, dict[str, Any]] = Field(
        ..., description="a registered map name, or an inline map object "
                         "{name, nodes: [{id, kind}], edges: [{from, behavior, to, landmarks?}]}")
    start: str = Field(..., max_length=200, description="start node, e.g. O-1")
    decoder: Literal["masked", "greedy", "beam"] = "masked"
    attention: bool = Field(False, description="include the fusion's attention weights")


class BodyLimit:
    """ASGI middleware: refuse bodies over ``limit`` bytes with 413 (Content-Length or counted)."""

    def __init__(self, app, limit: int):
        self.app, self.limit = app, limit

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        for k, v in scope.get("headers", ()):
            if k == b"content-length":
                try:
                    too_big = int(v) > self.limit
                except ValueError:
                    too_big = False
                if too_big:
                    return await self._refuse(send)
        seen = 0
        state = {"started": False, "refused": False}

        async def counting_receive():
            nonlocal seen
            if state["refused"]:
                return {"type": "http.disconnect"}
            msg = await receive()
            if msg["type"] == "http.request":
                seen += len(msg.get("body", b""))
                if seen > self.limit:
                    # answer 413 now; the app sees the client go away and its replies are dropped
                    state["refused"] = True
                    if not state["started"]:
                        state["started"] = True
                        await self._refuse(send)
                    return {"type": "http.disconnect"}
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

    async def _refuse(self, send):
        body = json.dumps({"detail": f"request body too large (limit {self.limit} bytes)"}).encode()
        await send({"type": "http.response.start", "status": 413,
                    "headers": [(b"content-type", b"application/json"),
                                (b"content-length", str(len(body)).encode())]})
        await send({"type": "http.response.body", "body": body})


class Batcher:
    """Collects prepared requests and decodes them in batches, one batch at a time."""

    def __init__(self, navigator, max_batch: int = 32, gather_s: float = 0.005):
        self.navigator = navigator
        self.gather_s = gather_s
        self.max_batch = max_batch
        self.queue: asyncio.Queue | None = None
        self.task: asyncio.Task | None = None
        self.batches = 0
        self.items = 0

    def start(self):
        self.queue = asyncio.Queue()
        self.task = asyncio.get_running_loop().create_task(self._worker())

    async def stop(self):
        if self.task:
            self.task.cancel()
            try:
                await self.task
            except (asyncio.CancelledError, Exception):
                pass

    async def submit(self, prepared, decoder: str, attention: bool):
        if self.queue is None:
            self.start()
        fut = asyncio.get_running_loop().create_future()
        await self.queue.put((prepared, decoder, attention, fut))
        return await fut

    async def _worker(self):
        while True:
            first = await self.queue.get()
            items = [first]
            # let requests that arrive together join, waiting at most ``gather_s``
            deadline = asyncio.get_running_loop().time() + self.gather_s
            while len(items) < self.max_batch:
                if not self.queue.empty():
                    items.append(self.queue.get_nowait())
                    continue
                left = deadline - asyncio.get_running_loop().time()
                if left <= 0:
                    break
                try:
                    items.append(await asyncio.wait_for(self.queue.get(), left))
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
                        self.navigator.run, [g[0] for g in live], decoder, attention)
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


def create_app(navigator, maps: dict | None = None, *, max_body: int = MAX_BODY,
               max_batch: int = 32) -> FastAPI:
    """The app around an already loaded :class:`~navplan.api.Navigator` and named maps."""
    from contextlib import asynccontextmanager

    from ..api import as_map, plan_json
    maps = {name: as_map(m) for name, m in (maps or {}).items()}
    batcher = Batcher(navigator, max_batch)

    @asynccontextmanager
    async def lifespan(app):
        batcher.start()
        yield
        await batcher.stop()

    app = FastAPI(title="navplan", version="0.1.0", lifespan=lifespan,
                  description="Translate navigation instructions into behavior plans on a "
                              "topological map.")
    app.state.navigator = navigator
    app.state.maps = maps
    app.state.batcher = batcher

    @app.exception_handler(NavplanError)
    async def _navplan_error(request: Request, exc: NavplanError):
        return JSONResponse(status_code=422, content={"detail": str(exc)})

    @app.exception_handler(RequestValidationError)
    async def _validation_error(request: Request, exc: RequestValidationError):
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
                "batches": batcher.batches, "translated": batcher.items}

    @app.get("/maps")
    async def list_maps():
        return {"maps": [{"name": n, "nodes": len(m.nodes), "triplets": len(m.triplets)}
                         for n, m in sorted(maps.items())]}

    @app.post("/translate")
    async def translate(req: TranslateRequest):
        if isinstance(req.map, str):
            if req.map not in maps:
                return JSONResponse(status_code=404, content={
                    "detail": f"no map named {req.map!r} (registered: "
                              f"{', '.join(sorted(maps)) or 'none'}; or send a map object)"})
            m = maps[req.map]
        else:
            from ..data.mapfile import map_from_obj
            m = map_from_obj(req.map, source="map")
        prepared = navigator.prepare(req.instruction, m, req.start)
        result = await batcher.submit(prepared, req.decoder, req.attention)
        return plan_json(m.name, result)

    return BodyLimit(app, max_body) if max_body else app


def app_of(asgi):
    """The FastAPI app inside the body-limit wrapper."""
    return getattr(asgi, "app", asgi)
