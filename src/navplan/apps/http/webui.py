"""The web page of `navplan serve`: the files under ``apps/http/web/`` and the JSON they read.

    GET  /                     the page (web/index.html); its script and style under /web/
    GET  /maps/{name}/drawing  a registered map to draw: nodes with kind and (x, y), edges (a
                               building: {name, storeys: [{level, name, drawing}]}, the page
                               draws one storey at a time)
    POST /maps/check           {"filename": "my-floor.yaml", "text": "..."} -> `navplan map
                               check`'s problems (with file, line and JSON path; the first 20
                               of a kind, then a count) and, where the map has no errors, its
                               drawing and the map object to translate on (a layout document
                               for a map with geometry, else nodes and edges). Checked in a
                               worker process within a time budget (navplan.apps.http.check_worker):
                               422 past it
    POST /maps/closures        {"map": name | map object, "closed": [tokens]} -> where the
                               closures are drawn (navplan.apps.draw.floorplan.closure_shapes):
                               crosses, hatched corridor stretches, closed nodes of a graph map
    GET  /examples             the bundled example instructions (examples/instructions.txt)
    GET  /behaviors            what each behavior means, in words (navplan.core.domain): the page
                               says it beside each step

The page is plain HTML, CSS and JavaScript shipped as package data: no build step, nothing
fetched from elsewhere. The plan itself comes from POST /translate, like any other client's.

Where nodes are drawn is decided by one function, :func:`navplan.apps.draw.coords.node_xy`
(the ROS node's markers and the floor plan read it too); the page only scales what it gets.
"""
from __future__ import annotations

import asyncio
import functools
import re
from collections import Counter
from pathlib import Path
from typing import Any
from urllib.parse import unquote

from pydantic import BaseModel, ConfigDict, Field
from fastapi import Request
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles

# PASSAGE_KINDS are drawn as places one walks along (squares), the rest as rooms one enters
# (labelled circles)
from ..draw import coords
from ..draw.floorplan import SLOT, Plan, closure_shapes, layout_of_map
from ..draw.show import storey_closures
from ..instructions import read_examples
from ..request_models import request_model
from ..request_schema import CLOSED, MAP
from ...core.domain import BEHAVIOR_MEANINGS, PASSAGE_KINDS
from ...core.errors import CheckBudgetExceeded, NavplanError
from ...core.paths import EXAMPLE_MAP_NAME, WEB_DIR
from ...maps.building import Building, building_closures
from ...maps.closures import parse_closures
from ...maps.graph import place_kind
from ...maps.mapfile import building_from_obj, check_text, format_of
from ...maps.problems import Problem, errors_of
from ...maps.yaml_loader import parse_text


# A room's box on the page, in floor-plan units (a slot is floorplan.SLOT = 1.5): wider and
# deeper than the pictures' floorplan.BOX, still clear of the neighbours' and of the corridor.
PAGE_ROOM_BOX = (1.1, 0.7)


class CheckRequest(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)
    filename: str = Field(..., max_length=300,
                          description="the file's name; its extension gives the format "
                                      "(.json, .yaml, .yml, .graph)")
    text: str = Field(..., description="the file's content")


# Where the page draws each node (x east, y north; the page flips y for the screen and scales
# the whole map to fit): the one coordinate function (navplan.apps.draw.coords) in the floor
# plan's units, so that a map with geometry is drawn to scale as the floor-plan pictures draw it,
# a position's two headings a little apart; a bare graph as the PNG pictures draw it.
node_xy = functools.partial(coords.node_xy, unit=SLOT, lane=0.15)


def floor_plan_of(m):
    """The floor plan a map with corridor geometry is drawn to scale on (floor-plan units,
    ``floorplan.SLOT`` a slot; the units :func:`node_xy` places its nodes in), or None."""
    doc = layout_of_map(m)
    return Plan(doc) if doc is not None else None


