"""Pictures of a translation: the map with the predicted (red) and gold (blue) paths, like
Figure 1(b) of Zang et al., and one heat map per attention head (instruction words x graph
triplets). Matplotlib with the Agg backend; PNG files.

A map with geometry (a layout map, or any position graph) is drawn to scale as a floor plan by
:mod:`navplan.apps.draw.floorplan`. A map without geometry is drawn as a graph: the layout is our own
deterministic force-directed one (Fruchterman-Reingold from fixed
starting positions), so the same map always gives the same picture and no extra dependency is
needed.
"""
from __future__ import annotations

import json
import math
import shlex
import textwrap
from pathlib import Path

import numpy as np

from . import floorplan
from .floorplan import (CLOSED_COLOR, CLOSED_MARK, GOLD_COLOR, PRED_COLOR, draw_floorplan,
                        layout_of_map, save_figure)
from ...api import as_map
from ...core.config import DEFAULT_DECODER
from ...core.domain import BEHAVIOR_SET, PASSAGE_KINDS, node_kind
from ...core.errors import NavplanError
from ...core.files import staged_folder, write_atomic
from ...core.progress import steps_bar
from ...maps.building import building_closures
from ...maps.closures import Closures, parse_closures
from ...maps.graph import natural_key
from ...maps.position import is_position

# The floor plan's room colours, plus the places a node-and-edge drawing also shows as nodes.
KIND_COLORS = {**floorplan.KIND_COLORS, "corridor": "#dddddd", "hall": "#bbbbbb",
               "unknown": "#ffffff"}


def layout(m, iterations: int = 300, seed: int = 0) -> dict[str, tuple[float, float]]:
    """Node -> (x, y) in [0, 1]^2: corridors start in the middle, rooms around them, then a
    fixed number of Fruchterman-Reingold steps. Deterministic in (map, seed)."""
    nodes = sorted(m.nodes, key=lambda n: (node_kind(n) not in PASSAGE_KINDS,
                                           natural_key(n)))
    n = len(nodes)
    idx = {v: i for i, v in enumerate(nodes)}
    edges = {tuple(sorted((idx[t.src], idx[t.dst]))) for t in m.triplets if t.src != t.dst}
    if n == 1:
        return {nodes[0]: (0.5, 0.5)}
    rng = np.random.default_rng(seed)
    pos = np.zeros((n, 2))
    for i, v in enumerate(nodes):   # golden-angle spiral: hubs (corridors) first, near centre
        r = math.sqrt((i + 0.5) / n)
        a = i * 2.399963
        pos[i] = (r * math.cos(a), r * math.sin(a))
    pos += rng.normal(scale=1e-3, size=pos.shape)
    k = math.sqrt(1.0 / n)
    E = np.array(sorted(edges), dtype=int).reshape(-1, 2)
    temp = 0.1
    for it in range(iterations):
        delta = pos[:, None, :] - pos[None, :, :]
        dist = np.linalg.norm(delta, axis=-1) + 1e-9
        disp = (delta / dist[..., None] * (k * k / dist)[..., None]).sum(axis=1)   # repulsion
        if len(E):
            d = pos[E[:, 0]] - pos[E[:, 1]]
            dl = np.linalg.norm(d, axis=-1, keepdims=True) + 1e-9
            f = d / dl * (dl * dl / k)
            np.add.at(disp, E[:, 0], -f)
            np.add.at(disp, E[:, 1], f)
        disp -= pos * 0.05 * n * k      # gentle gravity keeps components together
        length = np.linalg.norm(disp, axis=-1, keepdims=True) + 1e-9
        pos += disp / length * np.minimum(length, temp)
        temp = max(0.002, temp * 0.985)
    pos -= pos.min(axis=0)
    pos /= max(pos.max(), 1e-9)
    return {v: (float(pos[i, 0]), float(pos[i, 1])) for i, v in enumerate(nodes)}


