"""The ROS 2 package in ros2/navplan_ros: package.xml, setup.py/setup.cfg, the launch file and
the parameters file, checked against the node they wrap (navplan.apps.ros), and built with
colcon in a temporary workspace, whose navplan_node is then started the way `ros2 run` does.

What needs a tool skips, saying which, where it is missing: catkin_pkg and colcon come with the
`dev` extra (make install), rclpy with `ros`; launch and launch_ros are no wheels on the package
index, so the launch file is checked by reading it, and run only where a ROS 2 distribution is
installed. Nothing is downloaded here."""
from __future__ import annotations

import ast
import configparser
import importlib.util
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import textwrap
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

import navplan
from navplan.apps.ros.parameters import PARAMETERS
from navplan.decode.dispatch import BEAM_SETTINGS

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "ros2" / "navplan_ros"
NAME = "navplan_ros"
EXECUTABLE = "navplan_node"
PARAMS = PKG / "config" / "navplan.params.yaml"
LAUNCH = PKG / "launch" / "navplan.launch.py"
# the node's modules: node.py and those it is split into (markers, poses, messages, parameters)
NODE_MODULES = sorted((ROOT / "src" / "navplan" / "apps" / "ros").glob("*.py"))
FLOOR = ROOT / "src" / "navplan" / "examples" / "floor.json"
DEV_HINT = "pip install -e '.[dev]' (make install installs it)"
START_TIMEOUT = 180.0   # a model load on a loaded 2-core machine


def manifest() -> ET.Element:
    return ET.parse(PKG / "package.xml").getroot()


def setup_data():
    """What setup.py hands setuptools, as colcon reads it: run up to setup()'s arguments."""
    import setuptools  # noqa: F401  (puts setuptools' distutils in place)
    from distutils.core import run_setup
    cwd = os.getcwd()
    os.chdir(PKG)           # its globs are relative, as colcon runs it
    try:
        return run_setup("setup.py", stop_after="init")
    finally:
        os.chdir(cwd)


def imported_modules(path: Path) -> set[str]:
    """The top-level modules a file imports anywhere (lazy imports too), less the standard
    library's and relative ones."""
    out = set()
    for n in ast.walk(ast.parse(path.read_text())):
        if isinstance(n, ast.Import):
            out |= {a.name.split(".")[0] for a in n.names}
        elif isinstance(n, ast.ImportFrom) and n.level == 0:
            out.add(n.module.split(".")[0])
    return out - set(sys.stdlib_module_names) - {"__future__"}


# ------------------------------------------------------------------ package.xml

def test_package_xml_is_format_3_with_what_rep_149_requires():
    root = manifest()
    assert root.tag == "package" and root.get("format") == "3"
    # the schema's order: name, version, description first
    assert [c.tag for c in root][:3] == ["name", "version", "description"]
    assert root.findtext("name") == NAME
    assert root.findtext("version") == navplan.__version__, "the release it wraps"
    assert root.findtext("description").strip()
    m = root.find("maintainer")
    assert m is not None and m.text.strip() and re.fullmatch(r"[^@\s]+@[^@\s]+\.\w+", m.get("email"))
    assert root.findtext("license").strip()
    assert root.findtext("export/build_type") == "ament_python"
    # the schema reference, which ament_xmllint validates against in a ROS workspace
    assert 'href="http://download.ros.org/schema/package_format3.xsd"' in \
        (PKG / "package.xml").read_text().split("<package", 1)[0]


def test_exec_depends_cover_what_the_node_and_launch_file_import():
    """Every ROS package the node's modules (apps/ros/) and the launch file import, lazy ones
    too, is an exec_depend, so rosdep in a workspace installs them."""
    depends = {e.text for e in manifest().iter("exec_depend")}
    node = set().union(*(imported_modules(p) for p in NODE_MODULES))
    assert {"rclpy", "std_msgs", "geometry_msgs", "nav_msgs", "visualization_msgs",
            "rcl_interfaces", "tf2_ros"} <= node       # the check itself sees them
    assert node <= depends, node - depends
    launch = imported_modules(LAUNCH)
    assert {"launch", "launch_ros", "ament_index_python"} == launch
    assert launch <= depends
    assert {e.text for e in manifest().iter("test_depend")}


