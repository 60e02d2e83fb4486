"""`navplan mcp`: the Model Context Protocol server over stdio, for LLM agents
(navplan.apps.mcp.server; needs the ``mcp`` extra)."""
from __future__ import annotations

import importlib.util

from .cmd_serve import parse_map_args
from .common import add_device_arg, threads_int
from ...core.errors import NavplanError
from ...core.paths import EXAMPLE_FLOOR, EXAMPLE_MAP_NAME


def register(sub) -> None:
    p = sub.add_parser("mcp", help="an MCP server over stdio: tools for LLM agents",
                       description="Serve navplan's tools (translate, route, check_map, "
                                   "list_places, describe_plan) to an LLM agent over the Model "
                                   "Context Protocol on standard input and output. The model "
                                   "and the maps load once. Needs the mcp extra: pip install "
                                   "-e '.[mcp]'. See docs/agents.md.")
    p.add_argument("--model", metavar="CKPT", help="checkpoint (default: the bundled model)")
    p.add_argument("--map", action="append", default=None, metavar="NAME=FILE",
                   help="a map the tools may name (repeatable; default: the example floor as "
                        f"{EXAMPLE_MAP_NAME!r})")
    p.add_argument("--threads", type=threads_int, default=1, help="torch threads (default 1)")
    add_device_arg(p)
    p.set_defaults(func=run)


def run(args) -> int:
    if importlib.util.find_spec("mcp") is None:
        raise NavplanError("navplan mcp needs the mcp package: pip install -e '.[mcp]' (or "
                           "make install EXTRAS=test,mcp)")
    from ..mcp.server import serve_stdio     # the SDK: only where the server starts
    maps = parse_map_args(args.map) if args.map else {EXAMPLE_MAP_NAME: EXAMPLE_FLOOR}
    return serve_stdio(args.model, maps, threads=args.threads, device=args.device)
