"""The hand-written floors (data/floors/): every gold plan walks on its map to exactly one room,
its goal; the loader names the file and line of every problem; the scorer's arithmetic, on a
fake navigator; `navplan evaluate --floors` end to end on a tiny random-weight model."""
from __future__ import annotations

import contextlib
import io
import json
from collections import Counter
from pathlib import Path
from unittest import mock

import pytest

from conftest import tiny_checkpoint
from navplan.core.domain import ROOM_KINDS
from navplan.core.errors import NavplanError
from navplan.experiments.floors import (DEFAULT_FLOORS, Prediction, evaluate_floors, format_scores,
                                        load_floor, load_floors, score_floors)
from navplan.maps.mapfile import check_map, load_doc
from navplan.maps.problems import errors_of

REPO = Path(__file__).resolve().parents[1]
FLOORS = REPO / "data" / "floors"
# held-out sets waiting for their one measurement (data/floors-check*/README.md): only their
# structure is checked here
HELD_OUT = sorted(p for p in (REPO / "data").glob("floors-check*") if p.is_dir())
# the id forms of the dataset's maps: a floor of ours uses none of them for a room
DATASET_IDS = ({f"O-{i}" for i in range(28)} | {f"R-{i}" for i in range(15)}
               | {f"K-{i}" for i in range(10)} | {f"B-{i}" for i in range(7)})


@pytest.fixture(scope="module")
def floors():
    return load_floors(FLOORS)


@pytest.fixture(scope="module", params=[FLOORS, *HELD_OUT],
                ids=["dev", *(p.name for p in HELD_OUT)])
def every_set(request):
    """The dev set and each held-out set: the structural checks hold for all."""
    return load_floors(request.param)


def test_the_default_set_is_the_repositorys():
    assert DEFAULT_FLOORS == FLOORS


def test_the_set_is_big_enough(floors):
    assert len(floors) >= 6
    items = [it for fl in floors for it in fl.items]
    assert len(items) >= 120
    kinds = Counter(k for it in items for k in it.kinds)
    for k in ("names", "landmarks", "ordinals", "cardinals", "last", "turns", "halls",
              "side-corridors", "simple"):
        assert kinds[k] >= 5, k


def test_every_gold_plan_walks_to_exactly_its_goal(every_set):
    """The loader checks it; checked here again, independently, on each map's own walk."""
    for fl in every_set:
        rooms = {n for n in fl.map.nodes if " " not in n}
        for it in fl.items:
            walk = fl.map.walk(it.start, it.behaviors)
            assert walk.executable, it.id
            assert not walk.ambiguous, it.id
            assert walk.end_nodes == frozenset([it.goal]), it.id
            assert it.goal in rooms and it.goal != it.start, it.id


def test_every_map_passes_the_check_and_has_no_dataset_room_ids(every_set):
    for fl in every_set:
        assert errors_of(check_map(fl.map_file)) == [], fl.map_file
        doc = load_doc(fl.map_file)
        rooms = [n for n, k in doc.nodes.items() if k in ROOM_KINDS]
        assert not DATASET_IDS & set(rooms), fl.name


def test_every_slot_side_has_a_door_or_is_named_a_wall(every_set):
    """A real floor: every slot holds a door, a junction or a hall (no empty slot the
    writers could not count), and a slot without doors is a corridor's junction."""
    for fl in every_set:
        lay = load_doc(fl.map_file).layout.layout
        for c, cor in lay.corridors.items():
            for s in range(cor.length + 1):
                assert lay.doors_at(c, s) or lay.junctions_at(c, s), (fl.name, c, s)


def test_ids_are_unique_over_the_set(every_set):
    ids = [it.id for fl in every_set for it in fl.items]
    assert len(ids) == len(set(ids))


@pytest.mark.parametrize("held_out", HELD_OUT or [None],
                         ids=[p.name for p in HELD_OUT] or ["none waiting"])
