"""Splits on disk -> :class:`Example` objects and one :class:`Map` per map id.

Zang et al.'s layout: for each split, line-aligned ``.instruction``, ``.answer``, ``.mapname``
and (in the original release) ``.graph`` files. When ``.graph`` is missing, each map's graph is
rebuilt from the plans of all four splits (:func:`navplan.maps.graph.rebuild_maps`), written in
the original format to a cache directory, and the manifest says ``rebuilt`` — a label every
result carries, since rebuilt graphs are not the papers' experiment.
"""
from __future__ import annotations

import hashlib
import json
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path

from .landmarks import add_landmarks
from .tokenize import tokenize
from ..core.domain import BEHAVIOR_SET, GRAPH_MODES, PROTOCOLS
from ..core.errors import NavplanError
from ..core.files import write_atomic
from ..maps.graph import Map, parse_graph_line
from ..maps.layout import start_first as reorganize
from ..maps.rebuild import VERSION as REBUILD_VERSION, rebuild_graphs

SPLITS = ("train", "dev", "test", "test_diff_maps")
SPLIT_TITLES = {"train": "train", "dev": "dev", "test": "Test-Repeated",
                "test_diff_maps": "Test-New"}
DEFAULT_DATA = Path("../shared/zang2018")
WHERE_TO_GET = ("Zang et al.'s dataset (EMNLP 2018): the zip linked from the GitHub repository "
                "StanfordVL/behavioral_navigation_nlp, or the data/ folder of "
                "amarsdd/R-NET-Behavioral-Navigation. Point navplan at it with --data DIR or "
                "NAVPLAN_DATA=DIR.")
GRAPH_LABEL = {"original": "original graphs",
               ("coarse", "all-plans"): "COARSE REBUILT graphs, all plans (union of plan "
                                        "triplets; not the papers' graphs)",
               ("coarse", "leak-free"): "COARSE REBUILT graphs, leak-free (union of plan "
                                        "triplets; not the papers' graphs)",
               ("layout", "all-plans"): "LAYOUT REBUILT graphs, all plans (corridor positions "
                                        "from plans; not the papers' graphs)",
               ("layout", "leak-free"): "LAYOUT REBUILT graphs, leak-free (corridor positions "
                                        "from plans; not the papers' graphs)"}


@dataclass
class Example:
    split: str
    index: int            # 0-based line in the split's files
    instruction: str
    tokens: list[str]
    map_id: str
    start: str
    goal: str
    plan: list[str]       # n0 b1 n1 ... bk nk, as in the .answer file
    graph: Map | None = None  # the graph this example is translated on (see load_dataset)

    @property
    def behaviors(self) -> list[str]:
        return self.plan[1::2]


@dataclass
class Dataset:
    root: Path
    examples: dict[str, list[Example]]
    maps: dict[str, Map]
    manifest: dict = field(default_factory=dict)

    @property
    def graph_source(self) -> str:
        return self.manifest.get("graphs", "rebuilt")

    @property
    def graph_label(self) -> str:
        if self.graph_source == "original":
            return GRAPH_LABEL["original"]
        return GRAPH_LABEL[(self.manifest.get("rebuild", "coarse"),
                            self.manifest.get("protocol", "all-plans"))]

    @property
    def graph_tag(self) -> str:
        """A short name for file names: original, coarse, layout, coarse-all-plans, ..."""
        if self.graph_source == "original":
            return "original"
        mode = self.manifest.get("rebuild", "coarse")
        return mode if self.manifest.get("protocol") == "leak-free" else f"{mode}-all-plans"


def example_graph(ex: Example, maps: dict[str, Map] | None = None) -> Map:
    """The graph an example is translated on: its own (leak-free protocols give each evaluation
    example a graph without its own plan), else its map's."""
    if ex.graph is not None:
        return ex.graph
    if maps is None:
        raise NavplanError(f"example {ex.split}:{ex.index + 1} has no graph")
    return maps[ex.map_id]


def find_data_dir(explicit: str | os.PathLike | None = None) -> Path:
    """--data, else $NAVPLAN_DATA, else ../shared/zang2018 (the first one given is the one
    looked at); where it holds no split, say where to get the data."""
    if explicit:
        how, path = "--data", Path(explicit)
    elif os.environ.get("NAVPLAN_DATA"):
        how, path = "NAVPLAN_DATA", Path(os.environ["NAVPLAN_DATA"])
    else:
        how, path = "default", DEFAULT_DATA
    try:
        if any((path / f"{s}.answer").is_file() for s in SPLITS):
            return path
    except OSError as e:        # e.g. a name too long for the file system
        raise NavplanError(f"no dataset found at {path} (from {how}): {e.strerror}") from None
    raise NavplanError(f"no dataset found at {path} (from {how}). Get {WHERE_TO_GET}")


