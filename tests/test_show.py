"""Pictures: PNGs of the right size that are not blank (PIL), for both model kinds."""
from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from navplan.api import Navigator
from navplan.maps.mapfile import load_map
from conftest import EXAMPLES, tiny_checkpoint


def not_blank(path, min_w=400, min_h=300):
    im = np.asarray(Image.open(path).convert("RGB"), dtype=float)
    assert im.shape[1] >= min_w and im.shape[0] >= min_h
    assert im.std() > 5, f"{path} looks blank"
    return im


@pytest.mark.parametrize("kind,heads", [("multihead", 2), ("baseline", 1)])
def test_show_writes_pictures(tmp_path, kind, heads):
    from navplan.apps.draw.show import show
    nav = Navigator.load(tiny_checkpoint(tmp_path / f"{kind}.pt", model=kind))
    m = load_map(EXAMPLES / "floor.json")
    r, paths, notes = show(nav, "go out of the office and turn left", m, "O-3",
                           tmp_path / "out", gold="ool cf lt cf iol")
    names = [p.name for p in paths]
    assert names == ["map.png"] + [f"attention_head{h}.png" for h in range(1, heads + 1)] + \
        ["attention.json"]
    assert notes == []
    im = not_blank(tmp_path / "out" / "map.png", 700, 600)
    red = (im[..., 0] > 180) & (im[..., 1] < 80) & (im[..., 2] < 80)
    blue = (im[..., 2] > 150) & (im[..., 0] < 80)
    assert red.sum() > 50 and blue.sum() > 50     # predicted and gold paths are drawn
    not_blank(tmp_path / "out" / "attention_head1.png")


def test_layout_is_deterministic_and_spread():
    from navplan.apps.draw.show import layout
    m = load_map(EXAMPLES / "floor.json")
    a, b = layout(m), layout(m)
    assert a == b and set(a) == set(m.nodes)
    pts = np.array(list(a.values()))
    d = np.linalg.norm(pts[:, None] - pts[None], axis=-1) + np.eye(len(pts))
    assert d.min() > 0.02     # no two nodes on top of each other


def test_show_cli_and_bad_gold(tmp_path, capsys):
    from navplan.apps.cli import main
    ck = tiny_checkpoint(tmp_path / "m.pt")
    rc = main(["show", "--model", str(ck), "--map", str(EXAMPLES / "floor.json"), "--start",
               "O-0", "--out", str(tmp_path / "o"), "go out and turn right"])
    assert rc == 0 and "wrote" in capsys.readouterr().out
    assert (tmp_path / "o" / "map.png").is_file()
    rc = main(["show", "--model", str(ck), "--map", str(EXAMPLES / "floor.json"), "--start",
               "O-0", "--gold", "O-0 ool", "--out", str(tmp_path / "o2"), "go"])
    assert rc == 2 and "--gold" in capsys.readouterr().err


def test_show_step_labels_cover_no_room_name():
    """The plan's step labels are placed clear of the rooms' (and the hall's) names and of
    each other, for the gold and predicted paths drawn together; and no path is drawn over a
    name (O-12's plan crosses the hall, and each plan ends in a room)."""
    from navplan.apps.draw.floorplan import (floorplan_figure, label_overlaps, layout_of_map,
                                             names_under_path)
    import matplotlib.pyplot as plt
    m = load_map(EXAMPLES / "floor.json")
    plans = {"O-12": "ool cf cf cf chs cf cf ior", "O-0": "ool cf cf cf cf lt cf cf iol",
             "O-3": "oor cf lt cf cf cf iol"}
    for start, plan in plans.items():
        fig = floorplan_figure(layout_of_map(m), m, start=start, predicted=plan.split(),
                               gold=plan.split())
        fig.canvas.draw()
        labels = [t for t in fig.axes[0].texts if t.get_gid() == "step-label"]
        assert len(labels) >= 2
        assert label_overlaps(fig) == [], start
        assert names_under_path(fig) == [], start
        # every label inside the drawing (texts past the axes are clipped)
        ax, renderer = fig.axes[0], fig.canvas.get_renderer()
        cut = [t.get_text() for t in ax.texts
               if not ax.bbox.contains(*t.get_window_extent(renderer).min)
               or not ax.bbox.contains(*t.get_window_extent(renderer).max)]
        assert cut == [], start
        plt.close(fig)


