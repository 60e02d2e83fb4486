"""Python's cyclic garbage collector paused while a big map's objects are built, and while
torch and a model load.

Reading a map builds a few objects a room (dicts, lists, strings; none of them garbage), and
each full collection the collector runs meanwhile walks every object built so far: for a
100,000-room map that walking was about half of the CPU time of reading it and most of
turning it into index tensors (data/batch.py). Paused, those objects are still freed by
reference counting; cycles left meanwhile are collected once the pause ends.

Importing torch builds ~260,000 objects, none of them garbage, and the collector ran ~370
times meanwhile: 0.4 s of the 1.5-2 s the import takes here. Kept for the life of the process,
those objects were then walked again by every full collection (with a dataset's maps beside
them, half a second once every few hundred answers), inside whichever answer met it. :func:`loading_for_good` pauses the
collector for such a load and then freezes what the process holds (``gc.freeze``): the
collector leaves it alone from then on.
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


@contextmanager
def loading_for_good():
    """:func:`gc_paused` around a load of what the process keeps to its end (torch, a model),
    and then every object the process holds moved out of the collector's sight
    (``gc.freeze``): still freed by reference counting, never walked again."""
    with gc_paused():
        yield
        gc.freeze()
