"""The command line at its edges: instant --help and --version, a reader that goes away
(`| head -1`), a closed standard output, --file answers as they are decoded, and one-line
errors that name the line (a predictions file that is not UTF-8, a layout map without
corridors, a name longer than YAML reads). Map ids that hold right-to-left or invisible
characters are printed escaped, as an instruction's words are."""
from __future__ import annotations

import contextlib
import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import EXAMPLES, tiny_checkpoint

ROOT = Path(__file__).resolve().parents[1]
FLOOR = str(EXAMPLES / "floor.json")
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "OMP_NUM_THREADS": "1"}
NAVPLAN = [sys.executable, "-m", "navplan.apps.cli"]


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    return tiny_checkpoint(tmp_path_factory.mktemp("m") / "tiny.pt")


def run_cli(argv):
    from navplan.apps.cli import main
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main([str(a) for a in argv])
        except SystemExit as e:
            code = e.code
    return code, out.getvalue(), err.getvalue()


@pytest.mark.parametrize("argv", [["--version"], ["--help"], ["map", "--help"]])
def test_help_and_version_do_not_load_torch(argv):
    """Building the commands' flags imported torch (3-9 s): DecodeSpec (--beam, --alpha) and
    the devices (--device) now import it only where a batch is decoded or a device set."""
    code = ("import sys, contextlib, io\nfrom navplan.apps.cli import main\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    try:\n        main(%r)\n    except SystemExit:\n        pass\n"
            "print('torch' in sys.modules)" % argv)
    r = subprocess.run([sys.executable, "-c", code], env=ENV, capture_output=True, text=True,
                       timeout=120)
    assert r.stdout.strip() == "False", r.stderr


def test_every_command_is_listed_and_runs_with_its_own_flags():
    code, out, _ = run_cli(["--help"])
    from navplan.apps.cli import COMMAND_MODULES
    for name in COMMAND_MODULES:
        assert name.rsplit("_", 1)[-1] in out
    code, out, _ = run_cli(["translate", "--help"])
    assert code == 0 and "--beam" in out and "--device" in out


def test_each_command_module_registers_the_command_it_is_named_after():
    """build_parser(argv) imports only the module named after argv's command: so each module
    must register exactly that command."""
    import argparse
    import importlib
    from navplan.apps.cli import COMMAND_MODULES, Parser
    for name in COMMAND_MODULES:
        sub = Parser(prog="navplan").add_subparsers()
        importlib.import_module(name).register(sub)
        assert list(sub.choices) == [name.rsplit("cmd_", 1)[-1]], name
    assert isinstance(sub, argparse._SubParsersAction)


def test_a_command_imports_only_its_own_module():
    """`navplan translate` imported every command's module (draw, serve, ros, ...): ~0.25 s of
    its start."""
    code = ("import sys\nfrom navplan.apps.cli import build_parser\n"
            "args = build_parser(['translate', '--map', 'f.json', 'go']).parse_args("
            "['translate', '--map', 'f.json', 'go'])\n"
            "print(sorted(m for m in sys.modules if m.startswith('navplan.apps.cli.cmd_')))")
    r = subprocess.run([sys.executable, "-c", code], env=ENV, capture_output=True, text=True,
                       timeout=120)
    assert r.stdout.strip() == "['navplan.apps.cli.cmd_translate']", r.stderr
    code, _, err = run_cli(["translat", "--help"])      # a misspelt command: every choice
    assert code == 2 and "translate" in err and "serve" in err


def test_a_reader_that_goes_away_is_no_error(model, tmp_path):
    f = tmp_path / "many.txt"
    f.write_text("O-0\tgo out of the office and turn left\n" * 2000)
    p = subprocess.Popen([*NAVPLAN, "translate", "--model", str(model), "--map", FLOOR,
                          "--file", str(f)], env=ENV, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE)
    first = p.stdout.readline()            # `| head -1`
    p.stdout.close()
    rc = p.wait(300)
    err = p.stderr.read().decode()
    assert first.startswith(b"[") and rc == 0 and err == "", (rc, err[-2000:])


def test_a_closed_standard_output_is_an_error(model):
    r = subprocess.run([*NAVPLAN, "translate", "--model", str(model), "--map", FLOOR, "--start",
                        "O-0", "go out"], env=ENV, capture_output=False, text=True,
                       stderr=subprocess.PIPE, preexec_fn=lambda: os.close(1), timeout=300)
    assert r.returncode == 2 and "standard output is closed" in r.stderr