def path_edges(m, start: str, behaviors) -> list[tuple[int, str, str, str]]:
    """(step, src, behavior, dst) for every map edge a walk may have used (all of them where a
    step is ambiguous); stops where the walk fails."""
    walk = m.walk(start, behaviors)
    out = []
    for i, b in enumerate(behaviors[:len(walk.frontiers) - 1]):
        for u in sorted(walk.frontiers[i]):
            for v in m.outgoing(u).get(b, ()):
                if v in walk.frontiers[i + 1]:
                    out.append((i + 1, u, b, v))
    return out


def _short(behaviors, limit: int = 24) -> str:
    s = " ".join(behaviors[:limit])
    return s + (f" ... ({len(behaviors)} behaviors)" if len(behaviors) > limit else "")


def _mark_closed_nodes(ax, pos: dict, closed) -> list:
    """A cross on each closed node of a graph drawing; its legend entry, or []."""
    from matplotlib.lines import Line2D   # matplotlib only where a picture is drawn
    shut = sorted({n for c in (closed.items if closed else ()) for n in c.nodes if n in pos})
    for v in shut:
        ax.scatter([pos[v][0]], [pos[v][1]], s=1400, marker="x", c=CLOSED_COLOR,
                   linewidths=3, zorder=7, gid=CLOSED_MARK)
    return [Line2D([0], [0], color=CLOSED_COLOR, marker="x", lw=0,
                   label=f"closed: {', '.join(shut)}"[:60])] if shut else []


def _runs(steps: list[tuple[int, str]]) -> str:
    """[(2,'cf'), (3,'cf'), (7,'cf')] -> '2-3:cf x2, 7:cf' (a self-loop's steps, compactly)."""
    runs: list[list] = []
    for step, b in steps:
        if runs and runs[-1][2] == b and runs[-1][1] == step - 1:
            runs[-1][1] = step
        else:
            runs.append([step, step, b])
    parts = [f"{a}:{b}" if a == z else f"{a}-{z}:{b} x{z - a + 1}" for a, z, b in runs]
    return "\n".join(", ".join(parts[i:i + 4]) for i in range(0, len(parts), 4))


def draw_map(m, out_path, *, start=None, predicted=None, gold=None, title: str = "",
             closed=None) -> Path:
    """The map with the paths; ``closed``: the request's closures (maps.closures.Closures),
    drawn where they are (on a graph map, a cross on each closed node)."""
    doc = layout_of_map(m)
    if doc is not None:
        return draw_floorplan(doc, m, out_path, start=start, predicted=predicted, gold=gold,
                              title=title, closed=closed)
    return _draw_graph(m, out_path, start=start, predicted=predicted, gold=gold, title=title,
                       closed=closed)


