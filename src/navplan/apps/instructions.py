"""The instruction-file format, read in one place (``navplan translate --file``, ``navplan
demo``, the page's examples; the format of navplan/examples/instructions.txt):

- one instruction a line; blank lines and lines starting with ``#`` are skipped;
- a line may start with its own start node and a TAB: ``O-3<TAB>Leave the office ...``;
  lines without one start wherever the reader says (``--start``);
- the file is UTF-8; a line that is not is reported, the others are still read.

:func:`parse_instructions` gives every line, each with the reason it cannot be translated where
there is one, so that a command can report bad lines and still translate the rest;
:func:`read_examples` is the strict reading of a file that must be all good (the bundled
examples): every line with its own start, the first bad line an error.
"""
from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

from ..core.errors import NavplanError
from ..core.files import read_bounded
from ..core.paths import EXAMPLE_INSTRUCTIONS


@dataclass
class Line:
    """One instruction line: its number, its own start node (or None), the text, or why the
    line cannot be translated."""
    lineno: int
    start: str | None = None
    text: str | None = None
    error: str | None = None


def parse_instructions(data: bytes) -> list[Line]:
    """Every instruction line of a file's bytes, in order (see the module for the format)."""
    out = []
    for i, raw in enumerate(data.split(b"\n"), 1):
        try:
            text_line = raw.decode("utf-8")
            line = text_line.strip()
        except UnicodeDecodeError as e:
            out.append(Line(i, error=f"not UTF-8 text (byte {raw[e.start]:#04x} at column "
                                     f"{e.start + 1})"))
            continue
        if not line or line.startswith("#"):
            continue
        start, tab, text = line.partition("\t")
        if not tab and "\t" in text_line and len(line.split()) == 1:
            # "O-0<TAB>" and nothing after it: a start node whose instruction is missing
            out.append(Line(i, error="empty instruction: nothing after the start node and "
                                     "its TAB"))
        elif not tab:
            out.append(Line(i, None, line))
        elif not start.strip() or len(start.split()) > 1:
            out.append(Line(i, error="expected START<TAB>instruction: the text before the TAB "
                                     "must be one node id"))
        elif not text.strip():
            out.append(Line(i, error="empty instruction: nothing after the start node and "
                                     "its TAB"))
        else:
            out.append(Line(i, start.strip(), text.strip()))
    return out


def read_instruction_file(path: str | Path) -> list[Line]:
    """:func:`parse_instructions` of a file; ``-`` reads standard input (the same rules)."""
    try:
        if str(path) == "-":
            stdin = getattr(sys.stdin, "buffer", None)
            data = read_bounded(stdin, what="instructions input", name="-") \
                if stdin is not None else sys.stdin.read().encode("utf-8", "surrogateescape")
        else:
            with open(path, "rb") as f:
                data = read_bounded(f, what="instructions file", name=str(path))
    except FileNotFoundError:
        raise NavplanError("instructions file not found", file=str(path)) from None
    except OSError as e:
        raise NavplanError(f"cannot read instructions: {e.strerror}", file=str(path)) from None
    return parse_instructions(data)


def read_examples(path: str | Path = EXAMPLE_INSTRUCTIONS) -> list[tuple[int, str, str]]:
    """(line, start, instruction) for each line of a file whose every line names its start
    (``START<TAB>instruction``); the first line that does not, or is bad, raises."""
    out = []
    for ln in read_instruction_file(path):
        if ln.error is None and ln.start is None:
            ln.error = "expected START<TAB>instruction"
        if ln.error is not None or ln.start is None or ln.text is None:
            raise NavplanError(ln.error or "expected START<TAB>instruction", file=str(path),
                               line=ln.lineno)
        out.append((ln.lineno, ln.start, ln.text))
    return out