def floor_shapes(plan) -> dict[str, Any]:
    """What the page draws of a floor plan besides its nodes, in :func:`node_xy`'s units: each
    corridor's bar (four corners) with its name, each room's box centre and door (a line from
    the wall), the halls where corridors cross, and ``box``: the size the page draws a room,
    larger than the pictures' (a room is the page's button: it must be big enough to tap)."""

    def pt(p):
        return [round(float(p[0]), 4), round(float(p[1]), 4)]
    lay = plan.doc.layout
    corridors = [{"name": c, "band": [pt(p) for p in plan.band(c)]} for c in sorted(lay.corridors)]
    rooms = [{"id": d.room, "box": pt(plan.room(d.room)),
              "door": [pt(p) for p in plan.door_stub(d)]} for d in lay.doors]
    halls = [{"at": pt(plan.slot(j.a, j.a_slot)), "r": 0.55}
             for j in lay.junctions if j.kind == "hall"]
    return {"corridors": corridors, "rooms": rooms, "halls": halls, "box": list(PAGE_ROOM_BOX)}


def map_drawing(m, kinds: dict[str, str] | None = None) -> dict[str, Any]:
    """What the page draws: {name, nodes: [{id, kind, room, x, y}], edges: [{from, behavior,
    to, landmarks}], floor}. ``kinds``: declared node kinds (a map file's); else from the id
    prefix. ``floor`` (:func:`floor_shapes`) is there for a map with geometry, else null."""
    kinds = kinds or {}
    pos, plan = node_xy(m), floor_plan_of(m)
    nodes = []
    for n in m.nodes:
        kind = kinds.get(n) or place_kind(m, n)     # the map's declared kind, else the prefix's
        x, y = pos[n]
        nodes.append({"id": n, "kind": kind, "room": kind not in PASSAGE_KINDS,
                      "x": round(float(x), 5), "y": round(float(y), 5)})
    edges = [{"from": t.src, "behavior": t.behavior, "to": t.dst,
              "landmarks": list(t.attributes)} for t in m.triplets]
    return {"name": m.name, "nodes": nodes, "edges": edges,
            "floor": floor_shapes(plan) if plan is not None else None}


# The page's closures request: the map and the closures of POST /translate (request_schema)
ClosuresRequest = request_model("ClosuresRequest", (MAP, CLOSED))


def closure_marks(m, tokens) -> dict[str, Any]:
    """Where the page draws the closures ``tokens`` name on map ``m``, in :func:`node_xy`'s
    units: {closures: [{token, what}], crosses: [[x, y]], stretches: [[[x, y] x 4]], nodes:
    [closed nodes of a graph map]}. A token that names nothing is a NavplanError naming it."""
    closures = parse_closures(tokens, m)
    plan = floor_plan_of(m)
    shapes = closure_shapes(plan, closures) if plan is not None else \
        {"crosses": [], "stretches": []}

    def pt(p):
        return [round(float(p[0]), 4), round(float(p[1]), 4)]
    items = closures.items if closures else ()
    return {"closures": [{"token": c.token, "what": c.what} for c in items],
            "crosses": [pt(p) for p in shapes["crosses"]],
            "stretches": [[pt(p) for p in corners] for corners in shapes["stretches"]],
            "nodes": [] if plan is not None else
            sorted({n for c in items for n in c.nodes if n in m.nodes})}


def building_drawing(b) -> dict[str, Any]:
    """What the page draws of a building of several storeys: {name, storeys: [{level, name,
    drawing}]}, each storey's :func:`map_drawing`; the page shows one storey at a time."""
    return {"name": b.name, "storeys": [
        {"level": lv, "name": st.name, "drawing": map_drawing(st.map, st.doc.nodes)}
        for lv, st in b.storeys.items()]}


def drawing_of(m) -> dict[str, Any]:
    """A registered map's drawing: :func:`map_drawing`, or a building's."""
    return building_drawing(m) if isinstance(m, Building) else map_drawing(m)


