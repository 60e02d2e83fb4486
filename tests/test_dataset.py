"""Loading splits: tiny datasets written to tmp_path, malformed inputs, and the real dataset."""
import json
import os
from pathlib import Path

import pytest

from navplan.core.errors import NavplanError
from navplan.data.dataset import SPLITS, find_data_dir, load_dataset, parse_answer, parse_mapname

from conftest import write_tiny

COARSE = dict(graphs="coarse", protocol="all-plans")   # the one-node-a-corridor rebuild


@pytest.fixture(autouse=True)
def _cache(tmp_path, monkeypatch):
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "cache"))


def test_load_tiny_rebuilt(tmp_path):
    ds = load_dataset(write_tiny(tmp_path / "data"), **COARSE)
    assert {s: len(v) for s, v in ds.examples.items()} == {"train": 3, "dev": 1, "test": 1,
                                                           "test_diff_maps": 1}
    ex = ds.examples["train"][1]
    assert (ex.split, ex.index, ex.map_id, ex.start, ex.goal) == ("train", 1, "map1", "O-3", "R-0")
    assert ex.tokens[:4] == ["leave", "office", "3", "and"]
    assert ex.behaviors == ["ool", "cf", "cf", "ior"]
    assert sorted(ds.maps) == ["map1", "map2", "map9"]
    assert ds.maps["map1"].to_line() == ("C-2 cf C-2 ; C-2 cf C-3 ; C-3 ior R-0 ; O-3 ool C-2")
    assert ds.graph_source == "rebuilt" and "REBUILT" in ds.graph_label
    m = ds.manifest
    assert m["graphs"] == "rebuilt" and m["splits"] == list(SPLITS)
    assert (m["rebuild"], m["protocol"]) == ("coarse", "all-plans") and ds.graph_tag == "coarse-all-plans"
    assert all(ex.graph is ds.maps[ex.map_id] for exs in ds.examples.values() for ex in exs)
    # the rebuilt graphs are written, in the original format, with the manifest
    cache = Path(m["cache"])
    assert cache.is_relative_to(tmp_path / "cache")
    assert json.loads((cache / "manifest.json").read_text())["graphs"] == "rebuilt"
    lines = (cache / "train.graph").read_text().splitlines()
    assert len(lines) == 3 and lines[0] == ds.maps["map1"].to_line()


def test_rebuilt_cache_roundtrips_as_original_graphs(tmp_path):
    data = write_tiny(tmp_path / "data")
    ds = load_dataset(data, **COARSE)
    for s in SPLITS:   # copying the cache next to the splits makes them "original" graphs
        (data / f"{s}.graph").write_text((Path(ds.manifest["cache"]) / f"{s}.graph").read_text())
    ds2 = load_dataset(data)
    assert ds2.graph_source == "original"
    assert {k: m.to_line() for k, m in ds2.maps.items()} == {k: m.to_line() for k, m in ds.maps.items()}


def test_real_graph_files_give_original(tmp_path):
    graphs = {"map1": "O-3 ool C-2 ( window bike ) ; C-2 cf C-3 ; C-3 ior R-0 ; C-3 rt C-9 ;",
              "map2": "R-1 oio O-4 ; O-4 oio R-1",
              "map9": "O-1 oor C-1 ; C-1 rt C-4 door ; C-4 iol L-2"}
    ds = load_dataset(write_tiny(tmp_path / "data", graphs=graphs))
    assert ds.graph_source == "original" and ds.graph_label == "original graphs"
    assert "cache" not in ds.manifest
    assert ds.maps["map1"].triplets[0].attributes == ("window", "bike")
    assert ds.maps["map1"].outgoing("C-3") == {"ior": ["R-0"], "rt": ["C-9"]}  # not in any plan
    assert ds.maps["map9"].outgoing("C-1") == {"rt": ["C-4 door"]}   # a node is its whole string
    assert all(ex.graph is not None for exs in ds.examples.values() for ex in exs)


def test_split_subset(tmp_path):
    ds = load_dataset(write_tiny(tmp_path / "data"), splits=("dev",), write_cache=False, **COARSE)
    assert list(ds.examples) == ["dev"] and list(ds.maps) == ["map1"]
    assert "cache" not in ds.manifest


