"""Hand-written floors: load them and score a model on them.

A set of floors is a directory of buildings (``data/floors/`` in the repository, the default).
Each building is a layout map (docs/maps.md) and an instruction file next to it,
``NAME.instructions.yaml`` (YAML, or JSON with a ``.json`` suffix):

    map: north-wing.map.yaml          # the building's layout map, relative to this file
    instructions:
      - id: nw-01                     # unique over the whole set
        start: O-103                  # the room the robot starts in
        instruction: Exit office 103 and turn left. Enter the second door on your right.
        plan: ool cf cf ior           # the gold plan: behaviors only, written by hand
        goal: O-106                   # optional: the room the plan must end in
        kinds: [ordinals]             # optional tags the scorer reports separately

:func:`load_floors` reads every instruction file of a directory (or one file) and checks each
gold plan on its map: executable from the start, ending in exactly one room, and that room the
``goal`` where one is given. Every problem is a :class:`~navplan.core.errors.NavplanError` naming the
file and the line. :func:`evaluate_floors` translates every instruction with a
:class:`~navplan.api.Navigator` and :func:`score_floors` scores the plans: exact match (M@0),
goal reached, M@1, F1 and ED, overall, per building and per kind.
"""
from __future__ import annotations

import re
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import NoReturn, Sequence

from ..metrics import score
from ...core.domain import BEHAVIOR_SET, ROOM_KINDS
from ...core.errors import NavplanError
from ...maps.graph import Map
from ...maps.mapfile import load_doc
from ...maps.yaml_loader import parse_text, read_text

# data/floors/ of a source checkout (src/navplan/experiments/floors/devset.py -> the repository root)
DEFAULT_FLOORS = Path(__file__).resolve().parents[4] / "data" / "floors"
SUFFIXES = (".instructions.yaml", ".instructions.yml", ".instructions.json")
ITEM_KEYS = ("id", "start", "instruction", "plan", "goal", "kinds")
_TAG = re.compile(r"^[a-z0-9][a-z0-9-]*$")


@dataclass
class FloorItem:
    """One instruction of a building with its gold plan, and where it was written."""
    id: str
    building: str
    start: str
    instruction: str
    behaviors: list[str]
    goal: str                     # the room the gold plan ends in (given, or its walk's end)
    kinds: tuple[str, ...]
    file: str
    line: int


@dataclass
class Floor:
    """A building: its map and its instructions."""
    name: str
    map: Map
    map_file: Path
    file: Path
    items: list[FloorItem] = field(default_factory=list)


def instruction_files(path: str | Path) -> list[Path]:
    """The instruction files under ``path`` (a directory, searched one level), or ``path``."""
    p = Path(path)
    if p.is_file():
        return [p]
    if not p.is_dir():
        raise NavplanError("no hand-written floors here: not a file or directory (give "
                           "--floors DIR, a directory of NAME.instructions.yaml files and "
                           "their maps)", file=str(p))
    files = sorted(f for f in p.iterdir() if f.is_file() and f.name.endswith(SUFFIXES))
    if not files:
        raise NavplanError("no instruction files (NAME.instructions.yaml) in this directory",
                           file=str(p))
    return files


def load_floors(path: str | Path = DEFAULT_FLOORS) -> list[Floor]:
    """Every building of a set (a directory) or one instruction file; item ids unique."""
    floors = [load_floor(f) for f in instruction_files(path)]
    seen: dict[str, FloorItem] = {}
    for fl in floors:
        for it in fl.items:
            if it.id in seen:
                first = seen[it.id]
                raise NavplanError(f"instruction id used twice (first at {first.file}:"
                                   f"{first.line})", file=it.file, line=it.line, token=it.id)
            seen[it.id] = it
    return floors


