"""A layout map drawn to scale: corridors as straight bars on the compass (north up), one grid
unit a slot, doors as boxes on their walls with the room's name, junctions and hall crossings,
the start, the plan as an arrowed path along the corridors, and the end.

Slots are the steps between doors that plans count, not metres, so "to scale" means: every
slot is one unit and every corridor keeps its compass direction. Where the junctions of a map do
not fit together at those lengths (``place_corridors`` reports them), the corridor is drawn where
its first junction puts it and the other junction as a dashed link.
"""
from __future__ import annotations

import textwrap
from collections import defaultdict
from pathlib import Path

from ...core.domain import FOLLOW, HEADING_UNIT as UNIT, ROOM_KINDS
from ...core.files import write_atomic
from ...maps.poses import Geometry, geometry_of
from ...maps.poses import place_corridors

ARROWS = {0: "↑", 1: "←", 2: "↓", 3: "→"}
# a colour per room kind, in ROOM_KINDS order: office, room, kitchen, bathroom, lab
KIND_COLORS = dict(zip(ROOM_KINDS, ("#a6cee3", "#b2df8a", "#fdbf6f", "#cab2d6", "#ffff99")))
PRED_COLOR, GOLD_COLOR, START_COLOR = "#d62728", "#1f77b4", "#2ca02c"
CLOSED_COLOR = "#8b0000"     # a closure: darker than the plan's red, so the two never blend
# Drawing units: a slot is SLOT apart, so that the rooms of a corridor and those of one leaving
# it at a right angle do not overlap (a room box reaches DOOR_OFFSET + 0.25 from its corridor).
SLOT = 1.5
DOOR_OFFSET = 0.8        # room box centre from the corridor's centre line
BAR = 0.36               # corridor half-width
BOX = (0.9, 0.5)         # room box width, height


