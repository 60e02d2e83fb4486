"""src/ passes the project's lint (ruff with the rules of pyproject.toml's [tool.ruff.lint]:
unused imports and variables, undefined names, syntax errors), so a leftover import or a
variable nothing reads fails the suite, not a reviewer's eye."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def test_src_is_clean_under_the_projects_lint():
    run = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "src"],
                         cwd=REPO, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr


def test_the_lint_finds_what_it_is_for(tmp_path):
    # the same command on a file with an unused import and an unread variable fails
    bad = tmp_path / "bad.py"
    bad.write_text("import os\n\n\ndef f():\n    x = 1\n")
    run = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "--config",
                          str(REPO / "pyproject.toml"), str(bad)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 1 and "F401" in run.stdout and "F841" in run.stdout, run.stdout