def read_lines(path: Path) -> list[str]:
    """A UTF-8 text file's lines (no trailing empty line); NavplanError naming the file."""
    try:
        data = path.read_bytes()
        # decoded whole (not read as text, a chunk at a time) so a bad byte's offset is the
        # file's; newlines read as open() reads them
        text = data.decode("utf-8").replace("\r\n", "\n").replace("\r", "\n")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        column = e.start - (data.rfind(b"\n", 0, e.start) + 1) + 1
        raise NavplanError(f"not UTF-8 text (byte {data[e.start]:#04x} at column {column})",
                           file=str(path), line=line) from None
    except OSError as e:
        raise NavplanError(f"cannot read: {e.strerror}", file=str(path)) from None
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return lines


def parse_answer(line: str, *, file: str | None = None, lineno: int | None = None) -> list[str]:
    """``n0 b1 n1 ... bk nk`` -> tokens; checks the alternation and the behaviors."""
    toks = line.split()
    if not toks:
        raise NavplanError("empty plan", file=file, line=lineno, token="<empty>")
    if len(toks) % 2 == 0:
        raise NavplanError(f"plan has {len(toks)} tokens; it must alternate node behavior ... node "
                           "(an odd count)", file=file, line=lineno, token=toks[-1])
    for i, tok in enumerate(toks):
        if i % 2 and tok not in BEHAVIOR_SET:
            raise NavplanError("unknown behavior", file=file, line=lineno, token=tok)
        if not i % 2 and tok in BEHAVIOR_SET:
            raise NavplanError("expected a node, found a behavior", file=file, line=lineno, token=tok)
        if not i % 2 and tok in ("(", ")", ";"):
            # These delimit the .graph format; a node named so could not be written back.
            raise NavplanError("a node name cannot be '(', ')' or ';'", file=file, line=lineno,
                               token=tok)
    return toks


def parse_mapname(line: str, *, file: str | None = None, lineno: int | None = None):
    """``map83_O-3_R-0_huge.png`` -> ('map83', 'O-3', 'R-0')."""
    parts = line.strip().split("_")
    if len(parts) < 3 or not parts[0] or not parts[1] or not parts[2]:
        raise NavplanError("map name must look like map83_O-3_R-0_huge.png", file=file,
                           line=lineno, token=line.strip() or "<empty>")
    return parts[0], parts[1], parts[2]


def load_split(root: Path, split: str) -> tuple[list[Example], list[str] | None]:
    """Examples of one split, and its raw ``.graph`` lines if the file exists."""
    files = {ext: root / f"{split}.{ext}" for ext in ("instruction", "answer", "mapname")}
    missing = [str(p) for p in files.values() if not p.is_file()]
    if missing:
        raise NavplanError(f"split {split!r} is missing {', '.join(missing)}")
    lines = {ext: read_lines(p) for ext, p in files.items()}
    gpath = root / f"{split}.graph"
    graph_lines = read_lines(gpath) if gpath.is_file() else None
    if graph_lines is not None:
        lines["graph"] = graph_lines
        files["graph"] = gpath
    counts = {ext: len(v) for ext, v in lines.items()}
    if len(set(counts.values())) > 1:
        ref = len(lines["answer"])
        ext = next(e for e, c in counts.items() if c != ref)
        raise NavplanError(f"line count mismatch: {counts['answer']} plans but {counts[ext]} lines "
                           f"in the .{ext} file (files must be line-aligned)",
                           file=str(files[ext]), line=min(counts[ext], ref) + 1)
    examples = []
    for i, (instr, ans, mname) in enumerate(zip(lines["instruction"], lines["answer"],
                                                 lines["mapname"])):
        tokens = tokenize(instr)
        if not tokens:
            raise NavplanError("empty instruction", file=str(files["instruction"]), line=i + 1,
                               token=instr or "<empty>")
        plan = parse_answer(ans, file=str(files["answer"]), lineno=i + 1)
        map_id, start, goal = parse_mapname(mname, file=str(files["mapname"]), lineno=i + 1)
        if plan[0] != start:
            raise NavplanError(f"plan starts at {plan[0]} but the map name says {start}",
                               file=str(files["answer"]), line=i + 1, token=plan[0])
        examples.append(Example(split, i, instr, tokens, map_id, start, goal, plan))
    return examples, graph_lines