def _corrupt(tmp_path, split, ext, lineno, text):
    """The tiny dataset with line ``lineno`` (1-based) of one file replaced (None: deleted)."""
    root = write_tiny(tmp_path / "data")
    p = root / f"{split}.{ext}"
    lines = p.read_text().split("\n")[:-1]
    if text is None:
        del lines[lineno - 1]
    else:
        lines[lineno - 1] = text
    p.write_text("".join(l + "\n" for l in lines))
    return root, p


@pytest.mark.parametrize("ext, lineno, text, want_line, token", [
    ("answer", 2, "O-3 ool C-2 cf", 2, "cf"),                   # even length
    ("answer", 2, "O-3 ool C-2 walk C-3", 2, "walk"),           # unknown behavior
    ("answer", 3, "R-1 oio oio", 3, "oio"),                     # behavior where a node goes
    ("answer", 1, "", 1, "<empty>"),                            # empty plan
    ("answer", 1, "C-2 ool C-2", 1, "C-2"),                     # start differs from map name
    ("instruction", 2, "", 2, "<empty>"),                       # empty instruction
    ("instruction", 2, "   ", 2, "   "),
    ("mapname", 3, "map2.png", 3, "map2.png"),                  # bad map name
    ("mapname", 3, None, 3, None),                              # line-count mismatch
])
def test_malformed_inputs_name_file_and_line(tmp_path, ext, lineno, text, want_line, token):
    root, p = _corrupt(tmp_path, "train", ext, lineno, text)
    with pytest.raises(NavplanError) as ei:
        load_dataset(root)
    e = ei.value
    assert e.file == str(p) and e.line == want_line
    if token is not None:
        assert e.token == token
    assert str(e).startswith(f"{p}:{want_line}: ")


def test_line_count_mismatch_message(tmp_path):
    root, p = _corrupt(tmp_path, "train", "instruction", 3, None)
    with pytest.raises(NavplanError, match="line count mismatch: 3 plans but 2 lines") as ei:
        load_dataset(root)
    assert ei.value.file == str(p) and ei.value.line == 3


def test_bad_graph_line_names_file_and_line(tmp_path):
    graphs = {"map1": "O-3 ool C-2", "map2": "R-1 oio O-4", "map9": "O-1 oor C-1"}
    root = write_tiny(tmp_path / "data", graphs=graphs)
    p = root / "train.graph"
    lines = p.read_text().splitlines()
    lines[2] = "R-1 oio O-4 ; O-4 ( oops"
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(NavplanError) as ei:
        load_dataset(root)
    assert (ei.value.file, ei.value.line) == (str(p), 3)


def test_missing_split_file(tmp_path):
    root = write_tiny(tmp_path / "data")
    (root / "dev.mapname").unlink()
    with pytest.raises(NavplanError, match="dev.mapname"):
        load_dataset(root)


def test_not_utf8(tmp_path):
    root = write_tiny(tmp_path / "data")
    (root / "dev.instruction").write_bytes(b"go \xff out\n")
    with pytest.raises(NavplanError, match="not UTF-8") as ei:
        load_dataset(root)
    assert ei.value.file.endswith("dev.instruction")


def test_find_data_dir_says_where_to_get_the_data(tmp_path, monkeypatch):
    with pytest.raises(NavplanError) as ei:
        find_data_dir(tmp_path / "nowhere")
    msg = str(ei.value)
    assert str(tmp_path / "nowhere") in msg and "--data" in msg
    assert "StanfordVL/behavioral_navigation_nlp" in msg and "NAVPLAN_DATA" in msg
    # from the environment, and from the default location (absent when run from tmp_path)
    monkeypatch.setenv("NAVPLAN_DATA", str(tmp_path / "env"))
    with pytest.raises(NavplanError, match="NAVPLAN_DATA"):
        find_data_dir()
    monkeypatch.delenv("NAVPLAN_DATA")
    monkeypatch.chdir(tmp_path)
    with pytest.raises(NavplanError, match="StanfordVL"):
        load_dataset()
    assert find_data_dir(write_tiny(tmp_path / "d")) == tmp_path / "d"


def test_parse_answer_and_mapname_directly():
    assert parse_answer("O-3 ool C-2") == ["O-3", "ool", "C-2"]
    assert parse_answer("R-0") == ["R-0"]
    assert parse_mapname("map83_O-3_R-0_huge.png\n") == ("map83", "O-3", "R-0")
    with pytest.raises(NavplanError):
        parse_mapname("map83__R-0_huge.png", file="f", lineno=1)


