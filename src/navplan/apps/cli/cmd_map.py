"""`navplan map check FILE [--model CKPT]`, `navplan map convert IN OUT` and
`navplan map export --data DIR MAP [OUT]`."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from .common import writable_file
from ...core.errors import NavplanError
from ...core.files import write_atomic
from ...core.paths import BUNDLED_MODEL
from ...data.dataset import SPLITS, find_data_dir, load_split
from ...maps.format_route_server import check_route_graph, storey_route_graphs
from ...maps.graph import natural_key
from ...maps.layout import reconstruct
from ...maps.layoutdoc import layout_doc_from_layout
from ...maps.mapfile import SUFFIXES, MapDoc, check_map, dump_doc, format_of, load_doc, save_map


def register(sub) -> None:
    p = sub.add_parser("map", help="check, convert or export map files (.json, .yaml, .graph)")
    msub = p.add_subparsers(dest="map_command", metavar="ACTION")
    msub.required = True
    c = msub.add_parser("check", help="report a map file's errors and warnings",
                        description="Errors (layout maps: two doors on one side of a slot, a "
                                    "room on two corridors, a junction slot outside its "
                                    "corridor, corridors that cannot all be straight on one "
                                    "compass; graph maps: unknown behaviors, edges to undeclared "
                                    "nodes, ...) and warnings (unreachable rooms, ambiguous "
                                    "steps, one line for the names the model does not "
                                    "know), each with its file:line. Exit 1 on errors.")
    c.add_argument("file")
    c.add_argument("--model", metavar="CKPT",
                   help="check names against this model's vocabulary (default: the bundled model)")
    c.add_argument("--json", action="store_true")
    c.set_defaults(func=run_check)
    v = msub.add_parser("convert", help="convert between .json, .yaml/.yml, .graph and "
                                        ".geojson",
                        description="Format by extension. A layout map (.json/.yaml with "
                                    "corridors) becomes the position-aware .graph line the "
                                    "model reads, and such a .graph line becomes a layout map "
                                    "again (lossless for the geometry; a .graph line holds no "
                                    "frame or places). A graph map's .graph keeps only the "
                                    "edges. .geojson: a layout map as a Nav2 Route Server graph "
                                    "(as export --format nav2-route), and back.")
    v.add_argument("input")
    v.add_argument("output")
    v.add_argument("--force", action="store_true", help="overwrite OUTPUT if it exists")
    v.set_defaults(func=run_convert)
    x = msub.add_parser("export", help="write a dataset map's rebuilt layout as a layout map, "
                                       "or a layout map as a Nav2 Route Server graph",
                        description="Rebuild MAP's corridor geometry from the plans of every "
                                    "split (navplan.maps.layout.reconstruct) and write it in the "
                                    "layout map format: real examples of the format. With "
                                    "--format nav2-route, write MAP (a dataset map id or a "
                                    "layout map file) as a Nav2 Route Server GeoJSON graph: "
                                    "nodes at their poses, directed edges with the behavior as "
                                    "metadata, node ids as in the answers' route.")
    x.add_argument("map_id", metavar="MAP", help="a map id of the dataset, e.g. map83 (or, "
                                                 "with --format nav2-route, a layout map file)")
    x.add_argument("output", nargs="?", help="OUT.yaml or OUT.json; OUT.geojson with --format "
                                             "nav2-route (default: on stdout)")
    x.add_argument("--format", choices=("layout", "nav2-route"), default="layout",
                   help="layout: a layout map (YAML/JSON); nav2-route: a Route Server graph")
    x.add_argument("--data", metavar="DIR", help="the dataset (default: $NAVPLAN_DATA, then "
                                                 "../shared/zang2018)")
    x.add_argument("--force", action="store_true", help="overwrite OUT if it exists")
    x.set_defaults(func=run_export)


def run_check(args) -> int:
    vocabs = None
    # Names are checked against the model that will read the map: --model, else the bundled
    # one (one summary line for all the names it has never seen, see docs/maps.md).
    model = args.model or (BUNDLED_MODEL if BUNDLED_MODEL.is_file() else None)
    if model:
        from ...translate.checkpoint import read_checkpoint    # torch: only where a model is read
        from ...data.batch import Vocabs
        vocabs = Vocabs.from_dict(read_checkpoint(model)["vocabs"])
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


def check_new_output(output: str, force: bool, input: str | None = None):
    """Refuse to overwrite a file without --force, and to write a map over its own input at
    all (a conversion drops the comments and layout of the file it reads)."""
    out = Path(output)
    if input is not None and out.exists() and Path(input).exists() and \
            out.resolve() == Path(input).resolve():
        if not force:
            raise NavplanError("the output is the input file: converting a map onto itself "
                               "rewrites it (its comments are lost); write elsewhere, or "
                               "give --force", file=output)
    elif out.exists() and not out.is_dir() and not force:
        raise NavplanError("the output file exists: give --force to overwrite it",
                           file=output)
    writable_file(out, "output")


def run_convert(args) -> int:
    check_new_output(args.output, args.force, args.input)
    doc = load_doc(args.input)
    save_map(doc, args.output)
    ldoc = doc.layout
    if format_of(Path(args.output)) == "graph" and ldoc is not None and (
            ldoc.places or not ldoc.frame.is_default()):
        print(f"navplan: warning: {args.output} keeps the geometry but not the frame or places "
              "(a .graph line holds triplets only); keep the .json/.yaml for them",
              file=sys.stderr)
    if ldoc is not None and ldoc.points is not None and format_of(Path(args.output)) != \
            "nav2-route":
        print(f"navplan: warning: {args.output} keeps the corridors and doors read from the "
              "Route Server graph but not its own coordinates and ids (a layout map spaces its "
              "slots evenly); keep the .geojson for them", file=sys.stderr)
    what = "a layout map, " if doc.layout is not None else ""
    print(f"wrote {args.output} ({what}{len(doc.nodes)} nodes, {len(doc.edges)} edges)")
    return 0


def export_layout(data, map_id: str):
    """The layout document of a dataset map, rebuilt from the plans of every split."""
    root = find_data_dir(data)
    plans: list = []
    ids: set[str] = set()
    used: list = []
    for split in SPLITS:
        if not (root / f"{split}.answer").is_file():
            continue
        exs, _ = load_split(root, split)
        mine = [ex for ex in exs if ex.map_id == map_id]
        ids.update(ex.map_id for ex in exs)
        plans += [(f"{split}:{ex.index + 1}", ex.plan) for ex in mine]
        if mine:
            used.append(split)
    if not plans:
        shown = ", ".join(sorted(ids, key=natural_key)[:8])
        raise NavplanError(f"no plans of map {map_id!r} in {root} (its maps: {shown} ...)",
                           token=map_id)
    lay = reconstruct(plans, map_id)
    note = (f"Rebuilt from the {len(plans)} plans of {map_id} ({', '.join(used)}) of Zang et "
            f"al.'s dataset by navplan.maps.layout.reconstruct: slots are the steps the plans "
            f"count between doors and junctions, not metres.")
    return layout_doc_from_layout(lay, [note])


def run_export(args) -> int:
    if args.format == "nav2-route":
        return _export_route(args)
    if args.output:    # checked before the layout is rebuilt from every plan of the dataset
        if format_of(Path(args.output)) == "graph":
            raise NavplanError("export writes a layout map: OUT must be .yaml, .yml or .json",
                               file=args.output)
        check_new_output(args.output, args.force)
    ldoc = export_layout(args.data, args.map_id)
    doc = MapDoc.from_layout(ldoc)
    if args.output:
        save_map(doc, args.output)
        lay = ldoc.layout
        print(f"wrote {args.output} ({len(lay.corridors)} corridors, {len(lay.doors)} doors, "
              f"{len(lay.junctions)} junctions)")
    else:
        print(dump_doc(doc, "yaml"), end="")
    return 0


def _export_route(args) -> int:
    """MAP (a layout map file, or a dataset map id) -> a Route Server graph, read back and
    checked before it is written."""
    if args.output:     # checked before any work
        if Path(args.output).suffix.lower() not in (".geojson", ".json"):
            raise NavplanError("a Route Server graph is GeoJSON: OUT must be .geojson (or "
                               ".json)", file=args.output)
        check_new_output(args.output, args.force)
    if Path(args.map_id).suffix.lower() in SUFFIXES and Path(args.map_id).exists():
        doc = load_doc(args.map_id)
        if doc.building is not None:
            return _export_storeys(args, doc.building)
        if doc.layout is None:
            raise NavplanError("a Route Server graph needs coordinates: this is a graph map "
                               "without geometry (write a layout map, docs/maps.md)",
                               file=args.map_id)
    else:
        doc = MapDoc.from_layout(export_layout(args.data, args.map_id))
    text = dump_doc(doc, "nav2-route")
    problems = check_route_graph(json.loads(text))
    if problems:    # a bug of ours: never hand a Route Server a graph it would refuse
        raise NavplanError(f"the graph written breaks the Route Server schema: "
                           f"{problems[0][0]}: {problems[0][1]}")
    if args.output:
        write_atomic(args.output, text)
        obj = json.loads(text)
        n_nodes = sum(f["geometry"]["type"] == "Point" for f in obj["features"])
        print(f"wrote {args.output} (a Nav2 Route Server graph: {n_nodes} nodes, "
              f"{len(obj['features']) - n_nodes} edges)")
    else:
        print(text, end="")
    return 0


def _export_storeys(args, building) -> int:
    """A building -> one Route Server graph a storey, OUT-level<L>.geojson each, with its
    links (format_route_server.storey_route_graphs)."""
    if not args.output:
        raise NavplanError("a building is one Route Server graph a storey: give OUT (they are "
                           "written as OUT-level0.geojson, OUT-level1.geojson, ...)")
    out = Path(args.output)
    paths = {lv: out.with_name(f"{out.stem}-level{lv}{out.suffix}") for lv in building.storeys}
    for p in paths.values():
        check_new_output(str(p), args.force)
    for lv, graph in storey_route_graphs(building).items():
        problems = check_route_graph(graph)
        if problems:    # a bug of ours: never hand a Route Server a graph it would refuse
            raise NavplanError(f"the graph of level {lv} breaks the Route Server schema: "
                               f"{problems[0][0]}: {problems[0][1]}")
        write_atomic(paths[lv], json.dumps(graph, indent=1) + "\n")
        n_nodes = sum(f["geometry"]["type"] == "Point" for f in graph["features"])
        print(f"wrote {paths[lv]} ({building.storeys[lv].name}: a Nav2 Route Server graph: "
              f"{n_nodes} nodes, {len(graph['features']) - n_nodes} edges, links "
              f"{', '.join(graph['navplan']['links']) or 'none'})")
    return 0
