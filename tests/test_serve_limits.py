"""The service under big maps: the attention part of an answer is bounded, and a request on a
big map is decoded in its own lane so small requests do not queue behind it."""
from __future__ import annotations

import asyncio
import json
import time
from types import SimpleNamespace

import pytest

from navplan.api import Navigator
from navplan.apps.http.batcher import Batcher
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


def test_a_big_inline_map_is_read_and_decoded_in_the_lane_process(tmp_path):
    """Its seconds of Python (checking the map, building its tensors) held this process's
    interpreter lock: ten of them beside 150 small requests made those 6x slower (median
    7.0-7.5 s against 1.2 s alone); in the lane's process 1.3-1.5x (scripts/lane_check.py).
    The answer is the one the API gives, and so are its errors."""
    from fastapi.testclient import TestClient
    from conftest import EXAMPLES, big_layout
    from navplan.apps.http.serve import create_app, estimated_triplets
    model = tiny_checkpoint(tmp_path / "tiny.pt")
    nav = Navigator.load(model, threads=None)
    doc = big_layout(300)
    assert estimated_triplets(doc) > 400
    text = "go out of the office and turn left then walk down the corridor"
    body = {"instruction": text, "map": doc, "start": "O-1", "attention": True}
    in_process = Navigator.load(model, threads=None)
    in_process.path = None       # no lane process: the in-process large lane decodes it
    with TestClient(create_app(in_process, {})) as c:
        want = c.post("/translate", json=body).json()
    with TestClient(create_app(nav, {"floor": EXAMPLES / "floor.json"}, warm_lane=True)) as c:
        r = c.post("/translate", json=body)
        assert r.status_code == 200, r.text
        assert r.json() == want and want["map"] == "big"
        health = c.get("/healthz").json()
        assert health["translated"] == 1 and health["batches"] == 0   # not this process's
        bad = c.post("/translate", json={"instruction": text, "map": doc, "start": "X-9"})
        assert bad.status_code == 422 and "start node is not in map big" in bad.json()["detail"]
        small = c.post("/translate", json={"instruction": text, "map": "floor", "start": "O-0"})
        assert small.status_code == 200 and c.get("/healthz").json()["batches"] == 1
        # an instruction that cannot be translated never makes the trip
        empty = c.post("/translate", json={"instruction": " ", "map": doc, "start": "O-1"})
        assert empty.status_code == 422 and "empty" in empty.json()["detail"]


def test_estimated_triplets_err_high():
    from conftest import EXAMPLES, big_layout
    from navplan.apps.http.serve import estimated_triplets
    from navplan.maps.mapfile import map_from_obj
    for doc in (json.loads((EXAMPLES / "floor.json").read_text()), big_layout(60),
                big_layout(2000)):
        assert estimated_triplets(doc) >= len(map_from_obj(doc, source="m").triplets)
    assert estimated_triplets({"nodes": [], "edges": [{}] * 7}) == 7
    assert estimated_triplets("no map") == estimated_triplets({"corridors": 3}) == 0


def test_the_lane_process_reads_every_field_of_the_request(tmp_path):
    """The lane must answer as the batches do: a start pose and alternatives reach it (they
    were dropped on the way: the lane answered from no start, with three plans), and POST
    /route on a big inline map is read there too."""
    from fastapi.testclient import TestClient
    from conftest import EXAMPLES, big_layout
    from navplan.apps.http.serve import create_app
    model = tiny_checkpoint(tmp_path / "tiny.pt")
    doc = big_layout(300)
    text = "go out of the office and turn left then walk down the corridor"
    in_process = Navigator.load(model, threads=None)
    in_process.path = None       # no lane process: the in-process large lane decodes it
    with TestClient(create_app(in_process, {})) as c:
        first = c.post("/translate", json={"instruction": text, "map": doc, "start": "O-1"})
        pose = {k: first.json()["poses"][0][k] for k in ("x", "y", "yaw")}   # O-1's own pose
        posed = {"instruction": text, "map": doc, "start_pose": pose, "alternatives": 2}
        want = c.post("/translate", json=posed).json()
        route = {"map": doc, "to": "O-40", "start_pose": pose}
        want_route = c.post("/route", json=route).json()
    assert want["start"] == "O-1" and want["start_pose"]["how"] == "in room"
    assert len(want["alternatives"]) == 2 and want_route["end_room"] == "O-40"
    nav = Navigator.load(model, threads=None)
    with TestClient(create_app(nav, {"floor": EXAMPLES / "floor.json"}, warm_lane=True)) as c:
        r = c.post("/translate", json=posed)
        assert r.status_code == 200, r.text
        assert r.json() == want
        r = c.post("/route", json=route)
        assert r.status_code == 200, r.text
        assert r.json() == want_route
        health = c.get("/healthz").json()
        assert health["translated"] == 1 and health["batches"] == 0   # a route decodes nothing
        bad = c.post("/route", json={**route, "to": "attic"})
        assert bad.status_code == 422 and "attic" in bad.json()["detail"]