def test_attention_pictures_are_legible_and_bounded_and_the_data_complete(tmp_path):
    import json
    from navplan.apps.draw import show as show_mod
    nav = Navigator.load(tiny_checkpoint(tmp_path / "m.pt"))
    m = load_map(EXAMPLES / "floor.json")
    words = " ".join(["go out of the office and turn left then"] * 12)   # 120 words
    r, paths, _ = show_mod.show(nav, words, m, "O-3", tmp_path / "out")
    heads = [p for p in paths if p.name.startswith("attention_head")]
    for p in heads:
        w, h = Image.open(p).size
        assert w <= 2600 and h <= 1500, (p.name, w, h)
    data = json.loads((tmp_path / "out" / "attention.json").read_text())
    assert len(data["triplets"]) == len(m.triplets) and len(data["words"]) == len(r.tokens)
    assert len(data["heads"]) == len(heads)
    assert len(data["heads"][0]) == len(m.triplets)
    assert len(data["heads"][0][0]) == len(r.tokens)
    assert show_mod.ATTENTION_FONT >= 8


def test_show_no_attention(tmp_path):
    from navplan.apps.cli import main
    ck = tiny_checkpoint(tmp_path / "m.pt")
    rc = main(["show", "--model", str(ck), "--map", str(EXAMPLES / "floor.json"), "--start",
               "O-0", "--out", str(tmp_path / "o"), "--no-attention", "go out and turn right"])
    assert rc == 0
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["map.png"]


def test_show_says_why_a_plan_has_no_attention_picture(tmp_path, monkeypatch):
    from navplan.apps.draw import show as show_mod
    nav = Navigator.load(tiny_checkpoint(tmp_path / "m.pt"))
    monkeypatch.setattr(show_mod, "path_edges", lambda *args: [])   # a plan failing at once
    _, paths, notes = show_mod.show(nav, "go out", load_map(EXAMPLES / "floor.json"), "O-3",
                                    tmp_path / "out")
    assert [p.name for p in paths] == ["map.png", "attention.json"]
    assert notes and "no attention picture" in notes[0]


def test_show_refuses_a_5000_room_map_at_once(tmp_path, capsys, monkeypatch):
    """A map too big to draw is refused before the model is loaded or anything translated
    (translating a 5,000-room floor takes minutes): one line with its size, the limit and the
    command that gives its plan; no output folder."""
    from conftest import big_layout
    from navplan.api import Navigator
    from navplan.apps.cli import main

    def no_model(*args, **kwargs):
        raise AssertionError("the model was loaded for a map show refuses")
    monkeypatch.setattr(Navigator, "load", no_model)
    big = tmp_path / "big.json"
    big.write_text(json.dumps(big_layout(5000)))
    rc = main(["show", "--map", str(big), "--start", "O-1", "--out", str(tmp_path / "big"),
               "go out and turn right"])
    out, err = capsys.readouterr()
    assert rc == 2 and out == ""
    assert "the map has 5,000 rooms, more than show draws legibly (1,500)" in err
    assert f"navplan translate --map {big} --start O-1" in err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "big").exists()


def test_show_api_refuses_a_map_too_big_before_translating(tmp_path, monkeypatch):
    from conftest import big_layout
    from navplan.apps.draw import show as show_mod
    from navplan.core.errors import NavplanError

    class NoTranslation:
        def translate(self, *args, **kwargs):
            raise AssertionError("translated a map show refuses")
    monkeypatch.setattr(show_mod, "MAX_DRAWN_ROOMS", 50)    # a 60-room map stands in
    (tmp_path / "big.json").write_text(json.dumps(big_layout(60, per_corridor=20)))
    m = load_map(tmp_path / "big.json")
    with pytest.raises(NavplanError, match="the map has 60 rooms, more than show draws "
                                           r"legibly \(50\)"):
        show_mod.show(NoTranslation(), "go out", m, "O-1", tmp_path / "out")
    assert not (tmp_path / "out").exists()
    monkeypatch.setattr(show_mod, "MAX_DRAWN_ROOMS", 60)    # at the limit: drawn
    nav = Navigator.load(tiny_checkpoint(tmp_path / "m.pt"))
    _, paths, _ = show_mod.show(nav, "go out", m, "O-1", tmp_path / "out", attention=False)
    assert [p.name for p in paths] == ["map.png"]


