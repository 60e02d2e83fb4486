"""Bad input at the command line is the project's own one-line error with exit 2, never a
traceback: every numeric option with random values, invalid Config values from flags and
--config files, deep or random map documents, a taken port; and `train` never overwrites or
silently reinterprets a run."""
from __future__ import annotations

import argparse
import contextlib
import csv
import io
import json
import socket
from pathlib import Path

import pytest
import torch
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from navplan.apps.cli import build_parser, main
from navplan.core.config import Config
from navplan.core.errors import NavplanError
from conftest import EXAMPLES, run_cli, tiny_checkpoint, tiny_dataset, write_glove

FLOOR = str(EXAMPLES / "floor.json")


def assert_own_error(code, err):
    assert code == 2, err
    lines = [l for l in err.splitlines() if l.strip()]
    assert lines and all(l.startswith("navplan") for l in lines), err
    assert "Traceback" not in err


# ----------------------------------------------------------------- every numeric option

def numeric_options():
    """(sub-command path, option) for every option of every command parsed as a number."""
    found = []

    def walk(parser, path):
        for a in parser._actions:
            if isinstance(a, argparse._SubParsersAction):
                for name, sub in a.choices.items():
                    walk(sub, path + [name])
            elif a.option_strings and a.type is not None and (
                    a.type in (int, float) or
                    getattr(a.type, "__name__", "") in ("integer", "number")):
                found.append((tuple(path), a.option_strings[-1]))
    walk(build_parser(), [])
    return found


OPTIONS = numeric_options()


def test_numeric_options_are_found():
    opts = {f"{' '.join(c)} {o}" for c, o in OPTIONS}
    for expected in ("translate --threads", "serve --port", "train --lr", "train --heads",
                     "train --batch-size", "train --dropout", "train --epochs",
                     "reproduce --seeds", "bench train --steps"):
        assert expected in opts


@pytest.fixture(scope="module")
def bases(tmp_path_factory):
    """Per command, arguments that make it stop (with a NavplanError) right after its
    arguments are checked: a missing model, an empty dataset directory, a bad --map."""
    d = tmp_path_factory.mktemp("cli")
    empty = d / "no-data"
    empty.mkdir()
    missing = str(d / "missing.pt")
    return {
        ("train",): ["--data", str(empty), "--out", str(d / "run")],
        ("reproduce",): ["--data", str(empty), "--out", str(d / "res"), "--runs", str(d / "r")],
        ("translate",): ["--map", FLOOR, "--start", "O-0", "--model", missing, "go"],
        ("evaluate",): ["--model", missing, "--split", "dev"],
        ("serve",): ["--map", "no-equals-sign", "--model", missing],
        ("ros",): ["--map", str(d / "missing-map.json"), "--model", missing],
        ("demo",): ["--model", missing, "--no-pictures"],
        ("show",): ["--map", FLOOR, "--start", "O-0", "--out", str(d / "pics"),
                    "--model", missing, "go"],
        ("bench", "train"): ["--data", str(empty)],
        ("bench", "translate"): ["--data", str(empty)],
        ("calibrate",): ["--model", missing, "--out", str(d / "cal.pt")],
        ("mcp",): ["--model", missing],
    }


values = (st.integers(-2**70, 2**70).map(str)
          | st.floats(allow_nan=True, allow_infinity=True).map(repr)
          | st.sampled_from(["0", "-1", "-0", "1e309", "nan", "-inf", "0x10", "1_000", "", " ",
                             "3.5", "65536", "4294967296", "2**8"])
          | st.text(max_size=6))