def _draw_graph(m, out_path, *, start, predicted, gold, title, closed) -> Path:
    """:func:`draw_map` of a map without geometry: its nodes where :func:`layout` puts them."""
    import matplotlib    # heavy: imported only where a picture is drawn (as everywhere)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt   # after use("Agg"): into files, no display needed
    from matplotlib.lines import Line2D
    pos = layout(m)
    n = len(pos)
    size = min(16.0, max(8.0, 0.45 * n + 4))
    fig, ax = plt.subplots(figsize=(size, size * 0.8), dpi=100)
    drawn = set()
    for t in m.triplets:
        if t.src == t.dst:
            continue
        key = tuple(sorted((t.src, t.dst)))
        if key in drawn:
            continue
        drawn.add(key)
        (x0, y0), (x1, y1) = pos[t.src], pos[t.dst]
        ax.plot([x0, x1], [y0, y1], color="#999999", lw=1, zorder=1)

    def draw_path(edges, color, lw, offset, label):
        loops: dict[str, list[tuple[int, str]]] = {}
        for step, u, b, v in edges:
            if u == v:
                loops.setdefault(u, []).append((step, b))
                continue
            (x0, y0), (x1, y1) = pos[u], pos[v]
            dx, dy = x1 - x0, y1 - y0
            L = math.hypot(dx, dy) or 1
            ox, oy = -dy / L * offset, dx / L * offset
            ax.annotate("", xy=(x1 + ox, y1 + oy), xytext=(x0 + ox, y0 + oy),
                        arrowprops=dict(arrowstyle="-|>", color=color, lw=lw,
                                        shrinkA=12, shrinkB=12), zorder=3)
            ax.text((x0 + x1) / 2 + 2.5 * ox, (y0 + y1) / 2 + 2.5 * oy, f"{step}:{b}",
                    color=color, fontsize=9, ha="center", va="center", zorder=5,
                    bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8))
        for u, labels in loops.items():
            x, y = pos[u]
            ax.text(x + offset * 3, y - 0.035 - offset * 2, _runs(labels), color=color,
                    fontsize=8, ha="center", va="top", zorder=5,
                    bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8))
        return Line2D([0], [0], color=color, lw=lw, label=label)

    handles = []
    if gold is not None and start is not None:
        handles.append(draw_path(path_edges(m, start, gold), GOLD_COLOR, 3.5, -0.008,
                                 f"gold: {_short(gold)}"))
    if predicted is not None and start is not None:
        handles.append(draw_path(path_edges(m, start, predicted), PRED_COLOR, 2.0, 0.008,
                                 f"predicted: {_short(predicted)}"))
    on_pred = set()
    if predicted is not None and start is not None:
        for f in m.walk(start, predicted).frontiers:
            on_pred.update(f)
    for v, (x, y) in pos.items():
        kind = node_kind(v)
        ec = PRED_COLOR if v in on_pred else "#333333"
        lw = 2.5 if v in on_pred else 1
        shape = "s" if kind in PASSAGE_KINDS else "o"
        ax.scatter([x], [y], s=900, marker=shape, c=KIND_COLORS.get(kind, "#ffffff"),
                   edgecolors=ec, linewidths=lw, zorder=4)
        ax.text(x, y, v, fontsize=10, ha="center", va="center", zorder=6,
                fontweight="bold" if v == start else "normal")
    handles += _mark_closed_nodes(ax, pos, closed)
    if start is not None and start in pos:
        x, y = pos[start]
        ax.text(x, y + 0.04, "start", fontsize=9, ha="center", va="bottom", color="#222222")
    ax.set_xlim(-0.08, 1.08)
    ax.set_ylim(-0.1, 1.08)
    ax.set_axis_off()
    if title:
        ax.set_title("\n".join(textwrap.wrap(title, 110)), fontsize=11)
    if handles:
        ax.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, -0.06), fontsize=9,
                  frameon=False, ncol=1)
    return save_figure(fig, out_path)


# Rooms past which `show` draws nothing: a floor of 5,000 rooms took minutes to draw into a
# picture where no name could be read, and minutes more to translate (`translate` gives its plan).
MAX_DRAWN_ROOMS = 1500
ATTENTION_FONT = 9          # points: the least size a word or triplet is written in
MAX_ATTENTION_ROWS = 40     # triplets in one picture (the plan's steps; the rest are data)
MAX_ATTENTION_WORDS = 80    # words across one picture


def attention_rows(attention: dict, steps) -> list[tuple[str, int]]:
    """(label, triplet index) of the triplets a plan's steps used, in step order: what the
    attention pictures show. ``steps``: :func:`path_edges`' (step, src, behavior, dst)."""
    index = {t: i for i, t in enumerate(attention["triplets"])}
    rows = []
    for step, u, b, v in steps:
        i = index.get(f"{u} {b} {v}")
        if i is not None:
            rows.append((f"{step}: {u} {b} {v}", i))
    return rows


def write_attention_data(attention: dict, out_path) -> Path:
    """Every head's full matrix (triplets x words) as JSON: what no picture of a big map can
    show legibly."""
    return write_atomic(out_path, json.dumps({
        "words": attention["words"], "triplets": attention["triplets"],
        "heads": [[[round(float(w), 5) for w in row] for row in head]
                  for head in attention["heads"]]}))


