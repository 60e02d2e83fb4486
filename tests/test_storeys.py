"""Buildings of several storeys: the format and its checks, plans across storeys (link steps),
routes across them, closures of a link, the storey reader, and the answers on the example
clinic (data/buildings/)."""
from __future__ import annotations

from pathlib import Path

import pytest

from navplan.api import Navigator, route
from navplan.core.domain import BEHAVIOR_SET, BEHAVIORS, link_step, parse_link_step
from navplan.core.errors import NavplanError
from navplan.core.paths import BUNDLED_MODEL
from navplan.experiments.floors.buildings import load_building_set, measure
from navplan.maps.building import Building, building_closures, route_across
from navplan.maps.mapfile import check_map, load_building, load_map
from navplan.routes.storeys import split_at_storey_change

ROOT = Path(__file__).resolve().parent.parent
CLINIC = ROOT / "data" / "buildings" / "clinic.map.yaml"
CLINIC_SET = ROOT / "data" / "buildings" / "clinic.instructions.yaml"
TEXT = CLINIC.read_text()


@pytest.fixture(scope="module")
def clinic() -> Building:
    return load_building(CLINIC)


def problems_of(tmp_path, text: str):
    p = tmp_path / "b.yaml"
    p.write_text(text)
    return [str(x) for x in check_map(p)]


def test_link_steps_are_not_behaviors():
    assert len(BEHAVIORS) == 12
    assert link_step("lift", 2) == "lift:2" and parse_link_step("stairs:-1") == ("stairs", -1)
    assert parse_link_step("cf") is None and parse_link_step("ladder:1") is None
    assert "lift:1" not in BEHAVIOR_SET


def test_the_clinic_checks_clean_and_loads_as_a_building(clinic):
    assert check_map(CLINIC) == []
    assert sorted(clinic.storeys) == [0, 1]
    assert clinic.storeys[1].name == "first floor"
    assert clinic.levels_of("lift-A") == [0, 1] and clinic.level_of("O-14") == 1
    with pytest.raises(NavplanError, match="building of 2 storeys"):
        load_map(CLINIC)


def test_a_building_of_one_storey_is_its_map(tmp_path):
    one = TEXT.split("  - level: 1")[0].replace("storeys:", "storeys:", 1)
    p = tmp_path / "one.yaml"
    p.write_text(one)
    m = load_map(p)
    assert "O-4" in m.nodes and load_building(p).triplets == m.triplets


@pytest.mark.parametrize("old,new,line,says", [
    ("  - level: 1\n", "  - level: 0\n", 27, "level 0 given twice"),
    ("O-16: office", "O-1: office", 30, "id O-1 is repeated"),
    ("at: {0: C-2@2 left, 1: C-4@2 left}", "at: {0: C-2@2 left}", 51, "serves one storey only"),
    ("at: {0: C-2@2 left, 1: C-4@2 left}", "at: {0: C-2@7 left, 1: C-4@2 left}", 51,
     "not on a corridor slot: slot 7 is outside C-2"),
    ("at: {0: C-2@2 left, 1: C-4@2 left}", "at: {0: C-9@2 left, 1: C-4@2 left}", 51,
     "no corridor C-9"),
    ("1: C-3@3 left}", "1: C-3@3 right}", 50, "has a door already (O-13)"),
    ("kind: stairs", "kind: ladder", 51, "kind is lift or stairs"),
    ("at: {0: C-2@2 left, 1: C-4@2 left}", "at: {0: C-2@2 left, 4: C-4@2 left}", 51,
     "names a level no storey has"),
])
def test_map_check_names_file_line_and_token(tmp_path, old, new, line, says):
    assert old in TEXT
    text = TEXT.replace(old, new, 1)
    if new == "O-1: office":        # the door too: the room is on both storeys
        text = text.replace("{left: O-16,", "{left: O-1,")
    found = problems_of(tmp_path, text)
    hits = [p for p in found if says in p]
    assert hits, found
    assert f"b.yaml:{line}: error" in hits[0] and "(token '" in hits[0]


def test_walking_a_plan_across_storeys(clinic):
    w = clinic.walk("O-1", "oor cf cf cf iol lift:1 ool cf cf iol".split())
    assert w.executable and w.end_nodes == ["O-14"] and w.levels[-1] == 1
    assert w.nodes[5:7] == ["lift-A", "lift-A"] and w.levels[5:7] == [0, 1]
    # a link step from outside a link, or to a level the link does not serve, fails there
    assert clinic.walk("O-1", ["oor", "lift:1"]).failed_at == 1
    assert clinic.walk("O-1", "oor cf cf cf iol lift:0".split()).failed_at == 5
    assert clinic.walk("O-1", "oor cf cf cf iol stairs:1".split()).failed_at == 5


