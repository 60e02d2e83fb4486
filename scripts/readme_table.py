"""Copy results/layout/table.md into README.md between its two marker lines, so the README's table is
the one `navplan reproduce` wrote, never a hand copy.

    python scripts/readme_table.py [--table results/layout/table.md] [--readme README.md] [--check]

--check changes nothing and exits 1 when the README's copy differs from the table.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

BEGIN = "<!-- begin results/layout/table.md (scripts/readme_table.py) -->"
END = "<!-- end results/layout/table.md -->"


def splice(readme: str, table: str) -> str:
    if readme.count(BEGIN) != 1 or readme.count(END) != 1 or readme.index(BEGIN) > readme.index(END):
        raise ValueError(f"README needs exactly one {BEGIN!r} line followed by one {END!r} line")
    body = table.split("\n", 1)[1].strip("\n")  # the table's own '# Table 1' title is dropped
    head, rest = readme.split(BEGIN, 1)
    tail = rest.split(END, 1)[1]
    return f"{head}{BEGIN}\n{body}\n{END}{tail}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--table", default="results/layout/table.md")
    ap.add_argument("--readme", default="README.md")
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args(argv)
    readme_path = Path(args.readme)
    try:
        new = splice(readme_path.read_text(), Path(args.table).read_text())
    except (OSError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.check:
        same = new == readme_path.read_text()
        print(f"{args.readme}: table {'matches' if same else 'DIFFERS from'} {args.table}")
        return 0 if same else 1
    readme_path.write_text(new)
    print(f"{args.readme}: table copied from {args.table}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
