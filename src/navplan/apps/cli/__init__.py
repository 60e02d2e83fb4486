"""The `navplan` command. Each sub-command lives in its own ``cmd_*`` module with a
``register(subparsers)`` function; this file only wires them and turns :class:`NavplanError`
into a one-line message and exit code 2 (never a traceback for bad input).

Heavy imports (torch, matplotlib) happen inside the handlers so `navplan --help` stays instant
(tests/test_cli_edges.py checks that building every command's flags imports no torch).
"""
from __future__ import annotations

import argparse
import importlib
import sys

from ... import __version__
from ...core.errors import NavplanError

# One module per command family, named after the command it registers (cmd_translate:
# `navplan translate`); add yours here.
COMMAND_MODULES = [
    "navplan.apps.cli.cmd_data",
    "navplan.apps.cli.cmd_evaluate",
    "navplan.apps.cli.cmd_train",
    "navplan.apps.cli.cmd_demo",
    "navplan.apps.cli.cmd_show",
    "navplan.apps.cli.cmd_bench",
    "navplan.apps.cli.cmd_translate",
    "navplan.apps.cli.cmd_route",
    "navplan.apps.cli.cmd_calibrate",
    "navplan.apps.cli.cmd_mcp",
    "navplan.apps.cli.cmd_map",
    "navplan.apps.cli.cmd_serve",
    "navplan.apps.cli.cmd_ros",
    "navplan.apps.cli.cmd_reproduce",
]


class Parser(argparse.ArgumentParser):
    """argparse with the project's error style: one line on stderr, exit 2 (the usage block
    is what --help is for). Sub-command parsers inherit the class."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser(argv: list[str] | None = None) -> argparse.ArgumentParser:
    """The command line's parser. Given the ``argv`` it will parse, only the named command's
    module is imported where one is named: importing all of them took ~0.25 s of every
    `navplan translate`. ``navplan --help``, a misspelt command or none: all of them."""
    parser = Parser(
        prog="navplan",
        description="Translate navigation instructions into behavior plans on a topological map.")
    parser.add_argument("--version", action="version", version=f"navplan {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    named = [m for m in COMMAND_MODULES if argv and m.rsplit(".", 1)[-1] == f"cmd_{argv[0]}"]
    for name in named or COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    # A shell cannot pass a NUL character; a caller of main() can, and no path may hold one.
    bad = next((a for a in argv if "\0" in a), None)
    if bad is not None:
        print(f"navplan: error: an argument holds a NUL character: {bad!r}", file=sys.stderr)
        return 2
    if sys.stdout is None:
        # started with its standard output closed (`navplan translate ... >&-`): every
        # command's answer would be lost, and it would still exit 0
        print("navplan: error: standard output is closed: nothing could be written",
              file=sys.stderr)
        return 2
    args = build_parser(argv).parse_args(argv)
    # the command line as given, for the reports that record the command that made them
    args.command_line = list(argv)
    try:
        code = int(args.func(args) or 0)
        sys.stdout.flush()     # here, where a closed pipe is still caught
        return code
    except NavplanError as e:
        print(f"navplan: error: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # the reader went away (`navplan ... | head -1`): as `git log | head`, no message,
        # exit 0; the interpreter must not try to flush into the closed pipe again
        _quiet_stdout()
        return 0
    except OSError as e:
        # The file system refused a path the user gave (too long a name, no permission, a
        # full disk) somewhere the command does not check it itself: one line, not a traceback.
        where = f"{e.filename}: " if e.filename else ""
        print(f"navplan: error: {where}{e.strerror or e}"[:2000], file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("navplan: interrupted", file=sys.stderr)
        return 130


def _quiet_stdout() -> None:
    """Point standard output at /dev/null, so that the flush at exit meets no broken pipe."""
    import os
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):
        pass


