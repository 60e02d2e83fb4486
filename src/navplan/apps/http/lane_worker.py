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
    map (an inline map document), start, decoder (a DecodeSpec), attention,
    attention_limit."""

    def __init__(self, model_path: str, threads: int | None = 1, device: str | None = None):
        super().__init__(_serve, "navplan-large-lane")
        self.model_path, self.threads, self.device = model_path, threads, device
        self.translated = 0

    def worker_args(self) -> tuple:
        return self.model_path, self.threads, self.device   # its model loads as it starts

    async def translate(self, request: dict) -> dict:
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
        self.translated += 1
        return value


def _serve(conn, model_path: str, threads, device) -> None:
    """The worker: answer requests until the pipe closes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)    # Ctrl-C is the server's to handle
    # the model's code (torch: seconds of imports) is imported here, once a Ctrl-C is ignored:
    # a Ctrl-C during those imports would end the worker with a traceback
    from ...api import Navigator, plan_json
    from ...maps.mapfile import map_from_obj
    nav = Navigator.load(model_path, threads=threads, device=device)
    while True:
        try:
            req = conn.recv()
        except (EOFError, OSError):   # the server is gone
            return
        try:
            prepared = nav.prepare(req["instruction"], map_from_obj(req["map"], source="map"),
                                   req["start"])
            r = nav.run([prepared], req["decoder"], req["attention"],
                        attention_limit=req["attention_limit"])[0]
            answer = ("ok", plan_json(prepared.map.name, r))
        except NavplanError as e:
            answer = ("error", str(e))
        except Exception:
            answer = ("bug", traceback.format_exc())
        del req
        conn.send(answer)
