"""The house rules of docs/architecture.md, checked on the source: which room of the package may
import which (the stages run one way: maps -> data -> model -> decode; the apps sit on top and
never import one another, except the CLI, which starts them), the pipeline room's own order, no
import cycles, where the heavy optional libraries may be imported, and a comment saying why
beside every import inside a function. Every import counts, at module top or inside a
function."""
from __future__ import annotations

import ast
import io
import tokenize
from pathlib import Path

SRC = Path(__file__).resolve().parent.parent / "src"
PACKAGE = SRC / "navplan"

# The package's root holds at most this many modules (__init__.py and api.py, the public
# entry, among them): every other module lives in the folder of its layer, so the folder list
# shows the pipeline.
ROOT_MODULES = 8

# The rooms of the pipeline, bottom up: core/ (the words, errors, paths and the few settings
# every layer reads), the stages (maps -> data -> model -> decode, routes beside decode),
# translate/ (what a translation is), api.py (the Navigator), experiments/ (models made and
# measured). "pipeline" is the three on top, which PIPELINE_FLOORS orders module by module.
STAGES = {"core", "maps", "data", "model", "decode", "routes"}
PIPELINE = {"translate", "api", "experiments"}

# room -> the rooms it may import (its own always)
ALLOWED = {
    "core": set(),
    "maps": {"core"},
    "data": {"core", "maps"},
    "model": {"core", "maps", "data"},
    "decode": {"core", "maps", "data", "model", "routes"},
    # the route reader and the search over a map's walks: words and maps, no model
    "routes": {"core", "maps", "data"},
    # a request checked, a checkpoint read, an answer's shape, its alternatives, ...
    "translate": STAGES,
    # navplan/api.py (the Navigator) and navplan/__init__.py
    "api": STAGES | {"translate"},
    # train, evaluate, metrics, reproduce, report, bench, analysis, the floors dev set
    "experiments": STAGES | {"translate", "api"},
    # navplan/apps/*.py: what every interface shares (the instruction-file format)
    "apps": {"core", "maps", "data"} | PIPELINE,
    "draw": {"core", "maps", "data", "apps"} | PIPELINE,
    "http": STAGES | PIPELINE | {"apps", "draw"},
    "ros": STAGES | PIPELINE | {"apps", "draw"},
    "mcp": {"core", "maps", "data", "apps"} | PIPELINE,
    # the `navplan` command starts every interface: `navplan serve`, `navplan ros`, `navplan show`
    "cli": STAGES | PIPELINE | {"apps", "draw", "http", "ros", "mcp"},
}
# a package's `python -m` entry point may start the CLI (python -m navplan.apps.ros)
ENTRY_POINT_MAY = {"cli"}

# The pipeline's floors, bottom up (docs/architecture.md lists the same): a module of
# translate/, api.py or experiments/ imports only modules on the floors below its own, never
# one beside or above it. A name is a module's path under navplan/ or a package's
# (experiments.floors: the floors dev set's modules).
PIPELINE_FLOORS = [
    # what an answer reads: what confidence means, a request checked, the shape of an answer,
    # a plan in words, a checkpoint read (the model and its decode settings)
    {"translate.calibration", "translate.request", "translate.answer", "translate.describe",
     "translate.checkpoint"},
    # how sure an answer is (its alternatives); answers across the storeys of a building
    {"translate.alternatives", "translate.across_storeys"},
    {"api"},                          # a model used: the Navigator, what every app calls
    # what the experiments read: scores, the report of a reproduction (table.md, its
    # figures), attention statistics
    {"experiments.metrics", "experiments.report", "experiments.analysis"},
    # a model's plans for examples and their scores (and the cache of those a commit made)
    {"experiments.evaluate", "experiments.floors"},
    {"experiments.train"},            # a model made
    # the experiments: they train, evaluate and report
    {"experiments.bench", "experiments.reproduce"},
]

# heavy optional libraries -> the rooms that may import them
FOREIGN = {
    # the pictures; the reports' figures (reproduce) and the calibration's
    "matplotlib": {"draw", "translate", "experiments"},
    "fastapi": {"http"}, "fastapi_offline": {"http"},
    # the service's and the MCP tools' models; in the apps room only the request schema's
    # pydantic form (PYDANTIC_IN_APPS), which the ROS node never imports
    "pydantic": {"http", "mcp", "apps"},
    "mcp": {"mcp"},                             # the MCP SDK: the agents' server only
    "starlette": {"http"}, "uvicorn": {"http", "cli"},
    **{m: {"ros", "cli"} for m in ("rclpy", "rcl_interfaces", "std_msgs", "geometry_msgs",
                                   "nav_msgs", "visualization_msgs")},
}


PYDANTIC_IN_APPS = {"navplan.apps.request_models"}


