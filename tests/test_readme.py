"""The README's results table is the one `navplan reproduce` wrote (scripts/readme_table.py)."""
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from readme_table import BEGIN, END, splice  # noqa: E402


def test_readme_table_is_results_table():
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "readme_table.py"), "--check"],
                          cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_splice_replaces_only_between_markers_and_drops_the_title():
    readme = f"intro\n{BEGIN}\nold table\n{END}\nafter\n"
    out = splice(readme, "# Table 1\n\n| a |\n")
    assert out == f"intro\n{BEGIN}\n| a |\n{END}\nafter\n"
    with pytest.raises(ValueError, match="exactly one"):
        splice("no markers", "# T\n| a |\n")


def test_check_compares_every_table_the_readme_names(tmp_path):
    from readme_table import main as readme_table, markers
    (tmp_path / "a.md").write_text("# T\n| a |\n")
    (tmp_path / "b.md").write_text("# T\n| b |\n")
    (b1, e1), (b2, e2) = markers(str(tmp_path / "a.md")), markers(str(tmp_path / "b.md"))
    readme = tmp_path / "README.md"
    readme.write_text(f"{b1}\n| a |\n{e1}\ntext\n{b2}\n| b |\n{e2}\n")
    assert readme_table(["--readme", str(readme), "--check"]) == 0
    (tmp_path / "b.md").write_text("# T\n| b changed |\n")
    assert readme_table(["--readme", str(readme), "--check"]) == 1
    assert readme_table(["--readme", str(readme), "--table", str(tmp_path / "b.md")]) == 0
    assert "| b changed |" in readme.read_text() and "| a |" in readme.read_text()


# ------------------------------------------------------------------ the README's commands
#
# Every ```sh block runs as written (bash -e, from a directory that holds the repository's
# src/ as the README assumes its root, with `navplan` on PATH as after `source
# .venv/bin/activate`), unless the line before its fence is the marker
#     <!-- readme-test: skip: <why> -->
# Every ```python block runs as written.

SKIP = re.compile(r"^<!-- readme-test: skip: (?P<why>\S.*?) -->$")
FENCE = re.compile(r"^```(?P<lang>\w*)\s*$")


def blocks(text: str) -> list[dict]:
    """The fenced blocks of a Markdown text: lang, code, first line number, skip reason."""
    out, lines, i, marker = [], text.splitlines(), 0, None
    while i < len(lines):
        m = FENCE.match(lines[i])
        if m:
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            out.append({"lang": m["lang"], "code": "\n".join(lines[i + 1:j]) + "\n",
                        "line": i + 1, "skip": marker})
            marker, i = None, j + 1
            continue
        sk = SKIP.match(lines[i].strip())
        if sk:
            marker = sk["why"]
        elif lines[i].strip():
            assert marker is None, f"README line {i}: a skip marker not right before a fence"
        elif "readme-test" in lines[i]:
            raise AssertionError(f"README line {i + 1}: malformed readme-test marker")
        i += 1
    return out


def test_blocks_convention():
    text = ("intro\n```sh\necho run\n```\n<!-- readme-test: skip: too slow -->\n```sh\nsleep 9\n"
            "```\n```python\nprint(1)\n```\n```\nplain\n```\n")
    b = blocks(text)
    assert [(x["lang"], x["skip"], x["line"]) for x in b] == [
        ("sh", None, 2), ("sh", "too slow", 6), ("python", None, 9), ("", None, 12)]
    assert b[0]["code"] == "echo run\n"
    with pytest.raises(AssertionError, match="not right before a fence"):
        blocks("<!-- readme-test: skip: x -->\ntext\n```sh\nls\n```\n")


README_BLOCKS = blocks((ROOT / "README.md").read_text(encoding="utf-8"))


def test_readme_skips_are_few_and_explained():
    sh = [b for b in README_BLOCKS if b["lang"] == "sh"]
    run = [b for b in sh if b["skip"] is None]
    assert run and all("navplan" in b["code"] for b in run)
    assert all(len(b["skip"]) > 5 for b in sh if b["skip"])


@pytest.fixture()
def readme_dir(tmp_path):
    """A scratch directory standing in for the repository root, and a `navplan` on PATH."""
    (tmp_path / "src").symlink_to(ROOT / "src")
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    shim = bin_dir / "navplan"
    shim.write_text(f'#!/bin/sh\nexec "{sys.executable}" -m navplan.apps.cli "$@"\n')
    shim.chmod(0o755)
    env = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}",
               PYTHONPATH=str(ROOT / "src"), MPLBACKEND="Agg")
    # the dataset where it lies beside the repository (the default ../shared/zang2018 is
    # relative to the root this scratch directory stands in for)
    env.setdefault("NAVPLAN_DATA", str(ROOT.parent / "shared" / "zang2018"))
    return tmp_path, env


@pytest.mark.parametrize("block", [b for b in README_BLOCKS
                                   if b["lang"] in ("sh", "python") and b["skip"] is None],
                         ids=lambda b: f"{b['lang']}-line{b['line']}")
def test_readme_block_runs_as_written(block, readme_dir):
    cwd, env = readme_dir
    cmd = (["bash", "-euo", "pipefail", "-c", block["code"]] if block["lang"] == "sh"
           else [sys.executable, "-c", block["code"]])
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, (f"README block at line {block['line']} failed:\n"
                                  f"{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    assert "Traceback" not in proc.stderr