def draw_attention(attention: dict, out_dir, steps, prefix: str = "attention") -> list[Path]:
    """One heat map per head, bounded in size and legible: rows the triplets the plan's
    ``steps`` used (at most MAX_ATTENTION_ROWS), columns the instruction's words (at most
    MAX_ATTENTION_WORDS), every label at ATTENTION_FONT points or more."""
    import matplotlib    # heavy: imported only where a picture is drawn (as everywhere)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt   # after use("Agg"): into files, no display needed
    words = attention["words"][:MAX_ATTENTION_WORDS]
    all_rows = attention_rows(attention, steps)
    rows = all_rows[:MAX_ATTENTION_ROWS]
    if not rows:
        return []
    heads = attention["heads"]
    T, M = len(words), len(rows)
    cut = []
    if len(all_rows) > M:
        cut.append(f"the first {M} of {len(all_rows)} step triplets")
    if len(attention["words"]) > T:
        cut.append(f"the first {T} of {len(attention['words'])} words")
    note = f" ({'; '.join(cut)}; all in attention.json)" if cut else ""
    w_in = 3.5 + 0.16 * ATTENTION_FONT / 9 * T + 0.07 * max(len(r[0]) for r in rows)
    h_in = max(3.2, 2.2 + 0.2 * M)
    paths = []
    for h, W in enumerate(heads, 1):
        W = np.asarray(W, dtype=float)
        fig, ax = plt.subplots(figsize=(w_in, h_in), dpi=100)
        im = ax.imshow(W[[i for _, i in rows]][:, :T], aspect="auto", cmap="viridis",
                       interpolation="nearest")
        ax.set_xticks(range(T))
        ax.set_xticklabels(words, rotation=90, fontsize=ATTENTION_FONT)
        ax.set_yticks(range(M))
        ax.set_yticklabels([r[0] for r in rows], fontsize=ATTENTION_FONT)
        ax.set_xlabel("instruction words", fontsize=ATTENTION_FONT + 1)
        ax.set_ylabel("the plan's steps: the triplet each used", fontsize=ATTENTION_FONT + 1)
        name = f"head {h} of {len(heads)}" if len(heads) > 1 else "soft attention (one head)"
        ax.set_title("\n".join(textwrap.wrap(
            f"fusion attention, {name}: what each step's triplet read{note}", 70)),
            fontsize=ATTENTION_FONT + 1)
        fig.colorbar(im, ax=ax, fraction=0.03, pad=0.01)
        paths.append(save_figure(fig, Path(out_dir) / f"{prefix}_head{h}.png"))
    return paths


def drawn_rooms(m) -> int:
    """The rooms a picture of the map shows: its nodes less corridors, halls and a layout's
    corridor positions."""
    return sum(node_kind(n) not in PASSAGE_KINDS and not is_position(n) for n in as_map(m).nodes)


def check_drawable(m, source: str | None = None, start: str | None = None) -> None:
    """Refuse, before anything is translated or written, a map too big to show: a NavplanError
    naming its size, the limit and the command that gives its plan anyway (``source``, the
    map's file, and ``start`` fill it in)."""
    rooms = drawn_rooms(m)
    if rooms > MAX_DRAWN_ROOMS:
        map_arg = shlex.quote(str(source)) if source else "FILE"
        start_arg = shlex.quote(start) if start else "NODE"
        raise NavplanError(
            f"the map has {rooms:,} rooms, more than show draws legibly ({MAX_DRAWN_ROOMS:,}); "
            f"nothing was translated or written. Its plan: navplan translate --map {map_arg} "
            f"--start {start_arg} INSTRUCTION (add --json --attention for the attention "
            f"weights)", file=source)


