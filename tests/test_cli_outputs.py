"""Output paths and inputs are checked before a command's long work:
a bad --out, --json or --compare is one line and exit 2 within seconds, never a traceback after
minutes of training or decoding, and nothing is overwritten or started afresh silently."""
from __future__ import annotations

import time

import pytest

from conftest import EXAMPLES, tiny_checkpoint
from test_cli_hardening import assert_own_error, run_cli

FLOOR = str(EXAMPLES / "floor.json")


@pytest.fixture()
def places(tmp_path):
    a_file = tmp_path / "a-file"
    a_file.write_text("not a directory\n")
    empty = tmp_path / "no-data"          # a dataset that is not there: the work would fail
    empty.mkdir()                          # later with "no dataset", so a path error must win
    return {"file": str(a_file), "proc": "/proc/navplan-run", "under-file": str(a_file / "x"),
            "data": str(empty), "tmp": tmp_path}


def bad_output_commands(p):
    """(argv, what the error names) for every command that writes somewhere."""
    ck = str(tiny_checkpoint(p["tmp"] / "m.pt"))
    data = ["--data", p["data"]]
    return [
        (["train", "--out", p["file"], *data], "exists and is not a directory"),
        (["train", "--out", p["proc"], *data], "cannot write there"),
        (["evaluate", "--model", ck, "--split", "dev", "--out", p["proc"], *data],
         "cannot write there"),
        (["evaluate", "--model", ck, "--split", "dev", "--out", p["file"], *data],
         "exists and is not a directory"),
        (["bench", "translate", "--json", "/proc/x.json", *data], "cannot write into /proc"),
        (["bench", "train", "--json", p["under-file"], *data], "cannot write into"),
        (["bench", "translate", "--json", str(p["tmp"]), *data], "is a directory"),
        (["reproduce", "--out", p["proc"], "--runs", str(p["tmp"] / "r"), *data],
         "cannot write there"),
        (["reproduce", "--runs", p["file"], "--out", str(p["tmp"] / "o"), *data],
         "exists and is not a directory"),
        (["reproduce", "--compare", "/nope.json", "--runs", str(p["tmp"] / "r"), *data],
         "--compare: file not found"),
        (["reproduce", "--compare", p["file"], "--runs", str(p["tmp"] / "r"), *data],
         "not a results.json"),
        (["show", "--map", FLOOR, "--start", "O-0", "--model", ck, "--out", p["proc"], "go"],
         "cannot write there"),
        (["demo", "--model", ck, "--out", p["file"]], "exists and is not a directory"),
        (["map", "convert", FLOOR, "/proc/x.yaml"], "cannot write into /proc"),
        (["map", "export", "map1", "/proc/x.yaml", *data], "cannot write into /proc"),
    ]


def test_every_bad_output_path_is_one_line_before_any_work(places):
    for argv, msg in bad_output_commands(places):
        t = time.monotonic()
        code, err = run_cli(argv)
        assert_own_error(code, err)
        assert msg in err and err.count("\n") == 1, (argv, err)
        assert "no dataset found" not in err, argv      # refused before the data was read
        assert time.monotonic() - t < 30, argv


def test_resume_of_a_missing_run_is_refused_naming_it(places):
    typo = places["tmp"] / "runs" / "multihed-s1"
    code, err = run_cli(["train", "--resume", "--out", str(typo), "--data", places["data"]])
    assert_own_error(code, err)
    assert str(typo) in err and "does not exist" in err and "no run to continue" in err
    assert not typo.exists()                                  # nothing was created
    typo.mkdir(parents=True)
    code, err = run_cli(["train", "--resume", "--out", str(typo), "--data", places["data"]])
    assert_own_error(code, err)
    assert "holds no last.pt" in err


def test_map_convert_never_overwrites_without_force(tmp_path):
    src = tmp_path / "floor.yaml"
    assert run_cli(["map", "convert", FLOOR, str(src)])[0] == 0
    src.write_text("# my notes\n" + src.read_text())
    before = src.read_text()
    code, err = run_cli(["map", "convert", FLOOR, str(src)])          # an existing output
    assert_own_error(code, err)
    assert "exists: give --force" in err and src.read_text() == before
    code, err = run_cli(["map", "convert", str(src), str(src)])       # onto itself
    assert_own_error(code, err)
    assert "the output is the input file" in err and src.read_text() == before
    code, err = run_cli(["map", "convert", str(src), str(tmp_path / "." / "floor.yaml")])
    assert_own_error(code, err)                                       # the same file, spelt otherwise
    assert run_cli(["map", "convert", FLOOR, str(src), "--force"])[0] == 0
    assert "# my notes" not in src.read_text()


