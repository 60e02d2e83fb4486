"""One cache for values derived from an object, looked up by that very object.

Maps (and the example lists of a split) are compared by identity, never by equality: two maps
with the same triplets may be different requests, and hashing a 5,000-triplet map to find its
graph encoding would cost more than encoding it. So every cache of this kind in navplan (a map's
index tensors, its graph encoding, its masks, a split's digest) is an :class:`IdentityCache`:

- keyed by ``id(obj)``, holding ``obj`` itself beside the value, so the object cannot be freed
  and its id reused by another object while the entry lives (and a lookup checks identity too);
- bounded: at most ``maxsize`` objects, the least recently used dropped first, so a long-running
  service fed new inline maps keeps a fixed memory.
"""
from __future__ import annotations

from collections import OrderedDict
from typing import Any, Callable

DEFAULT_MAXSIZE = 1024   # objects: a service's working set of maps, ~100 train maps, a batch's


class IdentityCache:
    def __init__(self, maxsize: int = DEFAULT_MAXSIZE):
        if maxsize < 1:
            raise ValueError(f"maxsize must be at least 1, not {maxsize}")
        self.maxsize = maxsize
        self._entries: OrderedDict[int, tuple[Any, Any]] = OrderedDict()  # id -> (obj, value)

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, obj) -> bool:
        entry = self._entries.get(id(obj))
        return entry is not None and entry[0] is obj

    def get(self, obj, default=None):
        """The value stored for ``obj`` (this object, not an equal one), else ``default``."""
        entry = self._entries.get(id(obj))
        if entry is None or entry[0] is not obj:
            return default
        self._entries.move_to_end(id(obj))
        return entry[1]

    def put(self, obj, value):
        """Store ``value`` for ``obj``, dropping the least recently used entries past maxsize;
        returns ``value``."""
        self._entries[id(obj)] = (obj, value)
        self._entries.move_to_end(id(obj))
        while len(self._entries) > self.maxsize:
            self._entries.popitem(last=False)
        return value

    def get_or_make(self, obj, make: Callable[[Any], Any]):
        """The value for ``obj``, made with ``make(obj)`` and stored on a miss."""
        entry = self._entries.get(id(obj))
        if entry is not None and entry[0] is obj:
            self._entries.move_to_end(id(obj))
            return entry[1]
        return self.put(obj, make(obj))

    def clear(self) -> None:
        self._entries.clear()

    def by_id(self) -> "_ByIdView":
        """This cache as the plain dict ``id(obj) -> (obj, value)`` that
        ``Translator.encode_graphs`` reads and fills (it predates this module and checks
        identity itself). Make one view per call: it also holds what it stored during that call,
        so an eviction cannot drop a row the same batch still reads."""
        return _ByIdView(self)


class _ByIdView:
    def __init__(self, cache: IdentityCache):
        self._cache = cache
        self._held: dict[int, tuple[Any, Any]] = {}

    def get(self, key: int, default=None):
        entry = self._held.get(key) or self._cache._entries.get(key)
        if entry is None:
            return default
        if key in self._cache._entries:
            self._cache._entries.move_to_end(key)
        return entry

    def __getitem__(self, key: int):
        entry = self.get(key)
        if entry is None:
            raise KeyError(key)
        return entry

    def __setitem__(self, key: int, entry: tuple[Any, Any]) -> None:
        obj, value = entry
        if key != id(obj):
            raise KeyError(f"key {key} is not id() of the object stored")
        self._held[key] = entry
        self._cache.put(obj, value)
