"""`navplan map check FILE [--model CKPT]` and `navplan map convert IN OUT`."""
from __future__ import annotations

import json


def register(sub) -> None:
    p = sub.add_parser("map", help="check or convert map files (.json, .yaml, .graph)")
    msub = p.add_subparsers(dest="map_command", metavar="ACTION")
    msub.required = True
    c = msub.add_parser("check", help="report a map file's errors and warnings",
                        description="Errors (unknown behaviors, edges to undeclared nodes, ...) "
                                    "and warnings (ambiguous steps, isolated or unreachable "
                                    "nodes, names the model does not know). Exit 1 on errors.")
    c.add_argument("file")
    c.add_argument("--model", metavar="CKPT", help="also check names against this model's vocabulary")
    c.add_argument("--json", action="store_true")
    c.set_defaults(func=run_check)
    v = msub.add_parser("convert", help="convert between .json, .yaml/.yml and .graph",
                        description="Format by extension. A .graph keeps only the edges.")
    v.add_argument("input")
    v.add_argument("output")
    v.set_defaults(func=run_convert)


def run_check(args) -> int:
    from ..data.mapfile import check_map
    vocabs = None
    if args.model:
        from ..checkpoint import load_checkpoint
        vocabs = load_checkpoint(args.model)[0].vocabs
    problems = check_map(args.file, vocabs)
    n_err = sum(p.severity == "error" for p in problems)
    if args.json:
        print(json.dumps({"file": args.file, "errors": n_err,
                          "warnings": len(problems) - n_err,
                          "problems": [p.to_dict() for p in problems]}))
    else:
        for p in problems:
            print(p)
        print(f"{args.file}: {n_err} error(s), {len(problems) - n_err} warning(s)")
    return 1 if n_err else 0


def run_convert(args) -> int:
    from ..data.mapfile import load_doc, save_map
    doc = load_doc(args.input)
    save_map(doc, args.output)
    print(f"wrote {args.output} ({len(doc.nodes)} nodes, {len(doc.edges)} edges)")
    return 0
