"""`navplan serve`: the HTTP service (navplan.apps.serve) with a model loaded once."""
from __future__ import annotations

from .common import add_bundled_model_arg


def register(sub) -> None:
    p = sub.add_parser("serve", help="serve POST /translate over HTTP",
                       description="Serve the translator over HTTP (FastAPI + uvicorn): POST "
                                   "/translate, GET /healthz, docs at /docs.")
    add_bundled_model_arg(p)
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--map", action="append", default=[], metavar="NAME=FILE",
                   help="register a map file under a name (repeatable; default: the "
                        "bundled example floor as example-floor)")
    p.add_argument("--threads", type=int, default=1, help="torch threads (default 1)")
    p.add_argument("--max-batch", type=int, default=32, help="most requests decoded together")
    p.add_argument("--max-body", type=int, default=1_000_000, help="body size limit in bytes")
    p.add_argument("--log-level", default="warning")
    p.set_defaults(func=run)


def parse_map_args(specs):
    from ..data.mapfile import load_map
    from ..errors import NavplanError
    maps = {}
    for spec in specs:
        name, sep, path = spec.partition("=")
        if not sep or not name or not path:
            raise NavplanError("--map wants NAME=FILE", token=spec)
        if name in maps:
            raise NavplanError("map name given twice", token=name)
        maps[name] = load_map(path)
    return maps


def run(args) -> int:
    import sys

    import uvicorn

    from ..api import Navigator
    from .serve import create_app
    maps = parse_map_args(args.map)
    if not args.map:   # so that plain `navplan serve` has something to show on its page
        from ..data.mapfile import load_map
        from .cmd_demo import EXAMPLES
        maps = {"example-floor": load_map(EXAMPLES / "floor.json")}
    nav = Navigator.load(args.model, threads=args.threads)
    app = create_app(nav, maps, max_body=args.max_body, max_batch=args.max_batch)
    print(f"navplan: serving {nav.path} on http://{args.host}:{args.port} "
          f"(maps: {', '.join(maps) or 'none'}; docs at /docs)", file=sys.stderr, flush=True)
    print(f"navplan: open http://{args.host}:{args.port}/ in a browser for the page",
          file=sys.stderr, flush=True)
    uvicorn.run(app, host=args.host, port=args.port, log_level=args.log_level,
                timeout_keep_alive=30)
    return 0