class Plan:
    """Where things are: slot points, door boxes, and a node -> point function for paths.

    Points come from the map's geometry (:class:`navplan.maps.poses.Geometry`, the one that
    gives the answers' poses and the ROS path), in the layout's frame (north up) at SLOT drawing
    units a slot: a plan is drawn through the poses a robot is sent to."""

    def __init__(self, doc):
        self.doc = doc
        lay = doc.layout
        self.geometry = Geometry(doc)
        self.misfits = place_corridors(lay)[2]
        self.origin = {c: (SLOT * x, SLOT * y) for c, (x, y) in self.geometry.grid.items()}
        self.where = self.geometry.where
        self.doors = self.geometry.doors
        self.shift = self._clear_rooms()

    def _bars(self):
        out = []
        for c, cor in self.doc.layout.corridors.items():
            (ax, ay), (bx, by) = self.slot(c, 0), self.slot(c, cor.length)
            out.append((c, min(ax, bx) - BAR, max(ax, bx) + BAR, min(ay, by) - BAR,
                        max(ay, by) + BAR))
        return out

    def _clear_rooms(self) -> dict[str, tuple[float, float]]:
        """Where a room box would sit on another room or across another corridor (doors at a
        slot where corridors cross, two corridors ending at one point), move it along its own
        corridor, away from the crossing, by up to a slot."""
        bars = self._bars()
        shift: dict[str, tuple[float, float]] = {}
        hw, hh = BOX[0] / 2 + 0.05, BOX[1] / 2 + 0.05
        # the boxes placed so far, by grid cell of one box: a clash is in the 3 x 3 cells
        # around (a list of all of them made a 5,000-room floor take minutes)
        placed: dict[tuple[int, int], list[tuple[float, float]]] = defaultdict(list)

        def cell(x, y):
            return int(x // (2 * hw)), int(y // (2 * hh))

        def clashes(x, y, own):
            i, j = cell(x, y)
            if any(abs(x - px) < 2 * hw and abs(y - py) < 2 * hh
                   for di in (-1, 0, 1) for dj in (-1, 0, 1) for px, py in placed[i + di, j + dj]):
                return True
            return any(c != own and x + hw > x0 and x - hw < x1 and y + hh > y0 and y - hh < y1
                       for c, x0, x1, y0, y1 in bars)

        lay = self.doc.layout
        for d in sorted(lay.doors, key=lambda d: (d.corridor, d.slot, d.side)):
            (x, y), (nx, ny) = self.slot(d.corridor, d.slot), self.normal(d.corridor, d.side)
            cx, cy = x + DOOR_OFFSET * nx, y + DOOR_OFFSET * ny
            dx, dy = UNIT[lay.corridors[d.corridor].direction]
            inward = 1 if d.slot * 2 < lay.corridors[d.corridor].length else -1
            best = (0.0, 0.0)
            for f in (0.0, 0.45, -0.45, 0.7, -0.7):
                ox, oy = inward * f * SLOT * dx, inward * f * SLOT * dy
                if not clashes(cx + ox, cy + oy, d.corridor):
                    best = (ox, oy)
                    break
            shift[d.room] = best
            placed[cell(cx + best[0], cy + best[1])].append((cx + best[0], cy + best[1]))
        return shift

    def slot(self, c: str, s: int) -> tuple[float, float]:
        dx, dy = UNIT[self.doc.layout.corridors[c].direction]
        ox, oy = self.origin[c]
        return ox + SLOT * s * dx, oy + SLOT * s * dy

    def normal(self, c: str, side: int) -> tuple[float, float]:
        """The unit vector from the centre line to the corridor's left (side 0) or right wall."""
        d = self.doc.layout.corridors[c].direction
        return UNIT[(d + 1) % 4] if side == 0 else UNIT[(d + 3) % 4]

    def room(self, r: str) -> tuple[float, float]:
        d = self.doors[r]
        (x, y), (nx, ny) = self.slot(d.corridor, d.slot), self.normal(d.corridor, d.side)
        sx, sy = self.shift.get(r, (0.0, 0.0)) if hasattr(self, "shift") else (0.0, 0.0)
        return x + DOOR_OFFSET * nx + sx, y + DOOR_OFFSET * ny + sy

    def point(self, node: str, lane: float = 0.0) -> tuple[float, float] | None:
        """A node's pose point, in drawing units (a room's is at its door, inside the room); a
        corridor position sits ``lane`` to the right of its heading, so that the way there and
        the way back are two lines."""
        return self.geometry.point(node, SLOT, lane)

    def band(self, c: str) -> list[tuple[float, float]]:
        """The corridor's bar: four corners, from just before slot 0 to just past its last."""
        cor = self.doc.layout.corridors[c]
        (ax, ay), (bx, by) = self.slot(c, 0), self.slot(c, cor.length)
        dx, dy = UNIT[cor.direction]
        nx, ny = -dy, dx
        a, b = (ax - 0.45 * dx, ay - 0.45 * dy), (bx + 0.45 * dx, by + 0.45 * dy)
        return [(a[0] + BAR * nx, a[1] + BAR * ny), (b[0] + BAR * nx, b[1] + BAR * ny),
                (b[0] - BAR * nx, b[1] - BAR * ny), (a[0] - BAR * nx, a[1] - BAR * ny)]

    def door_stub(self, d) -> tuple[tuple[float, float], tuple[float, float]]:
        """The short line of a door: from the corridor's wall to the room box's near edge."""
        (rx, ry), (nx, ny) = self.room(d.room), self.normal(d.corridor, d.side)
        sx, sy = self.slot(d.corridor, d.slot)
        return (sx + BAR * nx, sy + BAR * ny), (rx - BOX[1] / 2 * nx, ry - BOX[1] / 2 * ny)

    def extent(self):
        xs, ys = [], []
        for c, cor in self.doc.layout.corridors.items():
            for s in (0, cor.length):
                x, y = self.slot(c, s)
                xs.append(x)
                ys.append(y)
        for r in self.doors:
            x, y = self.room(r)
            xs.append(x)
            ys.append(y)
        return min(xs) - 1.2, max(xs) + 1.2, min(ys) - 1.2, max(ys) + 1.2


def _path_points(plan: Plan, m, start, behaviors, lane):
    """[(point, behavior that led there, step)] along the walk, stopping where it fails."""
    walk = m.walk(start, behaviors)
    pts = []
    for i, frontier in enumerate(walk.frontiers):
        node = sorted(frontier)[0]
        p = plan.point(node, lane)
        if p is not None:
            pts.append((p, behaviors[i - 1] if i else None, i))
    return pts, walk


def _mark(ax, plan, node, p, text, color, font):
    """A ring round the node and its word on the far side of the room from the corridor."""
    from matplotlib.patches import Ellipse   # matplotlib only where a picture is drawn (the page reads this module for its layout)
    ax.add_patch(Ellipse(p, BOX[0] + 0.35, BOX[1] + 0.35, fc="none", ec=color, lw=2.5, zorder=8))
    nx, ny = (0.0, -1.0)
    if node in plan.doors:
        d = plan.doors[node]
        nx, ny = plan.normal(d.corridor, d.side)
    ax.text(p[0] + 0.7 * nx, p[1] + 0.48 * ny, text,
            fontsize=font, color=color, ha="center" if not nx else ("left" if nx > 0 else "right"),
            va="center" if nx else ("bottom" if ny > 0 else "top"), fontweight="bold", zorder=8)


# The texts' gid, what the overlap check reads: a room's (or hall's) name, a step's label;
# and the plan's arrows'.
ROOM_LABEL, STEP_LABEL, PATH_ARROW = "room-label", "step-label", "path-arrow"
CLOSED_MARK = "closed-mark"     # the artists that draw a closure
# Room and hall names are drawn above the path's arrows (zorder 6), each on a halo of its own
# background, so that a path crossing a hall or ending in a room leaves the name readable.
NAME_Z, HALL_COLOR = 6.5, "#cfcfcf"


def _halo(color):
    from matplotlib import patheffects   # matplotlib only where a picture is drawn (the page reads this module for its layout)
    return [patheffects.withStroke(linewidth=3, foreground=color)]


def _boxes_hit(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def place_step_labels(fig, ax, labels, room_boxes, fontsize) -> None:
    """Write each step's label ("3:ior") at the first spot near its step's arrow, going out
    from the midpoint, where it covers no room box, no room name and no label placed before."""
    ax.apply_aspect()           # the data scale the picture is drawn in, equal aspect applied
    renderer = fig.canvas.get_renderer()
    to_data = ax.transData.inverted()
    taken = list(room_boxes)
    taken += [_data_box(t, renderer, to_data) for t in ax.texts if t.get_gid() == ROOM_LABEL]
    for p, q, text, color in labels:
        t = ax.text(0, 0, text, fontsize=fontsize, color=color, ha="center", va="center",
                    zorder=7, gid=STEP_LABEL, fontweight="bold",
                    bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.85))
        x0, y0, x1, y1 = _data_box(t, renderer, to_data)
        w, h = x1 - x0, y1 - y0
        dx, dy = q[0] - p[0], q[1] - p[1]
        length = (dx * dx + dy * dy) ** 0.5
        # two poses at one point (a hall crossing's headings): look sideways and along x
        ux, uy = (dx / length, dy / length) if length > 1e-6 else (0.0, 1.0)
        mx, my = (p[0] + q[0]) / 2, (p[1] + q[1]) / 2
        spots = [(mx + side * -uy * r + ux * a, my + side * ux * r + uy * a)
                 for r in (0.3, 0.5, 0.75, 1.0, 1.3, 1.7, 2.2, 2.8)
                 for a in (0.0, 0.35, -0.35, 0.7, -0.7, 1.1, -1.1) for side in (1, -1)]
        best = spots[0]
        for x, y in spots:
            box = (x - w / 2, y - h / 2, x + w / 2, y + h / 2)
            if not any(_boxes_hit(box, o) for o in taken):
                best = (x, y)
                break
        t.set_position(best)
        taken.append((best[0] - w / 2, best[1] - h / 2, best[0] + w / 2, best[1] + h / 2))


def _data_box(t, renderer, to_data):
    (x0, y0), (x1, y1) = to_data.transform(t.get_window_extent(renderer).get_points())
    return min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1)


