"""`navplan route --map M --start S --to kitchen`: the shortest executable plan to a named
place, without an instruction (navplan.maps.route; no model is loaded)."""
from __future__ import annotations

import json

from ...api import plan_json, route
from ...maps.mapfile import load_building
from .cmd_translate import format_result
from .common import add_closed_arg, add_start_args, check_start_args


def register(sub) -> None:
    p = sub.add_parser("route", help="the shortest plan to a named place (no instruction)",
                       description="The shortest executable plan from the start to a place: a "
                                   "room (O-3), a named place of a layout map (reception), a "
                                   "kind and number (office 3) or a kind of room (kitchen: "
                                   "the nearest). Answers as `navplan translate` does.")
    p.add_argument("--map", required=True, metavar="FILE", help="map file (.json, .yaml, "
                                                                ".graph, .geojson)")
    add_start_args(p, "start node, e.g. O-1")
    p.add_argument("--to", required=True, metavar="PLACE",
                   help="where to go: a room, a named place, 'office 3', 'kitchen'")
    add_closed_arg(p)
    p.add_argument("--json", action="store_true", help="print the answer as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    check_start_args(args)
    m = load_building(args.map)     # a map, or a building of several storeys
    r = route(m, args.to, args.start, start_pose=args.start_pose, closed=args.closed)
    print(json.dumps(plan_json(m.name, r)) if args.json else format_result(r))
    return 0
