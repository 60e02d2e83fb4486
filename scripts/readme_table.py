"""Copy a results table (results/<graphs>/table.md) into results/README.md between the two marker
lines that name it, so every results table there is the one `navplan reproduce` wrote, never a
hand copy.

    python scripts/readme_table.py [--table results/layout-final/table.md] [--readme results/README.md]
    python scripts/readme_table.py --check      # every table the document's markers name

--check changes nothing and exits 1 when a copy differs from its table. Paths are read from the
repository's root.
"""
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

from navplan.core.files import write_atomic

DEFAULT_TABLE = "results/layout-final/table.md"
MARKER = re.compile(r"^<!-- begin (?P<table>\S+) \(scripts/readme_table\.py\) -->$", re.M)


def markers(table: str = "results/layout/table.md") -> tuple[str, str]:
    return f"<!-- begin {table} (scripts/readme_table.py) -->", f"<!-- end {table} -->"


BEGIN, END = markers()


def splice(readme: str, table: str, table_path: str = "results/layout/table.md") -> str:
    begin, end = markers(table_path)
    if readme.count(begin) != 1 or readme.count(end) != 1 or readme.index(begin) > readme.index(end):
        raise ValueError(f"README needs exactly one {begin!r} line followed by one {end!r} line")
    body = table.split("\n", 1)[1].strip("\n")  # the table's own '# Table 1' title is dropped
    head, rest = readme.split(begin, 1)
    tail = rest.split(end, 1)[1]
    return f"{head}{begin}\n{body}\n{end}{tail}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--table", help=f"the table to copy (default {DEFAULT_TABLE}; with --check: "
                                    "every table the README names)")
    ap.add_argument("--readme", default="results/README.md")
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args(argv)
    readme_path = Path(args.readme)
    try:
        readme = readme_path.read_text()
        tables = ([args.table] if args.table else MARKER.findall(readme) if args.check
                  else [DEFAULT_TABLE])
        new = readme
        for table in tables:
            new = splice(new, Path(table).read_text(), table)
    except (OSError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.check:
        same = new == readme
        print(f"{args.readme}: tables {'match' if same else 'DIFFER from'} {', '.join(tables)}")
        return 0 if same else 1
    write_atomic(readme_path, new)
    print(f"{args.readme}: table copied from {', '.join(tables)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
