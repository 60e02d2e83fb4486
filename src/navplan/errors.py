"""One error type for every bad input, carrying where the problem is.

The CLI prints these as one line (``file:line: message [token 'x']``) and exits 2; nothing else
in the project should surface a traceback for user input.
"""
from __future__ import annotations


class NavplanError(Exception):
    """A problem with user input or the environment that the user can fix."""

    def __init__(self, message: str, *, file: str | None = None, line: int | None = None,
                 token: str | None = None):
        self.message = message
        self.file = file
        self.line = line
        self.token = token
        super().__init__(str(self))

    def __str__(self) -> str:
        where = ""
        if self.file is not None:
            where = str(self.file)
            if self.line is not None:
                where += f":{self.line}"
            where += ": "
        elif self.line is not None:
            where = f"line {self.line}: "
        tok, t = "", self.token
        if isinstance(t, str) and len(t) > SHOWN_TOKEN:
            # one line, whatever the input: a 20,000-character token is cut, its length said
            tok = f" (token {t[:SHOWN_TOKEN]!r}... of {len(t):,} characters)"
        elif t is not None:
            tok = f" (token {t!r})"
        return f"{where}{self.message}{tok}"


SHOWN_TOKEN = 80   # characters of a token a message repeats
