"""docs/images/architecture.png: the rooms of the package and the imports between them, read
from the source by the same code that enforces the rules (tests/test_architecture.py).

    python scripts/architecture_picture.py [OUT.png]

An arrow runs from a room to a room it imports; its width grows with the number of imports.
Every arrow points down the picture: that is the rule the test checks. Every room reads the
core room (the domain's words, errors, paths, config): those arrows are left out."""
from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
from test_architecture import imports, modules, room_of  # noqa: E402

from navplan.core.files import write_atomic  # noqa: E402

# (x, y) of each room: stages bottom-up, the apps on top; the CLI starts the others
PLACE = {"core": (2, 0), "maps": (2, 1), "data": (2, 2), "model": (2, 3), "decode": (2, 4),
         "translate": (2, 5), "api": (2, 6), "experiments": (3.5, 6.8),
         "apps": (0.6, 7.6), "draw": (2, 7.6), "http": (0.75, 8.8),
         "ros": (2.2, 8.8), "mcp": (3.65, 8.8), "cli": (2, 10.0), "routes": (3.5, 3.0)}
WHAT = {"core": "domain, config, errors,\npaths, cache, devices",
        "maps": "graphs, walks, formats, layout,\nrebuild, user maps, poses",
        "data": "dataset, tokens, vocabularies,\nlandmarks, batches",
        "model": "encoders, fusion, decoder", "decode": "greedy, beam, the map mask",
        "translate": "request, answer, checkpoint,\nalternatives, calibration",
        "api": "api.py: the Navigator",
        "experiments": "train, evaluate, metrics,\nfloors, reproduce, bench",
        "apps": "apps/*.py: instruction\nfiles, the request schema", "draw": "apps/draw: coordinates,\nfloor plan, pictures",
        "http": "apps/http: service, page", "ros": "apps/ros: the ROS 2 node",
        "mcp": "apps/mcp: the agents' server",
        "routes": "route reader, sketch,\nwalks, costs, search",
        "cli": "apps/cli: the navplan command"}


def room_edges() -> Counter:
    edges: Counter = Counter()
    for module, is_pkg, path in modules():
        a = room_of(module)
        for _, name in imports(module, is_pkg, path):
            if name.startswith("navplan.") and path.name != "__main__.py":
                b = room_of(name)
                if a != b and b != "core":       # every room reads core: not drawn
                    edges[(a, b)] += 1
    return edges


def main(out: str = str(ROOT / "docs" / "images" / "architecture.png")) -> None:
    edges = room_edges()
    fig, ax = plt.subplots(figsize=(8.5, 11.5), dpi=100)
    w, h = 1.25, 0.62
    for (a, b), n in sorted(edges.items()):
        (xa, ya), (xb, yb) = PLACE[a], PLACE[b]
        skip = ya - yb
        rad = 0.0 if skip <= 1.3 and abs(xa - xb) < 0.1 else (0.18 if xa <= xb else -0.18)
        if skip > 1.3 and abs(xa - xb) < 0.1:
            rad = 0.12 * min(skip, 5) * (1 if (a, b) < (b, a) else -1)
        ax.add_patch(FancyArrowPatch((xa, ya - h / 2), (xb, yb + h / 2),
                                     connectionstyle=f"arc3,rad={rad}", arrowstyle="-|>",
                                     mutation_scale=12, lw=0.6 + 0.25 * min(n, 12) ** 0.5,
                                     color="#4a6fa5", alpha=0.55, zorder=1))
    for room, (x, y) in PLACE.items():
        stage = room in ("maps", "data", "model", "decode", "routes")
        app = room in ("apps", "draw", "http", "ros", "cli", "mcp")
        ax.add_patch(FancyBboxPatch((x - w / 2, y - h / 2), w, h, boxstyle="round,pad=0.03",
                                    fc="#dbe9f6" if stage else ("#fde3c8" if app else "#eeeeee"),
                                    ec="#333333", lw=1.0, zorder=2))
        ax.text(x, y + 0.12, room, ha="center", va="center", fontsize=11, fontweight="bold",
                zorder=3)
        ax.text(x, y - 0.14, WHAT[room], ha="center", va="center", fontsize=7, zorder=3,
                color="#333333")
    ax.set_xlim(-0.4, 4.45)
    ax.set_ylim(-0.6, 10.6)
    ax.set_axis_off()
    ax.set_title("navplan: the rooms and their imports (an arrow: imports; all point down;\n"
                 "every room reads core, not drawn)", fontsize=10)
    fig.tight_layout()
    write_atomic(out, lambda f: fig.savefig(f, format="png"))
    print(f"wrote {out} ({sum(edges.values())} imports between rooms above core, "
          f"{len(edges)} arrows)")


if __name__ == "__main__":
    main(*sys.argv[1:])
