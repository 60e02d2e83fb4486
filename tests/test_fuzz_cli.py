"""A fuzzer over the whole command line: random commands, random flags from each
command's own parser, random values (numbers, paths that exist, cannot be written or are taken,
map files good and broken, odd text), run in this process. Each run must end as the project's
own answer (exit 0/1, or 2 with `navplan...` lines), never a traceback, within a time budget,
and must never change a file it was not told to overwrite (--force).

What would otherwise run for long is kept short: the dataset directory is empty (train,
reproduce, evaluate and bench stop when they look for it), `serve` and `ros` return where they
would start serving, the model is a tiny random one unless the fuzzer picks another."""
from __future__ import annotations

import argparse
import signal
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from navplan.apps.cli import build_parser
from conftest import EXAMPLES, free_port, tiny_checkpoint
from test_cli_hardening import run_cli

BUDGET_S = 30          # one command line; the slowest legitimate one here takes a few seconds
KEEP = "# a file nobody asked to overwrite\n"


def commands() -> dict[tuple, argparse.ArgumentParser]:
    found = {}

    def walk(parser, path):
        subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
        if not subs and path:
            found[tuple(path)] = parser
        for a in subs:
            for name, sub in a.choices.items():
                walk(sub, path + [name])
    walk(build_parser(), [])
    return found


COMMANDS = commands()


def test_every_command_is_fuzzed():
    assert {("translate",), ("train",), ("map", "convert"), ("serve",), ("ros",),
            ("bench", "translate"), ("reproduce",), ("evaluate",), ("show",),
            ("demo",)} <= set(COMMANDS)


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    d = tmp_path_factory.mktemp("fuzz")
    (d / "no-data").mkdir()
    # copies: a command line with --force may overwrite any path it is given
    floor = d / "floor.json"
    floor.write_text((EXAMPLES / "floor.json").read_text())
    instructions = d / "instructions.txt"
    instructions.write_text((EXAMPLES / "instructions.txt").read_text())
    keep = d / "keep.yaml"
    keep.write_text(KEEP)
    broken = d / "broken.json"
    broken.write_text('{"nodes": [{"id": "O-0"}], "edges": [{"from": "O-0", "to": ')
    two = d / "two.graph"
    two.write_text("O-0 ool C-0 ; C-0 iol O-1\nO-0 oor C-0\n")
    unseen = d / "unseen.yaml"
    unseen.write_text("rooms: {O-40: office, O-41: office}\ncorridors:\n"
                      "  C-20: {direction: E, slots: [{left: O-40, right: O-41}]}\n")
    return {"dir": d, "keep": keep, "model": str(tiny_checkpoint(d / "m.pt")),
            "data": str(d / "no-data"),
            "paths": [str(floor), str(broken), str(two), str(unseen),
                      str(keep), str(d), str(d / "new-out"), str(d / "new.yaml"),
                      "/proc/navplan-x", "/proc/x.json", str(keep) + "/under", "-", "",
                      str(d / "m.pt"), str(instructions)]}


TEXT = st.sampled_from(["go out and turn left", "", " ", "O-0", "Ex\u200bit left", "\x00",
                        "\u202eleft", "turn " * 400, "emoji \U0001F600", "--", "-x"])
NUMBERS = st.sampled_from(["0", "-1", "1", "3", "65536", "1e309", "nan", "0.5", "10", "1024"])


def value_for(action, world):
    if action.choices:
        return st.sampled_from([*map(str, action.choices), "nonsense"])
    name = action.dest
    if name in ("host",):
        return st.just("127.0.0.1")          # a resolver lookup is not what is tested here
    if name in ("start",):
        return st.sampled_from(["O-0", "O-3", "Z-9", "", "C-0 nt O-0 O-1 E"])
    if name in ("map",):
        return st.sampled_from(world["paths"][:5] + ["floor=" + world["paths"][0], "x"])
    return st.sampled_from(world["paths"]) | NUMBERS | TEXT


@st.composite
def command_lines(draw, world):
    path = draw(st.sampled_from(sorted(COMMANDS)))
    parser = COMMANDS[path]
    options = [a for a in parser._actions if a.option_strings and a.dest != "help"]
    argv = list(path)
    for a in draw(st.lists(st.sampled_from(options), max_size=4, unique_by=id)):
        flag = a.option_strings[-1]
        if a.nargs == 0:
            argv.append(flag)
        elif a.nargs == argparse.REMAINDER:
            continue          # --ros-args: its own test (test_ros_cli.py)
        else:
            argv += [flag, draw(value_for(a, world))]
    for a in parser._actions:
        if not a.option_strings and a.nargs in (None, "?") and draw(st.booleans() | st.just(True)):
            argv.append(draw(st.sampled_from(world["paths"]) | TEXT | st.just("map1")))
    # keep the long work away: no dataset, a tiny model, pictures into the scratch directory
    if "--data" not in argv and any(a.dest == "data" for a in options):
        argv += ["--data", world["data"]]
    if "--model" not in argv and any(a.option_strings == ["--model"] and a.choices is None
                                     for a in options):
        argv += ["--model", world["model"]]
    if path == ("demo",):
        argv.append("--no-pictures")
    if path == ("serve",) and "--port" not in argv:
        argv += ["--port", str(free_port())]
    return argv


