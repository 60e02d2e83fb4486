"""Map files: the one registry of map formats (:data:`FORMATS`: a name, its file suffixes, its
check and its writer) and the front door that reads and writes through it (:func:`load_map`,
:func:`check_map`, :func:`save_map`, ...); and the graph document, one of the shapes a JSON or
YAML map file holds.

Two shapes, told apart by their keys. A document with ``corridors`` is a *layout* map (rooms,
corridors as rows of slots with doors on their sides, junctions, a compass): see
:mod:`navplan.maps.usermap` and docs/maps.md; it becomes the position-aware graph the model reads,
and walks on it end at one node. A document with ``nodes`` and ``edges`` is a bare graph:

    {"name": "my-floor",
     "nodes": [{"id": "O-1", "kind": "office"}, {"id": "C-1", "kind": "corridor"}, ...],
     "edges": [{"from": "O-1", "behavior": "ool", "to": "C-1", "landmarks": ["window"]}, ...]}

``kind`` is one of :data:`KINDS` (it may be left out where the id's prefix says it: ``O-`` office,
``C-`` corridor, ...). ``landmarks`` is optional; landmarks become the triplet's attributes, as
the parenthesised tokens of Zang et al.'s ``.graph`` lines do. ``.graph`` files (one map a line,
``node behavior node ; ...``) are read too: a map file holds one such line (a dataset's
``.graph`` file, one map an example, is refused: copy out the line you mean).

:func:`load_map` is strict: anything :func:`check_map` calls an *error* raises
:class:`~navplan.errors.NavplanError`, naming the file, the line where it can be found and the
JSON path (``edges[3].behavior``). Warnings (ambiguous steps, isolated or unreachable nodes,
nodes a model does not know) never stop a load. Every check reports into one
:class:`~navplan.maps.problems.Problems` collector.

To add a format: write its check (text -> document and located problems) and its writer, and
add a :class:`MapFormat` to :data:`FORMATS`; every reader (the CLI, the HTTP service, the page,
the ROS node) takes it from there.
"""
from __future__ import annotations

import functools
import json
import re
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import yaml

from ..domain import BEHAVIOR_SET, BEHAVIORS, KINDS, NODE_KINDS, node_kind  # noqa: F401
from ..errors import NavplanError
from ..files import read_bounded, write_atomic
from ..domain import HEADINGS
from ..gcpause import gc_paused
from ..progress import stage, stages
from .confusables import check_ids
from .graph import (Map, Triplet, node_aliases, node_parts, parse_graph_line,
                    unknown_names_message)
from .problems import Problem, Problems, errors_of
from .routegraph import (FORMAT as ROUTE_FORMAT, check_route_graph, doc_from_plain_route_graph,
                         doc_from_route_graph, is_plain, route_graph)
from .usermap import (MAX_NAME_CHARS, LayoutDoc, check_layout_doc, duplicate_keys, dump_layout,
                      is_layout_obj, is_position_graph, layout_doc_from_map, parse_layout_obj)

_BAD_TOKEN = re.compile(r"[\s;()]")
MAX_DEPTH = 4   # map -> edges -> edge -> landmarks: deeper documents are never maps
# Nodes that YAML aliases (*name) may add to a document when expanded: plenty for reusing a
# landmark list, far below a "billion laughs" (400 bytes of aliases that expand to 10^9 nodes).
MAX_ALIAS_NODES = 10_000