@settings(max_examples=150, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(option=st.sampled_from(OPTIONS), value=values)
def test_random_numeric_option_values(bases, option, value):
    (command, opt) = option
    assert command in bases, f"no fast-failing arguments for {command}: add them to bases"
    code, err = run_cli([*command, f"{opt}={value}", *bases[command]])
    assert_own_error(code, err)


@pytest.mark.parametrize("argv,msg", [
    (["translate", "--threads", "-3", "--map", FLOOR, "--start", "O-0", "go"],
     "argument --threads: -3 is out of range"),
    (["translate", "--threads", "0", "--map", FLOOR, "--start", "O-0", "go"],
     "argument --threads: 0 is out of range"),
    (["serve", "--port", "-5"], "argument --port: -5 is out of range"),
    (["serve", "--port", "65536"], "argument --port: 65536 is out of range"),
    (["train", "--lr", "-1"], "lr = -1.0: must be >= 0"),
    (["train", "--lr", "nan"], "lr = nan"),
    (["train", "--heads", "3"], "heads = 3: must divide 2 * hidden = 256"),
    (["train", "--heads", "3", "--hidden", "96"], None),      # 192 / 3: fine
    (["train", "--batch-size", "0"], "batch_size = 0"),
    (["train", "--dropout", "1.5"], "dropout = 1.5: must be >= 0 and < 1"),
    (["train", "--epochs", "0"], "epochs = 0"),
    (["train", "--threads", "-1"], "argument --threads: -1 is out of range"),
    (["train", "--threads", "0"], "argument --threads: 0 is out of range"),
    (["train", "--lr", "0"], "lr = 0.0: a training run needs a learning rate > 0"),
    (["reproduce", "--lr", "0"], "lr = 0.0: a training run needs"),
    (["train", "--dev-limit", "0"], "argument --dev-limit: 0 is out of range"),
])
def test_listed_bad_values(bases, argv, msg):
    code, err = run_cli(argv + bases[(argv[0],)] if argv[0] in ("train", "reproduce") else argv)
    assert_own_error(code, err)
    if msg is None:   # valid: it got as far as the (empty) dataset
        assert "no dataset found" in err
    else:
        assert msg in err and "\n" == err[-1] and err.count("\n") == 1


@pytest.mark.parametrize("content,msg", [
    ('{"epochs": "many"}', "epochs = 'many': must be an integer"),
    ('{"dropout": 1.5}', "dropout = 1.5"),
    ('{"heads": 5}', "heads = 5: must divide"),
    ('{"freeze_glove": "yes"}', "freeze_glove"),
    ('{"model": "transformer"}', "model = 'transformer'"),
    ('{"colour": 1}', "unknown config key(s): colour"),
    ('[1, 2]', "config must be a JSON object"),
    ('{"epochs": ', "config is not valid JSON"),
    ("[" * 100_000, "config is nested too deeply"),
])
def test_bad_config_files(bases, tmp_path, content, msg):
    cfg = tmp_path / "cfg.json"
    cfg.write_text(content)
    code, err = run_cli(["train", "--config", str(cfg), *bases[("train",)]])
    assert_own_error(code, err)
    assert msg in err and str(cfg) in err


def test_config_validates_everywhere():
    with pytest.raises(NavplanError, match="heads"):
        Config(heads=3)
    with pytest.raises(NavplanError, match="dropout"):
        Config().replace(dropout=1.0)
    with pytest.raises(NavplanError, match="epochs"):
        Config.from_dict({"epochs": True})      # a bool is not an integer here
    assert Config(model="baseline", heads=3).heads == 3   # the baseline has no heads to split
    assert Config.from_dict({"lr": 1}).lr == 1.0 and isinstance(Config(lr=1).lr, float)


# ----------------------------------------------------------------- map documents

map_json = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8)
    | st.sampled_from(["O-0", "C-0", "ool", "cf", "office", "corridor"]),
    lambda kids: st.lists(kids, max_size=4)
    | st.dictionaries(st.sampled_from(["name", "nodes", "edges", "id", "kind", "from", "to",
                                       "behavior", "landmarks", "x"]) | st.text(max_size=4),
                      kids, max_size=5),
    max_leaves=30)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(doc=map_json, fmt=st.sampled_from([".json", ".yaml"]))
def test_random_map_documents(tmp_path_factory, doc, fmt):
    """load_map / check_map on random documents: a Map, or a NavplanError / problems list."""
    from navplan.maps.mapfile import check_map, load_map
    path = tmp_path_factory.mktemp("maps") / f"m{fmt}"
    if fmt == ".json":
        path.write_text(json.dumps(doc))
    else:
        import yaml
        path.write_text(yaml.safe_dump(doc))
    try:
        m = load_map(path)
        assert m.triplets
    except NavplanError as e:
        assert str(e)
    problems = check_map(path)
    assert all(p.severity in ("error", "warning") for p in problems)


@pytest.mark.parametrize("text", [
    "[" * 100_000,
    '{"nodes": ' * 5000 + "1" + "}" * 5000,
    "a:\n" + "".join("  " * i + "- \n" for i in range(1, 3000)),
    "[" * 3000 + "]" * 3000,      # parses, nests too deep for the line finder: still checked
])
@pytest.mark.parametrize("ext", [".json", ".yaml"])
def test_deeply_nested_maps(tmp_path, text, ext):
    path = tmp_path / f"deep{ext}"
    path.write_text(text)
    code, err = run_cli(["map", "check", str(path)])
    assert code in (1, 2) and "Traceback" not in err
    code, err = run_cli(["translate", "--map", str(path), "--start", "O-0", "go"])
    assert_own_error(code, err)
    assert str(path) in err