def test_file_answers_come_as_they_are_decoded_and_ctrl_c_keeps_them(model, tmp_path):
    f = tmp_path / "many.txt"
    f.write_text("O-0\tgo out of the office and turn left then walk down the corridor\n"
                 * 20_000)
    # Ctrl-C as a terminal sends it, whatever this suite inherited: a suite started in the
    # background (`cmd &`) passes SIGINT on ignored, and Python then never raises on it
    p = subprocess.Popen([*NAVPLAN, "translate", "--model", str(model), "--map", FLOOR,
                          "--file", str(f), "--json"], env=ENV, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    first = json.loads(p.stdout.readline())
    assert first["line"] == 1 and p.poll() is None     # answered while the rest is decoded
    p.send_signal(signal.SIGINT)
    rest, err = p.stdout.read(), p.stderr.read()   # read on from the buffer readline filled
    assert p.wait(120) == 130 and "interrupted" in err
    kept = [json.loads(x) for x in rest.splitlines()]  # every line printed is whole
    assert [x["line"] for x in [first, *kept]] == list(range(1, len(kept) + 2))


def test_a_predictions_file_that_is_not_utf8_names_its_line(tmp_path):
    gold = tmp_path / "dev.answer"
    gold.write_text("O-0 ool C-0 cf C-1\nO-1 oor C-2\nO-2 ool C-3\n")
    pred = tmp_path / "pred.txt"
    pred.write_bytes(b"ool cf\noor\nool \xff\n")
    code, out, err = run_cli(["evaluate", "--gold", gold, "--pred", pred])
    assert code == 2 and err.count("\n") == 1
    assert f"{pred}:3: not UTF-8 text (byte 0xff at column 5)" in err


@pytest.mark.parametrize("text, ext, says", [
    ('{"rooms": {"O-1": "office"}}', "json", "missing 'corridors': a layout map"),
    ("rooms: {O-1: office}\n", "yaml", "missing 'corridors': a layout map"),
    ("name: x\nrooms:\n  O-%s: office\ncorridors:\n  C-0: {slots: [{left: O-1}]}\n" % ("1" * 1100),
     "yaml", "a key of 1,102 characters (YAML reads keys of at most 1,024"),
    ('{"nodes": ["O-%s", "C-1"], "edges": []}' % ("1" * 300), "json",
     "node id is 302 characters long (at most 200)"),
])
def test_map_shapes_say_what_is_wrong_in_one_line(tmp_path, text, ext, says):
    f = tmp_path / f"m.{ext}"
    f.write_text(text)
    code, out, err = run_cli(["map", "check", f])
    assert code == 1 and says in out, out
    assert max(len(line) for line in out.splitlines()) < 600


def test_hidden_and_right_to_left_map_ids_are_printed_escaped(model, tmp_path):
    m = json.loads(Path(FLOOR).read_text())
    # an invisible character in an id is refused, named, and never printed raw
    hidden = tmp_path / "hidden.json"
    hidden.write_text(json.dumps(m).replace('"O-0"', '"O-\\u202e0"'))
    code, out, err = run_cli(["translate", "--model", model, "--map", hidden, "--start",
                              "O-\u202e0", "go out of the office and turn left"])
    assert code == 2 and "U+202E" in err and "\u202e" not in err, err
    # letters of a right-to-left script are an id like any other, escaped where listed
    rtl = tmp_path / "rtl.json"
    rtl.write_text(json.dumps(m).replace('"K-0"', '"K-\\u05e9"'))
    code, out, err = run_cli(["translate", "--model", model, "--map", rtl, "--start", "O-0",
                              "go out of the office and turn left"])
    assert code == 0, err
    code, out, err = run_cli(["translate", "--model", model, "--map", rtl, "--start", "X",
                              "go out of the office and turn left"])
    assert code == 2 and "\u05e9" not in err and "K-\\u05e9" in err


def test_duplicate_keys_in_a_request_body_are_refused(model):
    from fastapi.testclient import TestClient
    from navplan.api import Navigator
    from navplan.apps.http.serve import create_app
    with TestClient(create_app(Navigator.load(model), {"floor": FLOOR})) as c:
        body = b'{"instruction": "go out", "map": "floor", "start": "O-0", "start": "O-1"}'
        r = c.post("/translate", content=body, headers={"content-type": "application/json"})
        assert r.status_code == 422 and "gives the key 'start' twice" in r.json()["detail"]
        inline = (b'{"instruction": "go out", "start": "O-1", "map": {"nodes": ["O-1", "C-1"],'
                  b' "edges": [{"from": "O-1", "behavior": "ool", "to": "C-1", "to": "C-2"}]}}')
        r = c.post("/translate", content=inline, headers={"content-type": "application/json"})
        assert r.status_code == 422 and "'to' twice" in r.json()["detail"]
        t0 = time.monotonic()
        r = c.post("/translate", json={"instruction": "go out of the office and turn left",
                                       "map": "floor", "start": "O-0"})
        assert r.status_code == 200 and time.monotonic() - t0 < 5
