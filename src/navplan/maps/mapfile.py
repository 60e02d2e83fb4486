"""Map files: the one registry of map formats (:data:`FORMATS`: a name, its file suffixes, its
check and its writer) and the front door that reads and writes through it (:func:`load_map`,
:func:`load_doc`, :func:`check_map`, :func:`check_text`, :func:`check_obj`,
:func:`map_from_obj`, :func:`save_map`, :func:`dump_doc`).

The suffix picks the format: ``.json`` and ``.yaml``/``.yml`` hold a document, ``.graph`` one
line of triplets, ``.geojson`` a Nav2 Route Server graph. A JSON or YAML document is one of two
shapes, told apart by its keys (:func:`check_obj`): one with ``corridors`` (or another key only
a layout has) is a *layout* map, :mod:`navplan.maps.format_layout`; one with ``nodes`` and
``edges`` a bare graph, :mod:`navplan.maps.format_nodes_edges`. The other formats are
:mod:`navplan.maps.format_graph_line` and :mod:`navplan.maps.format_route_server`; the text
of every JSON and YAML file goes through the hardened loader, :mod:`navplan.maps.yaml_loader`.

:func:`load_map` is strict: anything :func:`check_map` calls an *error* raises
:class:`~navplan.core.errors.NavplanError`, naming the file, the line where it can be found and the
JSON path (``edges[3].behavior``). Warnings (ambiguous steps, isolated or unreachable nodes,
nodes a model does not know) never stop a load. Every check reports into one
:class:`~navplan.maps.problems.Problems` collector.

To add a format: write its module, ``format_<name>.py``, with its check (text -> document and
located problems) and its writer, and add a :class:`MapFormat` to :data:`FORMATS`; every
reader (the CLI, the HTTP service, the page, the ROS node) takes it from there.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

from ..core.domain import KINDS, NODE_KINDS  # noqa: F401  (KINDS, NODE_KINDS: __all__)
from ..core.errors import NavplanError
from ..core.files import write_atomic
from ..core.gcpause import gc_paused
from ..core.progress import stage, stages
from .building import Building
from .format_building import check_building, is_building_obj
from .format_graph_line import check_graph_file, dump_graph_file
from .format_layout import check_layout, is_layout_obj
from .format_layout_write import dump_layout
from .format_nodes_edges import check_nodes_edges, dump_json, dump_yaml
from .format_route_server import (FORMAT as ROUTE_FORMAT, check_route_server_file,
                                  dump_route_server_file)
from .graph import Map
from .mapdoc import MapDoc
from .problems import Problem, Problems, errors_of
from .yaml_loader import duplicate_keys, parse_text, read_text


# ------------------------------------------- JSON and YAML: a layout or a nodes/edges document

def _check_document(fmt: str):
    """The check of a JSON or YAML file: a layout document (it has ``corridors``) or a graph
    document (``nodes`` and ``edges``); a layout's keys given twice in one object are errors."""
    def check(text: str, file: str | None, vocabs=None) -> tuple[MapDoc | None, list[Problem]]:
        stage(f"reading the {fmt.upper()}")
        try:
            obj, find = parse_text(text, fmt, file)
        except NavplanError as e:
            return None, [Problem.of_error(e)]
        if is_layout_obj(obj) or is_building_obj(obj):
            dups = [Problem("error", f"key {key!r} given twice in one object (a reader keeps "
                            "only the last; a slot has at most one door a side)", "", file, line,
                            key)
                    for line, key in duplicate_keys(text, getattr(find, "root", None))]
            doc, problems = check_obj(obj, file=file, find_line=find, vocabs=vocabs)
            return (None if dups else doc), dups + problems
        return check_obj(obj, file=file, find_line=find, vocabs=vocabs)
    return check


def check_obj(obj: Any, *, file: str | None = None, find_line=None, vocabs=None
              ) -> tuple[MapDoc | None, list[Problem]]:
    """Check a map document already parsed (e.g. a request body): (document, problems)."""
    ck = Problems(file, find_line)
    if is_building_obj(obj):
        return check_building(obj, ck, vocabs), ck.problems
    if is_layout_obj(obj):
        return check_layout(obj, ck, vocabs), ck.problems
    return check_nodes_edges(obj, ck, vocabs), ck.problems


def _dump_json(doc: MapDoc) -> str:
    return dump_layout(doc.layout, "json") if doc.layout is not None else dump_json(doc)


def _dump_yaml(doc: MapDoc) -> str:
    return dump_layout(doc.layout, "yaml") if doc.layout is not None else dump_yaml(doc)


# ---------------------------------------------------------------------- the one registry

@dataclass(frozen=True)
class MapFormat:
    """A map file format: its name (``--format``, ``fmt``), the file suffixes that mean it, the
    check that reads a file's text into a document with every problem located, and the writer
    of a document in it. Add a format by adding one entry to :data:`FORMATS`."""
    name: str
    suffixes: tuple[str, ...]
    check: Callable[..., tuple[MapDoc | None, list[Problem]]]   # (text, file, vocabs)
    dump: Callable[[MapDoc], str]
    about: str


