"""The documents users read: their results tables are the ones `navplan reproduce` wrote
(scripts/readme_table.py), their code blocks run as written, and their links resolve."""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from readme_table import BEGIN, END, splice  # noqa: E402


def test_results_tables_are_the_tables_reproduce_wrote():
    for doc in ("results/README.md", "README.md"):
        proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "readme_table.py"),
                               "--readme", doc, "--check"],
                              cwd=ROOT, capture_output=True, text=True)
        assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "(scripts/readme_table.py) -->" in (ROOT / "results" / "README.md").read_text()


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


# ------------------------------------------------------------------ the pages' commands
#
# The pages: README.md, every docs/*.md and results/README.md. Their blocks run as written, a
# page's in order in one scratch directory of its own that stands in for the repository's root
# (src/, scripts/, configs/ and data/ linked, results/ copied where a block reads it, the
# dataset at ../shared/zang2018 as the default --data has it, `navplan` and `python` on PATH as
# after `source .venv/bin/activate`), so a later block may read what an earlier one wrote:
#     ```sh       runs with bash -euo pipefail
#     ```python   runs with this interpreter
#     ```yaml     is written to NAME when the line before its fence is
#                     <!-- readme-test: file: NAME -->
# unless the line before the fence is the marker
#     <!-- readme-test: skip: <why> -->
# A block that reads Zang et al.'s dataset says so with
#     <!-- readme-test: data: <what it reads> -->
# and runs where the dataset is (NAVPLAN_DATA, else ../shared/zang2018), else skips saying why:
# the README promises that Python and the package index are enough for the rest.
# A fence without a language is output or a listing and is never run; any other language, or a
# yaml block with neither marker, fails test_every_code_block_is_run_or_says_why.

PAGES = ["README.md", *sorted(str(p.relative_to(ROOT)) for p in (ROOT / "docs").glob("*.md")),
         "results/README.md"]
MARKER = re.compile(r"^<!-- readme-test: (?P<kind>skip|file|data): (?P<arg>\S.*?) -->$")
FENCE = re.compile(r"^```(?P<lang>\w*)\s*$")
RUN_LANGS = ("sh", "python")


def blocks(text: str) -> list[dict]:
    """The fenced blocks of a Markdown text: lang, code, first line number, skip reason, file."""
    out, lines, i, marker = [], text.splitlines(), 0, None
    while i < len(lines):
        m = FENCE.match(lines[i])
        if m:
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            out.append({"lang": m["lang"], "code": "\n".join(lines[i + 1:j]) + "\n",
                        "line": i + 1,
                        "skip": marker["arg"] if marker and marker["kind"] == "skip" else None,
                        "file": marker["arg"] if marker and marker["kind"] == "file" else None,
                        "data": marker["arg"] if marker and marker["kind"] == "data" else None})
            marker, i = None, j + 1
            continue
        mk = MARKER.match(lines[i].strip())
        if mk:
            marker = mk
        elif lines[i].strip():
            assert marker is None, f"line {i}: a readme-test marker not right before a fence"
        elif "readme-test" in lines[i]:
            raise AssertionError(f"line {i + 1}: malformed readme-test marker")
        i += 1
    return out


def test_blocks_convention():
    text = ("intro\n```sh\necho run\n```\n<!-- readme-test: skip: too slow -->\n```sh\nsleep 9\n"
            "```\n```python\nprint(1)\n```\n```\nplain\n```\n"
            "<!-- readme-test: file: a.yaml -->\n```yaml\nk: v\n```\n")
    b = blocks(text)
    assert [(x["lang"], x["skip"], x["file"], x["line"]) for x in b] == [
        ("sh", None, None, 2), ("sh", "too slow", None, 6), ("python", None, None, 9),
        ("", None, None, 12), ("yaml", None, "a.yaml", 16)]
    assert b[0]["code"] == "echo run\n" and b[4]["code"] == "k: v\n"
    with pytest.raises(AssertionError, match="not right before a fence"):
        blocks("<!-- readme-test: skip: x -->\ntext\n```sh\nls\n```\n")
    (d,) = blocks("<!-- readme-test: data: dev.answer -->\n```sh\nnavplan data report\n```\n")
    assert d["data"] == "dev.answer" and d["skip"] is None and runs(d)


