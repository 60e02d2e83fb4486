"""Requests that arrive together decoded together: :class:`Batcher`'s worker tasks drain
their queues into batches and run each in a thread, so the event loop keeps accepting requests
while torch works."""
from __future__ import annotations

import asyncio

from ...api import MAX_ALTERNATIVES

MAX_ATTENTION = 50_000     # attention weights in one answer (~0.4 MB of JSON)
LARGE_TRIPLETS = 400       # maps above this are decoded in the large-request lane


class Batcher:
    """Collects prepared requests and decodes them in batches, one batch at a time per lane.

    Two lanes, each a queue, a worker task and its own Navigator (same model, own caches and
    lock): requests on maps of more than ``large_triplets`` triplets go to the "large" lane,
    one at a time; all others to the "small" lane, batched. A 5,000-triplet map then costs the
    small requests a share of the CPU, not a place in the queue behind it."""

    def __init__(self, navigator, max_batch: int = 32, gather_s: float = 0.005,
                 large_triplets: int = LARGE_TRIPLETS, max_attention: int | None = MAX_ATTENTION):
        self.navigator = navigator
        self.gather_s = gather_s
        self.max_batch = max_batch
        self.large_triplets = large_triplets
        self.max_attention = max_attention
        self.lanes: dict = {}
        self.tasks: list[asyncio.Task] = []
        self.batches = 0
        self.items = 0
        self.in_flight = 0       # requests submitted and not answered yet

    def start(self):
        fork = getattr(self.navigator, "fork", None)
        for name, nav, size in (("small", self.navigator, self.max_batch),
                                ("large", fork() if fork else self.navigator, 1)):
            q: asyncio.Queue = asyncio.Queue()
            self.lanes[name] = q
            self.tasks.append(asyncio.get_running_loop().create_task(self._worker(q, nav, size)))

    async def stop(self):
        for task in self.tasks:
            task.cancel()
            try:
                await task
            except (asyncio.CancelledError, Exception):
                pass

    def lane_of(self, prepared) -> str:
        return "large" if len(prepared.map.triplets) > self.large_triplets else "small"

    async def submit(self, prepared, decoder, attention: bool):
        if not self.lanes:
            self.start()
        fut = asyncio.get_running_loop().create_future()
        self.in_flight += 1
        try:
            await self.lanes[self.lane_of(prepared)].put((prepared, decoder, attention, fut))
            return await fut
        finally:
            self.in_flight -= 1

    async def _worker(self, queue: asyncio.Queue, navigator, max_batch: int):
        while True:
            first = await queue.get()
            items = [first]
            # let requests that arrive together join, waiting at most ``gather_s``, and only
            # while others are in flight: a lone client's every request paid the whole wait
            wait = self.gather_s if self.in_flight > 1 else 0.0
            deadline = asyncio.get_running_loop().time() + wait
            while len(items) < max_batch:
                if not queue.empty():
                    items.append(queue.get_nowait())
                    continue
                left = deadline - asyncio.get_running_loop().time()
                if left <= 0:
                    break
                try:
                    items.append(await asyncio.wait_for(queue.get(), left))
                except asyncio.TimeoutError:
                    break
            groups: dict = {}
            for it in items:
                groups.setdefault((it[1], it[2]), []).append(it)
            for (decoder, attention), group in groups.items():
                live = [g for g in group if not g[3].done()]
                if not live:
                    continue
                try:
                    results = await asyncio.to_thread(
                        navigator.run, [g[0] for g in live], decoder, attention,
                        attention_limit=self.max_attention, alternatives=MAX_ALTERNATIVES)
                except Exception as e:   # a NavplanError or a bug: every waiter hears it
                    for g in live:
                        if not g[3].done():
                            g[3].set_exception(e)
                    continue
                self.batches += 1
                self.items += len(live)
                for g, r in zip(live, results):
                    if not g[3].done():
                        g[3].set_result(r)