FORMATS: dict[str, MapFormat] = {f.name: f for f in (
    MapFormat("json", (".json",), _check_document("json"), _dump_json,
              "a layout map (corridors) or a graph (nodes and edges) as JSON"),
    MapFormat("yaml", (".yaml", ".yml"), _check_document("yaml"), _dump_yaml,
              "the same documents as YAML"),
    MapFormat("graph", (".graph",), check_graph_file, dump_graph_file,
              "one line of Zang et al.'s triplets 'node behavior node ; ...'"),
    MapFormat(ROUTE_FORMAT, (".geojson",), check_route_server_file, dump_route_server_file,
              "a Nav2 Route Server graph (maps/format_route_server.py)"),
)}
SUFFIXES = {s: f.name for f in FORMATS.values() for s in f.suffixes}   # ".yml" -> "yaml"


def format_of(path: str | Path, fmt: str | None = None) -> str:
    """The format a map file is in: ``fmt`` where given, else the one its suffix means."""
    if fmt:
        return fmt
    f = SUFFIXES.get(Path(path).suffix.lower())
    if f is None:
        known = list(SUFFIXES)
        raise NavplanError(f"unknown map file format (use {', '.join(known[:-1])} or "
                           f"{known[-1]})", file=str(path))
    return f


def _format(fmt: str) -> MapFormat:
    if fmt not in FORMATS:
        raise NavplanError(f"unknown map format {fmt!r}")
    return FORMATS[fmt]


# ------------------------------------------------------------------------ the front door

def check_map(path: str | Path, vocabs=None, fmt: str | None = None) -> list[Problem]:
    """Every problem of a map file, errors and warnings, each with its location.

    ``vocabs`` (a model's :class:`~navplan.data.batch.Vocabs`) adds warnings for node names the
    model does not know. A file that cannot be read at all raises NavplanError."""
    path = Path(path)
    with stages(f"checking {path.name}"), gc_paused():
        _, problems = _format(format_of(path, fmt)).check(read_text(path), str(path), vocabs)
    return problems


def check_text(text: str, filename: str, vocabs=None) -> tuple[MapDoc | None, list[Problem]]:
    """Like :func:`check_map` for a file's text already in hand (an upload): the format comes
    from ``filename``'s extension; (document or None where it cannot be parsed, problems)."""
    with gc_paused():
        return _format(format_of(filename)).check(text, filename, vocabs)


def _raise_first(problems: list[Problem]):
    errs = errors_of(problems)
    if errs:
        e = errs[0].to_error()
        if len(errs) > 1:
            e.message += f" (and {len(errs) - 1} more error(s); run `navplan map check`)"
        raise e


def _checked(doc: MapDoc | None, problems: list[Problem], what: str) -> MapDoc:
    """A check's document, its first error raised (a check without a document reports one)."""
    _raise_first(problems)
    if doc is None:
        raise NavplanError(f"{what}: not a map document")
    return doc


def load_doc(path: str | Path, fmt: str | None = None) -> MapDoc:
    path = Path(path)
    with stages(f"loading {path.name}"), gc_paused():
        doc, problems = _format(format_of(path, fmt)).check(read_text(path), str(path))
    doc = _checked(doc, problems, str(path)).name_if_unnamed(path.stem)
    if doc.building is not None and len(doc.building.storeys) == 1:
        return next(iter(doc.building.storeys.values())).doc     # one storey: its map
    return doc


def load_map(path: str | Path, fmt: str | None = None) -> Map:
    """A map file (.json, .yaml/.yml, .graph: its first line, .geojson) -> :class:`Map`."""
    doc = load_doc(path, fmt)
    with gc_paused():
        return doc.to_map()


def load_building(path: str | Path, fmt: str | None = None) -> Map | Building:
    """A map file's :class:`Map`, or its :class:`~navplan.maps.building.Building` where it
    holds several storeys (a building of one storey is that storey's map)."""
    doc = load_doc(path, fmt)
    if doc.building is not None and len(doc.building.storeys) > 1:
        return doc.building
    with gc_paused():
        return doc.to_map()


def building_from_obj(obj: Any, *, source: str | None = None) -> Map | Building:
    """:func:`load_building` for an inline map document."""
    with gc_paused():
        doc = _checked(*check_obj(obj, file=source), source or "the map")
        if doc.building is not None and len(doc.building.storeys) > 1:
            return doc.building
        return doc.to_map()


def map_from_obj(obj: Any, *, source: str | None = None) -> Map:
    """An inline map document (the map-file JSON shape) -> :class:`Map`; errors raise."""
    with gc_paused():
        return _checked(*check_obj(obj, file=source), source or "the map").to_map()


def dump_doc(doc: MapDoc, fmt: str) -> str:
    if doc.building is not None:
        # the writers write a map of one storey: a building of one is that storey's document,
        # one of several is refused (MapDoc.to_map says so), never written as an empty graph
        doc.to_map()
        doc = next(iter(doc.building.storeys.values())).doc
    return _format(fmt).dump(doc)


def save_map(m: Map | MapDoc, path: str | Path, fmt: str | None = None) -> None:
    """Write a map in the format its extension says (unless ``fmt`` is given). A .graph file
    keeps only the edges (kinds come back from the id prefixes)."""
    path = Path(path)
    fmt = format_of(path, fmt)
    doc = m if isinstance(m, MapDoc) else MapDoc.from_map(m)
    # atomic: a full disk leaves the file it would replace whole (navplan.core.files)
    write_atomic(path, dump_doc(doc, fmt))


__all__ = ["KINDS", "Problem", "MapDoc", "MapFormat", "FORMATS", "SUFFIXES", "format_of",
           "check_map", "check_obj", "load_map", "load_building", "building_from_obj",
           "Building", "load_doc", "map_from_obj", "check_text",
           "save_map", "dump_doc", "errors_of", "NODE_KINDS"]
