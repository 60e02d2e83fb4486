"""Progress bars for long commands (`evaluate --model`, `show`, reproduce's evaluations): tqdm
on standard error, as training's, and silent where standard error is not a terminal (a log
file, a pipe, a test), so that output meant for reading stays clean."""
from __future__ import annotations

import sys


def steps_bar(total: int | None, desc: str, unit: str = "step"):
    """A tqdm bar of ``total`` ``unit``s (a context manager; ``update()`` per one done)."""
    from tqdm import tqdm   # ~70 ms to import: only once a bar is made (not on `--help`)
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False,
                mininterval=0.5, disable=not sys.stderr.isatty())