def building_closure_marks(b, tokens) -> dict[str, Any]:
    """:func:`closure_marks` on a building: {closures, storeys: {level: marks}}, each storey's
    closures (a closed link on every storey it serves: draw.show.storey_closures)."""
    read = building_closures(b, tokens)
    shut = storey_closures(b, tokens)
    said = [] if read is None else \
        [{"token": c.token, "what": c.what} for cs in read.per_level.values() for c in cs.items] \
        + [{"token": lk, "what": f"the {b.links[lk].kind} {lk}"} for lk in sorted(read.links)]
    return {"closures": said, "storeys": {
        str(lv): closure_marks(b.storeys[lv].map, [c.token for c in shut[lv].items])
        for lv in shut}}


def check_upload(text: str, filename: str, vocabs=None) -> dict[str, Any]:
    """`navplan map check` on an uploaded file's text. ``map`` (the drawing) and ``doc`` (the
    map object for POST /translate) are given only where the map has no errors."""
    name = Path(filename).name or "upload"
    try:
        doc, problems = check_text(text, name, vocabs)
    except NavplanError as e:   # e.g. an extension that is no map format
        return {"file": name, "errors": 1, "warnings": 0, "map": None, "doc": None,
                "problems": [{"severity": "error", "message": e.message, "path": "",
                              "file": name, "line": e.line, "token": e.token}]}
    n_err = len(errors_of(problems))
    shown, omitted = shown_problems(problems)
    out = {"file": name, "errors": n_err, "warnings": len(problems) - n_err,
           "problems": [p.to_dict() for p in shown], "omitted": omitted, "map": None,
           "doc": None}
    if doc is not None and not n_err and doc.building is not None and \
            len(doc.building.storeys) > 1:
        # a building of several storeys: drawn a storey at a time, and sent to /translate as
        # the document it was read from (the building format has no writer)
        doc.name_if_unnamed(Path(name).stem)
        out["building"] = (f"a building of {len(doc.building.storeys)} storeys "
                           f"({doc.building.describe_storeys()}): the page draws one storey "
                           "at a time and translates across them")
        out["map"] = building_drawing(doc.building)
        out["doc"] = parse_text(text, format_of(name), name)[0]
    elif doc is not None and not n_err:
        doc.name_if_unnamed(Path(name).stem)
        out["map"] = map_drawing(doc.to_map(), doc.nodes)
        # A map with geometry goes back as its layout document (rooms, corridors, ...), the form
        # /translate reads it in: its nodes/edges form has corridor positions for node ids
        # ("C-0 nt O-0 O-1 E"), which an inline map's one-word ids cannot hold.
        out["doc"] = doc.layout.to_obj() if doc.layout is not None else doc.to_obj()
    return out


SHOWN_PER_KIND = 20        # problems of one kind listed in an answer; the rest are counted
OMITTED_PATH = "..."       # the path of the line that counts the problems left out


def problem_kind(p) -> tuple[str, str]:
    """Problems of one kind differ only in the names and numbers in their message: each word
    holding a digit reads ``#``. A split, not ``re.sub(r"\\S*\\d\\S*", ...)``: that pattern
    rescans a long word from each of its characters (a 100,000-character name: over a minute)."""
    return p.severity, " ".join("#" if _DIGIT.search(w) else w for w in p.message.split())


_DIGIT = re.compile(r"\d")


def shown_problems(problems: list, per_kind: int = SHOWN_PER_KIND) -> tuple[list, int]:
    """(the first ``per_kind`` problems of each kind in their order, each kind with more
    followed by one line that counts the rest; how many were left out). 5,013 warnings of one
    kind made a 6 MB answer."""
    kinds = [problem_kind(p) for p in problems]
    total = Counter(kinds)
    seen: Counter = Counter()
    out = []
    for p, kind in zip(problems, kinds):
        seen[kind] += 1
        if seen[kind] <= per_kind:
            out.append(p)
        if seen[kind] == per_kind and total[kind] > per_kind:
            out.append(Problem(p.severity, f"... and {total[kind] - per_kind:,} more like the "
                               "one above (`navplan map check` lists them all)", OMITTED_PATH,
                               p.file))
    return out, sum(max(0, n - per_kind) for n in total.values())