def room_of(module: str) -> str:
    parts = module.split(".")
    if len(parts) == 1 or parts[1] == "api" or not (
            (PACKAGE / parts[1]).is_dir() or (PACKAGE / f"{parts[1]}.py").is_file()):
        return "api"            # navplan/__init__.py and its names (__version__), navplan/api.py
    if parts[1] == "apps":
        if len(parts) >= 4 or (len(parts) == 3 and (PACKAGE / "apps" / parts[2]).is_dir()):
            return parts[2]                    # cli, http, ros, draw
        return "apps"
    return parts[1]        # the layer's folder (a module left at the root is in no room)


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


def _pydantic_violations():
    """pydantic in the apps room outside PYDANTIC_IN_APPS, and a module the ROS node imports,
    however far down, that imports pydantic."""
    out, importers = [], set()
    for module, is_pkg, path in modules():
        for line, name in imports(module, is_pkg, path):
            if name.split(".")[0] != "pydantic":
                continue
            importers.add(module)
            if room_of(module) == "apps" and module not in PYDANTIC_IN_APPS:
                out.append(f"{path.relative_to(SRC)}:{line} imports {name}: in the apps room "
                           f"only {', '.join(PYDANTIC_IN_APPS)} may")
    graph = import_graph()
    for module in sorted(m for m in graph if room_of(m) == "ros"):
        seen, todo = set(), [module]
        while todo:
            for t in graph.get(todo.pop(), ()):
                if t not in seen:
                    seen.add(t)
                    todo.append(t)
        out += [f"{module} imports {m}, which imports pydantic" for m in sorted(seen & importers)]
    return out


def test_pydantic_stays_out_of_the_ros_node_and_the_plain_request_schema():
    assert _pydantic_violations() == []


def test_the_rule_sees_the_rooms_and_catches_a_wrong_way(tmp_path):
    rooms = {room_of(m) for m, _, _ in modules()}
    assert rooms == set(ALLOWED)               # every room exists and no module is unplaced
    assert room_of("navplan.apps.http.webui") == "http"
    assert room_of("navplan.apps.instructions") == "apps"
    assert room_of("navplan.core.domain") == "core" and room_of("navplan.api") == "api"
    assert room_of("navplan.experiments.floors.devset") == "experiments"
    assert room_of("navplan.__version__") == "api"
    assert "ros" not in ALLOWED["http"] and "http" not in ALLOWED["ros"]
    assert not any(ALLOWED[s] & {"apps", "cli", "http", "ros", "draw"}
                   for s in ("core", "maps", "data", "model", "decode", "translate", "api",
                             "experiments"))
    assert not ALLOWED["translate"] & {"api", "experiments"} and "experiments" not in ALLOWED["api"]
    # the parser reads relative imports as the package does
    f = tmp_path / "m.py"
    f.write_text("from ..http import webui\nfrom ...maps.graph import Map\nimport rclpy\n")
    got = [name for _, name in imports("navplan.apps.ros.node", False, f)]
    assert got == ["navplan.apps.http", "navplan.maps.graph", "rclpy"]
    assert [room_of(n) for n in got[:2]] == ["http", "maps"]


def test_the_package_root_holds_few_modules_and_every_folder_is_a_room():
    """At most ROOT_MODULES modules at src/navplan/ (the rest in their layers' folders), and
    every package folder there is a room of ALLOWED (apps/: its rooms)."""
    root = sorted(p.name for p in PACKAGE.glob("*.py"))
    assert len(root) <= ROOT_MODULES, (f"{len(root)} modules at src/navplan/ ({', '.join(root)}):"
                                       f" at most {ROOT_MODULES}; move one into its layer")
    folders = {p.parent.name for p in PACKAGE.glob("*/__init__.py")}
    assert folders - {"apps"} <= set(ALLOWED), sorted(folders - set(ALLOWED))


# ------------------------------------------------------------------ the pipeline's order

PIPELINE_PACKAGES = {"navplan", "navplan.translate", "navplan.experiments"}   # on no floor


def floor_name(module: str) -> str | None:
    """The name PIPELINE_FLOORS gives a pipeline module (navplan.experiments.floors.devset:
    the floors package's, experiments.floors), None for a module it does not name."""
    rest = module.removeprefix("navplan.")
    return next((n for f in PIPELINE_FLOORS for n in f if rest == n or rest.startswith(n + ".")),
                None)


def pipeline_floor(module: str) -> int | None:
    """The floor of a pipeline module, None for one on no floor."""
    name = floor_name(module)
    return next((i for i, f in enumerate(PIPELINE_FLOORS) if name in f), None)


