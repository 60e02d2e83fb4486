"""One error type for every bad input, carrying where the problem is; and the one for work
past a budget the service sets.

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
        return f"{where}{self.message}{token_note(self.token)}"


class CheckBudgetExceeded(Exception):
    """A map check ran past the service's time or memory budget (the message says which, and
    what to run instead). Not a NavplanError: the map may be fine, only too big for the server.
    The check worker raises it (apps/http/check_worker.py); the page's route answers 422."""


SHOWN_TOKEN = 80   # characters of a token a message repeats


def printable(text: str) -> str:
    """``text`` with the characters that do not print (bidi controls, zero-width marks) written
    as escapes: a message never hides or reorders what it says."""
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii")
                   for c in text)


def token_note(token) -> str:
    """`` (token 'x')`` after a message, or "" without a token: one line whatever the input, a
    20,000-character token cut and its length said."""
    if isinstance(token, str) and len(token) > SHOWN_TOKEN:
        return f" (token {token[:SHOWN_TOKEN]!r}... of {len(token):,} characters)"
    return f" (token {token!r})" if token is not None else ""
