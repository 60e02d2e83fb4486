"""A failed write loses nothing: every file navplan writes goes through navplan.core.files (a
temporary file in the same folder, fsync, rename), so a full disk leaves the old file whole and
no partial one; `show --out` refuses a folder with files in it unless --force, writes all its
files or none, and replaces a symlink in the folder rather than follow it out.

A full disk is made real with RLIMIT_FSIZE in a child process: each write past the limit fails
with EFBIG, as writes on a full file system fail with ENOSPC."""
from __future__ import annotations

import errno
import json
import os
import resource
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from navplan.core.errors import NavplanError
from navplan.core.files import staged_folder, write_all_atomic, write_atomic
from conftest import EXAMPLES, tiny_checkpoint

FLOOR = str(EXAMPLES / "floor.json")
ROOT = Path(__file__).resolve().parents[1]


def leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.startswith("."))


# ------------------------------------------------------------------------ the helper

@settings(max_examples=60, deadline=None)
@given(old=st.binary(max_size=200), new=st.binary(min_size=1, max_size=400),
       fail_at=st.integers(0, 400))
def test_a_write_failing_anywhere_leaves_the_old_file_whole(tmp_path_factory, old, new,
                                                             fail_at):
    d = tmp_path_factory.mktemp("w")
    target = d / "f.bin"
    target.write_bytes(old)

    def writer(f):
        f.write(new[:fail_at])
        if fail_at < len(new):
            raise OSError(errno.ENOSPC, "No space left on device")
        f.write(new[fail_at:])
    if fail_at < len(new):
        with pytest.raises(NavplanError, match=r"f.bin: cannot write: No space left on device "
                                               r"\(nothing was changed\)"):
            write_atomic(target, writer)
        assert target.read_bytes() == old
    else:
        write_atomic(target, writer)
        assert target.read_bytes() == new
    assert leftovers(d) == []


def test_all_or_none(tmp_path):
    (tmp_path / "a").write_text("old a")

    def broken(f):
        raise OSError(errno.ENOSPC, "No space left on device")
    with pytest.raises(NavplanError, match="b: cannot write"):
        write_all_atomic([(tmp_path / "a", "new a"), (tmp_path / "b", broken)])
    assert (tmp_path / "a").read_text() == "old a" and not (tmp_path / "b").exists()
    assert leftovers(tmp_path) == []


def test_a_symlink_is_replaced_not_followed(tmp_path):
    outside = tmp_path / "outside.json"
    outside.write_text("precious")
    inside = tmp_path / "out"
    inside.mkdir()
    (inside / "attention.json").symlink_to(outside)
    write_atomic(inside / "attention.json", "{}")
    assert outside.read_text() == "precious"
    assert not (inside / "attention.json").is_symlink()
    with staged_folder(inside) as stage:      # the same through a staged folder
        (inside / "map.png").symlink_to(outside)
        write_atomic(stage / "map.png", b"png")
    assert outside.read_text() == "precious" and (inside / "map.png").read_bytes() == b"png"


def test_a_new_file_gets_the_usual_mode(tmp_path):
    write_atomic(tmp_path / "f", "x")
    umask = os.umask(0)
    os.umask(umask)
    assert (tmp_path / "f").stat().st_mode & 0o777 == 0o666 & ~umask


# ------------------------------------------------------------------------ on a full disk

def navplan_with_file_limit(args, limit: int, cwd: Path):
    """`navplan ARGS` in a child whose every file may hold at most ``limit`` bytes."""
    def limited():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # EFBIG, not death by signal
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "PYTHONDONTWRITEBYTECODE": "1",
           "OMP_NUM_THREADS": "1"}
    return subprocess.run([sys.executable, "-m", "navplan.apps.cli", *args], cwd=cwd,
                          capture_output=True, text=True, preexec_fn=limited, env=env,
                          timeout=300)


@pytest.mark.parametrize("command", [
    ["map", "convert", FLOOR, "{out}.yaml"],
    ["map", "convert", FLOOR, "{out}.json"],
    ["map", "export", FLOOR, "{out}.geojson", "--format", "nav2-route"],
])
def test_a_full_disk_loses_no_map_file(tmp_path, command):
    suffix = Path(command[3]).suffix
    out = tmp_path / f"out{suffix}"
    args = [a.replace("{out}" + suffix, str(out)) for a in command]
    # --force over an old file: the old file stays whole
    out.write_text("old content\n")
    r = navplan_with_file_limit([*args, "--force"], 500, tmp_path)
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and str(out) in r.stderr and "nothing was changed" in \
        r.stderr, r.stderr
    assert out.read_text() == "old content\n" and leftovers(tmp_path) == []
    # no old file: none is left behind, so the rerun does not say "the output file exists"
    out.unlink()
    r = navplan_with_file_limit(args, 500, tmp_path)
    assert r.returncode == 2 and not out.exists() and leftovers(tmp_path) == []
    r = navplan_with_file_limit(args, 10_000_000, tmp_path)
    assert r.returncode == 0 and out.stat().st_size > 500, r.stderr


