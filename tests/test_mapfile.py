"""Map files: load/save in JSON, YAML and .graph; check_map's problems and their locations."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from navplan.core.errors import NavplanError
from navplan.maps.mapfile import check_map, load_doc, load_map, map_from_obj, save_map

EXAMPLES = Path(__file__).resolve().parent.parent / "src" / "navplan" / "examples"

GOOD = {"name": "t", "nodes": [{"id": "O-1", "kind": "office"}, {"id": "C-1", "kind": "corridor"},
                               {"id": "K-1", "kind": "kitchen"}],
        "edges": [{"from": "O-1", "behavior": "ool", "to": "C-1", "landmarks": ["window"]},
                  {"from": "C-1", "behavior": "cf", "to": "C-1"},
                  {"from": "C-1", "behavior": "ior", "to": "K-1"},
                  {"from": "K-1", "behavior": "oor", "to": "C-1"}]}

BAD_JSON = """{
  "name": "bad",
  "nodes": [
    {"id": "O-1", "kind": "office"},
    {"id": "C-1", "kind": "corridor"},
    {"id": "C-2", "kind": "corridor"},
    {"id": "R-5", "kind": "room"},
    {"id": "O-3", "kind": "office"}
  ],
  "edges": [
    {"from": "O-1", "behavior": "ool", "to": "C-1"},
    {"from": "C-1", "behavior": "cf", "to": "C-1"},
    {"from": "C-1", "behavior": "cf", "to": "C-2"},
    {"from": "C-2", "behavior": "jump", "to": "C-1"},
    {"from": "C-2", "behavior": "iol", "to": "O-9"},
    {"from": "O-3", "behavior": "ool", "to": "C-2"}
  ]
}
"""


def write(tmp_path, name, obj):
    p = tmp_path / name
    p.write_text(json.dumps(obj) if name.endswith(".json") else obj)
    return p


@pytest.mark.parametrize("ext", [".json", ".yaml", ".yml", ".graph"])
def test_roundtrip_formats(tmp_path, ext):
    m = map_from_obj(GOOD)
    out = tmp_path / f"m{ext}"
    save_map(load_doc(write(tmp_path, "g.json", GOOD)), out)
    back = load_map(out)
    assert back.triplets == m.triplets
    assert check_map(out) == [] or all(p.severity == "warning" for p in check_map(out))


def test_example_map_is_clean():
    doc = load_doc(EXAMPLES / "floor.json")
    assert doc.layout is not None                       # the example floor has geometry
    assert 15 <= len(doc.layout.layout.rooms) <= 25
    m = doc.to_map()
    assert not m.ambiguous_steps()
    problems = check_map(EXAMPLES / "floor.json")
    assert problems == []


def test_graph_only_floor_still_loads():
    m = load_map(Path(__file__).parent / "data" / "graph-floor.json")
    assert 15 <= len(m.nodes) <= 25 and m.ambiguous_steps()   # a bare graph may be ambiguous


def test_problems_have_locations(tmp_path):
    p = tmp_path / "bad.json"
    p.write_text(BAD_JSON)
    probs = check_map(p)
    by = {(q.severity, q.path): q for q in probs}
    e = by[("error", "edges[3].behavior")]
    assert e.line == 14 and e.token == "jump" and "unknown behavior" in e.message
    e = by[("error", "edges[4].to")]
    assert e.line == 15 and e.token == "O-9" and "undeclared" in e.message
    amb = [q for q in probs if "ambiguous" in q.message]
    assert amb and amb[0].severity == "warning" and amb[0].line == 13
    iso = [q for q in probs if "isolated" in q.message]
    assert [q.token for q in iso] == ["R-5"] and iso[0].line == 7
    unr = [q for q in probs if "unreachable" in q.message]
    assert [q.token for q in unr] == ["O-3"]
    assert str(e).startswith(f"{p}:15: error: edges[4].to:")
    with pytest.raises(NavplanError) as ei:
        load_map(p)
    assert ei.value.line == 14 and "more error" in ei.value.message


def test_yaml_lines(tmp_path):
    import yaml
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(json.loads(BAD_JSON), sort_keys=False))
    probs = check_map(p)
    e = next(q for q in probs if q.path == "edges[3].behavior")
    assert e.line is not None and "jump" in p.read_text().splitlines()[e.line - 1]


def test_vocab_warnings(tmp_path):
    from navplan.data.batch import Vocabs
    vocabs = Vocabs.build([["go"]], [map_from_obj(GOOD)])
    obj = json.loads(json.dumps(GOOD))
    obj["nodes"].append({"id": "O-42", "kind": "office"})
    obj["edges"].append({"from": "C-1", "behavior": "iol", "to": "O-42"})
    probs = check_map(write(tmp_path, "v.json", obj), vocabs)
    unk = [q for q in probs if "<unk>" in q.message and q.token == "O-42"]
    assert unk and unk[0].severity == "warning"


@pytest.mark.parametrize("text,msg", [
    ("{ not json", "not valid JSON"),
    ("[1, 2]", "must be an object"),
    ('{"nodes": [], "edges": []}', "no edges"),
    ('{"nodes": [{"id": "O-1"}, {"id": "O-1"}], "edges": []}', "declared twice"),
    ('{"nodes": [{"id": "Q-1"}], "edges": []}', "needs a 'kind'"),
    ('{"nodes": [{"id": "O-1", "kind": "attic"}], "edges": []}', "unknown node kind"),
    ('{"nodes": ["O-1", "C-1"], "edges": [{"from": "O-1", "to": "C-1"}]}', "needs a 'behavior'"),
    ('{"nodes": ["O-1", "C-1"], "edges": [{"from": "O-1", "behavior": "ool", "to": "C-1", '
     '"landmarks": "x"}]}', "landmarks"),
    ('{"nodes": ["a b"], "edges": []}', "one word"),
])
def test_bad_documents_raise(tmp_path, text, msg):
    p = tmp_path / "x.json"
    p.write_text(text)
    with pytest.raises(NavplanError, match=msg):
        load_map(p)


def test_bad_yaml_and_graph_and_ext(tmp_path):
    (tmp_path / "x.yaml").write_text("nodes: [a\n  b: :\n")
    with pytest.raises(NavplanError, match="not valid YAML") as e:
        load_map(tmp_path / "x.yaml")
    assert e.value.file.endswith("x.yaml")
    (tmp_path / "x.graph").write_text("O-1 fly C-1\n")
    with pytest.raises(NavplanError, match="no known behavior"):
        load_map(tmp_path / "x.graph")
    with pytest.raises(NavplanError, match="unknown map file format"):
        load_map(tmp_path / "x.txt")
    with pytest.raises(NavplanError, match="not found"):
        load_map(tmp_path / "missing.json")
    (tmp_path / "b.json").write_bytes(b"\xff\xfe\x00")
    with pytest.raises(NavplanError, match="UTF-8"):
        load_map(tmp_path / "b.json")


def test_graph_file_is_one_line(tmp_path):
    (tmp_path / "m.graph").write_text("O-1 ool C-1 ( window ) ; C-1 iol O-2\n")
    m = load_map(tmp_path / "m.graph")
    assert [t.dst for t in m.triplets] == ["C-1", "O-2"] and m.triplets[0].attributes == ("window",)
    # a second map is not silently ignored (see tests/test_cli_outputs.py)
    (tmp_path / "m.graph").write_text("O-1 ool C-1 ( window ) ; C-1 iol O-2\nC-9 cf C-9\n")
    with pytest.raises(NavplanError, match=r"m.graph:2: .*line\(s\) 2 hold more"):
        load_map(tmp_path / "m.graph")


def test_cli_map_check_and_convert(tmp_path, capsys):
    from navplan.apps.cli import main
    p = tmp_path / "bad.json"
    p.write_text(BAD_JSON)
    assert main(["map", "check", str(p)]) == 1
    out = capsys.readouterr().out
    assert f"{p}:14: error: edges[3].behavior" in out and "2 error(s)" in out
    assert main(["map", "check", str(EXAMPLES / "floor.json"), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["errors"] == 0
    assert main(["map", "convert", str(EXAMPLES / "floor.json"), str(tmp_path / "f.yml")]) == 0
    assert main(["map", "convert", str(tmp_path / "f.yml"), str(tmp_path / "f.json")]) == 0
    assert load_doc(tmp_path / "f.json").nodes == load_doc(EXAMPLES / "floor.json").nodes
    assert main(["map", "convert", str(p), str(tmp_path / "o.json")]) == 2


# ------------------------------------------------------------------------- hostile YAML

def test_alias_bomb_is_refused_before_anything_walks_it(tmp_path):
    """428 bytes that expand to 9**9 strings: refused at once, naming the aliases and lines,
    in both map shapes and through every reader (load, check)."""
    import time

    from conftest import alias_bomb
    for key in ("corridors", "nodes"):
        p = tmp_path / f"bomb-{key}.yaml"
        p.write_text(alias_bomb(key=key))
        t0 = time.monotonic()
        with pytest.raises(NavplanError, match=r"YAML aliases expand the map to [\d,]{11,} "
                                               r"nodes.*\*a0 \(line 2, 9 uses\)") as e:
            load_map(p)
        assert (e.value.file, e.value.line, e.value.token) == (str(p), 2, "*a0")
        [problem] = check_map(p)
        assert problem.severity == "error" and "*a8" not in problem.message  # first five
        assert time.monotonic() - t0 < 5


def test_recursive_alias_is_refused(tmp_path):
    p = tmp_path / "loop.yaml"
    p.write_text("name: x\nloop: &a [1, *a]\ncorridors: *a\n")
    with pytest.raises(NavplanError, match=r"alias \*a is inside the value it names") as e:
        load_map(p)
    assert e.value.line == 2


def test_a_few_aliases_are_fine(tmp_path):
    """Reusing a value (a landmark list) is what aliases are for: the map is the one written
    out, and a key given twice inside an aliased object is reported once."""
    aliased = ("rooms: {O-1: office, O-2: office}\ncorridors:\n  C-1:\n    direction: E\n"
               "    slots:\n      - {left: O-1, landmarks: &w [window, plant]}\n"
               "      - {right: O-2, landmarks: *w}\n")
    plain = aliased.replace("&w ", "").replace("*w", "[window, plant]")
    (tmp_path / "a.yaml").write_text(aliased)
    (tmp_path / "b.yaml").write_text(plain)
    assert load_map(tmp_path / "a.yaml").triplets == load_map(tmp_path / "b.yaml").triplets
    from navplan.maps.yaml_loader import duplicate_keys
    assert duplicate_keys("x: &d {k: 1, k: 2}\ny: [*d, *d, *d]\n") == [(1, "k")]


@pytest.mark.parametrize("text,shown", [
    ("name: " + "1" * 5000 + "\ncorridors: {C-1: [{left: O-1}]}\n", "cannot read the value '111"),
    ("name: x\ncorridors: {C-1: [{left: O-1}]}\nnotes: [2001-02-30]\n", "cannot read the value '2001-02-30': day is out of range"),
])
def test_values_python_cannot_make_are_yaml_errors_with_a_line(tmp_path, text, shown):
    p = tmp_path / "v.yaml"
    p.write_text(text)
    with pytest.raises(NavplanError, match="not valid YAML: " + shown) as e:
        load_map(p)
    assert e.value.line == (1 if text.startswith("name: 1") else 3)


def test_a_json_number_past_the_digit_limit_is_an_error_with_a_line(tmp_path):
    p = tmp_path / "n.json"
    p.write_text('{"name": "x",\n "nodes": [' + "9" * 5000 + "], \"edges\": []}")
    with pytest.raises(NavplanError, match="not valid JSON: Exceeds the limit") as e:
        load_map(p)
    assert e.value.line == 2


def test_a_load_makes_its_map_once_and_names_it_in_one_place(tmp_path, monkeypatch):
    """Loading a layout map builds one Map (the check's, which the document keeps), and a
    document without a name takes its file's: the document, its layout and its map."""
    import navplan.maps.graph as graph
    made = []
    real = graph.Map.__post_init__
    monkeypatch.setattr(graph.Map, "__post_init__", lambda m: made.append(m) or real(m))
    obj = json.loads((EXAMPLES / "floor.json").read_text())
    obj.pop("name", None)
    path = tmp_path / "hall.json"
    path.write_text(json.dumps(obj))
    doc = load_doc(path)
    m = doc.to_map()
    assert made == [m] and doc.to_map() is m and m.layout is doc.layout
    assert doc.name == doc.layout.name == m.name == "hall"
    made.clear()
    m2 = load_map(path)
    assert made == [m2] and m2.triplets == m.triplets


def test_a_nul_in_a_yaml_map_is_one_error_with_its_line(tmp_path):
    from navplan.maps.mapfile import check_map as check_file
    p = tmp_path / "nul.yaml"
    p.write_bytes(b"name: x\nrooms: {O-1: office}\ncorridors:\n  C-1:\n    direction: E\n"
                  b"    slots:\n      - {left: O-1\x00}\n")
    (e,) = check_file(p)
    assert e.severity == "error" and e.line == 7 and "U+0000" in e.message
    assert "\n" not in e.message


def test_the_problems_of_the_maps_we_ship_are_the_recorded_ones(tmp_path, monkeypatch):
    """Checking (with and without the bundled model's names) and loading the floors, the
    examples and two big maps gives what the check gave before it was made linear in the rooms
    (tests/data/map-problems.json, recorded with the earlier code): the same problems, lines
    and triplets."""
    import hashlib
    from navplan.translate.checkpoint import read_checkpoint
    from navplan.data.batch import Vocabs
    from navplan.maps.big import big_layout_yaml
    from navplan.core.paths import BUNDLED_MODEL
    root = Path(__file__).resolve().parents[1]
    monkeypatch.chdir(root)     # the record names the files relative to the repository
    want = json.loads((root / "tests" / "data" / "map-problems.json").read_text())
    vocabs = Vocabs.from_dict(read_checkpoint(BUNDLED_MODEL)["vocabs"])
    for name, rec in want.items():
        path = name
        if name.startswith("big_layout_yaml("):
            path = str(tmp_path / f"{name}.yaml")
            Path(path).write_text(big_layout_yaml(int(name[16:-1])))
        got = {"plain": [p.to_dict() for p in check_map(path)],
               "vocab": [p.to_dict() for p in check_map(path, vocabs)]}
        got = json.loads(json.dumps(got).replace(json.dumps(path)[1:-1], name))
        assert got["plain"] == rec["plain"] and got["vocab"] == rec["vocab"], name
        triplets = load_map(path).triplets
        assert hashlib.sha256(repr(triplets).encode()).hexdigest() == rec["triplets"], name
