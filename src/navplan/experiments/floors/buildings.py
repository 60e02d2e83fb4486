"""Instructions across the storeys of a building, written by hand with their gold plans, and
how the answers and the routes do on them (``data/buildings/clinic.instructions.yaml``;
``python scripts/storeys_check.py``).

    map: clinic.map.yaml                 # a building of several storeys, beside this file
    instructions:
      - id: clinic-1
        start: O-2
        instruction: Leave the office, turn left ... Take it up to the first floor. ...
        plan: ool cf cf iol lift:1 oor cf cf iol      # behaviors and link steps, by hand
        goal: R-3
    routes:                              # the shortest plans across storeys, by hand
      - {start: O-1, to: O-14, plan: oor cf cf cf iol lift:1 ool cf cf iol}
      - {start: O-1, to: O-14, closed: [lift-A], plan: ...}

Every gold plan is walked on the building before anything is measured: it must be
executable from its start and end in its goal (a NavplanError naming the file and line
where not).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import NoReturn

from ...core.errors import NavplanError
from ...maps.building import Building, building_closures, route_across
from ...maps.mapfile import load_building
from ...maps.yaml_loader import parse_text, read_text


@dataclass
class BuildingSet:
    file: str
    building: Building
    instructions: list[dict] = field(default_factory=list)   # id, start, instruction, plan, goal
    routes: list[dict] = field(default_factory=list)          # start, to, closed, plan


def load_building_set(path: str | Path) -> BuildingSet:
    path = Path(path)
    file = str(path)
    obj, line_of = parse_text(read_text(path), "yaml", file)

    def fail(msg, where=(), token=None) -> NoReturn:
        raise NavplanError(msg, file=file, line=line_of(where) if where else None, token=token)

    if not isinstance(obj, dict) or not isinstance(obj.get("map"), str):
        fail("an instruction file of a building names its 'map' (a file beside it)")
    b = load_building(path.parent / obj["map"])
    if not isinstance(b, Building):
        fail("the map is not a building of several storeys", ("map",), obj["map"])
    out = BuildingSet(file, b)
    for key, rows in (("instructions", out.instructions), ("routes", out.routes)):
        for i, raw in enumerate(obj.get(key) or []):
            where = (key, i)
            if not isinstance(raw, dict) or not isinstance(raw.get("plan"), str) \
                    or not isinstance(raw.get("start"), str):
                fail(f"each of '{key}' has a start and a plan", where)
            plan = raw["plan"].split()
            walk = b.walk(raw["start"], plan)
            if walk.failed_at is not None:      # (not executable)
                fail(f"the gold plan cannot be walked: step {walk.failed_at + 1} "
                     f"({plan[walk.failed_at]}) from {walk.nodes[-1]}", where + ("plan",))
            if raw.get("goal") is not None and walk.end_nodes != [raw["goal"]]:
                fail(f"the gold plan ends at {walk.nodes[-1]}, not its goal {raw['goal']}",
                     where + ("plan",))
            rows.append({**raw, "plan": plan})
    return out


def measure(nav, bset: BuildingSet, decoder=None) -> dict:
    """The default answer's exact matches on the set's instructions (every miss with its plan
    and gold), and ``route``'s plans against the shortest plans by hand."""
    answers = []
    for item in bset.instructions:
        try:
            kwargs = {} if decoder is None else {"decoder": decoder}
            r = nav.translate(item["instruction"], bset.building, item["start"], **kwargs)
            got, warnings = list(r.behaviors), r.warnings
        except NavplanError as e:
            got, warnings = None, [f"error: {e}"]
        answers.append({"id": item["id"], "right": got == item["plan"],
                        "plan": " ".join(got) if got is not None else None,
                        "gold": " ".join(item["plan"]), "warnings": warnings})
    routes = []
    for item in bset.routes:
        closures = building_closures(bset.building, item.get("closed"), item["start"])
        steps = route_across(bset.building, item["start"], item["to"],
                             closures.walk_on() if closures else None,
                             closures.links if closures else frozenset())[0]
        routes.append({"start": item["start"], "to": item["to"],
                       "closed": item.get("closed") or [], "right": steps == item["plan"],
                       "plan": " ".join(steps), "gold": " ".join(item["plan"])})
    return {"exact": sum(a["right"] for a in answers), "instructions": len(answers),
            "routes_right": sum(r["right"] for r in routes), "routes": len(routes),
            "answers": answers, "route_checks": routes}
