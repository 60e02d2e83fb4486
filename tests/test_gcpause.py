"""The cyclic collector paused while a big map's objects are built (navplan.core.gcpause)."""
from __future__ import annotations

import gc
import threading

from navplan.core.gcpause import gc_paused


def test_the_collector_is_off_inside_and_back_on_after_the_last_pause():
    assert gc.isenabled()
    with gc_paused():
        assert not gc.isenabled()
        with gc_paused():             # nested (a map check inside a load)
            assert not gc.isenabled()
        assert not gc.isenabled()
    assert gc.isenabled()


def test_a_pause_on_another_thread_keeps_it_off_until_both_end():
    inside, leave = threading.Event(), threading.Event()

    def other():
        with gc_paused():
            inside.set()
            leave.wait(5)
    t = threading.Thread(target=other)
    with gc_paused():
        t.start()
        inside.wait(5)
    assert not gc.isenabled()       # the other thread's pause still holds
    leave.set()
    t.join(5)
    assert gc.isenabled()


def test_a_collector_turned_off_by_the_program_stays_off():
    gc.disable()
    try:
        with gc_paused():
            pass
        assert not gc.isenabled()
    finally:
        gc.enable()


def test_an_error_inside_ends_the_pause():
    try:
        with gc_paused():
            raise ValueError
    except ValueError:
        pass
    assert gc.isenabled()


def test_a_load_for_good_is_built_unwatched_and_then_frozen():
    """loading_for_good: the collector off inside, back on after, and what the process held
    then moved out of its sight (gc.freeze); an error inside leaves it on, nothing frozen."""
    from navplan.core.gcpause import loading_for_good
    frozen = gc.get_freeze_count()
    try:
        with loading_for_good():
            raise ValueError("a broken checkpoint")
    except ValueError:
        pass
    assert gc.isenabled() and gc.get_freeze_count() == frozen
    with loading_for_good():
        assert not gc.isenabled()
        kept = [[] for _ in range(1000)]
    assert gc.isenabled() and gc.get_freeze_count() >= frozen + len(kept)
