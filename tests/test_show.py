"""Pictures: PNGs of the right size that are not blank (PIL), for both model kinds."""
from __future__ import annotations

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
    r, paths = show(nav, "go out of the office and turn left", m, "O-3", tmp_path / "out",
                    gold="ool cf lt cf iol")
    names = [p.name for p in paths]
    assert names == ["map.png"] + [f"attention_head{h}.png" for h in range(1, heads + 1)]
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