def test_a_held_out_set_shares_no_id_with_dev(floors, held_out):
    """A held-out item id never repeats one of dev's, so the sets can join later (room ids are
    a building's own and may repeat across buildings)."""
    if held_out is None:
        pytest.skip("no held-out set waits for its measurement in data/floors-check*: each "
                    "one measured has joined the dev set")
    check = load_floors(held_out)
    assert len(check) >= 5 and sum(len(fl.items) for fl in check) >= 100
    ids = {it.id for fl in floors for it in fl.items}
    assert not ids & {it.id for fl in check for it in fl.items}


# ------------------------------------------------------------------------------ the loader

MAP = """\
name: tiny
corridors:
  C-1:
    direction: E
    slots:
      - {left: O-101, right: O-102}
      - {left: O-103, right: K-12}
"""


def write_set(tmp_path: Path, items: str, head: str = "map: tiny.map.yaml\n") -> Path:
    (tmp_path / "tiny.map.yaml").write_text(MAP)
    f = tmp_path / "tiny.instructions.yaml"
    f.write_text(head + "instructions:\n" + items)
    return f


GOOD = """\
  - id: t-1
    start: O-101
    instruction: exit and turn left, the first door on the left
    plan: ool cf iol
    goal: O-103
    kinds: [ordinals, simple]
  - id: t-2
    start: O-102
    instruction: go out of office 102 and turn right, enter the kitchen on your right
    plan: oor cf ior
    kinds: [names]
"""


def test_a_good_file_loads(tmp_path):
    fl = load_floor(write_set(tmp_path, GOOD))
    assert fl.name == "tiny" and [it.id for it in fl.items] == ["t-1", "t-2"]
    assert fl.items[1].goal == "K-12"            # no goal given: the walk's end room
    assert fl.items[0].line == 3 and fl.items[0].kinds == ("ordinals", "simple")


@pytest.mark.parametrize("change, line, words", [
    (("plan: ool cf iol", "plan: ool cf cf iol"), 6, "cannot be walked"),
    (("plan: ool cf iol", "plan: ool xx iol"), 6, "not a behavior"),
    (("plan: ool cf iol", "plan: ool cf"), 6, "exactly one room"),
    (("goal: O-103", "goal: K-12"), 7, "not in its goal"),
    (("start: O-101", "start: O-999"), 4, "not a room"),
    (("kinds: [ordinals, simple]", "kinds: ordinals"), 8, "kinds"),
    (("    goal: O-103\n", "    goal: O-103\n    gaol: O-103\n"), 8, "unknown key"),
    (("    instruction: exit and turn left, the first door on the left\n", ""), 3,
     "'instruction' is missing"),
    (("id: t-2", "id: t-1"), 9, "id used twice"),
])
def test_loader_errors_name_file_and_line(tmp_path, change, line, words):
    f = write_set(tmp_path, GOOD.replace(*change))
    with pytest.raises(NavplanError) as e:
        load_floors(tmp_path)
    assert e.value.file == str(f) and e.value.line == line, str(e.value)
    assert words in e.value.message, str(e.value)


def test_loader_errors_about_the_map(tmp_path):
    with pytest.raises(NavplanError, match="its map missing.yaml") as e:
        load_floor(write_set(tmp_path, GOOD, head="map: missing.yaml\n"))
    assert e.value.line == 1
    with pytest.raises(NavplanError, match="'map' must name") as e:
        load_floor(write_set(tmp_path, GOOD, head=""))
    with pytest.raises(NavplanError, match="not valid YAML") as e:
        load_floor(write_set(tmp_path, "  - id: [\n"))
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(NavplanError, match="no instruction files"):
        load_floors(empty)
    (tmp_path / "graph.map.json").write_text(json.dumps(
        {"nodes": [{"id": "O-1"}, {"id": "C-1"}], "edges": [{"from": "O-1", "behavior": "ool",
                                                               "to": "C-1"}]}))
    with pytest.raises(NavplanError, match="must be a layout map"):
        load_floor(write_set(tmp_path, GOOD, head="map: graph.map.json\n"))


# ------------------------------------------------------------------------------ the scorer