def show(navigator, instruction: str, m, start: str, out_dir, gold=None,
         decoder: str = DEFAULT_DECODER, attention: bool = True, closed=None) -> tuple:
    """Translate and draw: (result, [written paths], [notes on what was not drawn and why]):
    the map; with ``attention``, a heat map per head of the plan's steps and every weight as
    JSON. ``gold``: behaviors (list or a string); ``closed``: closure tokens the plan avoids,
    drawn on the map. A map of more than MAX_DRAWN_ROOMS rooms is refused at once
    (:func:`check_drawable`)."""
    check_drawable(m)
    closures = parse_closures(closed, as_map(m), start)     # a bad token before translating
    if isinstance(gold, str):
        gold = gold.split()
    if gold is not None:
        bad = [b for b in gold if b not in BEHAVIOR_SET]
        if bad:
            raise NavplanError("--gold must be behaviors only (e.g. 'ool cf iol')", token=bad[0])
    out_dir = Path(out_dir)
    notes: list[str] = []
    # All files or none: drawn into a folder of their own inside out_dir, then renamed into
    # place (a full disk halfway leaves out_dir as it was, not a map without its attention).
    with steps_bar(3 if attention else 2, "show") as bar, staged_folder(out_dir) as stage:
        bar.set_postfix_str("translating")
        r = navigator.translate(instruction, m, start, decoder=decoder, attention=attention,
                                closed=closed)
        bar.update()
        mp = as_map(m)
        title = f"{instruction!r} from {start}"
        bar.set_postfix_str("drawing the map")
        paths = [draw_map(mp, stage / "map.png", start=start, predicted=r.behaviors,
                          gold=gold, title=title, closed=closures)]
        bar.update()
        if attention:
            bar.set_postfix_str("attention")
            pictures = draw_attention(r.attention, stage, path_edges(mp, start, r.behaviors))
            if not pictures:
                notes.append("no attention picture: the plan's steps use no triplet of the map "
                             "(attention.json has every weight)")
            paths += pictures
            paths.append(write_attention_data(r.attention, stage / "attention.json"))
            bar.update()
    return r, [out_dir / p.name for p in paths], notes


def show_building(navigator, instruction: str, b, start: str, out_dir,
                  decoder: str = DEFAULT_DECODER, closed=None) -> tuple:
    """:func:`show` on a building of several storeys (navplan.maps.building): the answer
    across storeys and one picture a storey, ``map-level<L>.png``, each with the plan's
    segments on that storey (its start where the plan enters it, the link) and the closures
    on it (a closed link on every storey it serves). No attention: each part of the words was
    read on its own storey's map."""
    out_dir = Path(out_dir)
    shut = storey_closures(b, closed)
    with staged_folder(out_dir) as stage:
        r = navigator.translate(instruction, b, start, decoder=decoder, closed=closed)
        walked = b.segments(start, r.behaviors) if r.executable else []
        paths = []
        for level, storey in b.storeys.items():
            mine = [(s, bs) for lv, s, bs in walked if lv == level]
            seg_start, behaviors = mine[0] if mine else (None, None)
            if len(mine) > 1:       # a storey left and entered again: its last visit
                seg_start, behaviors = mine[-1]
            title = f"{storey.name} (level {level}): {instruction!r} from {start}"
            paths.append(draw_map(storey.map, stage / f"map-level{level}.png",
                                  start=seg_start, predicted=behaviors, title=title,
                                  closed=shut.get(level)))
    return r, [out_dir / p.name for p in paths], []


def storey_closures(b, closed) -> dict:
    """Per level, the closures to draw on that storey (maps.closures.Closures): those read on
    it, and each closed link as the room it is there."""
    read = building_closures(b, closed)
    if read is None:
        return {}
    out = {}
    for level, storey in b.storeys.items():
        items = list(read.per_level[level].items) if level in read.per_level else []
        links = [lk for lk in sorted(read.links) if level in b.links[lk].at]
        closed_links = parse_closures(links, storey.map) if links else None
        if closed_links is not None:
            items += closed_links.items
        if items:
            out[level] = Closures(tuple(items), storey.map)
    return out
