"""A stop asked for while requests are in flight: SIGTERM and SIGINT set an event
(:func:`tell_on_signal`) and every request waiting on work answers 503 at once
(:func:`unless_stopping`, :class:`ServerStopping`), so the server stops in seconds instead of
waiting for a minute's decode."""
from __future__ import annotations

import asyncio
import signal
import threading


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


def tell_on_signal(stopping: asyncio.Event, loop) -> None:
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