def test_catkin_pkg_parses_and_validates_package_xml():
    package = pytest.importorskip("catkin_pkg.package", reason=f"catkin_pkg: {DEV_HINT}")
    warnings: list[str] = []
    pkg = package.parse_package(str(PKG), warnings=warnings)
    pkg.validate(warnings=warnings)     # raises InvalidPackage on what REP 149 forbids
    assert warnings == []
    assert (pkg.name, pkg.version, pkg.package_format) == (NAME, navplan.__version__, 3)
    assert pkg.get_build_type() == "ament_python"
    assert {d.name for d in pkg.exec_depends} >= {"rclpy", "std_msgs", "geometry_msgs",
                                                   "nav_msgs", "visualization_msgs"}


# ------------------------------------------------------------------ setup.py, setup.cfg

def test_setup_installs_the_script_where_ros2_run_looks_and_the_shared_files():
    dist = setup_data()
    assert dist.metadata.name == NAME and dist.metadata.version == navplan.__version__
    assert dist.entry_points["console_scripts"] == [f"{EXECUTABLE} = {NAME}.main:main"]
    installed = {(dest, src) for dest, files in dist.data_files for src in files}
    assert installed == {
        ("share/ament_index/resource_index/packages", f"resource/{NAME}"),
        (f"share/{NAME}", "package.xml"),
        (f"share/{NAME}/launch", "launch/navplan.launch.py"),
        (f"share/{NAME}/config", "config/navplan.params.yaml")}
    assert all((PKG / src).is_file() for _, src in installed)
    cfg = configparser.ConfigParser()
    cfg.read(PKG / "setup.cfg")
    # ros2 run <package> <executable> runs <prefix>/lib/<package>/<executable>
    assert cfg["develop"]["script_dir"] == cfg["install"]["install_scripts"] == \
        f"$base/lib/{NAME}"


