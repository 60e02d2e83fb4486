"""`navplan translate`: one instruction (or a file of them, one a line) -> behavior plans.

The --file format (that of examples/instructions.txt) is read by navplan.apps.instructions."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from .common import (add_beam_args, add_closed_arg, add_device_arg, add_start_args,
                     alternatives_int, beam_settings, check_start_args, threads_int, write_whole)
from ..instructions import read_instruction_file
from ...api import DEFAULT_ALTERNATIVES, Navigator, instruction_tokens, plan_json
from ...core.config import DECODERS, DEFAULT_DECODER
from ...core.errors import NavplanError
from ...core.progress import stage, stages
from ...data.tokenize import shown
from ...maps.building import Building, building_closures
from ...maps.closures import parse_closures
from ...maps.mapfile import load_building


FILE_CHUNK = 64   # --file lines decoded (and then printed) together: one batch


def register(sub) -> None:
    p = sub.add_parser("translate", help="translate instructions into a behavior plan on a map",
                       description="Translate a navigation instruction into a behavior plan on a "
                                   "map file (.json, .yaml or .graph), starting at a node.")
    p.add_argument("instruction", nargs="?", help="the instruction (or use --file)")
    p.add_argument("--model", metavar="CKPT",
                   help="model checkpoint (default: the bundled model, if installed)")
    p.add_argument("--map", required=True, metavar="FILE", help="map file (.json, .yaml, .graph)")
    add_start_args(p, "start node, e.g. O-1 (with --file: for lines without their own)")
    p.add_argument("--alternatives", metavar="K", type=alternatives_int, default=None,
                   help="how many plans to list, the plan itself first (default 3)")
    p.add_argument("--file", metavar="F",
                   help="instructions one a line, '#' lines skipped, optionally "
                        "START<TAB>instruction ('-': standard input)")
    p.add_argument("--decoder", choices=DECODERS, default=DEFAULT_DECODER,
                   help=f"decoding strategy (default: {DEFAULT_DECODER})")
    add_beam_args(p)
    add_closed_arg(p)
    p.add_argument("--attention", action="store_true", help="include attention weights (JSON)")
    p.add_argument("--json", action="store_true", help="print JSON (one object a line with --file)")
    p.add_argument("--threads", type=threads_int, default=1, help="torch threads (default 1)")
    add_device_arg(p)
    p.set_defaults(func=run)


def format_result(r) -> str:
    lines = [f"plan:       {r.plan_line()}",
             f"behaviors:  {' '.join(r.behaviors) or '(none)'}"]
    if r.executable and r.end_room is not None:
        room = shown(r.end_room, limit=10**6)
        at = room if r.end == r.end_room else f"{room} (at [{shown(r.end, limit=10**6)}])"
        lines.append(f"executable: yes; ends at {at}")
    elif r.executable:
        lines.append(f"executable: yes; ends at one of "
                     f"{', '.join(shown(n, limit=10**6) for n in r.end_nodes)} (ambiguous: "
                     "a map without geometry does not tell which)")
    else:
        last = r.nodes[-1] if isinstance(r.nodes[-1], list) else [r.nodes[-1]]
        lines.append(f"executable: NO: behavior {r.failed_at + 1} ({r.behaviors[r.failed_at]}) "
                     f"cannot be executed from {', '.join(shown(n, limit=10**6) for n in last)}")
    if r.in_words:
        lines.append(f"in words:   {shown(r.in_words, limit=10**6)}")
    if r.start_pose is not None:
        sp = r.start_pose
        node = shown(f"[{r.start}]" if " " in r.start else r.start, limit=10**6)
        lines.append(f"start pose: ({sp['x']:g}, {sp['y']:g}, yaw {sp['yaw']:g}): {sp['how']} "
                     f"{node}, {sp['distance_m']:g} m from its pose")
    if r.destination is not None:
        lines.append(f"to:         {shown(r.destination, limit=10**6)}")
    lines.append(f"confidence: {r.confidence:.3f}")
    for i, a in enumerate(r.alternatives[1:], 2):
        ends = shown(a["end_room"] or ", ".join(a["end_nodes"]) or "-", limit=10**6)
        lines.append(f"option {i}:   {a['probability']:.3f} {' '.join(a['behaviors'])} "
                     f"(ends at {ends})")
    if r.clarify:
        lines.append(f"clarify:    {shown(r.clarify, limit=10**6)}")
    for w in r.warnings:
        lines.append(f"warning:    {w}")
    return "\n".join(lines)


def run(args) -> int:
    if (args.instruction is None) == (args.file is None):
        raise NavplanError("give one instruction, or --file F (one a line; '-' for stdin)")
    check_start_args(args, needed=args.file is None)   # --file lines may name their own
    if args.attention and not args.json:
        raise NavplanError("--attention adds the attention weights to the JSON output: give "
                           "--json too (or `navplan show` for pictures of them)")
    if args.instruction is not None:
        instruction_tokens(args.instruction)     # before seconds of loading the model
    # One line on a terminal naming the stage, once a big map has taken a few seconds
    with stages(f"translating on {Path(args.map).name}"):
        m = load_building(args.map)     # a map, or a building of several storeys
        if isinstance(m, Building):
            building_closures(m, args.closed)     # a bad token is said before the model loads
        else:
            parse_closures(args.closed, m)     # a bad token is said before the model loads
        stage("loading the model")
        nav = Navigator.load(args.model, threads=args.threads, device=args.device)
        spec = nav.decode_spec(args.decoder, **beam_settings(args))
        if args.file is None:
            stage("translating")
            r = nav.translate(args.instruction, m, args.start, decoder=spec,
                              attention=args.attention, start_pose=args.start_pose,
                              alternatives=args.alternatives or DEFAULT_ALTERNATIVES,
                              closed=args.closed)
    if args.file is None:
        print(json.dumps(plan_json(m.name, r)) if args.json else format_result(r))
        return 0
    return translate_file(args, nav, m, spec)


def translate_file(args, nav, m, spec) -> int:
    """``--file``: each line translated and printed in file order, a chunk at a time."""
    src = "<stdin>" if args.file == "-" else args.file
    lines = read_instruction_file(args.file)
    if not lines:
        raise NavplanError("no instructions to translate", file=src)
    # One bad line is reported with its number; the others are still translated. Lines are
    # decoded a chunk at a time and each chunk's answers printed (and flushed) at once, in file
    # order: 30,000 lines gave a minute of silence, and Ctrl-C kept nothing.
    bad = 0
    for k in range(0, len(lines), FILE_CHUNK):
        chunk = lines[k:k + FILE_CHUNK]
        prepared, good, across = [], [], {}
        for ln in chunk:
            if ln.error is None:
                start = ln.start or args.start
                pose = args.start_pose if ln.start is None else None
                if start is None and pose is None:
                    ln.error = "no start node: write START<TAB>instruction or give --start"
                    continue
                try:
                    if isinstance(m, Building):     # each line on its storeys, one at a time
                        across[ln.lineno] = nav.translate(
                            ln.text, m, start, decoder=spec, start_pose=pose,
                            closed=args.closed, attention=args.attention)
                        continue
                    prepared.append(nav.prepare(ln.text, m, start, pose, spec, args.closed))
                    good.append(ln)
                except NavplanError as e:
                    ln.error = str(NavplanError(e.message, token=e.token))
        results = dict(zip((ln.lineno for ln in good),
                           nav.run(prepared, decoder=spec, attention=args.attention,
                                   alternatives=args.alternatives or DEFAULT_ALTERNATIVES)))
        results.update(across)
        out = []
        for ln in chunk:
            if ln.error is not None:
                bad += 1
                print(f"navplan: error: {src}:{ln.lineno}: {ln.error}", file=sys.stderr)
                if args.json:   # keep the output one object a line, in file order
                    out.append(json.dumps({"line": ln.lineno, "error": ln.error}) + "\n")
                continue
            r = results[ln.lineno]
            if args.json:
                out.append(json.dumps({"line": ln.lineno, **plan_json(m.name, r)}) + "\n")
            else:
                out.append(f"[{src}:{ln.lineno}] from {r.start}: {r.instruction}\n"
                           f"{format_result(r)}\n\n")
        # one write a chunk, whole: Ctrl-C leaves whole answers, never half of one (with the
        # alternatives an answer is longer, and a chunk overfills a pipe, so the write blocks
        # where the Ctrl-C comes: common.write_whole lets it finish first)
        write_whole("".join(out))
    if bad:
        print(f"navplan: {bad} of {len(lines)} line(s) of {src} not translated", file=sys.stderr)
        return 2
    return 0
