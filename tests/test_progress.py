"""Progress bars on standard error: drawn on a terminal, silent elsewhere."""
from __future__ import annotations

import io
import sys


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_a_bar_is_drawn_on_a_terminal_and_silent_off_one(monkeypatch):
    from navplan.core.progress import steps_bar
    monkeypatch.setattr(sys, "stderr", io.StringIO())
    with steps_bar(3, "evaluate") as bar:
        bar.update(3)
    assert sys.stderr.getvalue() == ""
    monkeypatch.setattr(sys, "stderr", Terminal())
    with steps_bar(3, "evaluate", unit="example") as bar:
        bar.update(3)
    assert "evaluate" in sys.stderr.getvalue() and "/3" in sys.stderr.getvalue()


def test_a_long_check_names_its_stages_on_a_terminal_only(monkeypatch, tmp_path):
    """A big map's check or load is one call: past STAGE_DELAY seconds a line on a terminal
    names the stage under way (drawn by a thread, so a long stage still shows), and nothing is
    written off a terminal or before the delay."""
    import threading
    import navplan.core.progress as progress
    from navplan.maps.big import big_layout_yaml
    from navplan.maps.mapfile import check_map, load_map
    f = tmp_path / "big.yaml"
    f.write_text(big_layout_yaml(200))
    monkeypatch.setattr(sys, "stderr", io.StringIO())
    monkeypatch.setattr(progress, "STAGE_DELAY", 0.0)
    assert check_map(f) == [] and sys.stderr.getvalue() == ""
    monkeypatch.setattr(sys, "stderr", Terminal())
    monkeypatch.setattr(progress, "STAGE_DELAY", 60.0)     # a quick check draws nothing
    assert check_map(f) == [] and sys.stderr.getvalue() == ""

    # A stage that lasts: the parse waits until the line has been drawn
    drawn = threading.Event()
    real = progress._Stages._draw

    def draw(self):
        self.stop.wait = lambda t, w=self.stop.wait: (drawn.set(), w(t))[1]
        real(self)
    monkeypatch.setattr(progress._Stages, "_draw", draw)
    monkeypatch.setattr(progress, "STAGE_DELAY", 0.0)
    import navplan.maps.mapfile as mapfile
    parse = mapfile.parse_text

    def slow_parse(*a):
        assert drawn.wait(10)
        drawn.clear()
        assert drawn.wait(10)      # once more: the line is drawn while the stage runs
        return parse(*a)
    monkeypatch.setattr(mapfile, "parse_text", slow_parse)
    load_map(f)
    err = sys.stderr.getvalue()
    assert "loading big.yaml: reading the YAML" in err, err
