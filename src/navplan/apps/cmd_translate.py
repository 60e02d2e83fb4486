"""`navplan translate`: one instruction (or a file of them, one a line) -> behavior plans."""
from __future__ import annotations

import json
import sys


def register(sub) -> None:
    p = sub.add_parser("translate", help="translate instructions into a behavior plan on a map",
                       description="Translate a navigation instruction into a behavior plan on a "
                                   "map file (.json, .yaml or .graph), starting at a node.")
    p.add_argument("instruction", nargs="?", help="the instruction (or use --file)")
    p.add_argument("--model", metavar="CKPT",
                   help="model checkpoint (default: the bundled model, if installed)")
    p.add_argument("--map", required=True, metavar="FILE", help="map file (.json, .yaml, .graph)")
    p.add_argument("--start", required=True, metavar="NODE", help="start node, e.g. O-1")
    p.add_argument("--file", metavar="F", help="instructions one a line ('-': standard input)")
    p.add_argument("--decoder", choices=("masked", "greedy", "beam"), default="masked")
    p.add_argument("--attention", action="store_true", help="include attention weights (JSON)")
    p.add_argument("--json", action="store_true", help="print JSON (one object a line with --file)")
    p.add_argument("--threads", type=int, default=1, help="torch threads (default 1)")
    p.set_defaults(func=run)


def format_result(r) -> str:
    lines = [f"plan:       {r.plan_line()}",
             f"behaviors:  {' '.join(r.behaviors) or '(none)'}"]
    if r.executable and r.end_room is not None:
        at = r.end_room if r.end == r.end_room else f"{r.end_room} (at [{r.end}])"
        lines.append(f"executable: yes; ends at {at}")
    elif r.executable:
        lines.append(f"executable: yes; ends at one of {', '.join(r.end_nodes)} (ambiguous: "
                     "a map without geometry does not tell which)")
    else:
        lines.append(f"executable: NO: behavior {r.failed_at + 1} ({r.behaviors[r.failed_at]}) "
                     f"cannot be executed from {', '.join(r.nodes[-1] if isinstance(r.nodes[-1], list) else [r.nodes[-1]])}")
    lines.append(f"confidence: {r.confidence:.3f}")
    for w in r.warnings:
        lines.append(f"warning:    {w}")
    return "\n".join(lines)


def _read_instructions(path: str) -> list[tuple[int, str]]:
    from ..errors import NavplanError
    try:
        text = sys.stdin.read() if path == "-" else open(path, encoding="utf-8").read()
    except FileNotFoundError:
        raise NavplanError("instructions file not found", file=path) from None
    except UnicodeDecodeError:
        raise NavplanError("instructions file is not UTF-8 text", file=path) from None
    except OSError as e:
        raise NavplanError(f"cannot read instructions: {e.strerror}", file=path) from None
    return [(i, line.strip()) for i, line in enumerate(text.splitlines(), 1) if line.strip()]


def run(args) -> int:
    from ..api import Navigator
    from ..data.mapfile import load_map
    from ..errors import NavplanError
    if (args.instruction is None) == (args.file is None):
        raise NavplanError("give one instruction, or --file F (one a line; '-' for stdin)")
    m = load_map(args.map)
    nav = Navigator.load(args.model, threads=args.threads)
    if args.file is None:
        r = nav.translate(args.instruction, m, args.start, decoder=args.decoder,
                          attention=args.attention)
        print(json.dumps(r.to_dict()) if args.json else format_result(r))
        return 0
    src = "<stdin>" if args.file == "-" else args.file
    lines = _read_instructions(args.file)
    if not lines:
        raise NavplanError("no instructions to translate", file=src)
    prepared = []
    for lineno, text in lines:
        try:
            prepared.append(nav.prepare(text, m, args.start))
        except NavplanError as e:
            raise NavplanError(e.message, file=src, line=lineno, token=e.token) from None
    results = nav.run(prepared, decoder=args.decoder, attention=args.attention)
    for (lineno, _), r in zip(lines, results):
        if args.json:
            print(json.dumps({"line": lineno, **r.to_dict()}))
        else:
            print(f"[{src}:{lineno}] {r.instruction}\n{format_result(r)}\n")
    return 0