def _wrapper():
    spec = importlib.util.spec_from_file_location(f"{NAME}_main", PKG / NAME / "main.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_navplan_node_is_navplan_ros(monkeypatch):
    import navplan.apps.cli as cli
    seen = []
    monkeypatch.setattr(cli, "main", lambda argv: seen.append(argv) or 0)
    argv = ["--map", "floor.json", "--ros-args", "--params-file", "p.yaml", "-r", "__ns:=/r1"]
    assert _wrapper().main(argv) == 0 and seen == [["ros", *argv]]


def test_navplan_node_without_navplan_says_what_to_install(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "navplan.apps.cli", None)    # makes the import fail
    assert _wrapper().main([]) == 2
    err = capsys.readouterr().err
    assert "navplan Python package is not importable" in err and "navplan[ros]" in err


# ------------------------------------------------------------------ the parameters file

def test_params_yaml_is_every_parameter_at_its_default():
    """Keys in parameters.py's order, values and their types (a 3 is no 3.0, false no 0), and
    each one's description in the comment above it; beam search's are left to the checkpoint."""
    doc = yaml.safe_load(PARAMS.read_text())
    assert list(doc) == ["/**"] and list(doc["/**"]) == ["ros__parameters"]
    values = doc["/**"]["ros__parameters"]
    assert list(values) == [p.name for p in PARAMETERS]
    for p in PARAMETERS:
        assert type(values[p.name]) is type(p.default) and values[p.name] == p.default, p.name
    assert not set(values) & set(BEAM_SETTINGS)
    comments, lines = {}, PARAMS.read_text().splitlines()
    for i, line in enumerate(lines):
        if m := re.fullmatch(r" {4}(\w+): .*", line):
            j = i
            while lines[j - 1].startswith("    # "):
                j -= 1
            comments[m[1]] = " ".join(x[6:] for x in lines[j:i])
    assert comments == {p.name: p.described() + ("; read-only" if p.read_only else "")
                        for p in PARAMETERS}


@pytest.fixture
def ros_domain(monkeypatch, tmp_path):
    """Localhost-only discovery in a random domain, logs in a temporary folder."""
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    monkeypatch.delenv("ROS_STATIC_PEERS", raising=False)
    monkeypatch.setenv("ROS_DOMAIN_ID", str(random.SystemRandom().randint(1, 99)))
    monkeypatch.setenv("ROS_LOG_DIR", str(tmp_path / "roslog"))


def test_params_yaml_as_rcl_reads_it(ros_domain):
    """The file through rcl's own parser (--params-file): each value arrives with its type."""
    pytest.importorskip("rclpy", reason="rclpy: pip install -e '.[ros]'")
    import rclpy
    from rclpy.context import Context
    from rclpy.signals import SignalHandlerOptions
    ctx = Context()
    rclpy.init(args=["navplan", "--ros-args", "--params-file", str(PARAMS)], context=ctx,
               signal_handler_options=SignalHandlerOptions.NO)
    try:
        node = rclpy.create_node("navplan", context=ctx, enable_rosout=False,
                                 start_parameter_services=False,
                                 automatically_declare_parameters_from_overrides=True)
        # rclpy declares its own (use_sim_time, ...) beside them
        got = {p.name: node.get_parameter(p.name).value for p in PARAMETERS}
        node.destroy_node()
    finally:
        rclpy.shutdown(context=ctx)
    assert got == {p.name: p.default for p in PARAMETERS}
    assert {n: type(v) for n, v in got.items()} == {p.name: type(p.default) for p in PARAMETERS}


# ------------------------------------------------------------------ the launch file

def test_launch_file_names_the_package_executable_and_parameters_file():
    """Read, not run (launch and launch_ros come with a ROS 2 distribution): its names are
    the package's, it declares the map argument and hands the node both parameter sources."""
    tree = ast.parse(LAUNCH.read_text())
    consts = {t.id: n.value.value for n in tree.body if isinstance(n, ast.Assign)
              for t in n.targets if isinstance(n.value, ast.Constant)}
    assert consts["PACKAGE"] == NAME and consts["EXECUTABLE"] == EXECUTABLE
    assert (PKG / "config" / consts["PARAMS_FILE"]).is_file()
    assert [n.name for n in tree.body if isinstance(n, ast.FunctionDef)] == \
        ["generate_launch_description"]
    calls = [n for n in ast.walk(tree) if isinstance(n, ast.Call)
             and isinstance(n.func, ast.Name)]
    args = [c.args[0].value for c in calls if c.func.id == "DeclareLaunchArgument"]
    assert args == ["map", "params_file", "namespace"]
    map_arg = next(c for c in calls if c.func.id == "DeclareLaunchArgument")
    assert "default_value" not in {k.arg for k in map_arg.keywords}, "the map is required"
    (node,) = [c for c in calls if c.func.id == "Node"]
    kw = {k.arg: k.value for k in node.keywords}
    assert ast.unparse(kw["package"]) == "PACKAGE" and ast.unparse(kw["executable"]) == \
        "EXECUTABLE"
    assert ast.unparse(kw["parameters"]).startswith("[LaunchConfiguration('params_file'), "
                                                    "{'map': ")


def test_launch_file_builds_its_description(monkeypatch, tmp_path):
    """With a ROS 2 distribution's launch and launch_ros: the description it returns."""
    launch = pytest.importorskip("launch", reason="launch (and launch_ros) are no wheels on "
                                 "the package index: needs a ROS 2 distribution")
    if not hasattr(launch, "LaunchDescription"):
        pytest.skip("the 'launch' importable here is not ROS 2's launch (PyPI's 'launch' is "
                    "another project)")
    pytest.importorskip("launch_ros", reason="launch_ros: needs a ROS 2 distribution")
    from launch.actions import DeclareLaunchArgument
    from launch_ros.actions import Node
    # the ament index as an installed workspace has it: the marker and the share folder
    (tmp_path / "share" / "ament_index" / "resource_index" / "packages").mkdir(parents=True)
    (tmp_path / "share" / "ament_index" / "resource_index" / "packages" / NAME).touch()
    (tmp_path / "share" / NAME).mkdir()
    monkeypatch.setenv("AMENT_PREFIX_PATH", str(tmp_path))
    spec = importlib.util.spec_from_file_location("navplan_launch", LAUNCH)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    ld = mod.generate_launch_description()
    assert isinstance(ld, launch.LaunchDescription)
    assert [a.name for a in ld.entities if isinstance(a, DeclareLaunchArgument)] == \
        ["map", "params_file", "namespace"]
    assert sum(isinstance(a, Node) for a in ld.entities) == 1


# ------------------------------------------------------------------ colcon

def _colcon(*args, cwd, timeout=120) -> subprocess.CompletedProcess:
    # colcon's own log folder would land in cwd: not in the checkout
    return subprocess.run([sys.executable, "-m", "colcon", "--log-base", os.devnull, *args],
                          cwd=cwd, capture_output=True, text=True, timeout=timeout,
                          stdin=subprocess.DEVNULL)


@pytest.fixture(scope="module")
def colcon():
    for mod, why in (("colcon_core", "colcon-core"), ("colcon_ros", "colcon-ros"),
                     ("colcon_python_setup_py", "colcon-python-setup-py"),
                     ("colcon_package_information", "colcon-package-information"),
                     ("colcon_package_selection", "colcon-package-selection")):
        pytest.importorskip(mod, reason=f"{why}: {DEV_HINT}")


def test_colcon_finds_the_package_as_ament_python(colcon):
    """colcon's discovery over the whole checkout finds this one package, of the ROS type
    (package.xml's build_type), not the navplan project itself."""
    proc = _colcon("list", "--base-paths", str(ROOT), cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines() == [f"{NAME}\t{PKG}\t(ros.ament_python)"], proc.stdout


@pytest.fixture(scope="module")
def workspace(colcon, tmp_path_factory):
    """A colcon workspace with the package in src/, built (about 5 s)."""
    ws = tmp_path_factory.mktemp("ws")
    shutil.copytree(PKG, ws / "src" / NAME)
    proc = _colcon("build", "--packages-select", NAME, "--event-handlers", "console_direct+",
                   cwd=ws)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return ws


def test_colcon_build_installs_what_ros2_run_and_launch_read(workspace):
    prefix = workspace / "install" / NAME
    script = prefix / "lib" / NAME / EXECUTABLE
    assert script.is_file() and os.access(script, os.X_OK)
    assert (prefix / "share" / "ament_index" / "resource_index" / "packages" / NAME).is_file()
    for rel in ("package.xml", "launch/navplan.launch.py", "config/navplan.params.yaml"):
        assert (prefix / "share" / NAME / rel).read_bytes() == (PKG / rel).read_bytes(), rel
    assert script.read_text().startswith(f"#!{sys.executable}")


def test_built_node_starts_as_ros2_run_starts_it(workspace, ros_domain, tmp_path):
    """install/setup.sh sourced, the prefix from the ament index (as `ros2 run` finds it), the
    installed parameters file, then a second one as the launch file adds its map: the node
    loads with the second file's map and start, and stops cleanly on SIGTERM."""
    pytest.importorskip("rclpy", reason="rclpy: pip install -e '.[ros]'")
    override = tmp_path / "override.yaml"
    override.write_text(textwrap.dedent(f"""\
        /**:
          ros__parameters:
            map: "{FLOOR}"
            start: "O-0"
        """))
    log = tmp_path / "node.log"
    script = textwrap.dedent(f"""\
        . install/setup.sh
        read -r prefix share < <("{sys.executable}" -c "from ament_index_python.packages import \\
        get_package_prefix as p, get_package_share_directory as s; print(p('{NAME}'), s('{NAME}'))")
        exec "$prefix/lib/{NAME}/{EXECUTABLE}" --ros-args \\
            --params-file "$share/config/navplan.params.yaml" --params-file "{override}"
        """)
    env = dict(os.environ, OMP_NUM_THREADS="1",
               PYTHONPATH=os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")]))
    with open(log, "w") as out:
        proc = subprocess.Popen(["bash", "-c", script], cwd=workspace, env=env, stdout=out,
                                stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + START_TIMEOUT
        while "ready:" not in log.read_text() and proc.poll() is None \
                and time.monotonic() < deadline:
            time.sleep(0.2)
        text = log.read_text()
        assert "ready:" in text, text[-3000:]
        assert "map example-floor (61 nodes), start O-0;" in text, text
        assert "answers on /navplan/plan" in text
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=30) == 0, log.read_text()[-3000:]
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    text = log.read_text()
    assert "navplan: stopped after 0 translation(s)" in text and "Traceback" not in text, text
