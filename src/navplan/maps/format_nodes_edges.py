"""The nodes/edges map format: a bare graph without geometry, as JSON or YAML.

    {"name": "my-floor",
     "nodes": [{"id": "O-1", "kind": "office"}, {"id": "C-1", "kind": "corridor"}, ...],
     "edges": [{"from": "O-1", "behavior": "ool", "to": "C-1", "landmarks": ["window"]}, ...]}

``kind`` is one of :data:`~navplan.core.domain.KINDS` (it may be left out where the id's prefix says
it: ``O-`` office, ``C-`` corridor, ...). ``landmarks`` is optional; landmarks become the
triplet's attributes, as the parenthesised tokens of Zang et al.'s ``.graph`` lines do.

:func:`check_nodes_edges` reads a parsed document into a :class:`~navplan.maps.mapdoc.MapDoc`
with every problem located; :func:`check_graph` holds the checks of any graph without geometry
(ambiguous steps, isolated or unreachable nodes, names a model does not know), which the
``.graph`` format runs too; :func:`dump_json` and :func:`dump_yaml` write such a document.
"""
from __future__ import annotations

import json
import re
from collections import deque
from typing import Any

import yaml

from .confusables import check_ids
from .graph import Triplet, node_aliases, unknown_names_message
from .mapdoc import MapDoc
from .position import MAX_NAME_CHARS
from .problems import Problems
from ..core.domain import BEHAVIOR_SET, BEHAVIORS, KINDS, node_kind

_BAD_TOKEN = re.compile(r"[\s;()]")


def check_nodes_edges(obj: Any, ck: Problems, vocabs=None) -> MapDoc:
    """A nodes/edges document already parsed -> the usable part of it; every problem goes to
    ``ck``, located."""
    doc = _doc_from_obj(obj, ck)
    if isinstance(obj, dict) and isinstance(obj.get("nodes"), list):
        for i, n in enumerate(obj["nodes"]):
            nid = n.get("id") if isinstance(n, dict) else n
            if isinstance(nid, str):
                doc.node_index.setdefault(nid, i)
    # index of each kept edge in the document, for locations
    found: list[int] = []
    if isinstance(obj, dict) and isinstance(obj.get("edges"), list):
        kept = iter(doc.edges)
        nxt = next(kept, None)
        for i, e in enumerate(obj["edges"]):
            if nxt is not None and isinstance(e, dict) and e.get("from") == nxt.src and \
                    e.get("to") == nxt.dst and e.get("behavior") == nxt.behavior:
                found.append(i)
                nxt = next(kept, None)
    edge_index = found if len(found) == len(doc.edges) else None
    check_graph(doc, ck, edge_index, vocabs)
    return doc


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
    return Triplet(e["from"], b, e["to"], tuple(lms)) if ok and isinstance(b, str) else None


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


def check_graph(doc: MapDoc, ck: Problems, edge_index: list[int] | None = None, vocabs=None):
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


def dump_json(doc: MapDoc) -> str:
    """A graph document as JSON, one node / edge a line: readable and diff-friendly."""
    obj = doc.to_obj()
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


def dump_yaml(doc: MapDoc) -> str:
    """A graph document as YAML."""
    return yaml.safe_dump(doc.to_obj(), sort_keys=False, default_flow_style=None)
