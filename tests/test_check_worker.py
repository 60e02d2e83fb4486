"""POST /maps/check's worker process: its time budget, and answers that count what they omit."""
from __future__ import annotations

import asyncio
import json
import time
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from conftest import big_layout, big_layout_yaml


def test_a_check_past_its_budget_is_stopped_and_the_next_one_runs():
    from navplan.apps.http.check_worker import CheckBudgetExceeded, MapChecker

    async def go():
        checker = MapChecker(budget_s=0.5)
        checker.start()
        try:
            t0 = time.monotonic()
            with pytest.raises(CheckBudgetExceeded, match=r"longer than the server's budget "
                                                          r"\(0.5 s\)"):
                await checker.check(big_layout_yaml(), "big.yaml")
            stopped_after = time.monotonic() - t0
            checker.budget_s = 120   # a fresh worker: the spawn and imports fit in this
            small = json.loads(await checker.check(json.dumps(big_layout(8)), "small.json"))
            return stopped_after, small
        finally:
            checker.close()
    stopped_after, small = asyncio.run(go())
    assert stopped_after < 3
    assert small["errors"] == 0 and len(small["map"]["nodes"]) > 8


def test_repeated_problems_are_listed_20_of_a_kind_then_counted():
    """Three corridors that meet nowhere: every room off the first one is unreachable, one
    warning a room, 40 of one kind."""
    from navplan.apps.http.webui import SHOWN_PER_KIND, check_upload
    obj = big_layout(60, per_corridor=20)
    obj.pop("junctions")
    for spec in obj["corridors"].values():
        spec["direction"] = "E"
    out = check_upload(json.dumps(obj), "b.json")
    assert out["errors"] == 0 and out["warnings"] == 40, out["problems"][:3]
    counted = [p for p in out["problems"] if p["path"] == "..."]
    listed = [p for p in out["problems"] if p["path"] != "..."]
    assert len(listed) + out["omitted"] == out["warnings"] and len(listed) == SHOWN_PER_KIND
    assert listed[0]["token"] == "O-21" and all("unreachable room" in p["message"] for p in listed)
    assert [p["message"] for p in counted] == [
        f"... and {40 - SHOWN_PER_KIND} more like the one above (`navplan map check` lists them all)"]
    assert out["problems"][-1] is not None and out["problems"][SHOWN_PER_KIND] == counted[0]


def _old_problem_kind(severity, message):
    import re
    return severity, " ".join(re.sub(r"\S*\d\S*", "#", message).split())


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(["room", "O-12", "x", "3", " ", "  ", "\t", "a1b", "...", "é٣"]),
                max_size=20))
def test_problems_group_as_before_in_linear_time(pieces):
    """Grouping reads a word holding a digit as ``#``, as the regex did (up to spacing); it is
    linear now: ``\\S*\\d\\S*`` rescanned a long name from each of its characters (10,000
    characters: 0.9 s, 100,000: over a minute, past the check's budget)."""
    from navplan.apps.http.webui import problem_kind
    from navplan.maps.problems import Problem
    message = "".join(pieces)
    assert problem_kind(Problem("warning", message)) == _old_problem_kind("warning", message)


def test_a_long_name_in_problems_is_grouped_at_once():
    from navplan.apps.http.webui import shown_problems
    from navplan.maps.problems import Problem
    name = "x" * 1_000_000
    problems = [Problem("warning", f"room {name} unreachable {k}") for k in range(30)]
    t0 = time.perf_counter()
    shown, omitted = shown_problems(problems)
    assert time.perf_counter() - t0 < 2.0
    assert omitted == 10 and len(shown) == 21


def test_the_page_checks_names_as_the_cli_does():
    """The page's check ran with the model's ids but not with how a names model reads unseen
    ids (as free known ids of their kind), so it told users to rename rooms the CLI passes."""
    from types import SimpleNamespace
    from navplan.apps.http.check_worker import MapChecker
    from navplan.apps.http.webui import check_upload
    from navplan.data.vocab import Vocab
    vocabs = SimpleNamespace(nodes=Vocab(["<pad>", "<unk>", "O-1", "O-2", "C-1", "E", "W", "N",
                                          "S"]), attributes=Vocab(["<pad>", "<unk>"]),
                             alias_names=True)
    checker = MapChecker(vocabs)
    assert checker.vocabs.alias_names is True
    floor = json.dumps({"corridors": {"C-1": {"direction": "E", "slots": [
        {"left": "O-107", "right": "O-2"}]}}})
    answer = check_upload(floor, "floor.json", checker.vocabs)
    assert not any("rename" in json.dumps(p) for p in answer.get("problems", []))
    assert "rename" in json.dumps(check_upload(floor, "floor.json", SimpleNamespace(
        nodes=vocabs.nodes, attributes=vocabs.attributes)))


def test_the_page_checks_a_building_and_draws_it_a_storey_at_a_time():
    """A building of several storeys passed map check but the page's check then drew it as one
    map, which raised (a 500): it is checked and drawn a storey at a time."""
    from navplan.apps.http.webui import check_upload
    path = Path(__file__).resolve().parent.parent / "data" / "buildings" / "clinic.map.yaml"
    answer = check_upload(path.read_text(encoding="utf-8"), path.name)
    assert answer["errors"] == 0 and "storeys" in answer["building"]
    assert [s["level"] for s in answer["map"]["storeys"]] == [0, 1]
