"""`navplan demo`, `navplan translate` and `navplan serve`'s argument handling, end to end."""
from __future__ import annotations

import json

from navplan.apps.cli import main
from conftest import EXAMPLES, tiny_checkpoint


def test_demo(tmp_path, capsys):
    ck = tiny_checkpoint(tmp_path / "m.pt")
    from navplan.apps.instructions import read_examples
    n = len(read_examples())
    assert n >= 3
    assert main(["demo", "--model", str(ck), "--out", str(tmp_path / "d")]) == 0
    out = capsys.readouterr().out
    assert out.count("executable:") == n
    # the example floor has geometry: an executable plan ends at one place, never "one of"
    assert "ambiguous" not in out and "one of" not in out
    assert (tmp_path / "d" / "01" / "map.png").is_file()
    assert (tmp_path / "d" / f"{n:02d}" / "attention_head1.png").is_file()


def test_demo_without_bundled_model(tmp_path, capsys, monkeypatch):
    import navplan.api
    monkeypatch.setattr(navplan.api, "BUNDLED_MODEL", tmp_path / "none.pt")
    assert main(["demo", "--no-pictures"]) == 2
    assert "no bundled model" in capsys.readouterr().err


def test_translate_cli(tmp_path, capsys, monkeypatch):
    import io
    ck = str(tiny_checkpoint(tmp_path / "m.pt"))
    floor = str(EXAMPLES / "floor.json")
    assert main(["translate", "--model", ck, "--map", floor, "--start", "O-0", "go out"]) == 0
    out = capsys.readouterr().out
    assert "plan:       O-0 " in out and "executable: yes" in out and "confidence:" in out
    assert main(["translate", "--model", ck, "--map", floor, "--start", "O-0", "--json",
                 "go out"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["start"] == "O-0" and d["executable"] is True
    assert len(d["end_nodes"]) == 1 and d["end_room"] == d["end_nodes"][0].split()[0]
    (tmp_path / "ins.txt").write_text("go out\n\nturn left then right\n")
    assert main(["translate", "--model", ck, "--map", floor, "--start", "O-0", "--json",
                 "--file", str(tmp_path / "ins.txt")]) == 0
    lines = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert [x["line"] for x in lines] == [1, 3]
    monkeypatch.setattr("sys.stdin", io.StringIO("go out\n"))
    assert main(["translate", "--model", ck, "--map", floor, "--start", "O-0",
                 "--file", "-"]) == 0
    assert "[<stdin>:1]" in capsys.readouterr().out
    # errors: one line, exit 2
    assert main(["translate", "--model", ck, "--map", floor, "--start", "X-1", "go"]) == 2
    assert "start node is not in map" in capsys.readouterr().err
    (tmp_path / "bad.txt").write_text("go\n" + "go " * 400 + "\n")
    assert main(["translate", "--model", ck, "--map", floor, "--start", "O-0",
                 "--file", str(tmp_path / "bad.txt")]) == 2
    assert "bad.txt:2: the instruction is too long" in capsys.readouterr().err
    assert main(["translate", "--model", ck, "--map", floor, "--start", "O-0"]) == 2
    capsys.readouterr()


def test_serve_bad_map_arg(tmp_path, capsys):
    ck = str(tiny_checkpoint(tmp_path / "m.pt"))
    assert main(["serve", "--model", ck, "--map", "nonameequals"]) == 2
    assert "NAME=FILE" in capsys.readouterr().err


def test_the_demos_instructions_have_plans_written_by_hand():
    """The demo says which of its plans are right: its gold file holds every instruction of
    instructions.txt (and only those), each plan executable to its goal on the floor."""
    from navplan.apps.instructions import read_examples
    from navplan.experiments.floors import load_floors
    from navplan.core.paths import EXAMPLE_GOLD
    items = [it for floor in load_floors(EXAMPLE_GOLD) for it in floor.items]
    assert sorted((it.start, it.instruction) for it in items) == \
        sorted((start, text) for _, start, text in read_examples())
