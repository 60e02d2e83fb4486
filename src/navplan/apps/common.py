"""Arguments and helpers shared by several commands."""
from __future__ import annotations

import argparse


def add_data_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", metavar="DIR", default=None,
                   help="dataset directory (default: $NAVPLAN_DATA, then ../shared/zang2018)")


def add_device_arg(p: argparse.ArgumentParser) -> None:
    """--device for the commands that run a model (navplan.devices)."""
    from ..devices import DEFAULT_DEVICE, DEVICES
    p.add_argument("--device", choices=DEVICES, default=DEFAULT_DEVICE,
                   help=f"where the model runs: cpu, cuda, or auto (CUDA when present); "
                        f"default {DEFAULT_DEVICE}")


def add_bundled_model_arg(p: argparse.ArgumentParser) -> None:
    """--model for the commands that fall back to the bundled model."""
    p.add_argument("--model", metavar="CKPT", help="checkpoint (default: the bundled model)")


# argparse types for options that are not Config fields (those are checked by Config.validate).
# A bad value is reported by argparse: usage, then "argument --x: ...", exit 2.

def _int_in(lo: int, hi: int | None, what: str):
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if v < lo or (hi is not None and v > hi):
            raise argparse.ArgumentTypeError(f"{v} is out of range: {what}")
        return v
    parse.__name__ = "integer"
    return parse


positive_int = _int_in(1, None, "must be 1 or more")
non_negative_int = _int_in(0, None, "must be 0 or more")
threads_int = _int_in(1, 1024, "torch threads must be between 1 and 1024")
port_int = _int_in(1, 65535, "a TCP port is between 1 and 65535")
seed_int = _int_in(0, 2**32 - 1, "a seed is between 0 and 2**32 - 1")
