"""One cache for values derived from an object, looked up by that very object.

Maps (and the example lists of a split) are compared by identity, never by equality: two maps
with the same triplets may be different requests, and hashing a 5,000-triplet map to find its
graph encoding would cost more than encoding it. So every cache of this kind in navplan (a map's
index tensors, its graph encoding, its masks, a split's digest) is an :class:`IdentityCache`:

- keyed by ``id(obj)``, holding ``obj`` itself beside the value, so the object cannot be freed
  and its id reused by another object while the entry lives (and a lookup checks identity too);
- bounded: at most ``maxsize`` objects, the least recently used dropped first; and, where
  ``max_bytes`` is given (every cache a long-running service or node holds), at most that many
  bytes, each entry weighed when it is stored (:func:`approx_bytes` of the value and of the
  object it keeps alive). A count alone did not bound memory: one 24,000-room inline map
  costs ~230 MB of caches, so 1,024 of them had no bound worth the name;
- thread-safe: the service's two lanes and the ROS node's worker share caches, and a lookup
  (find, then mark as recently used) must not meet another thread's eviction between the two.
  ``make`` runs outside the lock, so a slow one does not hold up other lookups (two threads
  may then both make a value; the last stored wins, and either is right).
"""
from __future__ import annotations

import sys
import threading
from collections import OrderedDict
from typing import Any, Callable

DEFAULT_MAXSIZE = 1024   # objects: a service's working set of maps, ~100 train maps, a batch's

# The byte budgets of the caches that live as long as a service or a ROS node: each Navigator's
# (the service has two, one a lane) graph encodings, the products kept beside them (the FC
# layer's graph half and the fusion's queries of a map, model.translator: half the graph
# cache's budget), index tensors and the names of a map's nodes the model does not know (the
# request's checks), and the map mask's rows (one for the process). Weighed by approx_bytes,
# which errs high (a 24,000-room map weighs ~158 MB and holds ~72 MB): together at most
# 2 x (512 + 256 + 256 + 64) + 256 MiB = 2.4 GiB weighed; a map each of them weighs is one map
# in memory.
# Each is big enough for the maps a service registers (a 5,000-room floor: ~65 MB of graph
# encoding and map), so those stay cached beside a stream of inline maps.
GRAPH_CACHE_BYTES = 512 << 20
BATCH_CACHE_BYTES = 256 << 20
MASK_ROWS_BYTES = 256 << 20
MAP_CHECKS_BYTES = 64 << 20


class IdentityCache:
    def __init__(self, maxsize: int = DEFAULT_MAXSIZE, *, max_bytes: int | None = None,
                 weigh: Callable[[Any, Any], int] | None = None):
        """``max_bytes``: the most bytes the entries may hold together, each weighed by
        ``weigh(obj, value)`` (default :func:`approx_bytes` of both) when stored; the most
        recently stored entry is kept even where it alone is over (the request in hand needs
        it), the others dropped least recently used first."""
        if maxsize < 1:
            raise ValueError(f"maxsize must be at least 1, not {maxsize}")
        self.maxsize = maxsize
        self.max_bytes = max_bytes
        self._weigh = weigh or (lambda obj, value: approx_bytes(obj) + approx_bytes(value))
        self.nbytes = 0          # what the entries weigh together (with max_bytes only)
        # id -> (obj, value, bytes)
        self._entries: OrderedDict[int, tuple[Any, Any, int]] = OrderedDict()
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
        """Store ``value`` for ``obj``, dropping the least recently used entries past maxsize
        (and max_bytes); returns ``value``."""
        size = self._weigh(obj, value) if self.max_bytes is not None else 0  # outside the lock
        with self._lock:
            old = self._entries.pop(id(obj), None)
            if old is not None:
                self.nbytes -= old[2]
            self._entries[id(obj)] = (obj, value, size)
            self.nbytes += size
            while len(self._entries) > self.maxsize or (
                    self.max_bytes is not None and self.nbytes > self.max_bytes
                    and len(self._entries) > 1):
                self.nbytes -= self._entries.popitem(last=False)[1][2]
        return value

    def put_unless_over(self, obj, value):
        """:meth:`put`, except that an entry weighing more than ``max_bytes`` alone is not
        stored (nor does it push the others out): for a value the caller holds for its own
        request anyway and that costs more to keep than to make again (a 100,000-room map's
        graph encoding, ~600 MB). Returns ``value``."""
        if self.max_bytes is not None and self._weigh(obj, value) > self.max_bytes:
            return value
        return self.put(obj, value)

    def get_or_make(self, obj, make: Callable[[Any], Any]):
        """The value for ``obj``, made with ``make(obj)`` and stored on a miss."""
        found, value = self._lookup(obj)
        return value if found else self.put(obj, make(obj))

    def clear(self) -> None:
        with self._lock:
            self._entries.clear()
            self.nbytes = 0


def approx_bytes(x, depth: int = 6) -> int:
    """About the memory ``x`` holds: a tensor its storage, containers and objects their
    parts (a long list or dict weighed by its first 64 items), down to ``depth`` levels.
    Shared parts count once per holder, so it errs high; it is a budget, not a measurement."""
    import torch   # already loaded wherever a cache holds tensors
    if isinstance(x, torch.Tensor):
        return x.untyped_storage().nbytes() + 100
    if hasattr(type(x), "approx_nbytes"):   # an object that knows its weight (maps.graph.Map)
        return x.approx_nbytes()
    size = sys.getsizeof(x)
    if depth == 0 or isinstance(x, (str, bytes, int, float, bool, type(None))):
        return size
    if isinstance(x, dict):
        items = list(_sample(x.items(), len(x)))
        part = sum(approx_bytes(k, depth - 1) + approx_bytes(v, depth - 1) for k, v in items)
        return size + _scaled(part, len(items), len(x))
    if isinstance(x, (list, tuple, set, frozenset)):
        items = list(_sample(x, len(x)))
        part = sum(approx_bytes(v, depth - 1) for v in items)
        return size + _scaled(part, len(items), len(x))
    fields = getattr(x, "__dict__", None)
    if fields is not None:
        return size + approx_bytes(fields, depth - 1)
    slots = [s for c in type(x).__mro__ for s in getattr(c, "__slots__", ())]
    return size + sum(approx_bytes(getattr(x, s, None), depth - 1) for s in slots)


_SAMPLE = 64


def _sample(items, n):
    it = iter(items)
    return (next(it) for _ in range(min(n, _SAMPLE)))


def _scaled(part: int, seen: int, n: int) -> int:
    return part if seen == n or seen == 0 else part * n // seen
