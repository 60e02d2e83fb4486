"""Ids that look like other ids (navplan.maps.confusables): a Latin O-1 beside a Cyrillic О-1
passed map check silently, and "office 1" then found no place."""
from __future__ import annotations

import pytest

from navplan.core.errors import NavplanError
from navplan.maps.confusables import invisible, mixed_scripts, skeleton
from navplan.maps.mapfile import check_map, check_obj, load_map

CYR_O, GREEK_O, FULL_O, ZWSP, RLO = "\u041e", "\u039f", "\uff2f", "\u200b", "\u202e"


def layout(tmp_path, rooms, name="conf.yaml"):
    """One corridor east with ``rooms`` (id: kind) on its left, one a slot, in order."""
    lines = ["name: conf", "rooms:"] + [f'  "{r}": {k}' for r, k in rooms.items()]
    lines += ["corridors:", "  C-1:", "    direction: E", "    slots:"]
    lines += [f'      - {{left: "{r}"}}' for r in rooms]
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def warnings(problems):
    return [p for p in problems if p.severity == "warning"]


def test_the_skeleton_folds_lookalikes_and_fullwidth_forms():
    assert skeleton(f"{CYR_O}-1") == skeleton(f"{GREEK_O}-1") == skeleton(f"{FULL_O}-\uff11") \
        == "O-1"
    assert skeleton("Кухня") == "Kyxня"     # letters not in the table stay as they are
    assert mixed_scripts("K\u0430b") == ["CYRILLIC", "LATIN"]
    assert mixed_scripts("会議室A") == [] and mixed_scripts("Кухня") == []
    assert "ZERO WIDTH SPACE (U+200B)" in invisible(f"O{ZWSP}-1")
    assert invisible("O-1") is None


def test_a_latin_and_a_cyrillic_id_that_look_alike_are_a_warning_naming_both(tmp_path):
    path = layout(tmp_path, {"O-1": "office", f"{CYR_O}-1": "office", "O-2": "office"})
    got = warnings(check_map(path))
    assert len(got) == 1
    w = got[0]
    # both ids, where the first is, the odd character and where in the id it is
    assert f"ids O-1 (line 3) and {CYR_O}-1 look alike" in w.message
    assert "CYRILLIC CAPITAL LETTER O (U+041E) at character 1" in w.message
    assert w.line == 4 and w.token == f"{CYR_O}-1" and w.file == str(path)
    # the map still loads (a warning), and a route by name says which rooms it could mean
    from navplan.maps.route import route_to
    m = load_map(path)
    with pytest.raises(NavplanError, match=f"names 2 rooms of map conf: O-1, {CYR_O}-1"):
        route_to(m, "O-2", "office 1")


def test_greek_and_fullwidth_lookalikes_and_mixed_scripts_are_warned(tmp_path):
    doc = {"nodes": ["O-1", {"id": f"{GREEK_O}-1", "kind": "office"}, {"id": f"{FULL_O}-3", "kind": "office"},
                     {"id": "K\u0430b", "kind": "lab"}, "C-0"],
           "edges": [{"from": n, "behavior": "oor", "to": "C-0"}
                     for n in ("O-1", f"{GREEK_O}-1", f"{FULL_O}-3", "K\u0430b")]}
    _, problems = check_obj(doc)
    said = {p.token: p for p in warnings(problems)
            if "look" in p.message or "mixes" in p.message}
    assert "GREEK CAPITAL LETTER OMICRON (U+039F)" in said[f"{GREEK_O}-1"].message
    assert said[f"{GREEK_O}-1"].path == "nodes[1].id"
    assert 'looks like "O-3"' in said[f"{FULL_O}-3"].message
    assert "mixes scripts (Cyrillic, Latin)" in said["K\u0430b"].message


def test_a_lone_cyrillic_id_that_only_looks_latin_is_told(tmp_path):
    # listed: a warning; unlisted, its kind unreadable: the error says why it looked fine
    path = layout(tmp_path, {"O-1": "office", f"{CYR_O}-5": "office"})
    (w,) = warnings(check_map(path))
    assert f'id {CYR_O}-5 looks like "O-5"' in w.message
    text = ("name: c\ncorridors:\n  C-1: {direction: E, slots: [{left: O-1}, "
            f'{{left: "{CYR_O}-3"}}]}}\n')
    (tmp_path / "c.yaml").write_text(text, encoding="utf-8")
    (e,) = [p for p in check_map(tmp_path / "c.yaml") if p.severity == "error"]
    assert "does not say its kind" in e.message and "CYRILLIC CAPITAL LETTER O" in e.message


def test_names_in_another_alphabet_alone_are_not_warned(tmp_path):
    path = layout(tmp_path, {"O-1": "office", "Кухня-1": "kitchen", "会議室A": "room"})
    assert warnings(check_map(path)) == []


@pytest.mark.parametrize("hidden", [ZWSP, RLO, "\u00ad", "\ufeff"])
def test_invisible_characters_in_an_id_are_an_error(tmp_path, hidden):
    path = layout(tmp_path, {"O-1": "office", f"O-{hidden}3": "office"})
    (e,) = [p for p in check_map(path) if p.severity == "error"]
    assert "invisible character" in e.message and f"U+{ord(hidden):04X}" in e.message
    assert e.line == 4
    with pytest.raises(NavplanError, match="invisible character"):
        load_map(path)


def test_a_graph_line_is_checked_too(tmp_path):
    path = tmp_path / "g.graph"
    path.write_text(f"O-1 oor C-0 ; C-0 cf C-0 ; C-0 ior {CYR_O}-1\n", encoding="utf-8")
    (w,) = warnings(check_map(path))
    assert "look alike" in w.message and w.line == 1
    path.write_text(f"O-1 oor C-0 ; C-0 ior O{ZWSP}-2\n", encoding="utf-8")
    with pytest.raises(NavplanError, match="invisible character"):
        load_map(path)
