"""The web page of `navplan serve`.

First its JSON endpoints in-process (always run); then the page itself in a real headless
Chromium driven by selenium, against the real server on a free loopback port. The browser tests
check what the page shows against what POST /translate answers for the same request, and save a
screenshot each under the test's tmp_path. Without Chromium they are skipped (one line says how
to enable them).
"""
from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from pathlib import Path

import httpx
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from conftest import EXAMPLES, live_server, tiny_checkpoint

WEB = Path(__file__).resolve().parent.parent / "src" / "navplan" / "apps" / "http" / "web"

BROKEN_YAML = """\
name: broken
nodes: [O-0, C-0]
edges:
  - {from: O-0, behavior: ool, to: C-0}
  - {from: C-0, behavior: fly, to: O-0}
"""
GOOD_YAML = """\
name: little
nodes:
  - {id: O-0, kind: office}
  - {id: O-1, kind: office}
  - {id: C-0, kind: corridor}
edges:
  - {from: O-0, behavior: ool, to: C-0}
  - {from: C-0, behavior: cf, to: C-0}
  - {from: C-0, behavior: iol, to: O-1}
  - {from: O-1, behavior: oor, to: C-0}
  - {from: C-0, behavior: ior, to: O-0}
"""
INSTRUCTION = "go out of the office and turn left then walk down the corridor xylophone"


# ------------------------------------------------------------------ the JSON, in-process

@pytest.fixture(scope="module")
def floor():
    from navplan.maps.mapfile import load_map
    return load_map(EXAMPLES / "floor.json")


@pytest.fixture(scope="module")
def client(tmp_path_factory, floor):
    from fastapi.testclient import TestClient

    from navplan.api import Navigator
    from navplan.apps.http.serve import create_app
    nav = Navigator.load(tiny_checkpoint(tmp_path_factory.mktemp("web") / "tiny.pt"))
    with TestClient(create_app(nav, {"floor": floor})) as c:
        yield c


def test_page_and_its_files_are_served_and_fetch_nothing_elsewhere(client):
    r = client.get("/")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    assert '<script src="/web/app.js">' in r.text and 'href="/web/style.css"' in r.text
    for name, kind in (("app.js", "javascript"), ("style.css", "text/css")):
        a = client.get(f"/web/{name}")
        assert a.status_code == 200 and kind in a.headers["content-type"]
    assert client.get("/web/nothing.js").status_code == 404
    for f in WEB.iterdir():   # only the SVG namespace may look like an address
        text = f.read_text().replace("http://www.w3.org/2000/svg", "")
        assert not re.search(r"(https?:)?//[a-z0-9.-]+\.[a-z]{2,}", text, re.I), f.name
    assert "/" not in client.get("/openapi.json").json()["paths"]   # the page is no API


def test_drawing_gives_every_node_a_place_and_every_edge(client, floor):
    from navplan.apps.http.webui import node_xy
    d = client.get("/maps/floor/drawing").json()
    assert d["name"] == "example-floor"
    assert [n["id"] for n in d["nodes"]] == floor.nodes
    pos = node_xy(floor)
    for n in d["nodes"]:
        assert (n["x"], n["y"]) == pytest.approx(pos[n["id"]], abs=1e-4)
        assert n["room"] == (n["kind"] not in ("corridor", "hall"))
    kinds = {n["id"]: n["kind"] for n in d["nodes"]}
    assert kinds["K-0"] == "kitchen"
    assert all(k == "corridor" for n, k in kinds.items() if n.startswith("C-"))  # positions
    assert [(e["from"], e["behavior"], e["to"]) for e in d["edges"]] == \
        [(t.src, t.behavior, t.dst) for t in floor.triplets]
    # a slot's landmarks ride on the cf steps into it (the example floor has some)
    assert any(e["landmarks"] for e in d["edges"] if e["behavior"] == "cf")
    r = client.get("/maps/nowhere/drawing")
    assert r.status_code == 404 and "no map named 'nowhere'" in r.json()["detail"]