DATA = Path(os.environ.get("NAVPLAN_DATA", ROOT.parent / "shared" / "zang2018"))
HAS_DATA = (DATA / "train.instruction").is_file()

PAGE_BLOCKS = {page: blocks((ROOT / page).read_text(encoding="utf-8")) for page in PAGES}


def runs(block: dict) -> bool:
    """Whether the test does something with a block: runs it, or writes it for later ones."""
    return block["skip"] is None and (block["lang"] in RUN_LANGS or block["file"] is not None)


STEPS = {page: [b for b in bs if runs(b)] for page, bs in PAGE_BLOCKS.items()}


def test_every_code_block_is_run_or_says_why():
    assert {"README.md", "docs/maps.md", "docs/translating.md", "results/README.md"} <= set(PAGES)
    for page, bs in PAGE_BLOCKS.items():
        for b in bs:
            where = f"{page}:{b['line']}"
            assert b["lang"] in (*RUN_LANGS, "yaml", ""), f"{where}: a ```{b['lang']} block"
            if b["lang"] == "yaml":
                assert b["skip"] or b["file"], f"{where}: a yaml block names no file and no skip"
            if b["file"]:
                assert b["lang"] == "yaml" and re.fullmatch(r"[\w.-]+", b["file"]), where
            if b["skip"]:
                assert len(b["skip"]) > 5, f"{where}: explain the skip"


def test_readme_skips_are_few_and_explained():
    sh = [b for b in PAGE_BLOCKS["README.md"] if b["lang"] == "sh"]
    run = [b for b in sh if b["skip"] is None]
    assert len(run) >= 4 and all("navplan" in b["code"] for b in run)
    assert len(run) > len(sh) - len(run)


def _scratch(tmp: Path, page: str) -> tuple[Path, dict]:
    """A directory standing in for the repository's root, and the environment to run in."""
    cwd = tmp / "repo"
    cwd.mkdir(parents=True)
    for name in ("src", "scripts", "configs", "data"):
        (cwd / name).symlink_to(ROOT / name)
    if any("results/" in b["code"] for b in STEPS[page]):
        shutil.copytree(ROOT / "results", cwd / "results")   # blocks may write beside it
    data = DATA
    (tmp / "shared").mkdir()
    (tmp / "shared" / "zang2018").symlink_to(data.resolve())
    bin_dir = tmp / "bin"
    bin_dir.mkdir()
    for name, cmd in (("navplan", f'"{sys.executable}" -m navplan.apps.cli'),
                      ("python", f'"{sys.executable}"')):
        (bin_dir / name).write_text(f'#!/bin/sh\nexec {cmd} "$@"\n')
        (bin_dir / name).chmod(0o755)
    env = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}",
               PYTHONPATH=str(ROOT / "src"), MPLBACKEND="Agg", NAVPLAN_DATA=str(data))
    return cwd, env


@pytest.fixture(scope="session")
def page_runner(tmp_path_factory):
    """Runs block i of a page after the page's earlier blocks, in the page's own directory."""
    state: dict[str, dict] = {}

    def step(page: str, block: dict, cwd: Path, env: dict) -> subprocess.CompletedProcess:
        if block["file"]:
            (cwd / block["file"]).write_text(block["code"], encoding="utf-8")
            return subprocess.CompletedProcess([], 0, "", "")
        cmd = (["bash", "-euo", "pipefail", "-c", block["code"]] if block["lang"] == "sh"
               else [sys.executable, "-c", block["code"]])
        return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True,
                              timeout=900, stdin=subprocess.DEVNULL)

    def run(page: str, index: int) -> subprocess.CompletedProcess:
        if page not in state:
            slug = re.sub(r"\W+", "-", page)
            cwd, env = _scratch(tmp_path_factory.mktemp(slug), page)
            state[page] = {"cwd": cwd, "env": env, "done": 0}
        st = state[page]
        while st["done"] < index:          # what a reader ran before this block, once
            earlier = STEPS[page][st["done"]]
            if earlier["data"] and not HAS_DATA:
                st["done"] += 1
                continue
            proc = step(page, earlier, st["cwd"], st["env"])
            assert proc.returncode == 0, f"{page}:{earlier['line']}, run before, failed"
            st["done"] += 1
        proc = step(page, STEPS[page][index], st["cwd"], st["env"])
        st["done"] = max(st["done"], index + 1)
        return proc

    return run


