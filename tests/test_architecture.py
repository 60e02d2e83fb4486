"""The house rules of docs/architecture.md, checked on the source: which room of the package may
import which (the stages run one way: maps -> data -> model -> decode; the apps sit on top and
never import one another, except the CLI, which starts them), and where the heavy optional
libraries may be imported. Every import counts, at module top or inside a function."""
from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parent.parent / "src"
PACKAGE = SRC / "navplan"

# navplan's own modules that are neither a stage nor an app: the words, errors, paths and the
# few settings every stage reads
BASE = {"domain", "errors", "paths", "files", "cache", "devices", "config"}

# room -> the rooms it may import (its own always)
ALLOWED = {
    "base": set(),
    "maps": {"base"},
    "data": {"base", "maps"},
    "model": {"base", "maps", "data"},
    "decode": {"base", "maps", "data", "model"},
    # navplan's top-level pipeline modules: api, train, evaluate, metrics, reproduce, ...
    "pipeline": {"base", "maps", "data", "model", "decode"},
    # navplan/apps/*.py: what every interface shares (the instruction-file format)
    "apps": {"base", "maps", "data", "pipeline"},
    "draw": {"base", "maps", "data", "pipeline", "apps"},
    "http": {"base", "maps", "data", "model", "decode", "pipeline", "apps", "draw"},
    "ros": {"base", "maps", "data", "model", "decode", "pipeline", "apps", "draw"},
    "mcp": {"base", "maps", "data", "pipeline", "apps"},
    # the `navplan` command starts every interface: `navplan serve`, `navplan ros`, `navplan show`
    "cli": {"base", "maps", "data", "model", "decode", "pipeline", "apps", "draw", "http", "ros",
            "mcp"},
}
# a package's `python -m` entry point may start the CLI (python -m navplan.apps.ros)
ENTRY_POINT_MAY = {"cli"}

# heavy optional libraries -> the rooms that may import them
FOREIGN = {
    "matplotlib": {"draw", "pipeline"},        # the pictures; the reports' figures (reproduce)
    "fastapi": {"http"}, "fastapi_offline": {"http"}, "pydantic": {"http", "mcp"},
    "mcp": {"mcp"},                             # the MCP SDK: the agents' server only
    "starlette": {"http"}, "uvicorn": {"http", "cli"},
    **{m: {"ros", "cli"} for m in ("rclpy", "rcl_interfaces", "std_msgs", "geometry_msgs",
                                   "nav_msgs", "visualization_msgs")},
}


def room_of(module: str) -> str:
    parts = module.split(".")
    if len(parts) == 1:
        return "pipeline"                      # navplan/__init__.py
    if parts[1] == "apps":
        if len(parts) >= 4 or (len(parts) == 3 and (PACKAGE / "apps" / parts[2]).is_dir()):
            return parts[2]                    # cli, http, ros, draw
        return "apps"
    if parts[1] in ("maps", "data", "model", "decode"):
        return parts[1]
    return "base" if parts[1] in BASE else "pipeline"


def modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(SRC).with_suffix("")
        parts = list(rel.parts)
        is_pkg = parts[-1] == "__init__"
        if is_pkg:
            parts = parts[:-1]
        yield ".".join(parts), is_pkg, path


