"""Python's cyclic garbage collector paused while a big map's objects are built.

Reading a map builds a few objects a room (dicts, lists, strings; none of them garbage), and
each full collection the collector runs meanwhile walks every object built so far: for a
100,000-room map that walking was about half of the CPU time of reading it and most of
turning it into index tensors (data/batch.py). Paused, those objects are still freed by
reference counting; cycles left meanwhile are collected once the pause ends.
"""
from __future__ import annotations

import gc
import threading
from contextlib import contextmanager

_lock = threading.Lock()
_paused = 0     # pauses in progress, on any thread: the collector runs again after the last
_was_enabled = True   # whether it was on when the first of them began


@contextmanager
def gc_paused():
    """The cyclic collector off inside (nested and threaded pauses count: it comes back on
    when the last one ends, and only if it was on before the first)."""
    global _paused, _was_enabled
    with _lock:
        if _paused == 0:
            _was_enabled = gc.isenabled()
            gc.disable()
        _paused += 1
    try:
        yield
    finally:
        with _lock:
            _paused -= 1
            if _paused == 0 and _was_enabled:
                gc.enable()
