"""One spawned process of the service's, answering over a pipe: what the map checker
(check_worker.py) and the lane for big inline maps (lane_worker.py) share.

The process is started on the first request (or earlier, by ``start()``) and ended by
``close()``: a worker that is stopped mid-work (past a budget, cancelled, dead) is not reused,
the next request starts a fresh one. Requests take turns through ``turn()``.
"""
from __future__ import annotations

import asyncio
import multiprocessing
from multiprocessing.connection import Connection
from multiprocessing.process import BaseProcess


class WorkerProcess:
    """``target(pipe_end, *self.worker_args())`` in a process of its own, named ``name``."""

    def __init__(self, target, name: str):
        self._target, self._name = target, name
        self._proc: BaseProcess | None = None
        self._conn: Connection | None = None
        self._lock: asyncio.Lock | None = None

    def worker_args(self) -> tuple:
        """What the worker is started with after its end of the pipe (read at each start)."""
        return ()

    def start(self) -> None:
        """Start the worker now: its imports overlap the wait for the first request."""
        if self._proc is None:
            ctx = multiprocessing.get_context("spawn")   # no fork of a threaded server
            self._conn, child = ctx.Pipe()
            self._proc = proc = ctx.Process(target=self._target,
                                            args=(child, *self.worker_args()),
                                            name=self._name, daemon=True)
            proc.start()
            child.close()

    def close(self) -> None:
        """End the worker at once (whatever it is doing)."""
        if self._proc is not None:
            self._proc.kill()
            self._proc.join(1)
            if self._conn is not None:
                self._conn.close()
        self._proc = self._conn = None

    def turn(self) -> asyncio.Lock:
        """The lock a request holds while the worker is its own (made on the running loop)."""
        if self._lock is None:
            self._lock = asyncio.Lock()
        return self._lock

    async def exchange(self, message, budget_s: float | None):
        """Send ``message`` to the started worker and return its answer, within ``budget_s``
        seconds (asyncio.TimeoutError past it). Sending and receiving run in threads: a worker
        still starting up, or a big answer, must not hold the event loop on a full pipe; a
        reader on the pipe says when the answer is there, so that a request past its budget
        leaves no thread blocked on it."""
        conn = self._conn
        assert conn is not None     # (started: the caller holds the turn after start())
        loop = asyncio.get_running_loop()
        ready = loop.create_future()

        async def send_and_receive():
            await asyncio.to_thread(conn.send, message)
            await ready
            return await asyncio.to_thread(conn.recv)
        fd = conn.fileno()

        def wake() -> None:
            if not ready.done():
                ready.set_result(None)
        loop.add_reader(fd, wake)
        try:
            return await asyncio.wait_for(send_and_receive(), budget_s)
        finally:
            loop.remove_reader(fd)