def _digest(root: Path, splits) -> str:
    h = hashlib.sha256()
    for s in splits:
        for ext in ("answer", "mapname"):
            p = root / f"{s}.{ext}"
            if p.is_file():
                h.update(p.read_bytes())
    return h.hexdigest()[:16]


def cache_dir() -> Path:
    if os.environ.get("NAVPLAN_CACHE"):
        return Path(os.environ["NAVPLAN_CACHE"])
    # the XDG base directory convention: $XDG_CACHE_HOME, else ~/.cache
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "navplan"


def dataset_for(config, data: str | os.PathLike | None = None, splits=SPLITS, *,
                graphs: str | None = None, protocol: str | None = None, force: bool = False,
                write_cache: bool = True, landmark_evidence: str | None = None) -> Dataset:
    """The dataset a model of ``config`` (a :class:`~navplan.core.config.Config`: a run's, or a
    checkpoint's ``model.config``) is trained and scored on: its graphs, protocol and
    ``start_first``. Every command that trains or scores a model loads its data here, so a
    coarse or start-first checkpoint is never scored on other graphs by accident.

    ``graphs`` / ``protocol``: what the user asked for (None: not asked). One that contradicts
    ``config`` is an error naming both, unless ``force`` (then the asked ones are loaded).
    A model trained with rebuilt landmarks (``config.landmarks``) gets them on every graph,
    placed from the plans ``landmark_evidence`` says (None: the config's own; another is not a
    contradiction: it only changes where the evaluated graphs' landmarks come from)."""
    asked = {"graphs": graphs, "protocol": protocol}
    contradictions = [(k, v, getattr(config, k)) for k, v in asked.items()
                      if v is not None and v != getattr(config, k)]
    if contradictions and not force:
        said = "; ".join(f"--{k} {v} contradicts the model's {k} {own}"
                         for k, v, own in contradictions)
        raise NavplanError(f"{said}. Drop the flag to use the model's own, or add "
                           "--force-graphs to score it on the ones asked for")
    dataset = load_dataset(data, splits=splits, graphs=graphs or config.graphs,
                           protocol=protocol or config.protocol,
                           start_first=config.start_first, write_cache=write_cache)
    if getattr(config, "landmarks", False) and "landmarks" not in dataset.manifest:
        evidence = landmark_evidence or getattr(config, "landmark_evidence", "others")
        dataset.manifest["landmarks"] = add_landmarks(dataset.examples, dataset.maps, evidence)
        if evidence != "others":      # the manifests of runs before the choice stay as written
            dataset.manifest["landmark_evidence"] = evidence
    return dataset


def load_dataset(data: str | os.PathLike | None = None, splits=SPLITS, *,
                 graphs: str = "layout", protocol: str = "leak-free", start_first: bool = False,
                 write_cache: bool = True) -> Dataset:
    """Examples of every split found, each with the graph it is translated on.

    With the original ``.graph`` files, an example's graph is its own line. Without them the
    graphs are rebuilt from the plans (``graphs``: ``coarse`` or ``layout``, see
    :mod:`navplan.maps.rebuild`) under ``protocol``: ``leak-free`` (no dev or test example's graph
    carries its own plan) or ``all-plans``. ``start_first`` moves the triplets that touch the
    start node to the front of each example's graph (Zang et al.'s ``reorganize``).
    """
    if graphs not in GRAPH_MODES:
        raise NavplanError(f"unknown graph mode {graphs!r} (one of {', '.join(GRAPH_MODES)})")
    if protocol not in PROTOCOLS:
        raise NavplanError(f"unknown protocol {protocol!r} (one of {', '.join(PROTOCOLS)})")
    root = find_data_dir(data)
    present = [s for s in splits if (root / f"{s}.answer").is_file()]
    if not present:
        raise NavplanError(f"no split files in {root}")
    examples: dict[str, list[Example]] = {}
    graph_lines: dict[str, list[str]] = {}
    for s in present:
        exs, glines = load_split(root, s)
        examples[s] = exs
        if glines is not None:
            graph_lines[s] = glines
    if set(graph_lines) == set(present):
        parsed: dict[str, Map] = {}       # identical lines share one Map
        maps: dict[str, Map] = {}
        for s in present:
            gfile = str(root / f"{s}.graph")
            for ex, gl in zip(examples[s], graph_lines[s]):
                if gl not in parsed:
                    parsed[gl] = parse_graph_line(gl, file=gfile, lineno=ex.index + 1,
                                                  name=ex.map_id)
                ex.graph = parsed[gl]
                maps.setdefault(ex.map_id, ex.graph)
        manifest: dict = {"graphs": "original", "data_dir": str(root.resolve()),
                          "splits": present}
    else:
        # Every split's plans describe the maps; which of them build which example's graph is
        # the protocol's business (rebuild.py). Rebuilt graphs are cached as .graph files.
        out = _cache_path(root, present, graphs, protocol)
        cached = _read_rebuilt(out, present, examples) if write_cache else None
        if cached is not None:
            maps, manifest = cached
        else:
            maps, info = rebuild_graphs(examples, graphs, protocol)
            manifest = {"graphs": "rebuilt", "rebuild": graphs, "protocol": protocol,
                        "data_dir": str(root.resolve()), "splits": present, **info}
            if write_cache:
                manifest["cache"] = str(out)
                _write_rebuilt(out, present, examples, maps, manifest)
    if start_first:
        for exs in examples.values():
            for ex in exs:
                ex.graph = reorganize(example_graph(ex, maps), ex.start)
        manifest["start_first"] = True
    return Dataset(root, examples, maps, manifest)


