"""The service's lane for big inline maps, in a process of its own.

Checking and encoding an inline map of 2,000 rooms is seconds of Python (the map checker, the
position graph, its index tensors): in a thread of the server it held the interpreter lock,
and ten of them beside 150 small requests made those wait 5x as long as alone. Here one spawned
process with its own copy of the model reads such a map, translates on it and sends back the
answer, one request at a time; the server's threads only wait on the pipe. A request that is
cancelled (the client left, SIGTERM) ends the process, and the next one starts a fresh one.
"""
from __future__ import annotations

import asyncio
import signal
import traceback

from ...errors import NavplanError
from .worker import WorkerProcess


class LaneProcess(WorkerProcess):
    """``await lane.translate(request)`` -> the plan's answer (api.plan_json) computed in the
    worker; a NavplanError for input that cannot be translated. ``request``: instruction,
    map (an inline map document), start or start_pose ({x, y, yaw}), alternatives (how many
    plans the answer lists), decoder (a DecodeSpec), attention, attention_limit: every field
    of POST /translate, so an answer from the lane is the answer the batches would give.
    ``await lane.route(request)``: POST /route's answer (map, to, start or start_pose), read on
    the same process, since reading the map is the slow part there too."""

    def __init__(self, model_path: str, threads: int | None = 1, device: str | None = None):
        super().__init__(_serve, "navplan-large-lane")
        self.model_path, self.threads, self.device = model_path, threads, device
        self.translated = 0

    def worker_args(self) -> tuple:
        return self.model_path, self.threads, self.device   # its model loads as it starts

    async def translate(self, request: dict) -> dict:
        answer = await self._ask({**request, "task": "translate"})
        self.translated += 1
        return answer

    async def route(self, request: dict) -> dict:
        return await self._ask({**request, "task": "route"})

    async def _ask(self, request: dict) -> dict:
        async with self.turn():
            self.start()
            conn = self._conn
            try:
                # send and wait in threads: a worker still loading, or a big answer, must not
                # hold the event loop
                await asyncio.to_thread(conn.send, request)
                status, value = await asyncio.to_thread(conn.recv)
            except (EOFError, OSError):     # the worker died (out of memory, killed)
                self.close()
                raise RuntimeError("the large-map worker stopped; the next request starts "
                                   "another") from None
            except BaseException:          # cancelled: stop the work in hand with it
                self.close()
                raise
        if status == "error":
            raise NavplanError(value)
        if status == "bug":
            raise RuntimeError("translation failed in the large-map worker:\n" + value)
        return value


# What each task of the worker reads; anything else in a request is a bug of the server's (a
# field added to POST /translate and not passed on here), answered as one, not ignored.
_FIELDS = {
    "translate": {"task", "instruction", "map", "start", "start_pose", "alternatives",
                  "decoder", "attention", "attention_limit", "closed"},
    "route": {"task", "map", "to", "start", "start_pose", "closed"},
}


def _serve(conn, model_path: str, threads, device) -> None:
    """The worker: answer requests until the pipe closes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)    # Ctrl-C is the server's to handle
    # the model's code (torch: seconds of imports) is imported here, once a Ctrl-C is ignored:
    # a Ctrl-C during those imports would end the worker with a traceback
    from ...api import Navigator
    nav = Navigator.load(model_path, threads=threads, device=device)
    while True:
        try:
            req = conn.recv()
        except (EOFError, OSError):   # the server is gone
            return
        answer = answer_one(nav, req)
        del req
        conn.send(answer)


def answer_one(nav, req: dict) -> tuple[str, object]:
    """("ok", the answer's JSON), ("error", a NavplanError's line) or ("bug", a traceback)."""
    # the worker's imports, made once _serve has ignored Ctrl-C (see there)
    from ...api import DEFAULT_ALTERNATIVES, plan_json, route
    from ...maps.mapfile import map_from_obj
    try:
        unknown = set(req) - _FIELDS.get(req.get("task"), set())
        if unknown:    # a field this worker would drop: say so, never answer without it
            raise RuntimeError(f"the large-map worker does not read {sorted(unknown)}")
        m = map_from_obj(req["map"], source="map")
        if req["task"] == "route":
            r = route(m, req["to"], req.get("start"), start_pose=req.get("start_pose"),
                      closed=req.get("closed"))
        else:
            prepared = nav.prepare(req["instruction"], m, req.get("start"),
                                   req.get("start_pose"), req["decoder"], req.get("closed"))
            r = nav.run([prepared], req["decoder"], req["attention"],
                        attention_limit=req["attention_limit"],
                        alternatives=req.get("alternatives", DEFAULT_ALTERNATIVES))[0]
        return "ok", plan_json(m.name, r)
    except NavplanError as e:
        return "error", str(e)
    except Exception:
        return "bug", traceback.format_exc()
