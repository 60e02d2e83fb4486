"""The README's results table is the one `navplan reproduce` wrote (scripts/readme_table.py)."""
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