# ----------------------------------------------------------------- serve

def test_serve_on_a_taken_port_is_one_line(tmp_path):
    ck = str(tiny_checkpoint(tmp_path / "m.pt"))
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        code, err = run_cli(["serve", "--model", ck, "--port", str(port)])
    assert_own_error(code, err)
    assert f"cannot listen on 127.0.0.1:{port}" in err and "serving" not in err
    code, err = run_cli(["serve", "--model", ck, "--host", "no-such-host.invalid"])
    assert_own_error(code, err)
    assert "cannot listen on no-such-host.invalid" in err


# ----------------------------------------------------------------- train's run directory

@pytest.fixture()
def train_cli(tmp_path, monkeypatch):
    import navplan.data.dataset
    monkeypatch.setattr(navplan.data.dataset, "load_dataset", lambda data=None, **kw: tiny_dataset())
    glove = write_glove(tmp_path / "glove.txt")
    out = tmp_path / "run"
    base = ["train", "--out", str(out), "--glove", str(glove), "--hidden", "16", "--heads", "2",
            "--batch-size", "4", "--dropout", "0", "--lr", "0.01", "--threads", "1"]
    return base, out


def epochs_logged(out: Path) -> list[int]:
    with (out / "log.csv").open() as f:
        return [int(r["epoch"]) for r in csv.DictReader(f)]


def test_train_refuses_to_overwrite_a_run(train_cli):
    base, out = train_cli
    assert run_cli(base + ["--epochs", "1"])[0] == 0
    assert (out / "best.pt").is_file() and epochs_logged(out) == [1]
    code, err = run_cli(base + ["--epochs", "1"])
    assert_own_error(code, err)
    assert "already holds a run" in err and "--resume" in err and "--force" in err
    assert epochs_logged(out) == [1]                         # untouched
    assert run_cli(base + ["--epochs", "2", "--resume"])[0] == 0   # more epochs: allowed
    assert epochs_logged(out) == [1, 2]
    assert run_cli(base + ["--epochs", "1", "--force"])[0] == 0    # afresh
    assert epochs_logged(out) == [1]
    code, err = run_cli(base + ["--resume", "--force"])
    assert_own_error(code, err)


def test_resume_with_contradicting_flags_refuses_and_lists_them(train_cli):
    base, out = train_cli
    assert run_cli(base + ["--epochs", "1"])[0] == 0
    code, err = run_cli(base[:1] + ["--out", str(out), "--resume", "--arch", "baseline",
                                    "--hidden", "64", "--epochs", "3"])
    assert_own_error(code, err)
    assert "model: 'multihead' -> 'baseline'" in err and "hidden: 16 -> 64" in err
    listed = err.split("(run -> flags):")[1].split(". A resumed run")[0]
    assert "epochs" not in listed                    # how long it goes on may change
    assert epochs_logged(out) == [1]


# ----------------------------------------------------------------- translate --file

@pytest.fixture(scope="module")
def tiny_ck(tmp_path_factory):
    return str(tiny_checkpoint(tmp_path_factory.mktemp("ck") / "m.pt"))


def translate(argv, stdin: bytes | None = None, monkeypatch=None):
    out, err = io.StringIO(), io.StringIO()
    if stdin is not None:
        monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(stdin)))
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        code = main(["translate", *argv])
    return code, out.getvalue(), err.getvalue()


def test_translate_file_reads_the_shipped_examples_format(tiny_ck):
    """examples/instructions.txt: '#' comments skipped, each line's own START<TAB> used."""
    from navplan.apps.instructions import read_examples
    shipped = read_examples()
    code, out, err = translate(["--model", tiny_ck, "--map", FLOOR, "--json", "--file",
                                str(EXAMPLES / "instructions.txt")])
    assert code == 0, err
    rows = [json.loads(l) for l in out.splitlines()]
    assert [(r["line"], r["start"], r["instruction"]) for r in rows] == shipped
    assert not any(r["instruction"].startswith("#") for r in rows)


