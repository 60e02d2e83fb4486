"""``python -m navplan.apps.ros [flags]``: the same as ``navplan ros [flags]``."""
import sys

from ..cli import main

if __name__ == "__main__":
    sys.exit(main(["ros", *sys.argv[1:]]))