@pytest.mark.parametrize("page,index", [
    pytest.param(p, i, id=f"{p}-line{b['line']}") for p in PAGES for i, b in enumerate(STEPS[p])])
def test_page_block_runs_as_written(page, index, page_runner):
    block = STEPS[page][index]
    if block["data"] and not HAS_DATA:
        pytest.skip(f"{page}:{block['line']} reads the dataset ({block['data']}), which is not "
                    f"at {DATA}: set NAVPLAN_DATA to Zang et al.'s data folder to run it")
    proc = page_runner(page, index)
    assert proc.returncode == 0, (f"{page}: the block at line {block['line']} failed:\n"
                                  f"{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    assert "Traceback" not in proc.stderr


# ------------------------------------------------------------------ links and anchors

LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\((?P<target>[^)\s]+)(?:\s+\"[^\"]*\")?\)"
                  r"|<(?:img|a)\s[^>]*?(?:src|href)=\"(?P<html>[^\"]+)\"")
LINKED = ["README.md", *PAGES[1:], "CHANGELOG.md"]


def github_anchor(heading: str) -> str:
    """The id GitHub gives a heading: lower case, markup and punctuation dropped, spaces -> '-'."""
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading.strip().lower())  # a link: its words
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path: Path) -> set[str]:
    seen: dict[str, int] = {}
    out = set()
    in_fence = False
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("```"):
            in_fence = not in_fence
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if m and not in_fence:
            a = github_anchor(m[1])
            n = seen.get(a, 0)
            seen[a] = n + 1
            out.add(a if n == 0 else f"{a}-{n}")
    return out


def test_github_anchor():
    assert github_anchor("Counting levers on dev: 20 epochs, 1–2 seeds, dev only") == \
        "counting-levers-on-dev-20-epochs-12-seeds-dev-only"
    assert github_anchor("Driving a robot: ~/path and ~/goal") == "driving-a-robot-path-and-goal"
    assert github_anchor("The `navplan` command (CLI)") == "the-navplan-command-cli"


def links(text: str) -> list[tuple[int, str]]:
    out, in_fence = [], False
    for n, line in enumerate(text.splitlines(), 1):
        if line.startswith("```"):
            in_fence = not in_fence
            continue
        if not in_fence:
            out += [(n, m["target"] or m["html"]) for m in LINK.finditer(re.sub(r"`[^`]*`", "", line))]
    return out


def test_links_finds_markdown_and_html_links():
    text = ("see [a](docs/a.md#x) and ![p](img.png \"t\") `[not](code.md)`\n"
            '<img src="pic.png" width="3">\n```\n[in](fence.md)\n```\n')
    assert links(text) == [(1, "docs/a.md#x"), (1, "img.png"), (2, "pic.png")]


@pytest.mark.parametrize("doc", LINKED)
def test_relative_links_and_anchors_resolve(doc):
    path = ROOT / doc
    bad = []
    for line, target in links(path.read_text(encoding="utf-8")):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target):      # https:, mailto: ...
            continue
        file, _, anchor = target.partition("#")
        dest = (path.parent / file).resolve() if file else path
        if not dest.is_relative_to(ROOT):
            bad.append(f"{doc}:{line}: {target}: outside the repository")
        elif not dest.exists():
            bad.append(f"{doc}:{line}: {target}: no such file")
        elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
            bad.append(f"{doc}:{line}: {target}: no heading with that anchor")
    assert not bad, "\n".join(bad)
