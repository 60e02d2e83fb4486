"""What a request's body must be before the schema reads it: at most ``limit`` bytes, all in
within a time budget (:class:`BodyLimit`, ASGI middleware), said to be JSON by its
Content-Type, each key of an object once (:class:`StrictJSONRoute`); and the 400 detail of a
body that is no JSON at all (:func:`body_not_parsed`)."""
from __future__ import annotations

import asyncio
import json
from typing import Any, Sequence

from fastapi import Request
from fastapi.responses import JSONResponse
from fastapi.routing import APIRoute

MAX_BODY = 1_000_000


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


def body_not_parsed(errors: Sequence[Any]) -> str | None:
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
