"""Names written in more than one place stay the same: the version, the cache directory, the
decoders the ROS node documents."""
import re
import tomllib
from pathlib import Path

import navplan
from navplan.core.config import DECODERS

ROOT = Path(__file__).resolve().parents[1]


def test_the_version_is_written_once():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert "version" not in project["project"] and "version" in project["project"]["dynamic"]
    assert project["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "navplan.__version__"}
    literal = re.compile(r"""["']\d+\.\d+\.\d+["']""")
    for f in (ROOT / "src" / "navplan").rglob("*.py"):
        if f.name != "__init__.py" or f.parent.name != "navplan":
            assert not literal.search(f.read_text()), f"a version literal in {f}"
    from navplan.apps.http.serve import create_app
    assert create_app(object(), max_body=0).version == navplan.__version__


def test_no_file_names_the_old_cache_directory():
    for name in ("Makefile", ".gitignore", "README.md"):
        assert ".navplan-cache" not in (ROOT / name).read_text(), name


def test_ros_node_documents_every_decoder():
    doc = (ROOT / "src" / "navplan" / "apps" / "ros" / "node.py").read_text().split('"""')[1]
    line = next(ln for ln in doc.splitlines() if ln.strip().startswith("decoder "))
    assert set(DECODERS) <= set(re.findall(r"[\w-]+", line)), line
