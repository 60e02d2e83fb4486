"""Where the files that ship inside the package are: the bundled model, the examples, the web
page. Every reader (the API, the CLI, the HTTP service, the ROS node) takes its paths here."""
from __future__ import annotations

from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent     # src/navplan (this file is in core/)
BUNDLED_MODEL = PACKAGE / "bundled" / "multihead.pt"      # the model a command uses by default
# the routes decoder's weights, fitted on dev for the bundled model (scripts/fit_rerank.py)
RERANK_WEIGHTS = PACKAGE / "bundled" / "rerank.json"
EXAMPLES = PACKAGE / "examples"
EXAMPLE_FLOOR = EXAMPLES / "floor.json"                    # the map `navplan demo` translates on
EXAMPLE_INSTRUCTIONS = EXAMPLES / "instructions.txt"       # START<TAB>instruction, one a line
EXAMPLE_GOLD = EXAMPLES / "floor.instructions.yaml"         # the same, with plans written by hand
EXAMPLE_MAP_NAME = "example-floor"                         # the name inside floor.json
WEB_DIR = PACKAGE / "apps" / "http" / "web"                # the page `navplan serve` serves