@settings(max_examples=80, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(name=st.text(alphabet=st.sampled_from(list("ab/?#% .&=+\\:") + ["é", "\u202e", "地"]),
                    min_size=1, max_size=12).filter(lambda n: n.strip() and n not in (".", "..")))
def test_any_map_name_reaches_its_drawing(client, floor, name):
    """The page asks for /maps/<encodeURIComponent(name)>/drawing; every name the server
    accepts comes back ("a/b" was a 404, "Cannot reach the server: Not Found")."""
    from urllib.parse import quote
    from fastapi.testclient import TestClient
    from navplan.apps.http.serve import create_app
    nav = client.app.app.state.navigator     # the client's app, inside its body limit
    app = create_app(nav, {name: floor, "floor": floor})
    c = TestClient(app)
    r = c.get(f"/maps/{quote(name, safe='')}/drawing")     # what encodeURIComponent sends
    assert r.status_code == 200, (name, r.text)
    assert [n["id"] for n in r.json()["nodes"]] == floor.nodes
    assert name in [m["name"] for m in c.get("/maps").json()["maps"]]


@pytest.mark.parametrize("name", [".", "..", "", "  "])
def test_a_map_name_that_cannot_be_in_a_url_is_refused_at_start(floor, name):
    from navplan.apps.cli import main
    from navplan.apps.http.serve import create_app
    from navplan.core.errors import NavplanError
    with pytest.raises(NavplanError, match="a map name must be text other than"):
        create_app(object(), {name: floor})
    if name.strip():
        assert main(["serve", "--map", f"{name}={EXAMPLES / 'floor.json'}"]) == 2


def test_map_check_reports_locations_and_gives_a_usable_map(client, floor):
    bad = client.post("/maps/check", json={"filename": "broken.yaml", "text": BROKEN_YAML}).json()
    assert bad["errors"] == 1 and bad["map"] is None and bad["doc"] is None
    err = [p for p in bad["problems"] if p["severity"] == "error"][0]
    assert (err["file"], err["line"], err["path"], err["token"]) == \
        ("broken.yaml", 5, "edges[1].behavior", "fly")
    assert "unknown behavior" in err["message"]

    good = client.post("/maps/check", json={"filename": "little.yaml", "text": GOOD_YAML}).json()
    assert good["errors"] == 0 and good["map"]["name"] == "little"
    assert {n["id"]: n["kind"] for n in good["map"]["nodes"]} == \
        {"O-0": "office", "O-1": "office", "C-0": "corridor"}
    # the map object it gives back is what /translate takes inline
    r = client.post("/translate", json={"instruction": "go out", "map": good["doc"],
                                        "start": "O-0"})
    assert r.status_code == 200 and r.json()["map"] == "little"

    graph = client.post("/maps/check", json={"filename": "floor.graph",
                                             "text": floor.to_line() + "\n"}).json()
    assert graph["errors"] == 0 and len(graph["map"]["edges"]) == len(floor.triplets)
    assert graph["map"]["name"] == "floor"

    js = client.post("/maps/check", json={"filename": "x.json", "text": "{\n  nope"}).json()
    assert js["errors"] == 1 and js["problems"][0]["line"] == 2
    assert "not valid JSON" in js["problems"][0]["message"]
    ext = client.post("/maps/check", json={"filename": "floor.txt", "text": "x"}).json()
    assert ext["errors"] == 1 and "unknown map file format" in ext["problems"][0]["message"]
    assert client.post("/maps/check", json={"text": "x"}).status_code == 422


def layout_map_files(floor) -> dict[str, str]:
    """The example floor in each format a user may upload: its JSON as written, and the YAML
    and .graph that `navplan map convert` writes (a `navplan map export` file is such a YAML)."""
    from navplan.maps.mapfile import dump_doc, load_doc
    doc = load_doc(EXAMPLES / "floor.json")
    return {"floor.json": (EXAMPLES / "floor.json").read_text(),
            "floor.yaml": dump_doc(doc, "yaml"), "floor.graph": dump_doc(doc, "graph")}


@pytest.mark.parametrize("filename", ["floor.json", "floor.yaml", "floor.graph"])
def test_an_uploaded_layout_map_translates_as_the_registered_one(client, floor, filename):
    """/maps/check once handed the page a layout map as position-graph nodes ("C-0 nt O-0 O-1
    E"), which /translate refuses as inline node ids: the page could draw it, not translate."""
    text = layout_map_files(floor)[filename]
    got = client.post("/maps/check", json={"filename": filename, "text": text}).json()
    assert got["errors"] == 0 and "corridors" in got["doc"]
    assert [(e["from"], e["behavior"], e["to"]) for e in got["map"]["edges"]] == \
        [(t.src, t.behavior, t.dst) for t in floor.triplets]
    body = {"instruction": INSTRUCTION, "start": "O-3", "decoder": "masked"}
    inline = client.post("/translate", json={**body, "map": got["doc"]})
    assert inline.status_code == 200, inline.text
    registered = client.post("/translate", json={**body, "map": "floor"}).json()
    # a .graph line holds triplets only: the floor's named places do not survive it
    skip = {"map"} | ({"places"} if filename.endswith(".graph") else set())
    assert {k: v for k, v in inline.json().items() if k not in skip} == \
        {k: v for k, v in registered.items() if k not in skip}


def test_examples_are_the_bundled_ones_on_the_registered_floor(client):
    from navplan.apps.instructions import read_examples
    ex = client.get("/examples").json()["examples"]
    assert [(e["start"], e["instruction"]) for e in ex] == \
        [(s, t) for _, s, t in read_examples()]
    assert {e["map"] for e in ex} == {"floor"}


def test_closures_are_marked_where_the_pictures_draw_them(client, floor):
    """POST /maps/closures: the shapes the floor-plan pictures draw for the same closures
    (floorplan.closure_shapes), in the drawing's units; on a graph map the closed nodes."""
    import yaml

    from navplan.apps.draw.floorplan import Plan, closure_shapes, layout_of_map
    from navplan.maps.closures import parse_closures
    tokens = ["O-2", "C-0@4-5"]
    r = client.post("/maps/closures", json={"map": "floor", "closed": tokens})
    assert r.status_code == 200, r.text
    got = r.json()
    want = closure_shapes(Plan(layout_of_map(floor)), parse_closures(tokens, floor))
    assert got["crosses"] == [pytest.approx(list(p), abs=1e-3) for p in want["crosses"]]
    assert len(got["stretches"]) == 2 and got["nodes"] == []
    assert [c["what"] for c in got["closures"]] == ["the door of O-2", "C-0, slots 4 to 5"]
    bad = client.post("/maps/closures", json={"map": "floor", "closed": ["C-0@99"]})
    assert bad.status_code == 422 and "slot 99 is outside corridor C-0" in bad.json()["detail"]
    graph = client.post("/maps/closures", json={"map": yaml.safe_load(GOOD_YAML),
                                                "closed": ["C-0"]}).json()
    assert graph["nodes"] == ["C-0"] and graph["crosses"] == graph["stretches"] == []


CLINIC = Path(__file__).resolve().parent.parent / "data" / "buildings" / "clinic.map.yaml"


def test_a_building_is_drawn_a_storey_at_a_time_and_its_upload_translates(floor,
                                                                          tmp_path_factory):
    """A registered building's drawing and an uploaded one's: a drawing a storey; the upload's
    document routes across storeys as the registered building does; its closures are marked
    a storey each, a closed link on both."""
    from fastapi.testclient import TestClient

    from navplan.api import Navigator
    from navplan.apps.http.serve import create_app
    from navplan.maps.mapfile import load_building
    clinic = load_building(CLINIC)
    nav = Navigator.load(tiny_checkpoint(tmp_path_factory.mktemp("webb") / "tiny.pt"))
    with TestClient(create_app(nav, {"clinic": CLINIC})) as c:
        drawing = c.get("/maps/clinic/drawing").json()
        assert [s["level"] for s in drawing["storeys"]] == [0, 1]
        for s in drawing["storeys"]:
            assert sorted(n["id"] for n in s["drawing"]["nodes"]) == \
                sorted(clinic.storeys[s["level"]].map.nodes)
        up = c.post("/maps/check", json={"filename": "clinic.map.yaml",
                                         "text": CLINIC.read_text()}).json()
        assert up["errors"] == 0 and up["map"] == drawing and "2 storeys" in up["building"]
        body = {"to": "O-14", "start": "O-1"}
        assert c.post("/route", json={**body, "map": up["doc"]}).json() == \
            c.post("/route", json={**body, "map": "clinic"}).json()
        marks = c.post("/maps/closures", json={"map": up["doc"],
                                               "closed": ["lift-A", "C-3@5"]}).json()
        assert sorted(marks["storeys"]) == ["0", "1"]
        assert len(marks["storeys"]["0"]["crosses"]) == 1          # the lift's door
        assert len(marks["storeys"]["1"]["crosses"]) == 1 and \
            len(marks["storeys"]["1"]["stretches"]) == 1
        assert [m["what"] for m in marks["closures"]] == ["C-3, slot 5", "the lift lift-A"]


# ------------------------------------------------------------------ the page, in Chromium

def walking_checkpoint(path: Path) -> Path:
    """The tiny model with <eos> made unlikely, so that its plans run to max_decode_len (6)
    behaviors: something to step through, not a single step."""
    import torch

    from navplan.translate.checkpoint import load_checkpoint, model_state, save_atomic
    net, ckpt = load_checkpoint(tiny_checkpoint(path))
    behaviors = net.vocabs.behaviors
    eos = list(getattr(behaviors, "itos", behaviors)).index("<eos>")
    with torch.no_grad():
        net.decoder.out.bias[eos] -= 30.0
    save_atomic(model_state(net, ckpt.get("manifest", {}), epoch=0), path)
    return path


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")
try:
    import selenium  # noqa: F401
    HAVE_SELENIUM = True
except ImportError:
    HAVE_SELENIUM = False
MISSING = None if (CHROMIUM and CHROMEDRIVER and HAVE_SELENIUM) else (
    "browser tests need Chromium: apt-get install chromium chromium-driver, and selenium "
    "(pip install -e '.[test]')")
# .ci/run sets this: there a missing browser is a failure, not a skip
REQUIRED = os.environ.get("NAVPLAN_BROWSER_TESTS") == "require"
browser_only = pytest.mark.skipif(bool(MISSING) and not REQUIRED, reason=MISSING or "")


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    ckpt = walking_checkpoint(tmp_path_factory.mktemp("websrv") / "walker.pt")
    yield from live_server(["--model", str(ckpt), "--map", f"floor={EXAMPLES / 'floor.json'}"],
                           start_timeout=120)


@pytest.fixture(scope="module")
def chrome():
    if MISSING:
        pytest.fail(f"NAVPLAN_BROWSER_TESTS=require, but {MISSING}")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    # the network is closed: nothing may try to reach out (updates, sync, QUIC probes)
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--window-size=1400,1000"):
        opts.add_argument(flag)
    profile = tempfile.mkdtemp(prefix="navplan-chromium-")
    opts.add_argument(f"--user-data-dir={profile}")
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    driver.set_page_load_timeout(30)
    yield driver
    driver.quit()
    shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture
def page(chrome, server):
    """The page freshly loaded at 1400x1000, its map drawn."""
    from selenium.webdriver.support.ui import WebDriverWait
    chrome.set_window_size(1400, 1000)
    chrome.get(server + "/")
    WebDriverWait(chrome, 20).until(lambda d: d.execute_script(
        "return document.querySelectorAll('#nodes .node').length"))
    return chrome


def by_css(d, css):
    from selenium.webdriver.common.by import By
    return d.find_elements(By.CSS_SELECTOR, css)


def until(d, fn, timeout=20):
    from selenium.webdriver.support.ui import WebDriverWait
    return WebDriverWait(d, timeout).until(lambda _: fn())


def settle(d, action):
    """Run ``action`` (a click, a key) and wait until the page says it is done or failed."""
    d.execute_script("document.getElementById('status').dataset.status = 'waiting'")
    action()
    until(d, lambda: d.find_element("id", "status").get_attribute("data-status")
          in ("done", "error"))
    return d.find_element("id", "status").get_attribute("data-status")


def shot(d, tmp_path, name):
    """A screenshot of the whole page (the window stretched to its height)."""
    w = d.get_window_size()["width"]
    for _ in range(3):   # a taller window lets the map grow (75vh): measure again
        h = d.execute_script("return document.documentElement.scrollHeight")
        d.set_window_size(w, min(h + 140, 4000))
    d.execute_script("window.scrollTo(0, 0)")
    path = tmp_path / f"{name}.png"
    d.save_screenshot(str(path))
    assert path.stat().st_size > 10_000
    return path


def api_translate(server, **body):
    body = {"map": "floor", "attention": True, "decoder": "masked", **body}
    r = httpx.post(server + "/translate", json=body, timeout=30)
    assert r.status_code == 200, r.text
    return r.json()


def expected_steps(m, start, behaviors):
    """(step, from, behavior, to) for every edge a plan may use: the PNG pictures' function."""
    from navplan.apps.draw.show import path_edges
    return sorted((str(s), u, b, v) for s, u, b, v in path_edges(m, start, behaviors))


def drawn_steps(d):
    return sorted(tuple(g.get_attribute(f"data-{k}") for k in ("step", "from", "behavior", "to"))
                  for g in by_css(d, "#path .step"))


def ring_nodes(d):
    return sorted(c.get_attribute("data-id") for c in by_css(d, "#here .ring"))


def as_list(n):
    return n if isinstance(n, list) else [n]


def translate_in_page(d, start, instruction, decoder=None):
    from selenium.webdriver.common.by import By
    by_css(d, f'#nodes .node[data-id="{start}"]')[0].click()
    box = d.find_element(By.ID, "instruction")
    box.clear()
    box.send_keys(instruction)
    if decoder:
        by_css(d, f'input[name="decoder"][value="{decoder}"]')[0].click()
    return settle(d, d.find_element(By.ID, "translate").click)


@browser_only
def test_plan_drawn_and_shown_as_the_api_answers(page, server, floor, tmp_path):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys
    d = page
    assert d.find_element("id", "map-select").get_attribute("value") == "floor"
    assert len(by_css(d, "#nodes .node")) == len(floor.nodes)
    assert translate_in_page(d, "O-0", INSTRUCTION) == "done"
    # the click set the start: on the map and in the start list
    assert by_css(d, '#nodes .node.start')[0].get_attribute("data-id") == "O-0"
    assert d.find_element("id", "start-select").get_attribute("value") == "O-0"

    a = api_translate(server, instruction=INSTRUCTION, start="O-0")
    n = len(a["behaviors"])
    assert n >= 3, "the walking model should give a plan to step through"
    assert [li.get_attribute("data-behavior") for li in by_css(d, "#behaviors li")] == \
        a["behaviors"]
    line = [a["start"]] + [x for b, node in zip(a["behaviors"], a["nodes"][1:])
                           for x in (b, node if isinstance(node, str)
                                     else "{" + "|".join(node) + "}")]
    assert d.find_element("id", "plan-line").text == " ".join(line)
    assert float(d.find_element("id", "confidence").text) == \
        pytest.approx(a["confidence"], rel=5e-3, abs=5e-4)
    assert d.find_element("id", "end").get_attribute("data-nodes").split() == a["end_nodes"]
    end_text = d.find_element("id", "end").text
    assert all(e in end_text for e in a["end_nodes"])
    assert [li.text for li in by_css(d, "#warnings li")] == a["warnings"]
    assert any("xylophone" in w for w in a["warnings"])     # the tiny model's unknown word
    # the path drawn is every map edge the plan may use, step by step
    assert drawn_steps(d) == expected_steps(floor, "O-0", a["behaviors"])
    assert drawn_steps(d), "no path drawn"

    # stepping with the keyboard: the ring follows the API's nodes, the list its behaviors
    d.find_element("id", "translate").send_keys("")  # focus off the text box
    keys = ActionChains(d)
    assert ring_nodes(d) == ["O-0"]
    assert d.find_element("id", "step-label").text.startswith(f"Start (step 0 of {n})")
    for k in (1, 2):
        keys.send_keys(Keys.ARROW_RIGHT).perform()
        assert ring_nodes(d) == sorted(as_list(a["nodes"][k]))
        assert by_css(d, "#behaviors li.current")[0].get_attribute("data-step") == str(k)
        assert {g.get_attribute("data-step") for g in by_css(d, "#path .step.current")} == {str(k)}
        assert {g.get_attribute("data-step") for g in by_css(d, "#path .step.done")} == \
            {str(j) for j in range(1, k)}
    keys.send_keys(Keys.ARROW_LEFT).perform()
    assert ring_nodes(d) == sorted(as_list(a["nodes"][1]))
    keys.send_keys(Keys.END).perform()
    assert d.find_element("id", "step-label").text.startswith(f"Step {n} of {n}")
    if a["executable"]:
        assert ring_nodes(d) == a["end_nodes"]
    assert not by_css(d, "#path .step.todo")
    keys.send_keys(Keys.HOME).perform()
    assert ring_nodes(d) == ["O-0"] and len(by_css(d, "#path .step.todo")) == len(drawn_steps(d))
    d.find_element("id", "step-next").click()                # and with the buttons
    assert by_css(d, "#behaviors li.current")[0].get_attribute("data-step") == "1"

    # the raw JSON link holds the API's answer
    raw = d.execute_async_script(
        "const done = arguments[0];"
        "fetch(document.getElementById('raw-json').href).then(r => r.text()).then(done);")
    raw = json.loads(raw)
    for k in ("behaviors", "nodes", "end_nodes", "executable", "warnings", "decoder", "tokens"):
        assert raw[k] == a[k], k
    assert raw["confidence"] == pytest.approx(a["confidence"], rel=1e-4)
    shot(d, tmp_path, "plan")


@browser_only
def test_attention_view_shows_each_steps_triplet_reads_per_head(page, server, floor, tmp_path):
    from selenium.webdriver.support.ui import Select
    d = page
    assert translate_in_page(d, "O-1", INSTRUCTION) == "done"
    a = api_translate(server, instruction=INSTRUCTION, start="O-1")
    att = a["attention"]
    heads = Select(d.find_element("id", "head-select"))
    assert [o.text for o in heads.options] == ["head 1 of 2", "head 2 of 2"]
    d.find_element("id", "step-next").click()
    step1 = {f"{u} {b} {v}" for s, u, b, v in expected_steps(floor, "O-1", a["behaviors"])
             if s == "1"}
    for h in (0, 1):
        heads.select_by_index(h)
        rows = by_css(d, "#step-words .reads")
        assert {r.get_attribute("data-triplet") for r in rows} == step1
        for r in rows:
            i = att["triplets"].index(r.get_attribute("data-triplet"))
            spans = r.find_elements("css selector", ".word")
            assert [s.text for s in spans] == att["words"]
            got = [float(s.get_attribute("data-weight")) for s in spans]
            assert got == pytest.approx(att["heads"][h][i], abs=1e-4)
    # the triplet table: the plan's triplets, or all of them
    on_path = {f"{u} {b} {v}" for _, u, b, v in expected_steps(floor, "O-1", a["behaviors"])}
    rows = by_css(d, "#triplet-table tbody tr")
    assert {r.get_attribute("data-triplet") for r in rows} == on_path
    d.find_element("id", "only-path").click()
    assert len(by_css(d, "#triplet-table tbody tr")) == len(att["triplets"])
    shot(d, tmp_path, "attention")


@browser_only
def test_example_and_decoder_choice(page, server, tmp_path):
    from selenium.webdriver.support.ui import Select
    d = page
    ex = httpx.get(server + "/examples").json()["examples"]
    Select(d.find_element("id", "example-select")).select_by_index(2)   # 0 is the prompt
    until(d, lambda: d.find_element("id", "start-select").get_attribute("value") == ex[1]["start"])
    assert d.find_element("id", "instruction").get_attribute("value") == ex[1]["instruction"]
    by_css(d, 'input[name="decoder"][value="beam"]')[0].click()
    assert settle(d, d.find_element("id", "translate").click) == "done"
    a = api_translate(server, instruction=ex[1]["instruction"], start=ex[1]["start"],
                      decoder="beam")
    assert d.find_element("id", "decoder-used").text == "beam"
    assert [li.get_attribute("data-behavior") for li in by_css(d, "#behaviors li")] == \
        a["behaviors"]
    shot(d, tmp_path, "example-beam")


@browser_only
def test_docs_render_offline(chrome, server, tmp_path):
    """Swagger UI draws the API from the package's own assets (the browser reaches nothing
    else: its network is closed), /translate among the operations."""
    chrome.get(server + "/docs")
    until(chrome, lambda: any("/translate" in e.text for e in by_css(chrome, ".opblock-summary")),
          timeout=30)
    chrome.save_screenshot(str(tmp_path / "docs.png"))


@browser_only
def test_broken_map_shows_its_errors_and_changes_nothing(page, server, tmp_path):
    d = page
    before = sorted(g.get_attribute("data-id") for g in by_css(d, "#nodes .node"))
    assert translate_in_page(d, "O-2", INSTRUCTION) == "done"
    plan_before = [li.get_attribute("data-behavior") for li in by_css(d, "#behaviors li")]
    broken = tmp_path / "broken.yaml"
    broken.write_text(BROKEN_YAML)
    assert settle(d, lambda: d.find_element("id", "map-file").send_keys(str(broken))) == "error"
    errors = [li.text for li in by_css(d, "#map-problems li.error")]
    assert errors == ["broken.yaml:5: error: edges[1].behavior: unknown behavior (expected one "
                      "of ool oor iol ior oio cf lt rt sp chl chr chs) (token 'fly')"]
    assert "1 error(s)" in d.find_element("id", "map-problems").text
    assert by_css(d, "#map-problems")[0].get_attribute("role") == "alert"
    # nothing else changed: the map, its start, the plan
    assert sorted(g.get_attribute("data-id") for g in by_css(d, "#nodes .node")) == before
    assert d.find_element("id", "map-select").get_attribute("value") == "floor"
    assert d.find_element("id", "start-select").get_attribute("value") == "O-2"
    assert [li.get_attribute("data-behavior") for li in by_css(d, "#behaviors li")] == plan_before
    shot(d, tmp_path, "broken-map")

    # a good file replaces the map, and the plan is made on it (sent inline)
    good = tmp_path / "little.yaml"
    good.write_text(GOOD_YAML)
    assert settle(d, lambda: d.find_element("id", "map-file").send_keys(str(good))) == "done"
    assert not by_css(d, "#map-problems li.error")
    assert sorted(g.get_attribute("data-id") for g in by_css(d, "#nodes .node")) == \
        ["C-0", "O-0", "O-1"]
    assert translate_in_page(d, "O-0", "go out of the office") == "done"
    doc = httpx.post(server + "/maps/check",
                     json={"filename": "little.yaml", "text": GOOD_YAML}).json()["doc"]
    a = api_translate(server, instruction="go out of the office", start="O-0", map=doc)
    assert [li.get_attribute("data-behavior") for li in by_css(d, "#behaviors li")] == \
        a["behaviors"]
    from navplan.maps.mapfile import map_from_obj
    assert drawn_steps(d) == expected_steps(map_from_obj(doc), "O-0", a["behaviors"])
    shot(d, tmp_path, "uploaded-map")


@browser_only
@pytest.mark.parametrize("filename", ["floor.json", "floor.yaml", "floor.graph"])
def test_page_translates_on_an_uploaded_layout_map(page, server, floor, tmp_path, filename):
    d = page
    f = tmp_path / filename
    f.write_text(layout_map_files(floor)[filename])
    assert settle(d, lambda: d.find_element("id", "map-file").send_keys(str(f))) == "done"
    assert not by_css(d, "#map-problems li.error")
    assert sorted(g.get_attribute("data-id") for g in by_css(d, "#nodes .node")) == \
        sorted(floor.nodes)
    status = translate_in_page(d, "O-3", INSTRUCTION)
    assert status == "done", d.find_element("id", "status").text
    a = api_translate(server, instruction=INSTRUCTION, start="O-3")    # the registered floor
    assert [li.get_attribute("data-behavior") for li in by_css(d, "#behaviors li")] == \
        a["behaviors"]
    assert drawn_steps(d) == expected_steps(floor, "O-3", a["behaviors"])
    shot(d, tmp_path, "uploaded-" + filename.replace(".", "-"))


@browser_only
def test_keyboard_alone_on_a_narrow_window(page, server, tmp_path):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys
    d = page
    d.set_window_size(400, 900)
    keys = ActionChains(d)

    def tab_to(css, limit=80):
        target = by_css(d, css)[0]
        for _ in range(limit):
            keys.send_keys(Keys.TAB).perform()
            if d.switch_to.active_element == target:
                return target
        raise AssertionError(f"Tab never reached {css}")

    d.execute_script("document.activeElement.blur()")
    tab_to("#instruction")
    keys.send_keys("go out of the office and turn left").perform()
    tab_to('#nodes .node[data-id="O-3"]')
    keys.send_keys(Keys.ENTER).perform()
    assert d.find_element("id", "start-select").get_attribute("value") == "O-3"
    tab_to("#translate")
    assert settle(d, lambda: keys.send_keys(Keys.ENTER).perform()) == "done"
    a = api_translate(server, instruction="go out of the office and turn left", start="O-3")
    tab_to("#step-next")
    keys.send_keys(Keys.ENTER).perform()
    assert ring_nodes(d) == sorted(as_list(a["nodes"][1]))

    # narrow: one column, nothing wider than the window
    width = d.execute_script("return document.documentElement.clientWidth")
    assert d.execute_script("return document.documentElement.scrollWidth") <= width + 1
    assert d.execute_script("""
        const c = document.getElementById('controls').getBoundingClientRect();
        const m = document.getElementById('map-panel').getBoundingClientRect();
        return m.top >= c.bottom && m.width <= innerWidth;""")
    # every control has a name a screen reader can say
    unnamed = d.execute_script("""
        return [...document.querySelectorAll('input, select, textarea, button, [role=button]')]
          .filter(e => !(e.labels && e.labels.length) && !e.getAttribute('aria-label')
                       && !e.getAttribute('aria-labelledby') && !e.textContent.trim())
          .map(e => e.outerHTML.slice(0, 80));""")
    assert unnamed == []
    shot(d, tmp_path, "narrow-keyboard")


@browser_only
def test_beam_settings_start_as_the_models_and_are_sent(page, server):
    d = page
    model = httpx.get(server + "/healthz").json()["model"]["decoding"]
    fields = d.find_element("id", "beam-width")   # inside the fieldset the decoder enables
    until(d, lambda: d.find_element("id", "beam-width").get_attribute("value") != "")
    assert d.find_element("id", "beam-width").get_attribute("value") == str(model["beam"])
    assert float(d.find_element("id", "beam-alpha").get_attribute("value")) == model["alpha"]
    assert d.find_element("id", "beam-require-room").is_selected() == model["require_room"]
    assert not fields.is_enabled()          # masked greedy reads no beam settings
    by_css(d, 'input[name="decoder"][value="beam"]')[0].click()
    assert fields.is_enabled()
    for box, value in (("beam-width", "1"), ("beam-alpha", "0.5")):
        d.find_element("id", box).clear()
        d.find_element("id", box).send_keys(value)
    d.find_element("id", "beam-require-room").click()
    assert translate_in_page(d, "O-0", INSTRUCTION) == "done"
    a = api_translate(server, instruction=INSTRUCTION, start="O-0", decoder="beam", beam=1,
                      alpha=0.5, require_room=not model["require_room"])
    assert [li.get_attribute("data-behavior") for li in by_css(d, "#behaviors li")] == \
        a["behaviors"]
    d.find_element("id", "beam-width").clear()
    d.find_element("id", "beam-width").send_keys("0")
    assert settle(d, d.find_element("id", "translate").click) == "error"
    assert "beam width" in d.find_element("id", "error").text


def set_viewport(d, width, height):
    """The window sized so that its viewport (innerWidth x innerHeight) is width x height."""
    d.set_window_size(width, height)
    w, h = d.execute_script("return [innerWidth, innerHeight]")
    d.set_window_size(2 * width - w, 2 * height - h)


# the boxes (getBoundingClientRect, CSS px) that overlap, of two lists of elements
OVERLAPS_JS = """
const box = (e) => { const r = e.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; };
const hits = (a, b) => a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
const [as, bs] = [document.querySelectorAll(arguments[0]), document.querySelectorAll(arguments[1])];
const out = [];
for (const a of as) for (const b of bs) {
  if (a !== b && hits(box(a), box(b))) out.push([a.textContent, b.textContent || b.tagName]);
}
return out;"""


def overlaps(d, css_a, css_b):
    return d.execute_script(OVERLAPS_JS, css_a, css_b)


# the texts of the elements matching arguments[0] that reach past the map's panel (CSS px)
OUTSIDE_MAP_JS = """
const m = document.getElementById('map').getBoundingClientRect();
return [...document.querySelectorAll(arguments[0])].filter((e) => {
  const r = e.getBoundingClientRect();
  return r.left < m.left || r.top < m.top || r.right > m.right || r.bottom > m.bottom;
}).map((e) => e.textContent);"""


def translate_from(d, start, instruction):
    """Translate with the start chosen in the list: on a narrow screen the map shows part of
    the floor, and the start's room may be out of view."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select
    Select(d.find_element(By.ID, "start-select")).select_by_value(start)
    box = d.find_element(By.ID, "instruction")
    box.clear()
    box.send_keys(instruction)
    return settle(d, d.find_element(By.ID, "translate").click)


@browser_only
@pytest.mark.parametrize("size", [(1280, 900), (400, 800)])
@pytest.mark.parametrize("start", ["O-0", "O-3", "O-12"])
def test_step_labels_cover_no_room_and_no_other_label(page, server, size, start):
    d = page
    set_viewport(d, *size)
    assert translate_from(d, start, INSTRUCTION) == "done"
    labels = by_css(d, "#path .step-label")
    assert labels and all(t.get_attribute("textContent") for t in labels)
    # the view the plan opens on shows every step's label and the start's whole
    assert d.execute_script(OUTSIDE_MAP_JS, "#path .step-label, #here .start-label") == []
    d.find_element("id", "zoom-fit").click()      # the whole map: every label in one view
    for rooms in ("#nodes .node.room .label", "#nodes .node.room rect",
                  ".hall-label", ".corridor-label", ".start-label"):
        assert overlaps(d, "#path .step-label", rooms) == [], rooms
    assert overlaps(d, "#path .step-label", "#path .step-label") == []
    # the hall's name is drawn above the path that crosses it (after it, in the SVG)
    above = d.execute_script("""
        const path = document.getElementById('path');
        return [...document.querySelectorAll('.hall-label')].map(
          (t) => Boolean(path.compareDocumentPosition(t) & Node.DOCUMENT_POSITION_FOLLOWING));""")
    assert above and all(above)


@browser_only
def test_narrow_window_scrolls_no_sideways_and_every_target_is_a_finger_wide(page, server):
    d = page
    set_viewport(d, 400, 800)
    assert translate_from(d, "O-12", INSTRUCTION) == "done"
    d.find_element("id", "only-path").click()          # the whole triplet table: its widest
    assert len(by_css(d, "#triplet-table tbody tr")) > 100
    assert d.execute_script("return innerWidth") == 400     # the page's own scroll bar aside
    width = d.execute_script("return document.documentElement.clientWidth")
    assert d.execute_script("return document.documentElement.scrollWidth") <= width
    small = d.execute_script("""
        const targets = document.querySelectorAll(
          'button, select, textarea, input[type=number], input[type=file], fieldset label, '
          + 'label.check, #nodes .node[role=button]');
        return [...targets].filter((e) => e.getClientRects().length).map((e) => {
          const r = e.getBoundingClientRect();
          return [e.id || e.dataset.id || e.textContent.trim().slice(0, 30),
                  Math.round(r.width), Math.round(r.height)];
        }).filter(([, w, h]) => w < 44 || h < 44);""")
    assert small == []
    # the rooms are buttons; the map's corridor positions are marks no finger is asked to hit
    assert len(by_css(d, "#nodes .node[role=button]")) == 21
    assert not by_css(d, "#nodes .node.position[tabindex]")


@browser_only
@pytest.mark.parametrize("instruction, message", [
    ("", "Type an instruction first."), ("zzzq qqxv", "no word"),
])
def test_an_error_clears_the_plan_and_shows_where_the_eye_is(page, server, instruction, message):
    from selenium.webdriver.common.by import By
    d = page
    set_viewport(d, 1280, 900)
    assert translate_in_page(d, "O-0", INSTRUCTION) == "done"
    assert by_css(d, "#path .step") and by_css(d, "#here .ring")
    box = d.find_element(By.ID, "instruction")
    box.clear()
    if instruction:
        box.send_keys(instruction)
    assert settle(d, d.find_element(By.ID, "translate").click) == "error"
    error = d.find_element(By.ID, "error")
    assert message in error.text
    # nothing of the old plan is left: not on the map, not in the Plan panel
    assert not by_css(d, "#path .step") and not by_css(d, "#here .ring")
    assert not d.find_element(By.ID, "plan").is_displayed()
    assert message in d.find_element(By.ID, "plan-empty").text
    assert not by_css(d, "#nodes .node.end")
    # the message is in the window, just under the instruction
    top, bottom = d.execute_script(
        "const r = document.getElementById('error').getBoundingClientRect();"
        "return [r.top, r.bottom];")
    assert 0 <= top and bottom <= 900
    assert 0 < top - d.execute_script(
        "return document.getElementById('instruction').getBoundingClientRect().bottom") < 150


@browser_only
def test_the_page_shows_the_other_plans_and_routes_to_a_place(page, server, floor):
    """The Plan panel lists the answer's other plans and its clarify question; the route field
    plans to a named place without an instruction, as POST /route answers."""
    from selenium.webdriver.common.by import By
    from navplan.api import route
    d = page
    assert translate_in_page(d, "O-0", INSTRUCTION) == "done"
    a = api_translate(server, instruction=INSTRUCTION, start="O-0")
    shown = [li.text for li in by_css(d, "#alternatives li")]
    want = [f"{' '.join(x['behaviors'])} (ends at " for x in a["alternatives"][1:]]
    assert len(shown) == len(want) and all(w in s for w, s in zip(want, shown)) or \
        (not want and shown == ["none"])
    clarify = d.find_element(By.ID, "clarify")
    assert clarify.is_displayed() == bool(a["clarify"])
    if a["clarify"]:
        assert clarify.text == a["clarify"]
    box = d.find_element(By.ID, "route-to")
    box.clear()
    box.send_keys("kitchen")
    assert settle(d, d.find_element(By.ID, "route").click) == "done"
    want = route(floor, "kitchen", "O-0")
    assert [li.get_attribute("data-behavior") for li in by_css(d, "#behaviors li")] == \
        want.behaviors
    assert "the nearest kitchen (K-0)" in d.find_element(By.ID, "status").text
    assert d.find_element(By.ID, "attention").get_attribute("hidden") is not None
    box.clear()
    box.send_keys("attic")
    assert settle(d, d.find_element(By.ID, "route").click) == "error"
    assert "no place 'attic'" in d.find_element(By.ID, "error").text


@browser_only
def test_the_page_draws_the_closures_and_the_plan_around_them(page, server, tmp_path):
    """The closed field goes with the request and is drawn: a cross on the closed door, a
    hatched stretch on the closed slot; the plan is the one POST /translate answers with
    those closures. A token that names nothing is an error, and nothing is drawn."""
    from selenium.webdriver.common.by import By
    d = page
    box = d.find_element(By.ID, "closed")
    box.send_keys("O-2, C-0@4")
    assert translate_in_page(d, "O-0", INSTRUCTION) == "done"
    assert len(by_css(d, "#closures .closed-cross")) == 1
    assert len(by_css(d, "#closures .closed-stretch")) == 1
    a = api_translate(server, instruction=INSTRUCTION, start="O-0", closed=["O-2", "C-0@4"])
    assert [li.get_attribute("data-behavior") for li in by_css(d, "#behaviors li")] == \
        a["behaviors"]
    assert "closed: the door of O-2; C-0, slot 4" in d.find_element(By.ID, "legend").text
    shot(d, tmp_path, "closures")
    box.clear()
    box.send_keys("C-0@99")
    assert settle(d, d.find_element(By.ID, "translate").click) == "error"
    assert "slot 99 is outside corridor C-0" in d.find_element(By.ID, "error").text
    assert not by_css(d, "#closures *")


@browser_only
def test_the_page_draws_a_building_a_storey_at_a_time_and_routes_across(page, server, tmp_path):
    """An uploaded building: a storey drawn at a time, the start's first; a route across
    storeys is the API's, each storey showing its own part of it."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select

    from navplan.api import route
    from navplan.apps.draw.show import path_edges
    from navplan.maps.mapfile import load_building
    d = page
    f = tmp_path / "clinic.map.yaml"
    f.write_text(CLINIC.read_text())
    assert settle(d, lambda: d.find_element("id", "map-file").send_keys(str(f))) == "done"
    clinic = load_building(CLINIC)
    assert d.find_element(By.ID, "storey-field").is_displayed()
    nodes = lambda: sorted(g.get_attribute("data-id") for g in by_css(d, "#nodes .node"))  # noqa: E731
    assert nodes() == sorted(clinic.storeys[0].map.nodes)
    by_css(d, '#nodes .node[data-id="O-1"]')[0].click()
    box = d.find_element(By.ID, "route-to")
    box.clear()
    box.send_keys("O-14")
    assert settle(d, d.find_element(By.ID, "route").click) == "done"
    want = route(clinic, "O-14", "O-1")
    assert [li.get_attribute("data-behavior") for li in by_css(d, "#behaviors li")] == \
        want.behaviors
    assert "crosses storeys" in d.find_element(By.ID, "status").text
    cut = want.behaviors.index("lift:1")

    def steps_on(level, start, behaviors, first):
        return sorted((str(s + first), u, b, v) for s, u, b, v in
                      path_edges(clinic.storeys[level].map, start, behaviors))
    assert drawn_steps(d) == steps_on(0, "O-1", want.behaviors[:cut], 0)
    Select(d.find_element(By.ID, "storey-select")).select_by_value("1")
    assert nodes() == sorted(clinic.storeys[1].map.nodes)
    assert drawn_steps(d) == steps_on(1, "lift-A", want.behaviors[cut + 1:], cut + 1)
    assert "lift" in " ".join(li.text for li in by_css(d, "#behaviors li"))
    shot(d, tmp_path, "building-level1")