def test_the_lane_worker_refuses_a_field_it_does_not_read():
    """A field added to POST /translate and not to the worker is a bug answered as one, never
    an answer made without it."""
    from navplan.apps.http.lane_worker import answer_one
    status, value = answer_one(None, {
        "task": "translate", "instruction": "go", "map": {}, "start": "O-0", "start_pose": None,
        "alternatives": 3, "decoder": "masked", "attention": False, "attention_limit": None,
        "speed": "fast"})
    assert status == "bug" and "does not read ['speed']" in value
    status, value = answer_one(None, {"task": "fly", "map": {}})
    assert status == "bug" and "does not read" in value


def test_a_request_past_the_large_lane_budget_is_a_504_and_frees_the_lane(tmp_path):
    """With no budget one 0.8 MB inline map held the lane 46 s, and every big map behind it
    waited. Past --large-timeout the request is answered 504, naming the budget and the
    map's size, the lane's process is started again, and the next request is answered; the
    small lane never waits on it."""
    from fastapi.testclient import TestClient
    from conftest import EXAMPLES, big_layout
    from navplan.apps.http.serve import create_app, estimated_triplets
    nav = Navigator.load(tiny_checkpoint(tmp_path / "tiny.pt"), threads=None)
    doc = big_layout(300)
    text = "go out of the office and turn left then walk down the corridor"
    body = {"instruction": text, "map": doc, "start": "O-1"}
    app = create_app(nav, {"floor": EXAMPLES / "floor.json"}, warm_lane=True,
                     large_timeout_s=0.01)      # no answer comes back within 10 ms
    with TestClient(app) as c:
        t0 = time.perf_counter()
        r = c.post("/translate", json=body)
        assert time.perf_counter() - t0 < 5.0
        assert r.status_code == 504, r.text
        answer = r.json()
        assert answer["budget_s"] == 0.01 and answer["triplets"] == estimated_triplets(doc)
        assert "budget (0.01 s, the server's --large-timeout)" in answer["detail"]
        assert f"about {estimated_triplets(doc):,} triplets" in answer["detail"]
        inner = app
        while not hasattr(inner, "state"):     # inside the body limit's middleware
            inner = inner.app
        lane = inner.state.large_lane
        assert lane.stopped == 1 and lane.translated == 0
        small = c.post("/translate", json={"instruction": text, "map": "floor", "start": "O-0"})
        assert small.status_code == 200
        routed = c.post("/route", json={"map": doc, "to": "O-40", "start": "O-1"})
        assert routed.status_code == 504 and lane.stopped == 2
        lane.budget_s = 120.0     # the lane was freed: the next request is answered
        r = c.post("/translate", json=body)
        assert r.status_code == 200, r.text
        assert lane.translated == 1


def test_a_lone_request_does_not_wait_for_others_to_join_its_batch():
    """The small lane waited up to its gather time for more requests on every one: a lone
    client over a kept-open connection paid it each time (5 ms of a 20 ms answer). It waits
    only while other requests are in flight, and those still share a batch."""
    log = []

    async def go():
        b = Batcher(SlowNavigator(log), max_batch=8, large_triplets=50, gather_s=0.5)
        b.start()
        t0 = time.monotonic()
        await b.submit(SimpleNamespace(instruction="one", map=corridor_map(3)), "masked", False)
        alone = time.monotonic() - t0
        small = [SimpleNamespace(instruction=f"s{i}", map=corridor_map(3)) for i in range(5)]
        await asyncio.gather(*(b.submit(s, "masked", False) for s in small))
        await b.stop()
        return alone, b.batches

    alone, batches = asyncio.run(go())
    assert alone < 0.3
    assert batches <= 3          # the five arriving together were decoded in one or two
