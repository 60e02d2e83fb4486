"""Progress bars for long commands (`evaluate --model`, `show`, reproduce's evaluations): tqdm
on standard error, as training's, and silent where standard error is not a terminal (a log
file, a pipe, a test), so that output meant for reading stays clean. A step that is one long
call (checking or loading a big map) names its stages instead (:func:`stages`)."""
from __future__ import annotations

import contextlib
import contextvars
import sys
import threading
import time


def steps_bar(total: int | None, desc: str, unit: str = "step"):
    """A tqdm bar of ``total`` ``unit``s (a context manager; ``update()`` per one done)."""
    from tqdm import tqdm   # ~70 ms to import: only once a bar is made (not on `--help`)
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False,
                mininterval=0.5, disable=not sys.stderr.isatty())


# ------------------------------------------------------------------ stages of one long step

STAGE_DELAY = 3.0     # seconds before a stage line is drawn: a small map's check draws nothing
_current: contextvars.ContextVar[_Stages | None] = contextvars.ContextVar("navplan_stages",
                                                                         default=None)


class _Stages:
    """What a :func:`stages` line shows: the stage under way. A thread draws it (a stage such
    as reading a big YAML file is one call that updates nothing for many seconds), from
    STAGE_DELAY seconds on, twice a second."""

    def __init__(self, desc: str, delay: float):
        self.desc, self.delay = desc, delay
        self.name = ""
        self.started = time.time()
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._draw, daemon=True)
        # imported here, not in the thread: an import there waits on the busy main thread for
        # the interpreter lock, thousands of times
        from tqdm import tqdm
        self.tqdm = tqdm

    def line(self) -> str:
        return f"{self.desc}: {self.name}" if self.name else self.desc

    def _draw(self) -> None:
        if self.stop.wait(self.delay):
            return
        bar = self.tqdm(total=None, desc=self.line(), unit="stage", file=sys.stderr,
                        leave=False, bar_format="{desc} [{elapsed}]")
        bar.start_t = self.started      # the time the step has run, not the line
        try:
            while True:
                bar.set_description_str(self.line(), refresh=False)
                bar.refresh()
                if self.stop.wait(0.5):
                    break
        finally:
            bar.close()


@contextlib.contextmanager
def stages(desc: str, delay: float | None = None):
    """A line on standard error naming the stage a long step is at (``checking big.yaml:
    reading the YAML [00:12]``), drawn only once the step has run ``delay`` seconds and only
    where standard error is a terminal; the code inside names each stage with :func:`stage`.
    Nested, the outer line is kept (one line a step)."""
    if _current.get() is not None or not sys.stderr.isatty():
        yield
        return
    st = _Stages(desc, STAGE_DELAY if delay is None else delay)
    token = _current.set(st)
    st.thread.start()
    try:
        yield
    finally:
        _current.reset(token)
        st.stop.set()
        st.thread.join()


def stage(name: str) -> None:
    """Name the stage under way for the :func:`stages` line, where one is open (a no-op
    otherwise: a library call, a service worker)."""
    st = _current.get()
    if st is not None:
        st.name = name