@dataclass
class MapDoc:
    """A map file's content, whatever its format: declared nodes (with kinds, isolated ones
    included) and edges, and for a map with geometry its layout document (then the edges are
    the layout's position graph). What the checks report on and the writers write;
    :meth:`to_map` is the :class:`Map` the model reads, made once."""
    name: str = ""
    nodes: dict[str, str] = field(default_factory=dict)        # id -> kind, in file order
    edges: list[Triplet] = field(default_factory=list)
    layout: LayoutDoc | None = None    # for maps with geometry (then edges derive)
    # where each node is declared in the document it was read from (its index under 'nodes'),
    # for the locations of problems about it; empty for a document not read from one
    node_index: dict[str, int] = field(default_factory=dict, repr=False, compare=False)
    # the Map of these edges, made once (by the check that read them, or by to_map)
    _map: Map | None = field(default=None, repr=False, compare=False)

    def to_map(self) -> Map:
        """The map the model reads: made once per document (the edges are not changed after
        a document is read), carrying the layout document where there is one."""
        if self._map is None:
            self._map = Map(list(self.edges), name=self.name)
        self._map.layout = self.layout
        if self.layout is None:     # a graph document's kinds (Q-7: kitchen) ride with its map
            self._map.kinds = {n: k for n, k in self.nodes.items() if k in KINDS}
        return self._map

    def name_if_unnamed(self, name: str) -> "MapDoc":
        """Give a document without a name ``name`` (its file's), and so its layout and its map:
        the one place a document read from a file or an upload gets its name."""
        if not self.name:
            self.name = name
            if self.layout is not None:
                self.layout.layout.name = name
            if self._map is not None:
                self._map.name = name
        return self

    @classmethod
    def from_layout(cls, ldoc: LayoutDoc, m: Map | None = None) -> "MapDoc":
        """The document of a layout map; ``m``: its position graph where the check that read
        it has made it already (usermap.check_layout_doc)."""
        m = ldoc.to_map() if m is None else m
        nodes = dict(ldoc.kinds)
        nodes.update({n: "corridor" for n in m.nodes if n not in nodes})
        return cls(ldoc.name, nodes, list(m.triplets), ldoc, _map=m)

    def to_obj(self) -> dict:
        return {"name": self.name,
                "nodes": [{"id": n, "kind": k} for n, k in self.nodes.items()],
                "edges": [{"from": t.src, "behavior": t.behavior, "to": t.dst,
                           **({"landmarks": list(t.attributes)} if t.attributes else {})}
                          for t in self.edges]}

    @classmethod
    def from_map(cls, m: Map) -> "MapDoc":
        kinds = getattr(m, "kinds", None) or {}
        return cls(m.name, {n: kinds.get(n) or node_kind(n) for n in m.nodes}, list(m.triplets),
                   _map=m)


# ------------------------------------------------------------------------------ reading

def _read_text(path: Path) -> str:
    try:
        with open(path, "rb") as f:
            return read_bounded(f, what="map file", name=str(path)).decode("utf-8")
    except FileNotFoundError:
        raise NavplanError("map file not found", file=str(path)) from None
    except UnicodeDecodeError:
        raise NavplanError("map file is not UTF-8 text", file=str(path)) from None
    except OSError as e:
        raise NavplanError(f"cannot read map file: {e.strerror}", file=str(path)) from None


YAML_KEY_CHARS = 1024   # PyYAML's longest plain (implicit) key