def label_overlaps(fig) -> list[tuple[str, str]]:
    """The (step label, room or step label) text pairs whose drawn boxes overlap, in a figure
    drawn here: the check the pictures' tests make."""
    renderer = fig.canvas.get_renderer()
    texts = [t for ax in fig.axes for t in ax.texts if t.get_gid() in (ROOM_LABEL, STEP_LABEL)]
    boxes = [(t, t.get_window_extent(renderer)) for t in texts]
    out = []
    for i, (a, ba) in enumerate(boxes):
        if a.get_gid() != STEP_LABEL:
            continue
        for j, (b, bb) in enumerate(boxes):
            # each pair once: a step label with every room label and the step labels after it
            if (b.get_gid() == ROOM_LABEL or j > i) and j != i and ba.overlaps(bb):
                out.append((a.get_text(), b.get_text()))
    return out


def names_under_path(fig) -> list[str]:
    """The room and hall names, in a figure drawn here, that one of the plan's arrows crosses
    drawn above them: the names a path hides."""
    renderer = fig.canvas.get_renderer()
    out = []
    for ax in fig.axes:
        arrows = [a for a in ax.patches if a.get_gid() == PATH_ARROW]
        for t in ax.texts:
            if t.get_gid() != ROOM_LABEL:
                continue
            box = t.get_window_extent(renderer)
            if any(a.get_zorder() >= t.get_zorder() and a.get_window_extent(renderer).overlaps(box)
                   for a in arrows):
                out.append(t.get_text())
    return out


