"""The ``.graph`` map format: a file of one line of Zang et al.'s triplets, ``node behavior node
; ...`` (the syntax, a :class:`~navplan.maps.graph.Map`'s own line, is in
:mod:`navplan.maps.graph`). A dataset's ``.graph`` file, one map an example, is refused: copy out
the line you mean. A position graph (corridor positions ``C-1 nt O-4 N``) is read back into the
layout it spells (:func:`~navplan.maps.layoutdoc.layout_doc_from_map`), any other graph as
nodes and edges, checked as the nodes/edges format checks its graphs.
"""
from __future__ import annotations

from pathlib import Path

from .confusables import check_ids
from .format_layout import check_layout_doc
from .format_nodes_edges import check_graph
from .graph import Map, node_parts, parse_graph_line
from .layoutdoc import is_position_graph, layout_doc_from_map
from .mapdoc import MapDoc
from .problems import Problem, Problems
from ..core.domain import HEADINGS
from ..core.errors import NavplanError


def check_graph_file(text: str, file: str | None, vocabs=None
                     ) -> tuple[MapDoc | None, list[Problem]]:
    """A ``.graph`` file: one map on its first line; a position graph is read as the layout it
    spells (corridor positions ``C-1 nt O-4 N``), any other graph as nodes and edges."""
    ck = Problems(file)
    lines = text.splitlines()
    first = lines[0] if text.strip() else ""
    # A dataset's .graph file holds one map an example; reading line 1 of it and ignoring
    # the rest would translate on a map the user may not have meant.
    more = [i for i, line in enumerate(lines[1:], 2) if line.strip()]
    if more:
        shown = ", ".join(map(str, more[:5])) + (f" and {len(more) - 5} more"
                                                 if len(more) > 5 else "")
        ck.problems.append(Problem(
            "error", f"a .graph map file holds one map, on line 1, but line(s) {shown} hold "
                     f"more: keep the one line you mean", "", file, more[0], None))
        return None, ck.problems
    try:
        m = parse_graph_line(first, file=file, lineno=1, name=Path(file).stem if file else "")
    except NavplanError as e:
        ck.problems.append(Problem.of_error(e, file))
        return None, ck.problems
    if is_position_graph(m):
        try:
            ldoc = layout_doc_from_map(m)
        except NavplanError as e:
            ck.warning(f"read as a graph without geometry: {e.message}", token=e.token)
        else:
            ck.find_line = lambda path: 1
            check_ids([(n, ()) for n in [*ldoc.layout.rooms, *ldoc.layout.corridors]], ck)
            if ck.error_count():
                return None, ck.problems
            return MapDoc.from_layout(ldoc, check_layout_doc(ldoc, ck, vocabs)), ck.problems
    doc = MapDoc.from_map(m)   # kinds from the id prefixes
    check_ids([(n, ()) for n in dict.fromkeys(p for n in m.nodes for p in node_parts(n)
                                               if p not in HEADINGS)], ck)
    if ck.error_count():
        for p in ck.problems:
            p.line = p.line or 1
        return None, ck.problems
    check_graph(doc, ck, None, vocabs)
    for p in ck.problems:
        p.line = p.line or 1
    return doc, ck.problems


def dump_graph_file(doc: MapDoc) -> str:
    """A map's edges as one ``.graph`` line (kinds come back from the id prefixes)."""
    if not doc.edges:
        raise NavplanError("a .graph file cannot hold a map without edges")
    return Map(list(doc.edges), name=doc.name).to_line() + "\n"