def _parse_text(text: str, fmt: str, file: str | None):
    """Text -> (python object, line finder). Syntax errors raise with the line."""
    if fmt == "json":
        try:
            obj = json.loads(text)
        except json.JSONDecodeError as e:
            raise NavplanError(f"not valid JSON: {e.msg}", file=file, line=e.lineno) from None
        except RecursionError:   # e.g. 100,000 '[': the parser recurses once per level
            raise NavplanError(f"not a map: nested more than Python can parse (a map file "
                               f"needs {MAX_DEPTH} levels at most)", file=file) from None
        except ValueError as e:   # a number past Python's int digit limit (4300)
            m = re.search(r"\d{1000,}", text)
            raise NavplanError(f"not valid JSON: {e}".split("; use sys.")[0], file=file,
                               line=text.count("\n", 0, m.start()) + 1 if m else None) from None
    else:
        try:
            obj, root = _load_yaml(text, file)
        except yaml.reader.ReaderError as e:
            # a NUL or another control character: the reader says where as a position only
            # (PyYAML gives the character's code point)
            raise NavplanError(f"not valid YAML: a character YAML does not allow "
                               f"(U+{e.character:04X}, "
                               "a NUL or another control character)", file=file,
                               line=text.count("\n", 0, e.position) + 1) from None
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            why = getattr(e, "problem", None) or e
            line = text.split("\n", mark.line + 1)[mark.line] if mark else ""
            key = line.split(": ", 1)[0].strip(" -{,")
            if mark and ": " in line and len(key) > YAML_KEY_CHARS:
                # PyYAML reads a plain key of at most 1,024 characters; past it, its own
                # message ("mapping values are not allowed here") says nothing of the reason
                why = (f"a key of {len(key):,} characters (YAML reads keys of at most "
                       f"{YAML_KEY_CHARS:,}; a name must be {MAX_NAME_CHARS} at most)")
            raise NavplanError(f"not valid YAML: {why}", file=file,
                               line=mark.line + 1 if mark else None) from None
        except RecursionError:
            raise NavplanError(f"not a map: nested more than Python can parse (a map file "
                               f"needs {MAX_DEPTH} levels at most)", file=file) from None
        # The tree the loader composed serves the line finder (composing it again took as long
        # as the load, the largest part of a big map's check), unless a merge key (<<) may be
        # in it: constructing flattens those mappings in place.
        if "<<" not in text and "merge" not in text:
            return obj, _line_finder(text, root)
    return obj, _line_finder(text)


def _load_yaml(text: str, file: str | None):
    """``yaml.safe_load`` (and the composed node tree, None for an empty document), but
    refusing aliases that expand the document past
    :data:`MAX_ALIAS_NODES` extra nodes or contain themselves, before anything walks it: the
    loader shares an alias's value, every reader after it (the checks, the line finder, a
    conversion) walks it once per use."""
    loader = _safe_map_loader()(text)
    try:
        root = loader.get_single_node()
        if root is None:
            return None, None
        unique, expanded = _alias_expansion(root)
        if expanded is None:
            name, line = _aliases(text, recursive=True)[0]
            raise NavplanError(f"YAML alias *{name} is inside the value it names (a map is a "
                               "tree, not a loop)", file=file, line=line, token=f"*{name}")
        if expanded - unique > MAX_ALIAS_NODES:
            uses: dict[str, list[int]] = {}
            for name, line in _aliases(text):
                uses.setdefault(name, []).append(line)
            shown = ", ".join(f"*{n} (line {lines[0]}" + (f", {len(lines)} uses)"
                                                         if len(lines) > 1 else ")")
                              for n, lines in list(uses.items())[:5])
            first = next(iter(uses.items()), None)
            raise NavplanError(f"YAML aliases expand the map to {expanded:,} nodes, more than "
                               f"{MAX_ALIAS_NODES:,} beyond the {unique:,} written: {shown}"
                               + (f" and {len(uses) - 5} more" if len(uses) > 5 else "")
                               + "; write the values out", file=file,
                               line=first[1][0] if first else None,
                               token=f"*{first[0]}" if first else None)
        return loader.construct_document(root), root
    finally:
        loader.dispose()


@functools.cache
def _safe_map_loader():

    class SafeMapLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
        """SafeLoader whose values that Python cannot make (a 5,000-digit integer, 2001-02-30)
        are YAML errors at their line, not a ValueError from inside the loader. libyaml's
        parser where PyYAML has it: the same nodes and lines, and 7.5 s of a 100,000-room
        map's 8.5 s of reading its YAML were the pure-Python parser's."""

        def construct_object(self, node, deep=False):
            try:
                return super().construct_object(node, deep)
            except (ValueError, OverflowError) as e:
                raise yaml.constructor.ConstructorError(
                    None, None, f"cannot read the value {str(node.value)[:40]!r}: "
                    + str(e).split("; use sys.")[0], node.start_mark) from None
    return SafeMapLoader