def test_route_across_storeys_and_around_a_closed_link():
    r = route(str(CLINIC), "O-14", "O-1")
    assert " ".join(r.behaviors) == "oor cf cf cf iol lift:1 ool cf cf iol"
    assert r.end_room == "O-14" and r.destination == "node O-14 on the first floor"
    assert [p["level"] for p in r.poses] == [0] * 6 + [1] * 5
    closed = route(str(CLINIC), "O-14", "O-1", closed=["lift-A"])
    assert "stairs:1" in closed.behaviors and "lift:1" not in closed.behaviors
    assert any("closed" in w for w in closed.warnings)
    with pytest.raises(NavplanError, match="no executable plan"):
        route(str(CLINIC), "O-14", "O-1", closed=["lift-A", "stairs-A"])
    with pytest.raises(NavplanError, match="nor on any other storey"):
        route(str(CLINIC), "O-14", "O-1", closed=["C-77"])


def test_a_tie_goes_to_the_lift(clinic, tmp_path):
    # stairs one slot past the lift on the other side: from O-2 to O-15, 9 steps either way
    text = TEXT.replace("at: {0: C-2@2 left, 1: C-4@2 left}", "at: {0: C-1@4 right, 1: C-3@4 right}")
    p = tmp_path / "tie.yaml"
    p.write_text(text)
    b = load_building(p)
    steps = route_across(b, "O-2", "O-15")[0]
    assert " ".join(steps) == "ool cf cf iol lift:1 ool cf cf ior"
    by_stairs = route_across(b, "O-2", "O-15", by="stairs")[0]
    assert " ".join(by_stairs) == "ool cf cf cf ior stairs:1 oor cf ior"


def test_closures_are_read_on_the_storey_that_has_them(clinic):
    c = building_closures(clinic, ["C-3@3", "lift-A", "O-5"], "O-1")
    assert sorted(c.per_level) == [0, 1] and c.links == {"lift-A"}


@pytest.mark.parametrize("text,start,level,kind,before,after", [
    ("Exit and turn left, take the elevator up to the first floor, then enter the second "
     "door on the left.", 0, 1, "lift", "Exit and turn left, take the elevator",
     "then enter the second door on the left."),
    ("Go up one floor by the stairs and enter office 16.", 0, 1, "stairs", "",
     "enter office 16."),
    ("upstairs, office 12", 0, 1, None, "", "office 12"),
    ("Take the stairs down to the ground floor and enter office 4.", 1, 0, "stairs",
     "Take the stairs", "enter office 4."),
    ("Level 0 please, the kitchen", 1, 0, None, "", "the kitchen"),
    ("Go out, turn right and take the lift on your left, then the second door on the left", 0,
     1, "lift", "Go out, turn right and take the lift on your left",
     "then the second door on the left"),
    ("Take the stairs. Leave them to the right and enter office 16", 0, 1, "stairs",
     "Take the stairs", "Leave them to the right and enter office 16"),
])
def test_the_storey_change_splits_the_words(clinic, text, start, level, kind, before, after):
    ch = split_at_storey_change(text, clinic, start)
    assert (ch.level, ch.kind, ch.before, ch.after) == (level, kind, before, after)


def test_no_change_and_a_storey_the_building_lacks(clinic):
    assert split_at_storey_change("Go out, turn left; the first door on the right.", clinic,
                                  0) is None
    assert split_at_storey_change("Turn left on the first floor.", clinic, 1) is None
    with pytest.raises(NavplanError, match="'second floor'.*its storeys: ground floor"):
        split_at_storey_change("Go to the second floor", clinic, 0)
    with pytest.raises(NavplanError, match="level 2"):
        split_at_storey_change("go upstairs", clinic, 1)
    assert split_at_storey_change("Exit the lift and turn left", clinic, 1) is None


@pytest.fixture(scope="module")
def nav():
    return Navigator.load(BUNDLED_MODEL, threads=1)


def test_translating_across_storeys(nav, clinic):
    r = nav.translate("Go up one floor by the stairs and enter office 16.", CLINIC, "O-1")
    assert r.end_room == "O-16" and "stairs:1" in r.behaviors
    assert any("do not say how to reach the stairs" in w for w in r.warnings)
    assert [p["level"] for p in r.poses][-1] == 1
    with pytest.raises(NavplanError, match="second floor"):
        nav.translate("Take the lift to the second floor.", clinic, "O-1")
    # words that stay on one storey are that storey's answer, as on a map of one storey
    same = nav.translate("Go out, turn right, and enter the kitchen.", clinic, "O-1")
    alone = nav.translate("Go out, turn right, and enter the kitchen.",
                          clinic.storeys[0].map, "O-1")
    assert same.behaviors == alone.behaviors == ["oor", "cf", "cf", "ior"]


