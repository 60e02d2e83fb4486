"""`navplan show`: translate one instruction and draw the map with the predicted (and gold)
path, plus one attention heat map per head (the plan's steps) as PNG files and every attention
weight as JSON."""
from __future__ import annotations

import sys

from .cmd_translate import format_result
from .common import add_bundled_model_arg, add_closed_arg, add_device_arg, empty_dir, threads_int
from ..draw.show import check_drawable, show, show_building
from ...api import Navigator, instruction_tokens
from ...core.config import DECODERS, DEFAULT_DECODER
from ...core.errors import NavplanError
from ...maps.building import Building, building_closures
from ...maps.closures import parse_closures
from ...maps.mapfile import load_building


def register(sub) -> None:
    p = sub.add_parser("show", help="draw a translation: map with paths, attention heat maps",
                       description="Translate one instruction and write DIR/map.png (predicted "
                                   "path red, gold blue), DIR/attention_head<k>.png (what the "
                                   "plan's steps read) and DIR/attention.json (every weight).")
    p.add_argument("instruction")
    add_bundled_model_arg(p)
    p.add_argument("--map", required=True, metavar="FILE")
    p.add_argument("--start", required=True, metavar="NODE")
    p.add_argument("--gold", metavar="BEHAVIORS", help='the true plan, e.g. "ool cf iol"')
    p.add_argument("--decoder", choices=DECODERS, default=DEFAULT_DECODER)
    p.add_argument("--out", required=True, metavar="DIR",
                   help="a new or empty folder for the pictures and data")
    p.add_argument("--force", action="store_true",
                   help="write into a folder that holds files already, replacing those of the "
                        "same names (map.png, attention*.png, attention.json)")
    p.add_argument("--no-attention", action="store_true",
                   help="draw the map only: no attention pictures or data")
    add_closed_arg(p)       # drawn on the map: a cross on a door, a hatched corridor stretch
    p.add_argument("--threads", type=threads_int, default=1)
    add_device_arg(p)
    p.set_defaults(func=run)


def run(args) -> int:
    instruction_tokens(args.instruction)    # before the model loads
    m = load_building(args.map)     # a map, or a building of several storeys
    if isinstance(m, Building):
        return _show_building(args, m)
    # a map too big to draw is refused now, not after minutes of translating, and before
    # the output folder is made
    check_drawable(m, args.map, args.start)
    parse_closures(args.closed, m, args.start)      # a bad token before the model loads
    empty_dir(args.out, "--out", args.force)
    nav = Navigator.load(args.model, threads=args.threads, device=args.device)
    r, paths, notes = show(nav, args.instruction, m, args.start, args.out, gold=args.gold,
                           decoder=args.decoder, attention=not args.no_attention,
                           closed=args.closed)
    print(format_result(r))
    for p in paths:
        print(f"wrote {p}")
    for note in notes:
        print(f"note: {note}", file=sys.stderr)
    return 0


def _show_building(args, b: Building) -> int:
    """One picture a storey, the plan across them (no attention: each part was read on its
    own storey's map)."""
    for storey in b.storeys.values():
        check_drawable(storey.map, args.map, args.start)
    if args.gold is not None:
        raise NavplanError("--gold draws a plan of one storey; a building's pictures show "
                           "the answer's plan only")
    building_closures(b, args.closed, None)          # a bad token before the model loads
    empty_dir(args.out, "--out", args.force)
    nav = Navigator.load(args.model, threads=args.threads, device=args.device)
    r, paths, _ = show_building(nav, args.instruction, b, args.start, args.out,
                                decoder=args.decoder, closed=args.closed)
    print(format_result(r))
    for p in paths:
        print(f"wrote {p}")
    return 0
