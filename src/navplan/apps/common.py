"""Arguments and helpers shared by several commands."""
from __future__ import annotations

import argparse


def add_data_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", metavar="DIR", default=None,
                   help="dataset directory (default: $NAVPLAN_DATA, then ../shared/zang2018)")


def add_bundled_model_arg(p: argparse.ArgumentParser) -> None:
    """--model for the commands that fall back to the bundled model."""
    p.add_argument("--model", metavar="CKPT", help="checkpoint (default: the bundled model)")
