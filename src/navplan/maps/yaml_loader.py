"""The hardened loader every map file's text goes through (and the floors' instruction files):
the file read with a bound on its size, JSON or YAML parsed into Python objects, and a line
finder from a JSON path (``edges[3].behavior``) to the file's line.

YAML is read with ``yaml.SafeLoader`` and guarded before anything walks the document: aliases
that expand it past :data:`MAX_ALIAS_NODES` extra nodes (a "billion laughs") or that contain
themselves are refused at their line; a value Python cannot make (a 5,000-digit integer,
2001-02-30) is a YAML error at its line, not a ValueError; a key past PyYAML's
:data:`YAML_KEY_CHARS` says so; a NUL or another control character is named with its line;
nesting past what Python can parse is refused. :func:`duplicate_keys` finds the keys given twice
in one object, which every reader would keep the last of silently. JSON goes through the
same composer for its line numbers (YAML is, nearly, a superset of JSON).
"""
from __future__ import annotations

import functools
import json
import re
from pathlib import Path

import yaml

from .position import MAX_NAME_CHARS
from ..core.errors import NavplanError
from ..core.files import read_bounded

MAX_DEPTH = 4   # map -> edges -> edge -> landmarks: deeper documents are never maps
# Nodes that YAML aliases (*name) may add to a document when expanded: plenty for reusing a
# landmark list, far below a "billion laughs" (400 bytes of aliases that expand to 10^9 nodes).
MAX_ALIAS_NODES = 10_000


def read_text(path: Path) -> str:
    """A map file's text: bounded in size (navplan.core.files), UTF-8; a file that cannot be read
    raises NavplanError naming it."""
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


def parse_text(text: str, fmt: str, file: str | None):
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
    # for duplicate_keys: composing a big file once is seconds (an attribute of the function,
    # which mypy does not model)
    find.root = root    # type: ignore[attr-defined]
    return find


def duplicate_keys(text: str, root=None) -> list[tuple[int, str]]:
    """(line, key) for every key given twice in one object: JSON and YAML readers keep the last
    silently, which would hide a second door on one side of a slot. ``root``: the text's
    composed YAML node tree, where the caller has it."""
    if root is None:
        try:
            root = yaml.compose(text, Loader=yaml.SafeLoader)
        except Exception:
            return []
    out = []
    stack = [root]
    walked: set[int] = set()    # an alias is its anchor's node: walk each node once
    while stack:
        node = stack.pop()
        if id(node) in walked:
            continue
        walked.add(id(node))
        if isinstance(node, yaml.MappingNode):
            seen = set()
            for k, v in node.value:
                kv = getattr(k, "value", None)
                if kv in seen:
                    out.append((k.start_mark.line + 1, str(kv)))
                seen.add(kv)
                stack.append(v)
        elif isinstance(node, yaml.SequenceNode):
            stack.extend(node.value)
    return sorted(out)