def _pipeline_violations():
    out = []
    for module, is_pkg, path in modules():
        if room_of(module) not in PIPELINE or module in PIPELINE_PACKAGES:
            continue
        here = pipeline_floor(module)
        if here is None:
            out.append(f"{path.relative_to(SRC)} is on no floor of PIPELINE_FLOORS")
            continue
        for line, name in imports(module, is_pkg, path):
            target = resolve(name)
            if (target is None or target in PIPELINE_PACKAGES or room_of(target) not in PIPELINE
                    or floor_name(target) == floor_name(module)):   # floors/ inside itself
                continue
            there = pipeline_floor(target)
            if there is not None and there >= here:
                out.append(f"{path.relative_to(SRC)}:{line} imports {target}: floor {there + 1} "
                           f"of the pipeline, and {module} stands on floor {here + 1}")
    return out


def test_the_pipeline_runs_one_way():
    assert _pipeline_violations() == []
    floor = {name.split(".")[-1]: i for i, f in enumerate(PIPELINE_FLOORS) for name in f}
    assert floor["train"] < floor["reproduce"] and floor["evaluate"] < floor["reproduce"]
    assert floor["report"] < floor["reproduce"]
    assert max(floor[m] for m in ("request", "answer", "alternatives")) < floor["api"]
    assert floor["api"] < min(floor[m] for m in ("metrics", "evaluate", "train", "bench"))
    assert sum(len(f) for f in PIPELINE_FLOORS) == len(floor)   # a name on one floor only
    # every name is a module or a package of translate/ or experiments/, or api.py
    for name in set().union(*PIPELINE_FLOORS):
        path = PACKAGE.joinpath(*name.split("."))
        assert path.with_suffix(".py").is_file() or (path / "__init__.py").is_file(), name


def test_the_architecture_page_lists_the_pipeline_floors_the_test_holds():
    """docs/architecture.md's table of the pipeline's floors is PIPELINE_FLOORS, floor by floor."""
    page = (SRC.parent / "docs" / "architecture.md").read_text(encoding="utf-8")
    section = page.split("### The pipeline's floors", 1)[1].split("\n\n", 3)[2]
    floors = {}
    for row in section.splitlines()[2:]:                 # after the head and the rule
        number, names = row.split("|")[1:3]
        floors[int(number)] = {n.strip(" `").removesuffix(".py").removesuffix("/")
                               .replace("/", ".") for n in names.split(",")}
    assert floors == {i + 1: f for i, f in enumerate(PIPELINE_FLOORS)}


# ------------------------------------------------------------------ no cycles

def resolve(name: str) -> str | None:
    """The navplan module an imported name is, or holds it (``navplan.maps.graph.Map`` ->
    ``navplan.maps.graph``); None outside navplan."""
    known = {m for m, _, _ in modules()}
    parts = name.split(".")
    while parts and ".".join(parts) not in known:
        parts.pop()
    return ".".join(parts) or None


