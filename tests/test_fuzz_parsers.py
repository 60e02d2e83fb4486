"""Fuzz every parser with random and mutated lines: each either succeeds or raises NavplanError
with a location (line not None). Any other exception type is a bug: the CLI would show a
traceback for bad input."""
import os
import tempfile
from pathlib import Path
from unittest import mock

from conftest import alias_bomb
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from navplan.core.domain import BEHAVIORS
from navplan.core.errors import NavplanError
from navplan.data.dataset import load_dataset, load_split, parse_answer, parse_mapname
from navplan.experiments.metrics import plan_behaviors
from navplan.maps.graph import parse_graph_line

FUZZ = settings(max_examples=120, deadline=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])

VALID = {
    "graph": "O-3 ool C-2 ( window bike ) ; C-2 door cf C-3 ; C-3 ior R-0 ;",
    "answer": "O-3 ool C-2 cf C-3 ior R-0",
    "behaviors": "ool cf cf ior",
    "mapname": "map83_O-3_R-0_huge.png",
    "instruction": "Go out of office-3, turn left; Room-0 is on the right.",
}
# Tokens the parsers care about, plus junk: mutations built from these reach the error branches.
PIECES = list(BEHAVIORS) + ["O-3", "C-2", "R-0", "(", ")", ";", "_", "map83", ".png", "", " ",
                            "\t", "\r", "\x0b", "\x1c", "\u00a0", "\u2028", "é", "0", "-"]
# No surrogates: they cannot be written to a UTF-8 file (that is the test's limit, not navplan's).
text = st.text(st.characters(blacklist_categories=("Cs",)), max_size=40)
piece = st.sampled_from(PIECES) | text


@st.composite
def mutated(draw, base):
    """``base`` split into tokens, then a few deletions, insertions, duplicates and swaps."""
    toks = base.split(" ")
    for _ in range(draw(st.integers(0, 4))):
        op = draw(st.sampled_from(["del", "ins", "dup", "swap", "chars"]))
        i = draw(st.integers(0, max(len(toks) - 1, 0)))
        if op == "del" and toks:
            del toks[i]
        elif op == "ins":
            toks.insert(i, draw(piece))
        elif op == "dup" and toks:
            toks.insert(i, toks[i])
        elif op == "swap" and len(toks) > 1:
            j = draw(st.integers(0, len(toks) - 1))
            toks[i], toks[j] = toks[j], toks[i]
        elif op == "chars" and toks:
            toks[i] = toks[i] + draw(piece)
    return " ".join(toks)


def line_for(kind):
    return mutated(VALID[kind]) | text | st.lists(piece, max_size=12).map(" ".join)


def assert_located(fn, *args, **kw):
    try:
        return fn(*args, **kw)
    except NavplanError as e:
        assert e.line is not None, f"{fn.__name__}: error without a line: {e}"
        return None


@FUZZ
@given(line_for("graph"))
def test_parse_graph_line(line):
    m = assert_located(parse_graph_line, line, file="g.graph", lineno=3)
    if m is not None:
        assert m.triplets and all(t.behavior in BEHAVIORS for t in m.triplets)
        # what we parsed we can write and read back
        assert parse_graph_line(m.to_line()).triplets == m.triplets


@FUZZ
@given(line_for("answer"))
def test_parse_answer(line):
    plan = assert_located(parse_answer, line, file="a.answer", lineno=3)
    if plan is not None:
        assert len(plan) % 2 == 1 and all(b in BEHAVIORS for b in plan[1::2])


@FUZZ
@given(line_for("mapname"))
def test_parse_mapname(line):
    r = assert_located(parse_mapname, line, file="m.mapname", lineno=3)
    if r is not None:
        assert len(r) == 3 and all(r)


@FUZZ
@given(line_for("answer") | line_for("behaviors"))
def test_plan_behaviors(line):
    r = assert_located(plan_behaviors, line, file="p.txt", line=3)
    if r is not None:
        bs, nodes = r
        assert all(b in BEHAVIORS for b in bs)
        assert nodes is None or len(nodes) == len(bs) + 1


ROWS = [("Go out, turn left.", "O-3 ool C-2 cf C-3 ior R-0", "map1_O-3_R-0_huge.png"),
        ("Leave office-3 and go straight.", "O-3 ool C-2 ior R-0", "map1_O-3_R-0_huge.png"),
        ("Exit and enter the room across.", "R-1 oio O-4", "map2_R-1_O-4_huge.png")]
GRAPHS = {"map1": "O-3 ool C-2 ; C-2 cf C-3 ; C-3 ior R-0 ; C-2 ior R-0", "map2": "R-1 oio O-4"}
COLUMNS = {"instruction": 0, "answer": 1, "mapname": 2}


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(ext=st.sampled_from(["instruction", "answer", "mapname", "graph"]),
       row=st.integers(0, len(ROWS) - 1), data=st.data(),
       edit=st.sampled_from(["replace", "replace", "replace", "delete", "insert"]))
