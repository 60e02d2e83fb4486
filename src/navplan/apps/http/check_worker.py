"""Map checks for the service's page (``POST /maps/check``), in a process of their own.

On the event loop a 5,000-room upload stalled every other request (``/healthz`` included) for
30 s; in a thread it would still share the interpreter lock. Here one spawned process (no torch,
only the map code) checks the uploads one at a time, within a time budget and a memory budget:
a check past ``budget_s`` is stopped by ending the process (a thread cannot be stopped), and
the next check starts a fresh one. The event loop only waits on the pipe.
"""
from __future__ import annotations

import asyncio
import json
import resource
import signal
import traceback
from types import SimpleNamespace

from .worker import WorkerProcess
from ...core.errors import CheckBudgetExceeded

CHECK_BUDGET_S = 60.0           # one check, upload to answer (a 5,000-room floor: ~15 s)
CHECK_MEMORY_BYTES = 2 << 30    # the worker's address space (it needs ~100 MB for 5,000 rooms)


class MapChecker(WorkerProcess):
    """``await checker.check(text, filename)`` -> :func:`navplan.apps.http.webui.check_upload`'s
    answer as JSON bytes, computed and encoded in the worker process (encoding a 5,000-room
    answer on the event loop took seconds too); raises :class:`CheckBudgetExceeded`."""

    def __init__(self, vocabs=None, budget_s: float = CHECK_BUDGET_S,
                 memory_bytes: int = CHECK_MEMORY_BYTES):
        super().__init__(_serve, "navplan-map-check")
        # only what the check reads (navplan.data.vocab objects, no torch), so the worker
        # never imports the model; alias_names too, or the page would tell a names model's
        # users to rename rooms the CLI reads as known ids
        self.vocabs = None if vocabs is None else SimpleNamespace(
            nodes=vocabs.nodes, attributes=vocabs.attributes,
            alias_names=getattr(vocabs, "alias_names", False))
        self.budget_s = budget_s
        self.memory_bytes = memory_bytes
        self.checks = 0

    def worker_args(self) -> tuple:
        return self.vocabs, self.memory_bytes

    async def check(self, text: str, filename: str) -> bytes:
        async with self.turn():
            self.start()
            try:
                status, value = await self.exchange((text, filename), self.budget_s)
            except asyncio.TimeoutError:
                self.close()
                raise CheckBudgetExceeded(
                    f"the map check took longer than the server's budget ({self.budget_s:g} s); "
                    "run `navplan map check FILE` on it instead") from None
            except (EOFError, OSError):   # the worker died: out of memory, or killed
                self.close()
                raise CheckBudgetExceeded("the map check ran out of the server's memory budget "
                                          f"({self.memory_bytes >> 20} MB); run `navplan map "
                                          "check FILE` on it instead") from None
            except BaseException:       # cancelled (the client left, shutdown): stop it too
                self.close()
                raise
            if status == "memory":
                raise CheckBudgetExceeded(value)
            if status == "bug":
                raise RuntimeError("map check failed in the worker:\n" + value)
            self.checks += 1
            return value


def _serve(conn, vocabs, memory_bytes: int) -> None:
    """The worker: answer (text, filename) messages until the pipe closes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)    # Ctrl-C is the server's to handle
    try:
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
    except (ValueError, OSError):    # a lower hard limit already in force: keep that one
        pass
    # the page's check (fastapi, the maps, the drawings) is imported here, once a Ctrl-C is
    # ignored: a Ctrl-C during those imports would end the worker with a traceback
    from .webui import check_upload
    while True:
        try:
            text, filename = conn.recv()
        except (EOFError, OSError):   # the server is gone
            return
        try:
            answer: tuple[str, str | bytes] = (
                "ok", json.dumps(check_upload(text, filename, vocabs)).encode())
        except MemoryError:
            answer = ("memory", f"the map check ran out of the server's memory budget "
                                f"({memory_bytes >> 20} MB); run `navplan map check FILE` on "
                                "it instead")
        except Exception:
            answer = ("bug", traceback.format_exc())
        conn.send(answer)
