"""The service under big maps: the attention part of an answer is bounded, and a request on a
big map is decoded in its own lane so small requests do not queue behind it."""
from __future__ import annotations

import asyncio
import time
from types import SimpleNamespace

import pytest

from navplan.api import Navigator
from navplan.apps.http.serve import Batcher
from navplan.maps.graph import Map, Triplet
from conftest import tiny_checkpoint


def corridor_map(n: int) -> Map:
    """O-0 -> C-0 -> C-1 -> ... : ``n`` + 1 triplets, no ambiguity."""
    trips = [Triplet("O-0", "ool", "C-0")]
    trips += [Triplet(f"C-{i}", "cf", f"C-{i + 1}") for i in range(n)]
    return Map(trips, name=f"corridor-{n}")


@pytest.fixture(scope="module")
def nav(tmp_path_factory):
    return Navigator.load(tiny_checkpoint(tmp_path_factory.mktemp("m") / "tiny.pt"))


def test_attention_is_bounded_and_keeps_the_most_attended_triplets(nav):
    m = corridor_map(300)
    p = nav.prepare("go out of the office and turn left then walk down the corridor", m, "O-0")
    full = nav.run([p], attention=True)[0].attention
    assert full["truncated"] is False and full["total_triplets"] == 301
    assert len(full["triplets"]) == 301 and "triplet_index" not in full
    limit = 2000
    cut = nav.run([p], attention=True, attention_limit=limit)[0].attention
    heads, words = len(cut["heads"]), len(cut["words"])
    shown = cut["triplet_index"]
    assert cut["truncated"] is True and cut["total_triplets"] == 301
    assert 0 < heads * len(shown) * words <= limit
    assert shown == sorted(shown) and len(shown) == len(cut["triplets"])
    assert cut["triplets"] == [full["triplets"][k] for k in shown]
    for h in range(heads):   # the same weights as the full answer, for the triplets shown
        assert cut["heads"][h] == [full["heads"][h][k] for k in shown]
    # the kept triplets are those with the highest weight in any head
    peak = [max(max(full["heads"][h][k]) for h in range(heads)) for k in range(301)]
    assert min(peak[k] for k in shown) >= max(peak[k] for k in range(301) if k not in shown)


class SlowNavigator:
    """Stands in for a Navigator: decoding a big map takes 1.5 s, a small one 10 ms."""

    def __init__(self, log):
        self.log = log

    def fork(self):
        return SlowNavigator(self.log)

    def run(self, prepared, decoder, attention, attention_limit=None, alternatives=None):
        big = any(len(p.map.triplets) > 50 for p in prepared)
        time.sleep(1.5 if big else 0.01)
        self.log.append(("big" if big else "small", time.monotonic()))
        return [SimpleNamespace(name=p.instruction) for p in prepared]


def test_a_big_request_does_not_stall_small_ones():
    log = []

    async def go():
        b = Batcher(SlowNavigator(log), max_batch=8, large_triplets=50)
        b.start()
        big = SimpleNamespace(instruction="big", map=corridor_map(100))
        small = [SimpleNamespace(instruction=f"s{i}", map=corridor_map(3)) for i in range(5)]
        t0 = time.monotonic()
        big_task = asyncio.ensure_future(b.submit(big, "masked", False))
        await asyncio.sleep(0.05)          # the big one is being decoded now
        done = await asyncio.gather(*(b.submit(s, "masked", False) for s in small))
        small_s = time.monotonic() - t0
        assert not big_task.done()         # the small ones did not wait for it
        assert (await big_task).name == "big"
        await b.stop()
        return [d.name for d in done], small_s

    names, small_s = asyncio.run(go())
    assert names == [f"s{i}" for i in range(5)]
    assert small_s < 1.0
    assert [k for k, _ in log][-1] == "big"