def load_floor(path: str | Path) -> Floor:
    """One instruction file and its map, every gold plan checked on the map."""
    path = Path(path)
    file = str(path)
    text = read_text(path)
    fmt = "json" if path.suffix == ".json" else "yaml"
    obj, line_of = parse_text(text, fmt, file)

    def fail(msg, where=(), token=None) -> NoReturn:
        raise NavplanError(msg, file=file, line=line_of(tuple(where)) if where else None,
                           token=token)

    if not isinstance(obj, dict):
        fail("an instruction file is a mapping with 'map' and 'instructions'")
    for key in obj:
        if key not in ("map", "instructions", "name", "notes"):
            fail("unknown key (expected map, instructions, name, notes)", (key,), str(key))
    if not isinstance(obj.get("map"), str) or not obj["map"]:
        fail("'map' must name the building's map file (relative to this file)",
             ("map",) if "map" in obj else ())
    map_file = (path.parent / obj["map"])
    try:
        doc = load_doc(map_file)
    except NavplanError as e:
        raise NavplanError(f"its map {obj['map']}: {e}", file=file,
                           line=line_of(("map",))) from None
    if doc.layout is None:
        fail("the map must be a layout map (corridors of slots, docs/maps.md): a graph map "
             "cannot say which door a plan ends at", ("map",), obj["map"])
    m = doc.to_map()
    name = str(obj.get("name") or doc.name or path.name.split(".")[0])
    floor = Floor(name, m, map_file, path)
    items = obj.get("instructions")
    if not isinstance(items, list) or not items:
        fail("'instructions' must be a list of {id, start, instruction, plan, goal, kinds}",
             ("instructions",) if "instructions" in obj else ())
    rooms = {n for n, k in doc.nodes.items() if k in ROOM_KINDS}
    for i, raw in enumerate(items):
        floor.items.append(_item(raw, i, name, m, rooms, file, line_of))
    return floor


def _item(raw, i: int, building: str, m: Map, rooms: set, file: str, line_of) -> FloorItem:
    at = ("instructions", i)
    line = line_of(at) or 0

    def fail(msg, key=None, token=None) -> NoReturn:
        raise NavplanError(msg, file=file, line=line_of(at + (key,)) if key else line,
                           token=token)

    if not isinstance(raw, dict):
        fail("an instruction is a mapping {id, start, instruction, plan, goal, kinds}")
    for key in raw:
        if key not in ITEM_KEYS:
            fail("unknown key (expected " + ", ".join(ITEM_KEYS) + ")", key, str(key))
    for key in ("id", "start", "instruction", "plan"):
        if not isinstance(raw.get(key), (str, int)) or not str(raw[key]).strip():
            fail(f"'{key}' is missing or empty", key if key in raw else None)
    item_id, start = str(raw["id"]), str(raw["start"])
    if start not in rooms:
        fail("the start is not a room of the map", "start", start)
    behaviors = str(raw["plan"]).split()
    for b in behaviors:
        if b not in BEHAVIOR_SET:
            fail("not a behavior (a plan is behaviors only, e.g. 'ool cf cf ior')", "plan", b)
    kinds = raw.get("kinds", [])
    if not isinstance(kinds, list) or not all(isinstance(k, str) and _TAG.match(k)
                                              for k in kinds):
        fail("'kinds' must be a list of lower-case words, e.g. [ordinals, turns]", "kinds")
    walk = m.walk(start, behaviors)
    if walk.failed_at is not None:      # (not executable)
        fail(f"the plan cannot be walked on the map: behavior {walk.failed_at + 1} "
             f"({behaviors[walk.failed_at]}) leads nowhere from there", "plan",
             behaviors[walk.failed_at])
    ends = sorted(walk.end_nodes)
    if len(ends) != 1 or ends[0] not in rooms:
        fail(f"the plan must end in exactly one room, not {', '.join(ends)}", "plan")
    goal = raw.get("goal")
    if goal is not None and str(goal) != ends[0]:
        fail(f"the plan ends in {ends[0]}, not in its goal", "goal", str(goal))
    return FloorItem(item_id, building, start, str(raw["instruction"]), behaviors, ends[0],
                     tuple(dict.fromkeys(kinds)), file, line)


