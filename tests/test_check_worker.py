"""POST /maps/check's worker process: its time budget, and answers that count what they omit."""
from __future__ import annotations

import asyncio
import json
import time

import pytest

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
