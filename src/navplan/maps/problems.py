"""The problems a map check reports, each with its location, and the collector every map
reader reports into (nodes/edges documents in format_nodes_edges.py, layout documents in
format_layout.py, frames and places in frame.py, .graph lines in format_graph_line.py, Route
Server graphs in format_route_server.py).

A problem is an *error* (the map cannot be used: a load raises the first one as a
:class:`~navplan.core.errors.NavplanError`) or a *warning* (it can, but something looks wrong).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from ..core.errors import NavplanError, printable, token_note


SHOWN_PATH = 120   # characters of a JSON path a one-line problem repeats (names can be long)


@dataclass
class Problem:
    severity: Literal["error", "warning"]
    message: str
    path: str = ""               # JSON path inside the document, e.g. edges[3].behavior
    file: str | None = None
    line: int | None = None
    token: str | None = None

    def __str__(self) -> str:
        where = ""
        if self.file:
            where = self.file + (f":{self.line}" if self.line else "") + ": "
        elif self.line:
            where = f"line {self.line}: "
        path = printable(self.path if len(self.path) <= SHOWN_PATH
                         else self.path[:SHOWN_PATH] + "...")
        at = f"{path}: " if path else ""
        return f"{where}{self.severity}: {at}{self.message}{token_note(self.token)}"

    def to_dict(self) -> dict:
        return {"severity": self.severity, "message": self.message, "path": self.path,
                "file": self.file, "line": self.line, "token": self.token}

    def to_error(self) -> NavplanError:
        msg = f"{printable(self.path)}: {self.message}" if self.path else self.message
        return NavplanError(msg, file=self.file, line=self.line, token=self.token)

    @classmethod
    def of_error(cls, e: NavplanError, file: str | None = None) -> "Problem":
        """A NavplanError (a syntax error, a refused document) as an error problem."""
        return cls("error", e.message, "", file or e.file, e.line, e.token)


def path_str(path: tuple) -> str:
    """``("edges", 3, "behavior")`` -> ``edges[3].behavior``."""
    s = ""
    for p in path:
        s += f"[{p}]" if isinstance(p, int) else (f".{p}" if s else p)
    return s


class Problems:
    """Collects the problems of one document: ``error``/``warning`` take a message and the JSON
    path (a tuple of keys and indices) of what it is about; ``find_line`` (a function from such
    a path to a 1-based line, or None) gives each problem its line in the file."""

    def __init__(self, file: str | None = None, find_line=None):
        self.file = file
        self.find_line = find_line or (lambda path: None)
        self.problems: list[Problem] = []

    def add(self, severity: Literal["error", "warning"], message: str, path=(), token=None,
            line=None) -> None:
        if line is None and path:
            line = self.find_line(tuple(path))
        self.problems.append(Problem(severity, message, path_str(tuple(path)), self.file,
                                     line, token))

    def error(self, *a, **k) -> None:
        self.add("error", *a, **k)

    def warning(self, *a, **k) -> None:
        self.add("warning", *a, **k)

    def error_count(self) -> int:
        return sum(p.severity == "error" for p in self.problems)


def errors_of(problems: list[Problem]) -> list[Problem]:
    return [p for p in problems if p.severity == "error"]