def imports(module: str, is_pkg: bool, path: Path):
    """(line, absolute module name) of every import in the file."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    here = module.split(".") if is_pkg else module.split(".")[:-1]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield node.lineno, a.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[:len(here) - node.level + 1]
                name = ".".join(base + ([node.module] if node.module else []))
            else:
                name = node.module
            if node.module is None or node.level and not node.module:
                for a in node.names:           # from . import x: x may be a module
                    yield node.lineno, f"{name}.{a.name}"
            else:
                yield node.lineno, name


def _violations():
    out = []
    for module, is_pkg, path in modules():
        room = room_of(module)
        for line, name in imports(module, is_pkg, path):
            top = name.split(".")[0]
            where = f"{path.relative_to(SRC)}:{line} imports {name}"
            if top == "navplan":
                if name == "navplan":
                    continue                   # from navplan import __version__
                target = room_of(name)
                if target == room:
                    continue
                if path.name == "__main__.py" and target in ENTRY_POINT_MAY:
                    continue
                if target not in ALLOWED[room]:
                    out.append(f"{where}: the {room} room may not import the {target} room")
            elif top in FOREIGN and room not in FOREIGN[top]:
                out.append(f"{where}: {top} belongs to the {'/'.join(sorted(FOREIGN[top]))} "
                           f"room, not {room}")
    return out


def test_every_import_runs_the_allowed_way():
    assert _violations() == []


def test_the_rule_sees_the_rooms_and_catches_a_wrong_way(tmp_path):
    rooms = {room_of(m) for m, _, _ in modules()}
    assert rooms == set(ALLOWED)               # every room exists and no module is unplaced
    assert room_of("navplan.apps.http.webui") == "http"
    assert room_of("navplan.apps.instructions") == "apps"
    assert room_of("navplan.domain") == "base" and room_of("navplan.api") == "pipeline"
    assert "ros" not in ALLOWED["http"] and "http" not in ALLOWED["ros"]
    assert not any(ALLOWED[s] & {"apps", "cli", "http", "ros", "draw"}
                   for s in ("base", "maps", "data", "model", "decode", "pipeline"))
    # the parser reads relative imports as the package does
    f = tmp_path / "m.py"
    f.write_text("from ..http import webui\nfrom ...maps.graph import Map\nimport rclpy\n")
    got = [name for _, name in imports("navplan.apps.ros.node", False, f)]
    assert got == ["navplan.apps.http", "navplan.maps.graph", "rclpy"]
    assert [room_of(n) for n in got[:2]] == ["http", "maps"]


# ------------------------------------------------------------------ each word defined once

def _literals(tree):
    """(line, the strings of a tuple/list/set literal or the keys of a dict literal, the dict)."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.Tuple, ast.List, ast.Set)):
            elts = node.elts
        elif isinstance(node, ast.Dict):
            elts = [k for k in node.keys if k is not None]
        else:
            continue
        yield node.lineno, {e.value for e in elts if isinstance(e, ast.Constant)}, node


def test_each_list_of_domain_words_is_spelled_out_in_one_file():
    from navplan.config import DECODERS
    from navplan.domain import BEHAVIOR_MEANINGS, BEHAVIORS, HEADINGS, KINDS
    owner = {"room kinds": "navplan/domain.py", "behaviors": "navplan/domain.py",
             "headings": "navplan/domain.py", "heading vectors": "navplan/domain.py",
             "decoders": "navplan/config.py"}
    found = []
    for _, _, path in modules():
        rel = path.relative_to(SRC).as_posix()
        for line, words, node in _literals(ast.parse(path.read_text(encoding="utf-8"))):
            what = None
            if len(words & set(KINDS)) >= 3:
                what = "room kinds"
            elif len(words & set(BEHAVIORS)) >= 3:
                what = "behaviors"
            elif len(words & set(HEADINGS)) >= 3:
                what = "headings"
            elif len(words & set(DECODERS)) >= 3 and not isinstance(node, ast.Dict):
                what = "decoders"      # a table keyed by decoder (reproduce's titles) reads them
            elif (isinstance(node, ast.Dict) and words == {0, 1, 2, 3}
                  and all(isinstance(v, ast.Tuple) and len(v.elts) == 2 for v in node.values)):
                what = "heading vectors"
            if what and rel != owner[what]:
                found.append(f"{rel}:{line} spells out the {what} ({owner[what]} owns them)")
    assert found == []
    # the page's script reads what the behaviors mean from the server (GET /behaviors)
    script = (PACKAGE / "apps" / "http" / "web" / "app.js").read_text(encoding="utf-8")
    assert not [m for m in BEHAVIOR_MEANINGS.values() if m in script]