def _cache_path(root: Path, present, graphs: str, protocol: str) -> Path:
    return cache_dir() / "graphs" / f"{_digest(root, present)}-{graphs}-{protocol}-v{REBUILD_VERSION}"


def _read_rebuilt(out: Path, present, examples) -> tuple[dict[str, Map], dict] | None:
    """The graphs a previous load wrote, or None (then they are rebuilt): each file must be as
    it was written (its digest in the manifest), so a cache edited by hand or by another tool
    (two lines swapped: every graph of the split beside the wrong instruction) is not read."""
    try:
        manifest = json.loads((out / "manifest.json").read_text())
        digests = manifest.pop(CACHE_DIGESTS, None)
        files = [f"{s}.graph" for s in present + ["maps"]] + ["maps.names"]
        if not isinstance(digests, dict) or any(
                digests.get(f) != _file_digest(out / f) for f in files):
            if digests is not None:
                print(f"navplan: note: the graph cache {out} was changed after it was written; "
                      "rebuilding it", file=sys.stderr)
            return None
        parsed: dict[str, Map] = {}
        for s in present + ["maps"]:
            lines = read_lines(out / f"{s}.graph")
            names = None
            if s == "maps":
                names = read_lines(out / "maps.names")
            elif len(lines) != len(examples[s]):
                return None
            for i, line in enumerate(lines):
                if line not in parsed:
                    parsed[line] = parse_graph_line(line, file=str(out / f"{s}.graph"),
                                                    lineno=i + 1)
            if names is None:
                for ex, line in zip(examples[s], lines):
                    ex.graph = parsed[line]
            else:
                maps = {n: parsed[line] for n, line in zip(names, lines)}
    except (OSError, ValueError, NavplanError):
        return None
    for exs in examples.values():
        for ex in exs:
            ex.graph.name = ex.map_id
    return maps, manifest


CACHE_DIGESTS = "cache_digests"   # the manifest's record of each cache file's sha256


def _file_digest(path: Path) -> str | None:
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return None


def _write_rebuilt(out: Path, present, examples, maps, manifest) -> None:
    """Write rebuilt graphs as ``{split}.graph`` files (the original format, one line an example),
    the per-map graphs as ``maps.graph`` with their names in ``maps.names``, and a manifest."""
    try:
        out.mkdir(parents=True, exist_ok=True)
        lines: dict[int, str] = {}

        def line(g):
            if id(g) not in lines:
                lines[id(g)] = g.to_line()
            return lines[id(g)]

        files = {s: [line(ex.graph) for ex in examples[s]] for s in present}
        files["maps"] = [line(maps[n]) for n in maps]
        # each file atomic, with a temporary name of its own (DDP ranks share the cache)
        for s, ls in files.items():
            write_atomic(out / f"{s}.graph", "".join(x + "\n" for x in ls))
        write_atomic(out / "maps.names", "".join(n + "\n" for n in maps))
        digests = {f: _file_digest(out / f) for f in [f"{s}.graph" for s in files] +
                   ["maps.names"]}
        write_atomic(out / "manifest.json",       # last: it vouches for the others
                     json.dumps({**manifest, CACHE_DIGESTS: digests}, indent=2) + "\n")
    except (OSError, NavplanError) as e:
        why = e.strerror if isinstance(e, OSError) else str(e)
        raise NavplanError(f"cannot write the graph cache ({why}); set NAVPLAN_CACHE to a "
                           "writable directory", file=str(out)) from None