def import_graph() -> dict[str, set[str]]:
    """navplan module -> the navplan modules it imports (at the top or inside a function)."""
    graph = {}
    for module, is_pkg, path in modules():
        graph[module] = {t for _, name in imports(module, is_pkg, path)
                         if (t := resolve(name)) is not None and t != module}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected parts of more than one module (Tarjan), each sorted: modules
    that import one another, however long the way round."""
    index, low, on_stack, stack, found = {}, {}, set(), [], []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            part = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                part.append(w)
                if w == v:
                    break
            if len(part) > 1:
                found.append(sorted(part))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_no_modules_import_one_another():
    """No cycle anywhere: none inside a room (between rooms the rule above allows none)."""
    assert cycles(import_graph()) == []
    # the finder sees a way round of any length, and nothing in a line
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": {"c"}}) == []


# ------------------------------------------------------------------ imports inside functions

# Files whose imports inside functions still lack the comment saying why; each is named until
# its turn comes (after the merge that touches them). The list may only shrink: a file
# named here that has no such import any more fails the test, so that its name goes too.
IMPORTS_TO_COMMENT = {
    "navplan/apps/cli/__init__.py", "navplan/apps/cli/cmd_bench.py",
    "navplan/apps/cli/cmd_evaluate.py", "navplan/apps/cli/cmd_reproduce.py",
    "navplan/apps/cli/cmd_train.py",
    "navplan/apps/cli/common.py", "navplan/decode/__init__.py", "navplan/decode/dispatch.py",
}


def uncommented_imports(source: str) -> list[int]:
    """The lines of the imports inside functions that no comment explains. A comment explains
    the import it stands on or right above, and the imports that follow that one, one
    statement after another (a run of imports under one comment)."""
    tree = ast.parse(source)
    commented = {tok.start[0] for tok in tokenize.generate_tokens(io.StringIO(source).readline)
                 if tok.type == tokenize.COMMENT}
    lines = source.splitlines()

    def own_comment(stmt) -> bool:
        above = stmt.lineno - 1
        return (any(n in commented for n in range(stmt.lineno, stmt.end_lineno + 1))
                or above >= 1 and lines[above - 1].lstrip().startswith("#"))

    found = set()
    for fn in ast.walk(tree):
        if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        for node in ast.walk(fn):
            for field in ("body", "orelse", "finalbody", "handlers"):
                block = getattr(node, field, None)
                if not isinstance(block, list):
                    continue
                explained = False    # the import before this one, if it is one, is explained
                for stmt in block:
                    if not isinstance(stmt, (ast.Import, ast.ImportFrom)):
                        explained = False
                        continue
                    explained = own_comment(stmt) or explained
                    if not explained:
                        found.add(stmt.lineno)
    return sorted(found)


def test_every_import_inside_a_function_says_why():
    missing, done = [], []
    for _, _, path in modules():
        rel = path.relative_to(SRC).as_posix()
        lines = uncommented_imports(path.read_text(encoding="utf-8"))
        if rel in IMPORTS_TO_COMMENT:
            if not lines:
                done.append(rel)
        else:
            missing += [f"{rel}:{n}" for n in lines]
    assert missing == [], "an import inside a function says why it is not at the top"
    assert done == [], "these files are done: take them off IMPORTS_TO_COMMENT"


def test_the_comment_rule_reads_runs_of_imports():
    source = (
        "def f():\n"
        "    import a  # a reason\n"
        "    import b\n"
        "    x = 1\n"
        "    import c\n"
        "    # a reason for d and e\n"
        "    import d\n"
        "    import e\n"
        "    if x:\n"
        "        import g\n"
        "import top\n")
    assert uncommented_imports(source) == [5, 10]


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
    from navplan.core.config import DECODERS
    from navplan.core.domain import BEHAVIOR_MEANINGS, BEHAVIORS, HEADINGS, KINDS
    owner = {"room kinds": "navplan/core/domain.py", "behaviors": "navplan/core/domain.py",
             "headings": "navplan/core/domain.py", "heading vectors": "navplan/core/domain.py",
             "decoders": "navplan/core/config.py"}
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


# ------------------------------------------------------------------ the map model

def test_the_architecture_page_names_each_type_of_the_map_model_where_it_lives():
    """docs/architecture.md's table of the map model: each type is a class of the module the
    table names, and the four are the ones the front door reads and makes."""
    page = (SRC.parent / "docs" / "architecture.md").read_text(encoding="utf-8")
    section = page.split("## The map model", 1)[1].split("\n## ", 1)[0]
    rows = [r.split("|")[1:3] for r in section.splitlines() if r.startswith("| `")]
    named = {t.strip(" `"): m.strip(" `") for t, m in rows}
    assert set(named) == {"Map", "MapDoc", "LayoutDoc", "Layout"}
    for cls, module in named.items():
        tree = ast.parse((PACKAGE / module).read_text(encoding="utf-8"))
        assert cls in {n.name for n in tree.body if isinstance(n, ast.ClassDef)}, (cls, module)


# ------------------------------------------------------------------ every module stays readable

MODULE_LINES = 600      # one concept a module: a file a newcomer reads in one sitting
FUNCTION_LINES = 80     # a longer function is split into named steps


def too_long(path: Path) -> list[str]:
    """The module ``path`` if it is over MODULE_LINES lines, and each of its functions (nested
    ones included: a function's lines count those of the functions inside it) over
    FUNCTION_LINES."""
    source = path.read_text(encoding="utf-8")
    rel = path.relative_to(SRC).as_posix() if path.is_relative_to(SRC) else path.name
    long = []
    if len(source.splitlines()) > MODULE_LINES:
        long.append(f"{rel}: {len(source.splitlines())} lines")
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            n = node.end_lineno - node.lineno + 1
            if n > FUNCTION_LINES:
                long.append(f"{rel}:{node.lineno} {node.name}: {n} lines")
    return long


def test_every_module_and_function_of_the_package_stays_short():
    """No module of src/navplan over MODULE_LINES lines, no function there over
    FUNCTION_LINES; the message names each one that is, with its length."""
    long = []
    for path in sorted(PACKAGE.rglob("*.py")):
        long += too_long(path)
    assert long == [], ("over the length rule (MODULE_LINES, FUNCTION_LINES): split them into "
                        "named steps: " + "; ".join(long))


def test_the_length_rule_sees_long_modules_and_nested_functions(tmp_path):
    body = "".join(f"        x{i} = {i}\n" for i in range(FUNCTION_LINES))
    f = tmp_path / "m.py"
    f.write_text("def outer():\n    def inner():\n" + body + "\n" * MODULE_LINES)
    assert [x.split(" ", 1)[1] for x in too_long(f)] == [
        f"{MODULE_LINES + FUNCTION_LINES + 2} lines", "outer: 82 lines", "inner: 81 lines"]