def test_a_full_disk_during_show_leaves_the_folder_as_it_was(tmp_path):
    ck = tiny_checkpoint(tmp_path / "m.pt")
    pics = tmp_path / "pics"
    pics.mkdir()
    (pics / "map.png").write_bytes(b"old picture")
    r = navplan_with_file_limit(["show", "--model", str(ck), "--map", FLOOR, "--start", "O-0",
                                 "--out", str(pics), "--force", "go out and turn left"],
                                20_000, tmp_path)
    assert r.returncode == 2, r.stderr
    err = [ln for ln in r.stderr.splitlines() if ln.startswith("navplan:")]
    assert len(err) == 1 and str(pics) in err[0] and "cannot write" in err[0], r.stderr
    assert ".navplan-" not in err[0]       # the file's own name, not the staging folder's
    assert sorted(p.name for p in pics.iterdir()) == ["map.png"]
    assert (pics / "map.png").read_bytes() == b"old picture"


# ------------------------------------------------------------------------ show --out

def test_show_refuses_a_folder_with_files_unless_forced(tmp_path, capsys, monkeypatch):
    from navplan.api import Navigator
    from navplan.apps.cli import main
    ck = tiny_checkpoint(tmp_path / "m.pt")
    pics = tmp_path / "pics"
    pics.mkdir()
    (pics / "mine.txt").write_text("keep")
    outside = tmp_path / "outside.json"
    outside.write_text("precious")
    (pics / "attention.json").symlink_to(outside)
    load = Navigator.load

    def no_model(*a, **k):
        raise AssertionError("the model was loaded for an output show refuses")
    monkeypatch.setattr(Navigator, "load", no_model)
    argv = ["show", "--model", str(ck), "--map", FLOOR, "--start", "O-0", "--out", str(pics),
            "go out and turn left"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "the folder is not empty" in err and "--force" in err
    monkeypatch.setattr(Navigator, "load", load)
    assert main([*argv, "--force"]) == 0
    assert outside.read_text() == "precious"              # the link was not followed
    assert not (pics / "attention.json").is_symlink()
    assert json.loads((pics / "attention.json").read_text())["words"]
    assert (pics / "mine.txt").read_text() == "keep" and leftovers(pics) == []
    assert main(argv[:-3] + ["--out", str(tmp_path / "new"), argv[-1]]) == 0   # a new folder


# ------------------------------------------------------------------------ the other writers

def failing_disk(monkeypatch):
    """Every write through navplan.core.files fails as on a full disk."""
    import navplan.core.files as files
    real = files._Recording.write

    def write(self, data):
        self.failed = OSError(errno.ENOSPC, "No space left on device")
        raise self.failed
    monkeypatch.setattr(files._Recording, "write", write)
    return real


@pytest.mark.parametrize("writer", ["checkpoint", "predictions", "map", "cache entry"])
def test_every_writer_keeps_the_old_file_on_a_full_disk(tmp_path, monkeypatch, writer):
    import torch
    from navplan.translate.checkpoint import save_atomic
    from navplan.decode import Plan
    from navplan.experiments.evaluate import write_predictions
    from navplan.maps.mapfile import load_map, save_map
    target = tmp_path / {"checkpoint": "best.pt", "predictions": "dev.txt", "map": "m.yaml",
                         "cache entry": "entry.json"}[writer]
    target.write_text("old\n")
    failing_disk(monkeypatch)
    with pytest.raises(NavplanError, match="No space left on device"):
        if writer == "checkpoint":
            save_atomic({"w": torch.zeros(3)}, target)
        elif writer == "predictions":
            write_predictions(target, [Plan(["ool", "cf"])])
        elif writer == "map":
            save_map(load_map(FLOOR), target)
        else:
            write_atomic(target, json.dumps({"metrics": {}}))
    assert target.read_text() == "old\n" and leftovers(tmp_path) == []