def draw_floorplan(doc, m, out_path, *, start=None, predicted=None, gold=None,
                   title: str = "", closed=None) -> Path:
    """Draw the layout document ``doc`` (with its position graph ``m``) and the paths;
    ``closed``: the request's closures (maps.closures.Closures), drawn where they are."""
    return save_figure(floorplan_figure(doc, m, start=start, predicted=predicted, gold=gold,
                                        title=title, closed=closed), out_path)


def floorplan_figure(doc, m, *, start=None, predicted=None, gold=None, title: str = "",
                     closed=None):
    """:func:`draw_floorplan`'s figure, laid out, before it is written."""
    import matplotlib    # heavy: imported only where a picture is drawn (as everywhere)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt   # after use("Agg"): into files, no display needed
    from matplotlib.lines import Line2D
    from matplotlib.patches import FancyArrowPatch

    plan = Plan(doc)
    lay = doc.layout
    x0, x1, y0, y1 = plan.extent()
    w, h = x1 - x0, y1 - y0
    scale = min(0.75, 20.0 / max(w, h))                  # inches a slot, at most 20 inches
    fig_w, fig_h = max(7.0, w * scale), max(5.0, h * scale + 1.6)
    fig, ax = plt.subplots(figsize=(fig_w, fig_h), dpi=100)
    font = max(6.0, min(9.0, 11.0 * scale))

    _draw_corridors(ax, plan, doc, font)
    _draw_junctions(ax, plan, lay, font)
    room_boxes = _draw_doors(ax, plan, doc, font)
    _draw_places(ax, plan, doc, font)
    handles = _draw_closures(ax, plan, closed)
    labels: list = []           # (from, to, text, colour) of the steps to label, placed last

    def draw_path(behaviors, color, lane, lw, label):
        pts, walk = _path_points(plan, m, start, behaviors, lane)
        for (p, _, _), (q, b, step) in zip(pts, pts[1:]):
            ax.add_patch(FancyArrowPatch(p, q, arrowstyle="-|>", mutation_scale=10 + 4 * lw,
                                         color=color, lw=lw, shrinkA=2, shrinkB=2,
                                         connectionstyle="arc3,rad=0.0", zorder=6, alpha=0.9,
                                         gid=PATH_ARROW))
            if b != FOLLOW:
                labels.append((p, q, f"{step}:{b}", color))
        handles.append(Line2D([0], [0], color=color, lw=lw, label=label))
        return walk

    if start is not None and start in plan.doors:
        if gold is not None:
            draw_path(gold, GOLD_COLOR, -0.14, 3.0, "gold: " + " ".join(gold))
        if predicted is not None:
            walk = draw_path(predicted, PRED_COLOR, 0.14, 1.8, "predicted: " + " ".join(predicted))
            if walk.executable and len(walk.end_nodes) == 1:
                end = next(iter(walk.end_nodes))
                p = plan.point(end, 0.14)
                if p is not None:
                    _mark(ax, plan, end, p, "end", PRED_COLOR, font)
        _mark(ax, plan, start, plan.room(start), "start", START_COLOR, font)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.text(x1 - 0.3, y1 - 0.3, "N↑", fontsize=font * 1.2, ha="right", va="top", color="#444444")
    if title:
        ax.set_title("\n".join(textwrap.wrap(title, max(40, int(fig_w * 11)))), fontsize=10)
    from matplotlib.patches import Patch   # matplotlib only where a picture is drawn (the page reads this module for its layout)
    kinds = sorted({doc.kinds.get(d.room, "room") for d in lay.doors})
    handles += [Patch(fc=KIND_COLORS.get(k, "#ffffff"), ec="#333333", label=k) for k in kinds]
    handles.append(Patch(fc="#e4e4e4", ec="#888888", label="corridor"))
    if any(j.kind == "hall" for j in lay.junctions):
        handles.append(Patch(fc=HALL_COLOR, ec="#777777", label="hall"))
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0), fontsize=8,
              frameon=False, ncol=min(4, len(handles)))
    fig.tight_layout()          # first: the labels are placed in the final data scale
    place_step_labels(fig, ax, labels, room_boxes, font)
    return fig