def _real_data_dir():
    env = os.environ.get("NAVPLAN_DATA")
    root = Path(env) if env else Path(__file__).resolve().parents[1] / ".." / "shared" / "zang2018"
    return root if (root / "train.answer").is_file() else None


@pytest.mark.skipif(_real_data_dir() is None, reason="real dataset not present")
def test_real_dataset_matches_readme():
    from navplan.apps.cli.cmd_data import build_report
    ds = load_dataset(_real_data_dir(), **COARSE)
    rep = build_report(ds)
    s = rep["splits"]
    assert {k: v["examples"] for k, v in s.items()} == {"train": 8094, "dev": 1011, "test": 1012,
                                                        "test_diff_maps": 971}
    assert {k: v["maps"] for k, v in s.items()} == {"train": 88, "dev": 85, "test": 86,
                                                    "test_diff_maps": 12}
    assert s["dev"]["maps_seen_in_train"] == 85 and s["test"]["maps_seen_in_train"] == 86
    assert s["test_diff_maps"]["maps_seen_in_train"] == 0
    a = rep["all"]
    assert (a["behaviors_min"], a["behaviors_max"]) == (1, 22)
    assert round(a["behaviors_mean"], 1) == 7.1
    if ds.graph_source == "rebuilt":
        assert (a["triplets_min"], a["triplets_max"]) == (7, 132)
        assert 59 <= a["triplets_median"] <= 62
    raw = s["train"]["words_per_instruction_raw"]
    assert raw["median"] == 29 and 85 <= raw["p99"] <= 95 and raw["max"] == 231


def _executable_share(ds):
    out = {}
    for split, exs in ds.examples.items():
        ok = sum(1 for ex in exs
                 if (lambda w: w.executable and w.end_nodes == {ex.goal})(
                     ex.graph.walk(ex.start, ex.behaviors)))
        out[split] = ok / len(exs)
    return out


@pytest.mark.skipif(_real_data_dir() is None, reason="real dataset not present")
def test_real_layout_graphs_leak_free():
    """The layout rebuild on the whole dataset: no conflict, and (leak-free) at least 99% of the
    gold plans of every split run on their example's graph and end at the goal, nowhere else."""
    from navplan.apps.cli.cmd_data import build_report
    ds = load_dataset(_real_data_dir())
    assert ds.graph_tag == "layout" and ds.manifest["conflicts"] == 0
    share = _executable_share(ds)
    assert share["train"] == 1.0 and min(share.values()) >= 0.99, share
    rep = build_report(ds)
    lay = rep["layout"]
    assert lay["conflicts"] == 0 and lay["corridors"] == 390
    assert all(rep["splits"][s]["executable"] >= 0.99 for s in SPLITS)


def test_a_cache_changed_after_it_was_written_is_rebuilt_not_read(tmp_path, capsys):
    """Two lines of a cached .graph file swapped put each graph beside the other example's
    instruction, silently (dev gold runs 99.9 -> 99.7%); the manifest's digests catch it."""
    data = write_tiny(tmp_path / "data")
    ds = load_dataset(data, **COARSE)
    want = {s: [ex.graph.to_line() for ex in exs] for s, exs in ds.examples.items()}
    train = Path(ds.manifest["cache"]) / "train.graph"
    lines = train.read_text().splitlines()
    assert lines[0] != lines[2]
    train.write_text("\n".join([lines[2], lines[1], lines[0]]) + "\n")
    capsys.readouterr()
    again = load_dataset(data, **COARSE)
    assert {s: [ex.graph.to_line() for ex in exs] for s, exs in again.examples.items()} == want
    assert "was changed after it was written; rebuilding it" in capsys.readouterr().err
    assert train.read_text().splitlines() == lines          # rewritten as it was
    assert "cache_digests" not in again.manifest             # the record stays in the cache
    load_dataset(data, **COARSE)
    assert capsys.readouterr().err == ""                     # read as written: no note


def test_the_graph_cache_follows_the_xdg_convention(monkeypatch, tmp_path):
    from navplan.data.dataset import cache_dir
    monkeypatch.delenv("NAVPLAN_CACHE", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache_dir() == tmp_path / "xdg" / "navplan"
    monkeypatch.setenv("NAVPLAN_CACHE", str(tmp_path / "mine"))
    assert cache_dir() == tmp_path / "mine"
    monkeypatch.delenv("NAVPLAN_CACHE")
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert cache_dir() == Path.home() / ".cache" / "navplan"