@pytest.mark.parametrize("text,lines", [
    ("O-0 ool C-0 ; C-0 iol O-1\nO-0 oor C-0\n", "2"),
    ("O-0 ool C-0 ; C-0 iol O-1\n\n\nO-2 oor C-0\nO-3 oor C-0\n", "4, 5"),
])
def test_graph_file_with_more_than_one_map_is_an_error_naming_the_lines(tmp_path, text, lines):
    f = tmp_path / "two.graph"
    f.write_text(text)
    code, err = run_cli(["map", "check", str(f)])
    assert code == 1
    code, err = run_cli(["translate", "--map", str(f), "--start", "O-0", "go"])
    assert_own_error(code, err)
    assert f"line(s) {lines} hold more" in err and f"{f}:{lines.split(',')[0]}:" in err
    f.write_text(text.splitlines()[0] + "\n\n")                # one map, trailing blank lines
    from navplan.maps.mapfile import load_map
    assert load_map(f).triplets


# ----------------------------------------------------------------- flags

def test_version(capsys):
    from navplan import __version__
    from navplan.apps.cli import main
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0 and capsys.readouterr().out.strip() == f"navplan {__version__}"


@pytest.mark.parametrize("argv,msg", [
    (["serve", "--max-body", "10"], "--max-body: 10 is out of range: a body limit must be at "
                                    "least 1024 bytes"),
    (["translate", "--map", FLOOR, "--start", "O-0", "--attention", "go"], "give --json too"),
    # refused before the model is read: the missing checkpoint is never reached
    (["translate", "--map", FLOOR, "--start", "O-0", "--model", "/nope.pt", " \t "],
     "the instruction is empty"),
    (["show", "--map", FLOOR, "--start", "O-0", "--model", "/nope.pt", "--out", "/tmp", ""],
     "the instruction is empty"),
    (["translate", "--map", FLOOR, "--start", "O-0", "--model", "/tmp", "go"],
     "/tmp: is a directory, not a model checkpoint"),
])
def test_flags_refused_with_the_reason(argv, msg):
    code, err = run_cli(argv)
    assert_own_error(code, err)
    assert msg in err


def test_file_line_with_a_start_and_no_instruction_says_empty(tmp_path):
    from test_cli_hardening import translate
    f = tmp_path / "ins.txt"
    f.write_text("O-0\t\nO-3\t   \n")
    ck = str(tiny_checkpoint(tmp_path / "m.pt"))
    code, out, err = translate(["--model", ck, "--map", FLOOR, "--file", str(f)])
    assert code == 2
    assert f"{f}:1: empty instruction" in err and f"{f}:2: empty instruction" in err
    assert "no start node" not in err


# ----------------------------------------------------------------- unseen names

def test_map_check_sums_up_unseen_names_in_one_line_by_default(tmp_path, capsys):
    from navplan.apps.cli import main
    rooms = {f"O-{k}": "office" for k in range(40, 100)}
    slots = [{"left": f"O-{k}", "right": f"O-{k + 1}"} for k in range(40, 100, 2)]
    import json
    f = tmp_path / "big.json"
    f.write_text(json.dumps({"rooms": rooms, "corridors": {"C-30": {"direction": "E",
                                                                       "slots": slots}}}))
    assert main(["map", "check", str(f)]) == 0          # no --model: the bundled model's names
    out = capsys.readouterr().out
    # the bundled model reads names: unseen ids stand in for its free known ids of their kind
    # (28 offices), so only the offices past those are summed up, in one line
    unseen = [l for l in out.splitlines() if "no known id of their kind left" in l]
    assert len(unseen) == 1, out
    assert "32 of 61 place name(s)" in unseen[0] and "O-68, O-69" in unseen[0]
    assert "and 24 more" in unseen[0] and "O-0..O-27" in unseen[0]


def test_unseen_names_script_renames_consistently():
    import importlib.util
    from navplan.maps.graph import Map, Triplet
    spec = importlib.util.spec_from_file_location(
        "unseen_names", EXAMPLES.parent.parent.parent / "scripts" / "unseen_names.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    known = {"O": list(range(28)), "C": list(range(10))}
    g = Map([Triplet("O-3", "ool", "C-1 nt O-3 O-4 E"), Triplet("C-1 nt O-3 O-4 E", "iol", "O-4")])
    names = mod.names_of(g)
    assert names == ["O-3", "C-1", "O-4"]
    table = mod.unseen_table(names, known)
    assert table == {"O-3": "O-31", "C-1": "C-11", "O-4": "O-32"}
    from navplan.data.names import renamed_node
    assert renamed_node("C-1 nt O-3 O-4 E", table) == "C-11 nt O-31 O-32 E"
    import random
    shuffled = mod.shuffled_table(names, known, random.Random(0))
    assert len(set(shuffled.values())) == 3
    assert all(int(v.split("-")[1]) < (28 if v[0] == "O" else 10) for v in shuffled.values())