# ---------------------------------------------------------------------------------- scoring

@dataclass
class Prediction:
    """What a model answered for one item: its plan, and where the plan ends (None where it
    cannot be walked or was not made: ``error`` says why)."""
    behaviors: list[str]
    end: str | None
    error: str | None = None


def predict_floors(navigator, floors: Sequence[Floor], decoder: str = "masked",
                   **settings) -> dict[str, Prediction]:
    """Every item translated by ``navigator`` (a :class:`~navplan.api.Navigator`) on its
    building's map; an item the model refuses (no known word, ...) is an empty plan."""
    items = [(it, fl.map) for fl in floors for it in fl.items]
    answers = navigator.translate_many([(it.instruction, m, it.start) for it, m in items],
                                       decoder=decoder, errors="return", **settings)
    out = {}
    for (it, _), r in zip(items, answers):
        if isinstance(r, NavplanError):
            out[it.id] = Prediction([], None, r.message)
        else:
            end = r.end_nodes[0] if r.executable and len(r.end_nodes) == 1 else None
            out[it.id] = Prediction(list(r.behaviors), end)
    return out


def score_floors(floors: Sequence[Floor], predictions: dict[str, Prediction]) -> dict:
    """Exact match (M@0), goal reached, M@1, F1, ED: overall, per building, per kind, and
    one row per item."""
    groups: dict[tuple[str, str], list[FloorItem]] = defaultdict(list)
    rows = []
    for fl in floors:
        for it in fl.items:
            p = predictions.get(it.id)
            if p is None:
                raise NavplanError(f"no prediction for item {it.id}", file=it.file,
                                   line=it.line)
            groups[("all", "all")].append(it)
            groups[("building", it.building)].append(it)
            for k in it.kinds:
                groups[("kind", k)].append(it)
            rows.append({"id": it.id, "building": it.building, "kinds": list(it.kinds),
                         "start": it.start, "instruction": it.instruction,
                         "gold": " ".join(it.behaviors), "goal": it.goal,
                         "pred": " ".join(p.behaviors), "end": p.end,
                         "exact": p.behaviors == it.behaviors, "reached": p.end == it.goal,
                         **({"error": p.error} if p.error else {})})

    def scores(its: list[FloorItem]) -> dict:
        s = score([predictions[it.id].behaviors for it in its], [it.behaviors for it in its],
                  goal_reached=[predictions[it.id].end == it.goal for it in its])
        return {"n": s["n"], "M@0": s["M@0"], "goal": s["goal"], "M@1": s["M@1"],
                "F1": s["F1"], "ED": s["ED"]}

    return {"all": scores(groups[("all", "all")]),
            "buildings": {b: scores(groups[("building", b)]) for b in
                          [fl.name for fl in floors] if ("building", b) in groups},
            "kinds": {k: scores(v) for (g, k), v in sorted(groups.items()) if g == "kind"},
            "items": rows}


def evaluate_floors(navigator, floors: Sequence[Floor], decoder: str = "masked",
                    **settings) -> dict:
    """:func:`score_floors` of :func:`predict_floors`."""
    return score_floors(floors, predict_floors(navigator, floors, decoder, **settings))


def format_scores(result: dict) -> str:
    """The scores as a plain-text table: all, then each building, then each kind."""
    head = f"{'':<24} {'n':>4} {'M@0':>7} {'goal':>7} {'M@1':>7} {'ED':>6}"
    lines = [head]

    def row(name, s):
        lines.append(f"{name:<24} {s['n']:>4} {s['M@0']:>7.2f} {s['goal']:>7.2f} "
                     f"{s['M@1']:>7.2f} {s['ED']:>6.2f}")
    row("all", result["all"])
    lines.append("per building")
    for b, s in result["buildings"].items():
        row("  " + b, s)
    lines.append("per kind (an instruction may have several)")
    for k, s in result["kinds"].items():
        row("  " + k, s)
    return "\n".join(lines)
