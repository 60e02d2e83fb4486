"""``python -m navplan.apps.cli [command] [flags]``: the same as ``navplan``."""
import sys

from . import main

sys.exit(main())
