"""Progress bars on standard error: drawn on a terminal, silent elsewhere."""
from __future__ import annotations

import io
import sys


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_a_bar_is_drawn_on_a_terminal_and_silent_off_one(monkeypatch):
    from navplan.progress import steps_bar
    monkeypatch.setattr(sys, "stderr", io.StringIO())
    with steps_bar(3, "evaluate") as bar:
        bar.update(3)
    assert sys.stderr.getvalue() == ""
    monkeypatch.setattr(sys, "stderr", Terminal())
    with steps_bar(3, "evaluate", unit="example") as bar:
        bar.update(3)
    assert "evaluate" in sys.stderr.getvalue() and "/3" in sys.stderr.getvalue()