def closed_pixels(path) -> int:
    """Pixels of the closures' colour (floorplan.CLOSED_COLOR, a dark red: not the plan's)."""
    im = np.asarray(Image.open(path).convert("RGB"), dtype=int)
    return int(((im[..., 0] > 100) & (im[..., 0] < 170) & (im[..., 1] < 25)
                & (im[..., 2] < 25)).sum())


def test_closures_are_drawn_where_they_are(tmp_path):
    """A closed door gets a cross on its room, a closed stretch a hatched bar, a closed node of
    a graph map a cross; the picture differs there and only there is the closures' colour."""
    from navplan.apps.draw.floorplan import CLOSED_MARK, Plan, floorplan_figure, layout_of_map
    from navplan.apps.draw.show import draw_map
    from navplan.maps.closures import parse_closures
    m = load_map(EXAMPLES / "floor.json")
    plan = "oor cf cf cf lt cf iol".split()
    closed = parse_closures(["O-2", "C-0@4-5"], m)
    fig = floorplan_figure(layout_of_map(m), m, start="O-0", predicted=plan, closed=closed)
    marks = [a for a in fig.axes[0].get_children() if a.get_gid() == CLOSED_MARK]
    where = Plan(layout_of_map(m))
    crosses = [a for a in marks if hasattr(a, "get_xdata")]
    assert len(crosses) == 1 and np.nanmean(np.asarray(crosses[0].get_xdata(), float)) == \
        pytest.approx(where.room("O-2")[0])
    assert len(marks) - len(crosses) == 2          # slots 4 and 5 hatched
    import matplotlib.pyplot as plt
    plt.close(fig)
    plain = draw_map(m, tmp_path / "plain.png", start="O-0", predicted=plan)
    shut = draw_map(m, tmp_path / "shut.png", start="O-0", predicted=plan, closed=closed)
    assert closed_pixels(plain) < 20 < 200 < closed_pixels(shut)
    # a graph map: a cross on the closed node
    from navplan.maps.graph import Map
    g = Map(list(m.triplets), name="bare")          # no layout: drawn as a graph
    shut = draw_map(g, tmp_path / "g.png", start="O-0", closed=parse_closures(["O-2"], g))
    assert closed_pixels(draw_map(g, tmp_path / "g0.png", start="O-0")) < 20 < 200 < \
        closed_pixels(shut)


def test_show_closed_draws_the_closures_and_the_plan_around_them(tmp_path, capsys):
    from navplan.apps.cli import main
    ck = tiny_checkpoint(tmp_path / "m.pt")
    argv = ["show", "--model", str(ck), "--map", str(EXAMPLES / "floor.json"), "--start",
            "O-0", "--no-attention", "go out and turn right"]
    assert main(argv[:1] + ["--out", str(tmp_path / "a")] + argv[1:]) == 0
    assert main(argv[:1] + ["--out", str(tmp_path / "b"), "--closed", "O-2,C-0@4"]
                + argv[1:]) == 0
    assert closed_pixels(tmp_path / "a" / "map.png") < 20 < 200 < \
        closed_pixels(tmp_path / "b" / "map.png")
    capsys.readouterr()
    assert main(argv[:1] + ["--out", str(tmp_path / "c"), "--closed", "C-0@99"]
                + argv[1:]) == 2
    assert "slot 99 is outside corridor C-0" in capsys.readouterr().err
    assert not (tmp_path / "c").exists()


def test_a_buildings_closures_are_drawn_on_the_storeys_that_have_them():
    """A closed link on every storey it serves, a storey's token on its own storey only."""
    from pathlib import Path

    from navplan.apps.draw.show import storey_closures
    from navplan.maps.mapfile import load_building
    clinic = load_building(Path(__file__).resolve().parent.parent / "data" / "buildings" /
                           "clinic.map.yaml")
    shut = storey_closures(clinic, ["lift-A", "C-3@0-1"])
    assert {lv: [c.token for c in cs.items] for lv, cs in shut.items()} == \
        {0: ["lift-A"], 1: ["C-3@0-1", "lift-A"]}
    assert storey_closures(clinic, None) == {}