def test_the_clinic_as_measured(nav):
    """results/storeys/clinic.md: 9 of 10 exactly right (clinic-6: "walk past the lift ...
    take the stairs" read as the lift), route 4 of 4."""
    got = measure(nav, load_building_set(CLINIC_SET))
    assert got["routes_right"] == got["routes"] == 4
    assert got["exact"] >= 9


def test_a_closed_lift_in_the_words_goes_around_by_the_stairs(nav, clinic):
    text = ("Go out of the office and turn right. Take the lift on your left to the first "
            "floor. Leave the lift, turn left and office 14 is the first door on your left "
            "after the intersection.")
    open_ = nav.translate(text, clinic, "O-1")
    assert " ".join(open_.behaviors) == "oor cf cf cf iol lift:1 ool cf cf iol"
    r = nav.translate(text, clinic, "O-1", closed=["lift-A"])
    assert " ".join(r.behaviors) == "oor cf cf cf cf cf lt cf cf iol stairs:1 oor cf cf rt ior"
    assert r.end_room == "O-14" and any("lift-A, which is closed" in w for w in r.warnings)
    with pytest.raises(NavplanError, match="no lift of building clinic joins"):
        nav.translate(text, clinic, "O-1", closed=["lift-A", "stairs-A"])


def test_the_worked_example_prints_what_docs_maps_shows(capsys, monkeypatch):
    """docs/maps.md's "Buildings of several storeys": each command and the output after it."""
    from conftest import doc_commands
    from navplan.apps.cli import main
    pairs = doc_commands("maps.md", "Buildings of several storeys")
    assert len(pairs) == 3
    monkeypatch.chdir(ROOT)
    for argv, shown in pairs:
        assert main(argv) == 0
        assert capsys.readouterr().out == shown


def test_show_draws_one_picture_a_storey(tmp_path, capsys):
    from navplan.apps.cli import main
    out = tmp_path / "pics"
    assert main(["show", "--map", str(CLINIC), "--start", "O-2", "--out", str(out),
                 "Leave the office and turn left. Take the lift on your left up to the first "
                 "floor, turn right out of it and go into the bathroom, the first door on "
                 "your left."]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["map-level0.png", "map-level1.png"]
    assert "ool cf cf iol lift:1 oor cf iol" in capsys.readouterr().out


def test_a_building_is_never_written_as_an_empty_map(tmp_path, capsys):
    from navplan.apps.cli import main
    assert main(["map", "convert", str(CLINIC), str(tmp_path / "x.json")]) == 2
    assert "building of 2 storeys" in capsys.readouterr().err
    assert not (tmp_path / "x.json").exists()


def test_the_route_server_export_is_one_graph_a_storey_with_its_links(tmp_path, capsys):
    import json

    from navplan.apps.cli import main
    assert main(["map", "export", str(CLINIC), str(tmp_path / "clinic.geojson"),
                 "--format", "nav2-route"]) == 0
    for level in (0, 1):
        path = tmp_path / f"clinic-level{level}.geojson"
        graph = json.loads(path.read_text())
        assert graph["navplan"]["storey"]["level"] == level
        assert graph["navplan"]["links"]["lift-A"] == {"kind": "lift", "levels": [0, 1]}
        lift = [f for f in graph["features"]
                if f["properties"]["metadata"].get("name") == "lift-A"]
        assert lift[0]["properties"]["metadata"]["link_kind"] == "lift"
        assert check_map(path) == []           # each reads back as the storey's map



def test_translate_file_on_a_building_reports_bad_lines_and_translates_the_rest(tmp_path,
                                                                                capsys):
    import json

    from navplan.apps.cli import main
    f = tmp_path / "lines.txt"
    f.write_text("O-2\tLeave the office and turn left. Take the lift on your left up to the "
                 "first floor, turn right out of it and go into the bathroom, the first door "
                 "on your left.\nO-99\tgo out\nO-1\tGo to the second floor\n")
    assert main(["translate", "--map", str(CLINIC), "--file", str(f), "--json"]) == 2
    out = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert out[0]["behaviors"] == "ool cf cf iol lift:1 oor cf iol".split()
    assert "O-99" in out[1]["error"] and "second floor" in out[2]["error"]


def test_a_start_pose_on_a_building_says_its_storey(clinic):
    r = route(clinic, "O-14", "O-1")
    lift = next(p for p in r.poses if p["node"] == "lift-A" and p["level"] == 1)
    pose = {k: lift[k] for k in ("x", "y", "yaw")}
    inside = route(clinic, "O-14", start_pose={**pose, "level": 1})
    assert inside.start == "lift-A" and inside.behaviors == ["ool", "cf", "cf", "iol"]
    assert inside.start_pose["level"] == 1 and inside.start_pose["how"] == "in room"
    with pytest.raises(NavplanError, match=r"says its storey: \{x, y, yaw, level\}"):
        route(clinic, "O-14", start_pose=pose)