def name_sent(raw_path: bytes | None, name: str) -> str:
    """The map name of a drawing request, decoded once from the raw path where it is one
    segment (the page encodes it whole: "a%2Fb", "%25aa"), else as the router decoded it. A
    decoded path cannot tell "%25aa" from "%aa" (and some clients decode it twice)."""
    if raw_path:
        parts = raw_path.decode("latin-1").rsplit("/", 2)
        if len(parts) == 3 and parts[0].endswith("/maps") and parts[2] == "drawing":
            return unquote(parts[1])
    return name


def examples_for(maps: dict) -> list[dict[str, Any]]:
    """The bundled examples, each with the registered name of the example floor they are
    written for (None where the server was not started with it)."""
    floor = next((k for k, m in sorted(maps.items()) if m.name == EXAMPLE_MAP_NAME), None)
    return [{"start": s, "instruction": t, "map": floor} for _, s, t in read_examples()]


def add_web_routes(app, navigator, maps: dict) -> None:
    """Add the page and its JSON endpoints to the service's FastAPI ``app``."""

    drawings: dict[str, dict] = {}     # registered maps never change: lay each out once
    app.mount("/web", StaticFiles(directory=WEB_DIR), name="web")

    @app.get("/", include_in_schema=False)
    async def page():
        return FileResponse(WEB_DIR / "index.html", media_type="text/html")

    # The page's own endpoints stay out of the API schema: the HTTP API is /translate, /maps and
    # /healthz; these serve the page and may change with it.
    # {name:path}: a registered name may hold "/" (the page sends it URL-encoded, %2F, and
    # the server decodes it before routing)
    @app.get("/maps/{name:path}/drawing", include_in_schema=False)
    async def drawing(name: str, request: Request):
        name = name_sent(request.scope.get("raw_path"), name)
        if name not in maps:
            return JSONResponse(status_code=404, content={
                "detail": f"no map named {name!r} (registered: {', '.join(sorted(maps)) or 'none'})"})
        if name not in drawings:   # a big floor takes seconds: not on the event loop
            drawings[name] = await asyncio.to_thread(drawing_of, maps[name])
        return drawings[name]

    @app.post("/maps/check", include_in_schema=False)
    async def check(req: CheckRequest):
        try:   # in the checker's own process, within its time and memory budget
            return Response(await app.state.unless_stopping(
                app.state.map_checker.check(req.text, req.filename)),
                media_type="application/json")
        except CheckBudgetExceeded as e:
            return JSONResponse(status_code=422, content={"detail": str(e)})

    # (ClosuresRequest is made at run time by create_model: mypy cannot read it as a type)
    @app.post("/maps/closures", include_in_schema=False)
    async def closures(req: ClosuresRequest):  # type: ignore[valid-type]
        if isinstance(req.map, str) and req.map not in maps:  # type: ignore[attr-defined]
            return JSONResponse(status_code=404, content={
                "detail": f"no map named {req.map!r} (registered: {', '.join(sorted(maps)) or 'none'})"})  # type: ignore[attr-defined]

        def marks():
            m = maps[req.map] if isinstance(req.map, str) else building_from_obj(req.map,
                                                                                 source="map")
            if isinstance(m, Building):
                return building_closure_marks(m, req.closed or [])
            return closure_marks(m, req.closed or [])
        return await asyncio.to_thread(marks)

    @app.get("/behaviors", include_in_schema=False)
    async def behaviors():
        return {"behaviors": BEHAVIOR_MEANINGS}

    @app.get("/examples", include_in_schema=False)
    async def examples():
        return {"examples": examples_for(maps)}