def test_translate_file_reports_bad_lines_and_translates_the_rest(tiny_ck, tmp_path):
    f = tmp_path / "ins.txt"
    f.write_bytes(b"# a comment\n"
                  b"go out\n"                        # 2: starts at --start
                  b"O-3\tturn left\n"                # 3: its own start
                  + b"go " * 400 + b"\n"             # 4: too long
                  b"Z-9\tgo out\n"                   # 5: start not in the map
                  b"go \xff out\n"                   # 6: not UTF-8
                  b"O 3\tgo\n"                       # 7: the start is not one word
                  b"\xf0\x9f\x98\x80\n"              # 8: no known word (an emoji)
                  b"\n"
                  b"walk down the corridor\n")       # 10
    code, out, err = translate(["--model", tiny_ck, "--map", FLOOR, "--start", "O-0", "--json",
                                "--file", str(f)])
    assert code == 2
    rows = [json.loads(l) for l in out.splitlines()]
    assert [r["line"] for r in rows] == [2, 3, 4, 5, 6, 7, 8, 10]
    ok = {r["line"]: r for r in rows if "error" not in r}
    assert set(ok) == {2, 3, 10} and ok[2]["start"] == "O-0" and ok[3]["start"] == "O-3"
    bad = {r["line"]: r["error"] for r in rows if "error" in r}
    assert "too long" in bad[4] and "start node is not in map" in bad[5]
    assert "not UTF-8" in bad[6] and "one node id" in bad[7] and "no word" in bad[8]
    for n in bad:
        assert f"{f}:{n}: " in err
    assert "5 of 8 line(s)" in err
    # without --start, a line without its own start is the only one refused
    code, out, err = translate(["--model", tiny_ck, "--map", FLOOR, "--json", "--file", str(f)])
    rows = {r["line"]: r for r in map(json.loads, out.splitlines())}
    assert "no start node" in rows[2]["error"] and "error" not in rows[3]


def test_non_utf8_instruction_is_refused_alike(tiny_ck, monkeypatch):
    """The same instruction with an undecodable byte, as an argument (which Python decodes
    with surrogateescape), on standard input and in a file, is refused all three ways."""
    code, _, err = translate(["--model", tiny_ck, "--map", FLOOR, "--start", "O-0",
                              "go \udcff out"])
    assert code == 2 and "not UTF-8 text" in err
    code, out, err = translate(["--model", tiny_ck, "--map", FLOOR, "--start", "O-0", "--file",
                                "-"], stdin=b"go \xff out\n", monkeypatch=monkeypatch)
    assert code == 2 and "<stdin>:1: not UTF-8 text" in err and out == ""


# ----------------------------------------------------------------- flags made from Config

def test_train_help_lists_every_config_field_with_its_range_or_choices(capsys):
    import dataclasses
    from navplan.core.config import flag_of
    with pytest.raises(SystemExit):
        main(["train", "--help"])
    text = " ".join(capsys.readouterr().out.split())   # argparse wraps lines anywhere
    for f in dataclasses.fields(Config):
        flag = flag_of(Config, f.name)
        assert flag in text, flag
        help_of = text.rsplit(f"{flag} ", 1)[1][:300]   # its help, after the usage line
        if f.metadata.get("range"):
            assert str(f.metadata["range"]) in help_of, flag
        if f.metadata.get("choices"):
            assert "{" + ",".join(f.metadata["choices"]) + "}" in text, flag
    assert "--arch {baseline,multihead}" in text and "--model" not in text


@pytest.mark.parametrize("argv,msg", [
    (["train", "--hidden", "5000"], "argument --hidden: 5000 is out of range: hidden = 5000: "
                                    "must be between 1 and 4096"),
    (["train", "--max-decode-len", "0"], "argument --max-decode-len: 0 is out of range"),
    (["train", "--clip", "0"], "argument --clip: 0 is out of range: clip = 0.0: must be > 0"),
    (["train", "--dense-train", "all"], "argument --dense-train: invalid choice: 'all'"),
    (["train", "--colour", "red"], "unrecognized arguments: --colour red"),
    (["train", "--arch", "transformer"], "argument --arch: invalid choice: 'transformer'"),
    (["train", "--model", "baseline"], "--model baseline: the architecture is --arch baseline"),
    (["reproduce", "--walk-counters", "--decoder", "zang"],
     "walk_counters = True: needs decoder 'luong' (Zang's decoder reads one-hot tokens) "
     "(given as --walk-counters)"),
    (["bench", "train", "--heads", "0"], "argument --heads: 0 is out of range"),
    (["bench", "train", "--arch", "both", "--heads", "3"], "heads = 3: must divide"),
    (["evaluate", "--beam", "0"],
     "argument --beam: 0 is out of range: beam = 0: must be between 1 and 32"),
])
def test_config_flags_out_of_range_or_unknown_exit_2_naming_the_flag(bases, argv, msg):
    command = tuple(argv[:2]) if argv[0] == "bench" else (argv[0],)
    code, err = run_cli(argv + bases[command])
    assert_own_error(code, err)
    assert msg in err and err.count("\n") == 1, err