def _draw_corridors(ax, plan, doc, font) -> None:
    """A bar from slot 0 to the last slot a corridor, its landmarks, its name and direction."""
    from matplotlib.patches import Polygon   # matplotlib only where a picture is drawn
    lay = doc.layout
    for c in sorted(lay.corridors):
        cor = lay.corridors[c]
        (ax_, ay), (bx, by) = plan.slot(c, 0), plan.slot(c, cor.length)
        dx, dy = UNIT[cor.direction]
        ax.add_patch(Polygon(plan.band(c), closed=True, fc="#e4e4e4", ec="#888888", lw=0.8,
                             zorder=1))
        for s in range(cor.length + 1):
            x, y = plan.slot(c, s)
            ax.plot([x], [y], marker="o", ms=2, color="#999999", zorder=2)
            if (c, s) in doc.landmarks:       # in the bar, just past the slot
                ax.text(x + 0.33 * SLOT * dx, y + 0.33 * SLOT * dy,
                        " ".join(doc.landmarks[(c, s)]), fontsize=font * 0.75, style="italic",
                        color="#555555", ha="center", va="center", rotation=90 if dy else 0,
                        zorder=3)
        # The name past a free end of the bar (no corridor meets there), else inside it.
        met = {j_s for j_c, j_s in ((j.a, j.a_slot) for j in lay.junctions) if j_c == c} | \
              {j_s for j_c, j_s in ((j.b, j.b_slot) for j in lay.junctions) if j_c == c}
        name = f"{c} {ARROWS[cor.direction]}"
        if 0 not in met:
            ax.text(ax_ - 0.85 * dx, ay - 0.85 * dy, name, fontsize=font * 0.85, ha="center",
                    va="center", fontweight="bold", color="#444444", zorder=3)
        elif cor.length not in met:
            ax.text(bx + 0.85 * dx, by + 0.85 * dy, name, fontsize=font * 0.85, ha="center",
                    va="center", fontweight="bold", color="#444444", zorder=3)
        else:
            k = SLOT * (cor.length // 2 + 0.5) if cor.length else 0.0
            ax.text(ax_ + k * dx, ay + k * dy, name, fontsize=font * 0.85, ha="center",
                    va="center", rotation=90 if dy else 0, fontweight="bold", color="#555555",
                    zorder=3)


def _draw_junctions(ax, plan, lay, font) -> None:
    """Junctions and hall crossings where the corridors meet; misfits as dashed links."""
    from matplotlib.patches import Circle   # matplotlib only where a picture is drawn
    for j in lay.junctions:
        pa, pb = plan.slot(j.a, j.a_slot), plan.slot(j.b, j.b_slot)
        if j.kind == "hall":
            ax.add_patch(Circle(pa, 0.55, fc=HALL_COLOR, ec="#777777", lw=0.8, zorder=1.5))
            ax.text(pa[0], pa[1], "hall", fontsize=font * 0.8, ha="center", va="center",
                    color="#333333", zorder=NAME_Z, gid=ROOM_LABEL,
                    path_effects=_halo(HALL_COLOR))
        else:
            ax.add_patch(Circle(pa, 0.12, fc="#777777", ec="none", zorder=2.5))
        if j in plan.misfits:
            ax.plot([pa[0], pb[0]], [pa[1], pb[1]], ls="--", color="#777777", lw=1, zorder=1.5)


def _draw_doors(ax, plan, doc, font) -> list[tuple[float, float, float, float]]:
    """A box on the wall a door, with the room's name; the boxes, which step labels keep off."""
    from matplotlib.patches import FancyBboxPatch   # matplotlib only where a picture is drawn
    room_boxes: list[tuple[float, float, float, float]] = []
    for d in doc.layout.doors:
        rx, ry = plan.room(d.room)
        (wx, wy), (bx, by) = plan.door_stub(d)
        ax.plot([wx, bx], [wy, by], color="#666666", lw=1.2, zorder=2)
        fill = KIND_COLORS.get(doc.kinds.get(d.room, "room"), "#ffffff")
        ax.add_patch(FancyBboxPatch((rx - BOX[0] / 2, ry - BOX[1] / 2), BOX[0], BOX[1],
                                    boxstyle="round,pad=0.02", fc=fill, ec="#333333", lw=0.8,
                                    zorder=4))
        ax.text(rx, ry, d.room, fontsize=font, ha="center", va="center", zorder=NAME_Z,
                gid=ROOM_LABEL, path_effects=_halo(fill))
        room_boxes.append((rx - BOX[0] / 2, ry - BOX[1] / 2, rx + BOX[0] / 2, ry + BOX[1] / 2))
    return room_boxes


def closure_shapes(plan, closures) -> dict:
    """Where a request's closures (maps.closures.Closures) are drawn, in drawing units:
    ``crosses``, the centres of a cross each (a closed door's room, a link's too, or a closed
    hall) and ``stretches``, the four corners of each closed corridor slot's part of its bar.
    The pictures and the page draw the same shapes."""
    slots: set[tuple[str, int]] = set()
    crosses: list[tuple[float, float]] = []
    for c in (closures.items if closures else ()):
        crosses += [plan.room(n) for n in sorted(c.nodes) if n in plan.doors]
        slots |= {plan.where[n][:2] for n in c.nodes if n in plan.where}
        if not c.nodes:           # a hall: no node is closed, its crossings are
            ends = {plan.where[n][:2] for step in c.steps for n in (step[0], step[2])
                    if n in plan.where}
            pts = [plan.slot(cor, s) for cor, s in sorted(ends)]
            crosses += [(sum(x for x, _ in pts) / len(pts), sum(y for _, y in pts) / len(pts))]
    stretches = []
    for cor, s in sorted(slots):
        (x, y), (dx, dy) = plan.slot(cor, s), UNIT[plan.doc.layout.corridors[cor].direction]
        half, nx, ny = SLOT / 2, -dy * BAR, dx * BAR
        stretches.append([(x - half * dx + nx, y - half * dy + ny),
                          (x - half * dx - nx, y - half * dy - ny),
                          (x + half * dx - nx, y + half * dy - ny),
                          (x + half * dx + nx, y + half * dy + ny)])
    return {"crosses": crosses, "stretches": stretches}


def _draw_closures(ax, plan, closures) -> list:
    """What a request closes, over the map (:func:`closure_shapes`): a cross on a closed door
    or hall, a hatched stretch over closed corridor slots; the legend's entry, or []."""
    if not closures:
        return []
    from matplotlib.patches import Patch, Polygon   # matplotlib only where a picture is drawn
    shapes = closure_shapes(plan, closures)
    for corners in shapes["stretches"]:
        ax.add_patch(Polygon(corners, closed=True, fc="none", ec=CLOSED_COLOR, hatch="xxx",
                             lw=1.2, zorder=5, gid=CLOSED_MARK))
    r = BOX[1] / 2 + 0.05
    for x, y in shapes["crosses"]:
        ax.plot([x - r, x + r, None, x - r, x + r], [y - r, y + r, None, y + r, y - r],
                color=CLOSED_COLOR, lw=2.5, zorder=NAME_Z + 0.5, gid=CLOSED_MARK,
                solid_capstyle="round")
    return [Patch(fc="none", ec=CLOSED_COLOR, hatch="xxx",
                  label="closed: " + ", ".join(c.token for c in closures.items)[:60])]


def _draw_places(ax, plan, doc, font) -> None:
    """Named places: a star at their pose (a room's at its door, inside), the name beside it."""
    for name in doc.places:
        c, s_ = doc.places[name]
        if s_ is None:
            lx, ly, _ = plan.geometry.layout_pose(c)
        else:
            lx, ly = plan.geometry.slot_xy(c, s_)
        ax.plot([SLOT * lx], [SLOT * ly], marker="*", ms=9, color="#6a3d9a", zorder=7)
        ax.text(SLOT * lx + 0.15, SLOT * ly + 0.15, name, fontsize=font * 0.8, color="#6a3d9a",
                style="italic", zorder=7,
                bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8))


def save_figure(fig, out_path) -> Path:
    """Lay out, write and close a figure (closing frees it: the service draws many)."""
    import matplotlib.pyplot as plt   # matplotlib only where a picture is drawn (the page reads this module for its layout)
    fig.tight_layout(pad=0.4)      # a thin margin; the size stays the figure's
    out_path = Path(out_path)
    try:   # atomic (navplan.core.files): a full disk leaves no half-drawn picture
        return write_atomic(out_path, lambda f: fig.savefig(f, format=out_path.suffix[1:] or
                                                            "png"))
    finally:
        plt.close(fig)


def layout_of_map(m):
    """The layout document behind a map (the one it was loaded from, with its frame), or None
    for a map without geometry."""
    geo = geometry_of(m)
    return geo.doc if geo is not None else None


__all__ = ["closure_shapes", "draw_floorplan", "layout_of_map", "Plan"]
