"""src/ passes the project's lint (ruff with the rules of pyproject.toml's [tool.ruff.lint]:
unused imports and variables, undefined names, syntax errors), so a leftover import or a
variable nothing reads fails the suite, not a reviewer's eye; and its type checker (mypy with
the settings of [tool.mypy]: an Optional value used as if it were there, a wrong return type),
so a None that can reach an attribute fails the suite too."""
from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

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


needs_mypy = pytest.mark.skipif(
    importlib.util.find_spec("mypy") is None,
    reason="mypy is not installed: `make install` installs it with the test extra "
           "(pip install -c constraints.txt -e '.[test]')")


@needs_mypy
def test_src_is_clean_under_the_type_checker():
    # [tool.mypy] names what it checks (src/navplan) and keeps its cache in .mypy_cache, so a
    # second run reads only the modules that changed
    run = subprocess.run([sys.executable, "-m", "mypy"], cwd=REPO, capture_output=True,
                         text=True, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr


@needs_mypy
def test_the_type_checker_finds_what_it_is_for(tmp_path):
    # the same settings on a file that adds to a value that may be None fail
    bad = tmp_path / "bad.py"
    bad.write_text("def f(x: int | None) -> int:\n    return x + 1\n")
    run = subprocess.run([sys.executable, "-m", "mypy", "--config-file",
                          str(REPO / "pyproject.toml"), "--cache-dir", str(tmp_path / "cache"),
                          str(bad)], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert run.returncode == 1 and "[operator]" in run.stdout, run.stdout + run.stderr