class Hang(Exception):
    pass


@pytest.fixture()
def no_serving(monkeypatch, world):
    """`serve`, `ros` and `mcp` return where they would begin to serve; everything runs in the
    scratch directory (demo-output/, predictions/, runs/ land there)."""
    import uvicorn
    monkeypatch.setattr(uvicorn.Server, "run", lambda self, sockets=None: None)
    try:
        import navplan.apps.mcp.server as mcp_server
    except ImportError:
        pass
    else:
        monkeypatch.setattr(mcp_server, "run_stdio", lambda server: None)
    try:
        import navplan.apps.ros.node as ros_node
    except ImportError:
        pass
    else:
        class StopAtOnce:
            def add_node(self, node):
                pass

            def spin_once(self, timeout_sec=None):
                ros_node._STOP.set()
        monkeypatch.setattr(ros_node, "SingleThreadedExecutor", StopAtOnce)
    monkeypatch.chdir(world["dir"])


@settings(max_examples=120, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture,
                                 HealthCheck.data_too_large])
@given(data=st.data())
def test_fuzz_command_lines(world, no_serving, data):
    argv = data.draw(command_lines(world), label="argv")

    def hang(signum, frame):
        raise Hang(f"past {BUDGET_S} s")
    old = signal.signal(signal.SIGALRM, hang)
    signal.alarm(BUDGET_S)
    t = time.monotonic()
    try:
        code, err = run_cli(argv)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    assert "Traceback" not in err, (argv, err)
    assert code in (0, 1, 2), (argv, code, err)
    if code == 2:
        lines = [l for l in err.splitlines() if l.strip()]
        assert lines and all(l.startswith("navplan") or l.startswith("usage") for l in lines), \
            (argv, err)
    if "--force" not in argv:
        assert world["keep"].read_text() == KEEP, argv      # no silent overwrite
    else:
        world["keep"].write_text(KEEP)
    assert time.monotonic() - t < BUDGET_S


def alias_bomb(levels: int, width: int = 9) -> str:
    """A "billion laughs" YAML document: each level a list of ``width`` aliases of the last."""
    lines = ["l0: &l0 [" + ", ".join(['"lol"'] * width) + "]"]
    for k in range(1, levels + 1):
        lines.append(f"l{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * width) + "]")
    return "\n".join(lines) + "\n"


def aliases_are_refused() -> bool:
    """Whether this tree refuses map files whose aliases expand past a bound:
    probed on a bomb small enough (10^5 nodes) to expand in about a second where it is not."""
    from navplan.maps.mapfile import check_text
    _, problems = check_text(alias_bomb(5), "probe.yaml")
    return any("alias" in p.message.lower() for p in problems)


def test_alias_bombs_stop_every_command_within_the_budget(world, no_serving, tmp_path):
    if not aliases_are_refused():
        pytest.skip("this tree does not refuse YAML alias bombs yet")
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text(alias_bomb(9))
    assert len(bomb.read_bytes()) < 1000
    runs = [["map", "check", str(bomb)],
            ["map", "convert", str(bomb), str(tmp_path / "out.json")],
            ["translate", "--model", world["model"], "--map", str(bomb), "--start", "O-0", "go"],
            ["show", "--model", world["model"], "--map", str(bomb), "--start", "O-0",
             "--out", str(tmp_path / "pics"), "go"],
            ["serve", "--model", world["model"], "--map", f"b={bomb}", "--port", str(free_port())]]
    try:
        import rclpy  # noqa: F401
        runs.append(["ros", "--model", world["model"], "--map", str(bomb)])
    except ImportError:
        pass
    for argv in runs:
        def hang(signum, frame):
            raise Hang(f"{argv[:2]} past {BUDGET_S} s")
        old = signal.signal(signal.SIGALRM, hang)
        signal.alarm(BUDGET_S)
        try:
            code, err = run_cli(argv)
        finally:
            signal.alarm(0)
            signal.signal(signal.SIGALRM, old)
        assert code in (1, 2) and "Traceback" not in err, (argv, err)
        assert code == 1 or ("alias" in err.lower() and str(bomb) in err), (argv, err)
