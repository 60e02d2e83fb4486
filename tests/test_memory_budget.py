"""The service's memory is bounded by bytes: inline maps are new objects each request, and the
caches that keep each map's encodings (navplan.core.cache: IdentityCache with max_bytes) drop the
old ones once their byte budget is full, so posting big maps again and again leaves the
process's memory where it settled. Bounded by a count of 1,024 maps, the same 880 KB map
posted 8 times grew the server by 230 MB a post (1.72 -> 3.69 GB)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

from navplan.core.cache import IdentityCache, approx_bytes
from conftest import tiny_checkpoint

ROOT = Path(__file__).resolve().parents[1]

# In a process of its own (a clean measure of its memory): the service with small budgets,
# so that they fill within a few posts, and the memory (VmRSS) after each post. The large-lane
# process (lane_worker.py) keeps the same caches; here they are the server's own.
SERVICE = textwrap.dedent("""
    import json, sys
    sys.path.insert(0, {tests!r})
    import navplan.api as api, navplan.decode.mask as mask
    from fastapi.testclient import TestClient
    from conftest import big_layout
    from navplan.apps.http.serve import create_app
    api.GRAPH_CACHE_BYTES = api.BATCH_CACHE_BYTES = mask.MASK_ROWS_BYTES = {budget}

    def rss_mb():
        for line in open("/proc/self/status"):
            if line.startswith("VmRSS"):
                return int(line.split()[1]) / 1024
    nav = api.Navigator.load({model!r}, threads=1)
    nav.path = None     # no large-lane process: these maps are decoded (and cached) in this one
    doc = big_layout({rooms})
    out = []
    with TestClient(create_app(nav, {{}})) as c:
        for i in range({posts}):
            r = c.post("/translate", json={{"instruction": "go out and turn left",
                                            "map": doc, "start": "O-1"}})
            assert r.status_code == 200, r.text
            out.append(rss_mb())
    print(json.dumps(out))
""")


def posted_rss(model: Path, budget: int, rooms: int = 1500, posts: int = 24) -> list[float]:
    code = SERVICE.format(tests=str(ROOT / "tests"), model=str(model), budget=budget,
                          rooms=rooms, posts=posts)
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "OMP_NUM_THREADS": "1"}
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                       timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout.strip().splitlines()[-1])


def test_memory_settles_while_big_inline_maps_are_posted(tmp_path):
    rss = posted_rss(tiny_checkpoint(tmp_path / "m.pt"), budget=24 << 20)
    first_half = rss[len(rss) // 2] - rss[0]
    second_half = rss[-1] - rss[len(rss) // 2]
    # the budgets fill in the first posts (about a dozen: the process settles near 350 MB by
    # then, and stays there over 36); after that a post frees what the next one takes
    assert second_half < max(15.0, 0.25 * first_half), [round(x) for x in rss]


def test_the_budget_is_kept_by_bytes():
    c = IdentityCache(max_bytes=10_000, weigh=lambda obj, value: len(value))
    keys = [object() for _ in range(10)]
    for k in keys:
        c.put(k, b"x" * 3000)
    assert c.nbytes <= 10_000 and len(c) == 3 and keys[-1] in c
    big = object()
    c.put(big, b"x" * 50_000)           # alone over: kept (the request in hand needs it)
    assert len(c) == 1 and big in c and c.nbytes == 50_000
    c.put(big, b"y")                     # stored again: weighed again
    assert c.nbytes == 1


def test_a_value_over_the_budget_alone_is_not_kept_where_the_caller_says_so():
    """A 100,000-room map's graph encoding (~600 MB) is over the graph cache's budget alone:
    kept, it stayed alive through the map's decoding (and after), the biggest part of its
    peak memory. ``put_unless_over`` hands it back without storing it, nor dropping others."""
    c = IdentityCache(max_bytes=10_000, weigh=lambda obj, value: len(value))
    small, big = object(), object()
    c.put(small, b"x" * 3000)
    value = b"x" * 50_000
    assert c.put_unless_over(big, value) is value
    assert big not in c and small in c and c.nbytes == 3000
    assert c.put_unless_over(big, b"y") == b"y" and big in c and c.nbytes == 3001


def test_approx_bytes_errs_high_on_a_map():
    import gc
    from conftest import big_layout
    from navplan.maps.mapfile import map_from_obj

    def rss():
        for line in open("/proc/self/status"):
            if line.startswith("VmRSS"):
                return int(line.split()[1]) * 1024
    gc.collect()
    before = rss()
    m = map_from_obj(big_layout(3000), source="map")
    gc.collect()
    held = rss() - before
    assert approx_bytes(m) >= held > 0 or held <= 0     # RSS may not move for small maps
    assert approx_bytes(m) > 50 * len(m.triplets)


def test_translating_sums_a_nodes_parts_without_the_parts_tensor_bit_for_bit(monkeypatch):
    """Under no_grad the graph encoder sums a compound node's part embeddings a slice of
    triplets at a time (no (G, M, 2, parts, h) tensor: 4 KB a triplet); what its recurrence
    reads is what the one lookup training makes gives, bit for bit, for parts of every width
    and padding."""
    import torch
    import navplan.model.encoders as encoders
    from navplan.model.encoders import GraphEncoder
    monkeypatch.setattr(encoders, "PARTS_CHUNK", 7)        # slices of 7 of the 40 triplets
    torch.manual_seed(0)
    enc = GraphEncoder(n_nodes=50, n_behaviors=12, n_attributes=5, hidden=16, dropout=0.0).eval()
    seen = []
    enc.gru.register_forward_pre_hook(lambda mod, args: seen.append(args[0].detach().clone()))
    for width in (1, 3, 5, 8, 13):
        triplets = torch.randint(1, 12, (3, 40, 3))
        parts = torch.randint(0, 50, (3, 40, 2, width))
        parts[1, 17:] = 0                                   # padding rows
        lens = torch.tensor([40, 17, 1])
        attributes = torch.zeros(3, 40, 0, dtype=torch.long)
        seen.clear()
        with torch.no_grad():
            enc(triplets, lens, attributes, parts)
        with torch.enable_grad():
            enc(triplets, lens, attributes, parts)
        assert torch.equal(seen[0], seen[1]), width
