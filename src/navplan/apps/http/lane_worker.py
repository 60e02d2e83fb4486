"""The service's lane for big inline maps, in a process of its own.

Checking and encoding an inline map of 2,000 rooms is seconds of Python (the map checker, the
position graph, its index tensors): in a thread of the server it held the interpreter lock,
and ten of them beside 150 small requests made those wait 5x as long as alone. Here one spawned
process with its own copy of the model reads such a map, translates on it and sends back the
answer, one request at a time; the server's threads only wait on the pipe. A request that is
cancelled (the client left, SIGTERM) ends the process, and the next one starts a fresh one.

Each request has a time budget (``budget_s``, `navplan serve --large-timeout`): one 0.8 MB
inline map held the lane 46 s, and every big map behind it waited as long. Past its budget a
request is answered :class:`LaneBudgetExceeded` (the service's 504) and the process is ended
(a computation in hand cannot be stopped otherwise) and started again, so the next request
finds the lane free.
"""
from __future__ import annotations

import asyncio
import signal
import traceback

from .worker import WorkerProcess
from ...core.errors import NavplanError

LARGE_TIMEOUT_S = 60.0   # one request's budget in the lane, from when the lane takes it up


class LaneBudgetExceeded(Exception):
    """A request ran past the large lane's time budget: the message names the budget and the
    map's size; ``budget_s`` and ``triplets`` (the map's estimated triplets) say them again
    for the service's JSON answer. Not a NavplanError: the request may be fine, only too big
    for the server's budget."""

    def __init__(self, budget_s: float, triplets: int | None):
        size = f"a map of about {triplets:,} triplets" if triplets else "its map"
        super().__init__(
            f"the request on {size} took longer than the large lane's budget ({budget_s:g} s, "
            "the server's --large-timeout) and was stopped; translate on that map with "
            "`navplan translate --map FILE` instead, or ask the server's operator for a "
            "longer budget")
        self.budget_s, self.triplets = budget_s, triplets


class LaneProcess(WorkerProcess):
    """``await lane.translate(request)`` -> the plan's answer (api.plan_json) computed in the
    worker; a NavplanError for input that cannot be translated. ``request``: instruction,
    map (an inline map document), start or start_pose ({x, y, yaw}), alternatives (how many
    plans the answer lists), decoder (a DecodeSpec), attention, attention_limit: every field
    of POST /translate, so an answer from the lane is the answer the batches would give.
    ``await lane.route(request)``: POST /route's answer (map, to, start or start_pose), read on
    the same process, since reading the map is the slow part there too. Past ``budget_s``
    seconds (None: none) either raises :class:`LaneBudgetExceeded`, ``triplets`` (the map's
    estimated size) named in its message."""

    def __init__(self, model_path: str, threads: int | None = 1, device: str | None = None,
                 budget_s: float | None = LARGE_TIMEOUT_S):
        super().__init__(_serve, "navplan-large-lane")
        self.model_path, self.threads, self.device = model_path, threads, device
        self.budget_s = budget_s
        self.translated = 0
        self.stopped = 0     # requests stopped past the budget

    def worker_args(self) -> tuple:
        return self.model_path, self.threads, self.device   # its model loads as it starts

    async def translate(self, request: dict, triplets: int | None = None) -> dict:
        answer = await self._ask({**request, "task": "translate"}, triplets)
        self.translated += 1
        return answer

    async def route(self, request: dict, triplets: int | None = None) -> dict:
        return await self._ask({**request, "task": "route"}, triplets)

    async def _ask(self, request: dict, triplets: int | None = None) -> dict:
        async with self.turn():
            self.start()
            try:
                status, value = await self.exchange(request, self.budget_s)
            except asyncio.TimeoutError:
                # the only way to stop the work in hand; a fresh worker loads its model
                # meanwhile, for the next request
                self.close()
                self.start()
                self.stopped += 1
                assert self.budget_s is not None    # (only a budget times out)
                raise LaneBudgetExceeded(self.budget_s, triplets) from None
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
        unknown = set(req) - _FIELDS.get(str(req.get("task")), set())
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
