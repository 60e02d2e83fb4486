"""One cache for values derived from an object, looked up by that very object.

Maps (and the example lists of a split) are compared by identity, never by equality: two maps
with the same triplets may be different requests, and hashing a 5,000-triplet map to find its
graph encoding would cost more than encoding it. So every cache of this kind in navplan (a map's
index tensors, its graph encoding, its masks, a split's digest) is an :class:`IdentityCache`:

- keyed by ``id(obj)``, holding ``obj`` itself beside the value, so the object cannot be freed
  and its id reused by another object while the entry lives (and a lookup checks identity too);
- bounded: at most ``maxsize`` objects, the least recently used dropped first, so a long-running
  service fed new inline maps keeps a fixed memory;
- thread-safe: the service's two lanes and the ROS node's worker share caches, and a lookup
  (find, then mark as recently used) must not meet another thread's eviction between the two.
  ``make`` runs outside the lock, so a slow one does not hold up other lookups (two threads
  may then both make a value; the last stored wins, and either is right).
"""
from __future__ import annotations

import threading
from collections import OrderedDict
from typing import Any, Callable

DEFAULT_MAXSIZE = 1024   # objects: a service's working set of maps, ~100 train maps, a batch's


class IdentityCache:
    def __init__(self, maxsize: int = DEFAULT_MAXSIZE):
        if maxsize < 1:
            raise ValueError(f"maxsize must be at least 1, not {maxsize}")
        self.maxsize = maxsize
        self._entries: OrderedDict[int, tuple[Any, Any]] = OrderedDict()  # id -> (obj, value)
        self._lock = threading.Lock()

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, obj) -> bool:
        entry = self._entries.get(id(obj))
        return entry is not None and entry[0] is obj

    def _lookup(self, obj):
        """(True, value) for ``obj`` itself, marked most recently used; else (False, None)."""
        with self._lock:
            entry = self._entries.get(id(obj))
            if entry is None or entry[0] is not obj:
                return False, None
            self._entries.move_to_end(id(obj))
            return True, entry[1]

    def get(self, obj, default=None):
        """The value stored for ``obj`` (this object, not an equal one), else ``default``."""
        found, value = self._lookup(obj)
        return value if found else default

    def put(self, obj, value):
        """Store ``value`` for ``obj``, dropping the least recently used entries past maxsize;
        returns ``value``."""
        with self._lock:
            self._entries[id(obj)] = (obj, value)
            self._entries.move_to_end(id(obj))
            while len(self._entries) > self.maxsize:
                self._entries.popitem(last=False)
        return value

    def get_or_make(self, obj, make: Callable[[Any], Any]):
        """The value for ``obj``, made with ``make(obj)`` and stored on a miss."""
        found, value = self._lookup(obj)
        return value if found else self.put(obj, make(obj))

    def clear(self) -> None:
        with self._lock:
            self._entries.clear()