class FakeNavigator:
    """Answers each instruction from a table: a plan, or an error (as translate_many's
    errors="return" does)."""

    def __init__(self, answers):
        self.answers = answers

    def translate_many(self, items, decoder=None, errors="raise", **settings):
        from navplan.api import Result
        out = []
        for instruction, m, start in items:
            plan = self.answers[instruction]
            if isinstance(plan, Exception):
                out.append(plan)
                continue
            walk = m.walk(start, plan.split())
            out.append(Result(instruction, start, plan.split(), [], walk.executable,
                              walk.failed_at, sorted(walk.end_nodes), 1.0, 0.0, "masked"))
        return out


def test_the_scorer_counts_exact_and_reached(tmp_path):
    fl = load_floor(write_set(tmp_path, GOOD + """\
  - id: t-3
    start: O-103
    instruction: leave, turn right, first door on your left
    plan: oor cf iol
    goal: O-102
    kinds: [ordinals]
"""))
    nav = FakeNavigator({fl.items[0].instruction: "ool cf iol",         # exact
                         fl.items[1].instruction: "oor cf ior",          # exact
                         fl.items[2].instruction: NavplanError("no word known")})
    res = evaluate_floors(nav, [fl])
    assert res["all"]["n"] == 3 and res["all"]["M@0"] == pytest.approx(200 / 3)
    assert res["kinds"]["ordinals"]["M@0"] == pytest.approx(50.0)
    assert res["kinds"]["names"]["goal"] == 100.0
    assert res["buildings"]["tiny"]["n"] == 3
    assert res["items"][2]["error"] == "no word known" and res["items"][2]["pred"] == ""
    # reached without exact: another plan that ends in the goal room
    res = score_floors([fl], {fl.items[0].id: Prediction(["ool", "cf", "iol"], "O-103"),
                              fl.items[1].id: Prediction(["oio"], "K-12"),   # not a real walk
                              fl.items[2].id: Prediction(["oor", "cf"], None)})
    assert res["all"]["M@0"] == pytest.approx(100 / 3)
    assert res["all"]["goal"] == pytest.approx(200 / 3)
    assert "per building" in format_scores(res) and "  names" in format_scores(res)


def run_cli(argv):
    from navplan.apps import cli
    out, err = io.StringIO(), io.StringIO()
    with mock.patch.object(cli, "COMMAND_MODULES", ["navplan.apps.cli.cmd_evaluate"]), \
            contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


def test_evaluate_floors_cli_on_a_tiny_model(tmp_path):
    """End to end: the table, and the results file with its provenance."""
    ckpt = tiny_checkpoint(tmp_path / "tiny.pt")
    sets = tmp_path / "floors"
    sets.mkdir()
    write_set(sets, GOOD)
    results = tmp_path / "out" / "floors.json"
    rc, out, err = run_cli(["evaluate", "--floors", sets, "--model", ckpt, "--json", results])
    assert rc == 0, err
    assert "per building" in out and "tiny" in out and "per kind" in out
    saved = json.loads(results.read_text())
    for key in ("command", "commit", "date", "model", "model_sha256", "decoder", "all",
                "buildings", "kinds", "items"):
        assert key in saved, key
    assert saved["command"].startswith("navplan evaluate --floors ")
    assert saved["all"]["n"] == 2 and len(saved["items"]) == 2
    rc, out, _ = run_cli(["evaluate", "--floors", sets, "--model", ckpt, "--json"])
    assert rc == 0 and json.loads(out)["all"]["n"] == 2
    # a bad gold plan stops before the model loads, with its file and line
    write_set(sets, GOOD.replace("plan: ool cf iol", "plan: ool cf cf iol"))
    rc, _, err = run_cli(["evaluate", "--floors", sets, "--model", tmp_path / "absent.pt"])
    assert rc == 2 and "tiny.instructions.yaml:6" in err
    rc, _, err = run_cli(["evaluate", "--floors", sets, "--split", "dev"])
    assert rc == 2 and "without --gold" in err


def test_json_file_is_only_for_floors(tmp_path):
    rc, _, err = run_cli(["evaluate", "--gold", "g", "--pred", "p", "--json", "x.json"])
    assert rc == 2 and "--json FILE is for --floors" in err
