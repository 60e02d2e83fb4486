"""IdentityCache: values found by the very object they were made from, bounded, LRU."""
import gc

import pytest

from conftest import run_threads
from navplan.core.cache import IdentityCache


class Thing:
    def __init__(self, name):
        self.name = name

    def __eq__(self, other):            # equal things are still different keys
        return isinstance(other, Thing) and other.name == self.name

    __hash__ = object.__hash__


def test_identity_not_equality():
    c = IdentityCache()
    a, b = Thing("x"), Thing("x")
    c.put(a, 1)
    assert a == b and a in c and b not in c
    assert c.get(a) == 1 and c.get(b) is None and c.get(b, "none") == "none"


def test_keeps_the_object_alive_so_its_id_is_not_reused():
    c = IdentityCache()
    c.put(Thing("temp"), "value")       # no other reference to the key
    gc.collect()
    fresh = [Thing(str(i)) for i in range(1000)]   # would likely reuse a freed id
    assert all(c.get(t) is None for t in fresh)
    assert len(c) == 1


def test_bounded_least_recently_used_goes_first():
    c = IdentityCache(maxsize=2)
    a, b, d = Thing("a"), Thing("b"), Thing("d")
    c.put(a, 1)
    c.put(b, 2)
    assert c.get(a) == 1                # a is now the most recently used
    c.put(d, 3)
    assert len(c) == 2 and a in c and d in c and b not in c
    with pytest.raises(ValueError):
        IdentityCache(maxsize=0)


def test_get_or_make_makes_once():
    c = IdentityCache()
    a = Thing("a")
    made = []
    assert c.get_or_make(a, lambda o: made.append(o) or "v") == "v"
    assert c.get_or_make(a, lambda o: made.append(o) or "w") == "v"
    assert made == [a]
    c.clear()
    assert len(c) == 0 and a not in c


def test_threads_never_meet_an_eviction_between_find_and_reuse():
    """Eight threads on a cache of two entries and six keys: each lookup races evictions. The
    unlocked cache raised KeyError here within a run (find, another thread evicts, then
    move_to_end)."""
    c = IdentityCache(2)
    keys = [Thing(str(i)) for i in range(6)]
    errors = []

    def hammer(k):
        try:
            for i in range(20000):
                key = keys[(i * (k + 1)) % len(keys)]
                assert c.get_or_make(key, lambda o: o.name) == key.name
                assert c.get(key) in (key.name, None)
        except Exception as e:   # noqa: BLE001 - a failure in a thread fails the test
            errors.append(repr(e))
    run_threads(hammer, 8, 1e-6)
    assert not errors and len(c) <= 2, errors[:3]