def test_load_split_and_dataset_on_mutated_files(ext, row, data, edit):
    new = data.draw(line_for(ext))
    with tempfile.TemporaryDirectory() as d:
        root = Path(d, "data")
        root.mkdir()
        files = {}
        for e, col in COLUMNS.items():
            files[e] = [r[col] for r in ROWS]
        files["graph"] = [GRAPHS[r[2].split("_")[0]] for r in ROWS]
        lines = files[ext]
        if edit == "replace":
            lines[row] = new
        elif edit == "delete":
            del lines[row]
        else:
            lines.insert(row, new)
        for e, ls in files.items():
            Path(root, f"train.{e}").write_text("".join(l + "\n" for l in ls), encoding="utf-8")
        r = assert_located(load_split, root, "train")
        with mock.patch.dict(os.environ, {"NAVPLAN_CACHE": str(Path(d, "cache"))}):
            ds = assert_located(load_dataset, root)
        if r is not None and ds is not None:
            assert len(ds.examples["train"]) == len(r[0])


# ------------------------------------------------------------------------- map files

def _floor_texts() -> dict[str, str]:
    from navplan.maps.mapfile import dump_doc, load_doc
    floor = Path(__file__).resolve().parent.parent / "src" / "navplan" / "examples" / "floor.json"
    doc = load_doc(floor)
    return {"yaml": dump_doc(doc, "yaml"), "json": floor.read_text(encoding="utf-8")}


FLOOR_TEXTS = _floor_texts()
MAP_BUDGET_S = 5.0       # a check of the 21-room floor takes ~0.05 s; a hang is minutes
# What a hostile or careless map file holds: aliases (a bomb, a loop, a merge), values Python
# cannot make, tags, flow and block junk, deep nesting.
HOSTILE = [
    "x: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]",
    "y: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]",
    "z: [*b, *b, *b, *b, *b, *b, *b, *b, *b]",
    "loop: &l [1, *l]", "m: &m {k: 1}", "<<: *m", "<<: [*m, *m]", "q: *nowhere",
    "n: " + "7" * 5000, "d: 2001-02-30", "t: !!python/object:os.system ls", "f: !!float x",
    "b: !!binary ###", "k: {? [a, b] : c}", "[" * 200, "- - - -", "\t- x", "? x", "&a", "*a",
    "'unterminated", "%YAML 9.9", "---", "...", "{{{{", "name: [O-1]", "rooms: *a",
    alias_bomb(key="bomb").rstrip(), alias_bomb(levels=5, key="notes").rstrip(),
]


@st.composite
def mutated_map(draw):
    fmt = draw(st.sampled_from(["yaml", "json"]))
    lines = FLOOR_TEXTS[fmt].splitlines()
    for _ in range(draw(st.integers(1, 5))):
        i = draw(st.integers(0, len(lines)))
        op = draw(st.sampled_from(["hostile", "hostile", "delete", "dup", "chars", "indent"]))
        if op == "hostile":
            lines.insert(i, draw(st.sampled_from(HOSTILE)))
        elif op == "delete" and i < len(lines):
            del lines[i]
        elif op == "dup" and i < len(lines):
            lines.insert(i, lines[i])
        elif op == "chars" and i < len(lines):
            j = draw(st.integers(0, len(lines[i])))
            lines[i] = lines[i][:j] + draw(piece) + lines[i][j:]
        elif op == "indent" and i < len(lines):
            lines[i] = draw(st.sampled_from(["  ", "    ", ""])) + lines[i].lstrip()
    return fmt, "\n".join(lines) + "\n"


@FUZZ
@given(mutated_map())
@example(("yaml", alias_bomb(key="bomb") + FLOOR_TEXTS["yaml"]))
@example(("yaml", FLOOR_TEXTS["yaml"] + "junctions: &j [*j]\n"))
def test_map_files_mutated_with_hostile_yaml(case):
    """A mutated map file is checked (problems with a file) or refused with a NavplanError,
    within a budget: never another exception, never a hang (the billion laughs took > 300 s)."""
    import time

    from navplan.maps.mapfile import check_text, load_doc
    fmt, text = case
    t0 = time.monotonic()
    doc, problems = check_text(text, f"floor.{fmt}")
    assert all(p.file == f"floor.{fmt}" for p in problems)
    with tempfile.TemporaryDirectory() as d:
        p = Path(d, f"floor.{fmt}")
        p.write_text(text, encoding="utf-8")
        try:
            load_doc(p)
        except NavplanError as e:
            assert e.file == str(p) and str(e)
    assert time.monotonic() - t0 < MAP_BUDGET_S
