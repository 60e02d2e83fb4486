"""Render a reproduction's table.md again from its results.json, with the current renderer.

    python scripts/render_table.py results/layout

The figures, command and commit are the ones results.json recorded; only the wording of the
table can change (use it after a change of navplan.experiments.report.render_table, never to edit numbers).
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

from navplan.core.files import write_atomic
from navplan.experiments.report import render_table


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    out = Path(argv[0])
    results = json.loads((out / "results.json").read_text())
    models = list(results["summary"])
    decoders = list(dict.fromkeys(d for m in results["summary"].values() for d in m))
    write_atomic(out / "table.md", render_table(results, models, results["seeds"], decoders))
    print(f"wrote {out / 'table.md'} from {out / 'results.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