def _alias_expansion(root) -> tuple[int, int | None]:
    """(nodes written, nodes once every alias is expanded; None where an alias contains
    itself), counted on the composed tree where each alias is its anchor's node, without
    expanding anything: a depth-first walk that sizes each distinct node once."""

    def children(node):
        if isinstance(node, yaml.MappingNode):
            return [x for kv in node.value for x in kv]
        if isinstance(node, yaml.SequenceNode):
            return node.value
        return ()
    size: dict[int, int] = {}
    on_path: set[int] = set()
    stack = [(root, False)]
    while stack:
        node, finished = stack.pop()
        key = id(node)
        if finished:
            on_path.discard(key)
            size[key] = 1 + sum(size[id(c)] for c in children(node))
            continue
        if key in size:
            continue
        on_path.add(key)
        stack.append((node, True))
        for c in children(node):
            if id(c) in on_path:
                return len(size), None
            if id(c) not in size:
                stack.append((c, False))
    return len(size), size[id(root)]


def _aliases(text: str, recursive: bool = False) -> list[tuple[str, int]]:
    """(anchor name, 1-based line) of each alias in the text, in order; with ``recursive``
    only those used inside the value of their own anchor."""
    out, open_anchors = [], []
    for ev in yaml.parse(text, Loader=yaml.SafeLoader):
        if isinstance(ev, yaml.AliasEvent):
            if not recursive or ev.anchor in open_anchors:
                out.append((ev.anchor, ev.start_mark.line + 1))
        elif isinstance(ev, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            open_anchors.append(ev.anchor)
        elif isinstance(ev, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            open_anchors.pop()
    return out


_UNSET = object()


def _line_finder(text: str, root=_UNSET):
    """A function from a JSON path (tuple of keys/indices) to a 1-based line, or None.

    YAML is (nearly) a superset of JSON, so PyYAML's composer gives every node of either format
    a position; where it cannot parse the text (e.g. tab-indented JSON) lines are left out.
    ``root``: the text's composed tree, where the caller has it."""
    if root is _UNSET:
        try:
            root = yaml.compose(text, Loader=yaml.SafeLoader)
        except Exception:
            root = None
    # A mapping's keys as a dict, made the first time a path goes through it: a scan of its
    # keys per problem was quadratic where thousands of rooms each have one.
    keyed: dict[int, dict] = {}

    def lookup(node, key: str):
        index = keyed.get(id(node))
        if index is None:
            index = keyed[id(node)] = {}
            for k, v in node.value:
                kv = getattr(k, "value", None)
                if isinstance(kv, str):
                    index.setdefault(kv, (k, v))   # the first, as the scan found
        return index.get(key)

    def find(path: tuple) -> int | None:
        node = root
        line = None
        for key in path:
            if node is None:
                break
            if isinstance(node, yaml.MappingNode) and isinstance(key, str):
                hit = lookup(node, key)
                node = None
                if hit is not None:
                    node = hit[1]
                    line = hit[0].start_mark.line + 1
            elif isinstance(node, yaml.SequenceNode) and isinstance(key, int):
                if key >= len(node.value):
                    break
                node = node.value[key]
                line = node.start_mark.line + 1
            else:
                break
        if node is not None and path and not isinstance(node, (yaml.MappingNode,
                                                               yaml.SequenceNode)):
            line = node.start_mark.line + 1
        return line
    find.root = root    # for duplicate_keys: composing a big file once is seconds
    return find


def _list_field(ck, obj: dict, key: str, shape: str) -> list:
    """obj[key] as a list, or [] after reporting it missing or not a list."""
    value = obj.get(key)
    if value is None:
        ck.error(f"missing '{key}' (a list of {shape})")
        return []
    if not isinstance(value, list):
        ck.error(f"'{key}' must be a list of {shape}", (key,))
        return []
    return value


def _doc_from_obj(obj: Any, ck: Problems) -> MapDoc:
    """Validate the document's shape; collect errors into ``ck`` and return what is usable."""
    doc = MapDoc()
    if not isinstance(obj, dict):
        ck.error("a map file must be an object with 'corridors' (a layout) or 'nodes' and "
                 "'edges' (a graph)")
        return doc
    for key in obj:
        if key not in ("name", "nodes", "edges"):
            ck.warning("unknown key ignored", (key,), token=str(key))
    name = obj.get("name", "")
    if not isinstance(name, (str, int)):
        ck.error("name must be a string", ("name",))
    else:
        doc.name = str(name)
    ids = []
    for i, n in enumerate(_list_field(ck, obj, "nodes", "{id, kind}")):
        node = _node_from_obj(n, ("nodes", i), doc.nodes, ck)
        if node is not None:
            doc.nodes[node[0]] = node[1]
            ids.append((node[0], ("nodes", i, "id")))
    check_ids(ids, ck)
    for i, e in enumerate(_list_field(ck, obj, "edges", "{from, behavior, to}")):
        edge = _edge_from_obj(e, ("edges", i), doc.nodes, ck)
        if edge is not None:
            doc.edges.append(edge)
    return doc


def _node_from_obj(n: Any, where: tuple, declared: dict, ck: Problems) -> tuple[str, str] | None:
    """One entry of 'nodes' (an object, or just the id) -> (id, kind), or None after reporting
    why it cannot be used."""
    if isinstance(n, str):            # shorthand: just the id
        n = {"id": n}
    if not isinstance(n, dict):
        ck.error("a node must be an object {id, kind}", where)
        return None
    nid = n.get("id")
    if not isinstance(nid, str) or not nid:
        ck.error("node needs an 'id' (a non-empty string)", where + ("id",))
        return None
    if len(nid) > MAX_NAME_CHARS:
        ck.error(f"node id is {len(nid):,} characters long (at most {MAX_NAME_CHARS})",
                 where + ("id",), token=nid)
        return None
    if _BAD_TOKEN.search(nid) or nid in BEHAVIOR_SET:
        ck.error("node id must be one word without ';', '(' or ')' and not a behavior name",
                 where + ("id",), token=nid)
        return None
    if nid in declared:
        ck.error("node declared twice", where + ("id",), token=nid)
        return None
    kind = n.get("kind")
    if kind is None:
        kind = node_kind(nid)
        if kind == "unknown":
            ck.error("node needs a 'kind' (one of " + ", ".join(KINDS) + ")", where, token=nid)
            return None
    elif kind not in KINDS:
        ck.error("unknown node kind (expected one of " + ", ".join(KINDS) + ")",
                 where + ("kind",), token=str(kind))
        return None
    elif node_kind(nid) not in ("unknown", kind):
        ck.warning(f"id prefix suggests a {node_kind(nid)}, but kind is {kind}",
                   where + ("kind",), token=nid)
    for key in n:
        if key not in ("id", "kind"):
            ck.warning("unknown key ignored", where + (key,), token=str(key))
    return nid, kind


def _edge_from_obj(e: Any, where: tuple, declared: dict, ck: Problems) -> Triplet | None:
    """One entry of 'edges' -> a Triplet between declared nodes, or None after reporting every
    problem it has."""
    if not isinstance(e, dict):
        ck.error("an edge must be an object {from, behavior, to, landmarks?}", where)
        return None
    ok = True
    for key in ("from", "to"):
        v = e.get(key)
        if not isinstance(v, str) or not v:
            ck.error(f"edge needs '{key}' (a node id)", where + ((key,) if key in e else ()))
            ok = False
        elif v not in declared:
            ck.error("edge refers to an undeclared node", where + (key,), token=v)
            ok = False
    b = e.get("behavior")
    if not isinstance(b, str):
        ck.error("edge needs a 'behavior' (one of " + " ".join(BEHAVIORS) + ")",
                 where + (("behavior",) if "behavior" in e else ()))
        ok = False
    elif b not in BEHAVIOR_SET:
        ck.error("unknown behavior (expected one of " + " ".join(BEHAVIORS) + ")",
                 where + ("behavior",), token=b)
        ok = False
    lms, lms_ok = _landmarks_from_obj(e.get("landmarks", []), where, ck)
    ok = ok and lms_ok
    for key in e:
        if key not in ("from", "to", "behavior", "landmarks"):
            ck.warning("unknown key ignored", where + (key,), token=str(key))
    return Triplet(e["from"], b, e["to"], tuple(lms)) if ok else None


def _landmarks_from_obj(lms: Any, where: tuple, ck: Problems) -> tuple[list, bool]:
    """An edge's 'landmarks' (absent or null: none) -> (the list, whether it is usable)."""
    if lms is None:
        return [], True
    if not isinstance(lms, list):
        ck.error("'landmarks' must be a list of words", where + ("landmarks",))
        return [], False
    ok = True
    for j, lm in enumerate(lms):
        if not isinstance(lm, str) or not lm or _BAD_TOKEN.search(lm):
            ck.error("a landmark must be one word without ';', '(' or ')'",
                     where + ("landmarks", j), token=str(lm))
            ok = False
    return lms, ok


def _semantic_checks(doc: MapDoc, ck: Problems, edge_index: list[int] | None, vocabs=None):
    """Checks on a well-formed document: ambiguity, reachability, vocabulary."""
    def epath(k):
        return ("edges", edge_index[k]) if edge_index is not None else ()

    if not doc.edges and not any(p.severity == "error" for p in ck.problems):
        ck.error("the map has no edges: a model cannot encode a map without triplets")
    seen: dict[tuple, int] = {}
    targets: dict[tuple, list[str]] = {}
    for k, t in enumerate(doc.edges):
        key3 = (t.src, t.behavior, t.dst)
        if key3 in seen:
            ck.warning(f"duplicate edge {t.src} {t.behavior} {t.dst}", epath(k))
        seen.setdefault(key3, k)
        dsts = targets.setdefault((t.src, t.behavior), [])
        if t.dst not in dsts:
            dsts.append(t.dst)
            if len(dsts) == 2:
                ck.warning(f"ambiguous: '{t.behavior}' from {t.src} leads to {dsts[0]} and "
                           f"{dsts[1]} (allowed; plans through it track both)", epath(k),
                           token=t.behavior)
    touched = {n for t in doc.edges for n in (t.src, t.dst)}
    for n in doc.nodes:
        if n not in touched:
            ck.warning("isolated node: no edge leads to or from it", _node_path(doc, n),
                       token=n)
    if doc.nodes and doc.edges:
        first = next(iter(doc.nodes))
        out: dict[str, set[str]] = {}
        for t in doc.edges:
            out.setdefault(t.src, set()).add(t.dst)
        reach = {first}
        queue = deque([first])
        while queue:
            for m in out.get(queue.popleft(), ()):
                if m not in reach:
                    reach.add(m)
                    queue.append(m)
        for n in doc.nodes:
            if n not in reach and n in touched:
                ck.warning(f"unreachable from the first node {first}", _node_path(doc, n),
                           token=n)
    if vocabs is not None:
        unknown = [n for n in doc.nodes if n not in vocabs.nodes]
        aliased = getattr(vocabs, "alias_names", False)
        if aliased:   # read as free known ids: only those left without one cost anything
            aliases = node_aliases(doc.nodes, vocabs.nodes, doc.nodes)
            unknown = [n for n in unknown if n not in aliases]
        if unknown:
            ck.warning(unknown_names_message(unknown, len(doc.nodes), vocabs.nodes, aliased),
                       _node_path(doc, unknown[0]), token=unknown[0])
        unknown_lm = sorted({a for t in doc.edges for a in t.attributes
                             if a not in vocabs.attributes})
        if unknown_lm:
            ck.warning(f"{len(unknown_lm)} landmark(s) not in the model's vocabulary, so it "
                       f"leaves each out (a landmark the words name still counts where the model reads landmarks): " + ", ".join(unknown_lm[:8])
                       + (" ..." if len(unknown_lm) > 8 else ""), token=unknown_lm[0])


def _node_path(doc: MapDoc, n: str) -> tuple:
    if n in doc.node_index:
        return ("nodes", doc.node_index[n], "id")
    return ()


# ------------------------------------------------------------------- the formats: checking

def _check_document(fmt: str):
    """The check of a JSON or YAML file: a layout document (it has ``corridors``) or a graph
    document (``nodes`` and ``edges``)."""
    def check(text: str, file: str | None, vocabs=None) -> tuple[MapDoc | None, list[Problem]]:
        stage(f"reading the {fmt.upper()}")
        try:
            obj, find = _parse_text(text, fmt, file)
        except NavplanError as e:
            return None, [Problem.of_error(e)]
        if is_layout_obj(obj):
            dups = [Problem("error", f"key {key!r} given twice in one object (a reader keeps "
                            "only the last; a slot has at most one door a side)", "", file, line,
                            key)
                    for line, key in duplicate_keys(text, getattr(find, "root", None))]
            doc, problems = check_obj(obj, file=file, find_line=find, vocabs=vocabs)
            return (None if dups else doc), dups + problems
        return check_obj(obj, file=file, find_line=find, vocabs=vocabs)
    return check


def _check_graph_line(text: str, file: str | None, vocabs=None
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
    _semantic_checks(doc, ck, None, vocabs)
    for p in ck.problems:
        p.line = p.line or 1
    return doc, ck.problems


def _check_route_graph(text: str, file: str | None, vocabs=None
                       ) -> tuple[MapDoc | None, list[Problem]]:
    """A Nav2 Route Server graph (GeoJSON): one navplan wrote read back into its layout, a
    plain one into the layout its geometry gives (routegraph.doc_from_plain_route_graph)."""
    try:
        obj, _ = _parse_text(text, "json", file)
    except NavplanError as e:
        return None, [Problem.of_error(e)]
    problems = [Problem("error", msg, path, file) for path, msg in check_route_graph(obj)]
    if problems:
        return None, problems
    try:
        if is_plain(obj):      # written by hand or another tool: read from its geometry
            ldoc, notes = doc_from_plain_route_graph(obj, file)
        else:
            ldoc, notes = doc_from_route_graph(obj, file), []
    except NavplanError as e:
        return None, [Problem.of_error(e, file)]
    ck = Problems(file)
    for note in notes:         # what the geometry could not say: warnings, the map still loads
        ck.warning(f"plain Route Server graph: {note}")
    check_ids([(n, ()) for n in [*ldoc.layout.rooms, *ldoc.layout.corridors]], ck)
    if ck.error_count():
        return None, ck.problems
    return MapDoc.from_layout(ldoc, check_layout_doc(ldoc, ck, vocabs)), ck.problems


def check_obj(obj: Any, *, file: str | None = None, find_line=None, vocabs=None
              ) -> tuple[MapDoc, list[Problem]]:
    """Check a map document already parsed (e.g. a request body): (document, problems)."""
    ck = Problems(file, find_line)
    if is_layout_obj(obj):
        ldoc = parse_layout_obj(obj, ck)
        if ldoc is None:
            return None, ck.problems
        return MapDoc.from_layout(ldoc, check_layout_doc(ldoc, ck, vocabs)), ck.problems
    doc = _doc_from_obj(obj, ck)
    if isinstance(obj, dict) and isinstance(obj.get("nodes"), list):
        for i, n in enumerate(obj["nodes"]):
            nid = n.get("id") if isinstance(n, dict) else n
            if isinstance(nid, str):
                doc.node_index.setdefault(nid, i)
    # index of each kept edge in the document, for locations
    edge_index = []
    if isinstance(obj, dict) and isinstance(obj.get("edges"), list):
        kept = iter(doc.edges)
        nxt = next(kept, None)
        for i, e in enumerate(obj["edges"]):
            if nxt is not None and isinstance(e, dict) and e.get("from") == nxt.src and \
                    e.get("to") == nxt.dst and e.get("behavior") == nxt.behavior:
                edge_index.append(i)
                nxt = next(kept, None)
    if len(edge_index) != len(doc.edges):
        edge_index = None
    _semantic_checks(doc, ck, edge_index, vocabs)
    return doc, ck.problems


# -------------------------------------------------------------------- the formats: writing

def _dump_json(doc: MapDoc) -> str:
    if doc.layout is not None:
        return dump_layout(doc.layout, "json")
    obj = doc.to_obj()
    # one node / edge a line: readable and diff-friendly
    lines = ["{", f'  "name": {json.dumps(obj["name"])},', '  "nodes": [']
    lines += [f"    {json.dumps(n)}," for n in obj["nodes"]]
    if obj["nodes"]:
        lines[-1] = lines[-1].rstrip(",")
    lines += ["  ],", '  "edges": [']
    lines += [f"    {json.dumps(e)}," for e in obj["edges"]]
    if obj["edges"]:
        lines[-1] = lines[-1].rstrip(",")
    lines += ["  ]", "}"]
    return "\n".join(lines) + "\n"


def _dump_yaml(doc: MapDoc) -> str:
    if doc.layout is not None:
        return dump_layout(doc.layout, "yaml")
    return yaml.safe_dump(doc.to_obj(), sort_keys=False, default_flow_style=None)


def _dump_graph_line(doc: MapDoc) -> str:
    if not doc.edges:
        raise NavplanError("a .graph file cannot hold a map without edges")
    return Map(list(doc.edges), name=doc.name).to_line() + "\n"


def _dump_route_graph(doc: MapDoc) -> str:
    if doc.layout is None:
        raise NavplanError("a Route Server graph needs coordinates: only a layout map "
                           "(corridors as rows of slots) has them")
    return json.dumps(route_graph(doc.layout), indent=1) + "\n"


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
    MapFormat("graph", (".graph",), _check_graph_line, _dump_graph_line,
              "one line of Zang et al.'s triplets 'node behavior node ; ...'"),
    MapFormat(ROUTE_FORMAT, (".geojson",), _check_route_graph, _dump_route_graph,
              "a Nav2 Route Server graph (maps/routegraph.py)"),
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
        _, problems = _format(format_of(path, fmt)).check(_read_text(path), str(path), vocabs)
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


def load_doc(path: str | Path, fmt: str | None = None) -> MapDoc:
    path = Path(path)
    with stages(f"loading {path.name}"), gc_paused():
        doc, problems = _format(format_of(path, fmt)).check(_read_text(path), str(path))
    _raise_first(problems)
    return doc.name_if_unnamed(path.stem)


def load_map(path: str | Path, fmt: str | None = None) -> Map:
    """A map file (.json, .yaml/.yml, .graph: its first line, .geojson) -> :class:`Map`."""
    doc = load_doc(path, fmt)
    with gc_paused():
        return doc.to_map()


def map_from_obj(obj: Any, *, source: str | None = None) -> Map:
    """An inline map document (the map-file JSON shape) -> :class:`Map`; errors raise."""
    with gc_paused():
        doc, problems = check_obj(obj, file=source)
        _raise_first(problems)
        return doc.to_map()


def dump_doc(doc: MapDoc, fmt: str) -> str:
    return _format(fmt).dump(doc)


def save_map(m: Map | MapDoc, path: str | Path, fmt: str | None = None) -> None:
    """Write a map in the format its extension says (unless ``fmt`` is given). A .graph file
    keeps only the edges (kinds come back from the id prefixes)."""
    path = Path(path)
    fmt = format_of(path, fmt)
    doc = m if isinstance(m, MapDoc) else MapDoc.from_map(m)
    # atomic: a full disk leaves the file it would replace whole (navplan.files)
    write_atomic(path, dump_doc(doc, fmt))


__all__ = ["KINDS", "Problem", "MapDoc", "MapFormat", "FORMATS", "SUFFIXES", "format_of",
           "check_map", "check_obj", "load_map", "load_doc", "map_from_obj", "check_text",
           "save_map", "dump_doc", "errors_of", "NODE_KINDS"]
