"""Arguments and helpers shared by several commands."""
from __future__ import annotations

import argparse
import dataclasses
import os
import signal
import sys
import tempfile
import threading
from pathlib import Path

from ...core.config import GRAPH_MODES, PROTOCOLS, THREADS, Range, flag_of
from ...core.errors import NavplanError
from ...maps.closures import CLOSURE_HELP


def add_data_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", metavar="DIR", default=None,
                   help="dataset directory (default: $NAVPLAN_DATA, then ../shared/zang2018)")


def add_device_arg(p: argparse.ArgumentParser) -> None:
    """--device for the commands that run a model (navplan.core.devices)."""
    from ...core.devices import DEFAULT_DEVICE, DEVICES    # torch: only for a command that runs a model
    p.add_argument("--device", choices=DEVICES, default=DEFAULT_DEVICE,
                   help=f"where the model runs: cpu, cuda, or auto (CUDA when present); "
                        f"default {DEFAULT_DEVICE}")


def add_bundled_model_arg(p: argparse.ArgumentParser) -> None:
    """--model for the commands that fall back to the bundled model."""
    p.add_argument("--model", metavar="CKPT", help="checkpoint (default: the bundled model)")


def add_beam_args(p: argparse.ArgumentParser) -> None:
    """--beam, --alpha, --require-room: beam search's settings, made from DecodeSpec's fields.
    Left out, each is the one the checkpoint records as chosen on dev (the bundled model's:
    width 3, alpha 1.0), else the config.DEFAULT_* one."""
    from ...decode import DecodeSpec
    add_dataclass_args(p, DecodeSpec, exclude=("name",),
                       default_text="the checkpoint's dev-chosen setting")


def add_dataclass_args(p: argparse.ArgumentParser, cls, *, exclude=(),
                       default_text: str | None = None) -> None:
    """One flag per field of the dataclass ``cls`` (Config, DecodeSpec), made from the field's
    metadata (config.option) as fairseq's gen_parser_from_dataclass does: its help text, its
    default (or ``default_text``), its choices or range. A number out of its range is
    argparse's error naming the flag (exit 2); a boolean field has --x and --no-x. Every flag
    is None when not given, so a caller tells given values from the defaults."""
    for f in dataclasses.fields(cls):
        if f.name in exclude:
            continue
        meta, flag = f.metadata, flag_of(cls, f.name)
        unset = meta.get("unset")
        default = default_text or (("on" if f.default else "off") if f.type == "bool" else
                                   unset[1] if unset and f.default == unset[0] else f.default)
        if f.type == "bool":
            p.add_argument(flag, dest=f.name, action=argparse.BooleanOptionalAction, default=None,
                           help=f"{meta['help']} (default: {default})")
            continue
        kw, values = {}, ""
        if meta.get("choices"):
            kw["choices"] = meta["choices"]   # argparse lists them
        elif f.type in ("int", "float"):
            kw["type"] = _field_type(f.name, f.type, meta.get("range"))
            kw["metavar"] = "N" if f.type == "int" else "X"
            values = f"; {meta['range']}" if meta.get("range") else ""
        p.add_argument(flag, dest=f.name, default=None,
                       help=f"{meta['help']} (default: {default}{values})", **kw)


def _field_type(name: str, kind: str, allowed: Range | None):
    """The argparse type of a numeric dataclass field: parse, then check the field's range."""
    def parse(text: str):
        try:
            v = int(text) if kind == "int" else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{text!r} is not {'an integer' if kind == 'int' else 'a number'}") from None
        why = allowed.problem(v) if allowed else None
        if why:
            raise argparse.ArgumentTypeError(f"{text} is out of range: {name} = {v!r}: {why}")
        return v
    parse.__name__ = "integer" if kind == "int" else "number"
    return parse


def add_graphs_override_args(p) -> None:
    """--graphs / --protocol / --force-graphs for commands that score a checkpoint: by default
    the checkpoint's own graphs (navplan.data.dataset.dataset_for)."""
    p.add_argument("--graphs", choices=GRAPH_MODES, default=None,
                   help="graphs to score on (default: the ones the checkpoint was trained on; "
                        "another one needs --force-graphs)")
    p.add_argument("--protocol", choices=PROTOCOLS, default=None,
                   help="leak-free or all-plans (default: the checkpoint's; another one needs "
                        "--force-graphs)")
    p.add_argument("--force-graphs", action="store_true", dest="force_graphs",
                   help="score on the --graphs / --protocol asked for even where they "
                        "contradict the checkpoint's")


def beam_settings(args) -> dict:
    """The beam settings a command line gives (None: not given, the checkpoint's apply)."""
    from ...decode.dispatch import BEAM_SETTINGS    # as add_beam_args: decode's, read late
    return {name: getattr(args, name) for name in BEAM_SETTINGS}


# argparse types for options that are not Config fields (those are checked by Config.validate).
# A bad value is reported by argparse: usage, then "argument --x: ...", exit 2.

def _int_in(lo: float, hi: float | None, what: str):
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
threads_int = _int_in(THREADS.lo, THREADS.hi, f"torch threads must be {THREADS}")
port_int = _int_in(1, 65535, "a TCP port is between 1 and 65535")
seed_int = _int_in(0, 2**32 - 1, "a seed is between 0 and 2**32 - 1")


def _seconds_in(hi: float, what: str):
    """An argparse type: seconds, more than 0 and at most ``hi`` (nan and inf are refused)."""
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
        if not 0 < v <= hi:
            raise argparse.ArgumentTypeError(f"{text} is out of range: {what}")
        return v
    parse.__name__ = "number"
    return parse


timeout_seconds = _seconds_in(86400.0, "a timeout is more than 0 and at most 86400 seconds")


def host_names_arg(text: str) -> list[str]:
    """--allowed-hosts A,B: host names or addresses (no port, no scheme), "*.example.org"
    for its subdomains, or "*" for any."""
    import ipaddress
    import re
    names = []
    for name in (t.strip().lower() for t in text.split(",")):
        bare = name[2:] if name.startswith("*.") else name.strip("[]")
        try:
            ipaddress.ip_address(bare)
            address = True
        except ValueError:
            address = False
        if name != "*" and not address and not re.fullmatch(r"[a-z0-9_-]+(\.[a-z0-9_-]+)*",
                                                            bare):
            raise argparse.ArgumentTypeError(
                f"{name!r} is not a host name: give names or addresses without port or "
                "scheme, comma-separated (localhost,robot.example.org), '*.example.org' or '*'")
        names.append(name if name.startswith("*") else bare)
    return names


# The smallest useful request (an instruction, a map name, a start) is ~100 bytes and the
# service's own answers to a refused one are bigger: below 1 KiB every request would be a 413.
MIN_BODY_BYTES = 1024
body_bytes_int = _int_in(MIN_BODY_BYTES, None, f"a body limit must be at least {MIN_BODY_BYTES} "
                                               f"bytes (smaller refuses every request)")


# Output paths are checked before a command's long work (training, decoding a split, timing),
# so a typo or a read-only place costs a one-line error at once, not a traceback an hour later.

def _cannot_write(directory) -> str | None:
    """Why files cannot be written into ``directory`` (created if missing), or None."""
    try:
        directory.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=directory):
            pass
    except OSError as e:
        return e.strerror or str(e)
    return None


def writable_dir(path, flag: str):
    """``path`` as a directory this process can write into, created if missing; else a
    NavplanError naming the flag and the path."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise NavplanError(f"{flag} {p}: exists and is not a directory")
    if (why := _cannot_write(p)) is not None:
        raise NavplanError(f"{flag} {p}: cannot write there ({why})")
    return p


def empty_dir(path, flag: str, force: bool):
    """:func:`writable_dir`, and without ``force`` a folder that holds nothing yet: a command
    that writes a set of files (``show``) must not replace files it did not write, unasked."""
    p = Path(path)
    if not force and p.is_dir() and any(p.iterdir()):
        raise NavplanError(f"{flag} {p}: the folder is not empty, and its files of the same "
                           "names would be replaced; give a new or empty folder, or --force")
    return writable_dir(p, flag)


def writable_file(path, flag: str):
    """``path`` as a file this process can write (its directory created if missing); else a
    NavplanError naming the flag and the path. An existing file is not touched here."""
    p = Path(path)
    if p.is_dir():
        raise NavplanError(f"{flag} {p}: is a directory, not a file")
    if p.exists() and not os.access(p, os.W_OK):
        raise NavplanError(f"{flag} {p}: the file is not writable")
    if (why := _cannot_write(p.parent)) is not None:
        raise NavplanError(f"{flag} {p}: cannot write into {p.parent} ({why})")
    return p


def start_pose_arg(text: str) -> dict:
    """--start-pose X,Y,YAW (metres, metres, radians in the map frame) -> {x, y, yaw}."""
    import math
    parts = [t.strip() for t in text.split(",")]
    try:
        values = [float(t) for t in parts]
    except ValueError:
        values = []
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(
            f"{text!r} is not X,Y,YAW: three finite numbers, metres and radians in the map "
            "frame (e.g. 2.0,0.0,1.57)")
    return dict(zip(("x", "y", "yaw"), values))


def alternatives_int(text: str) -> int:
    from ...api import ALTERNATIVES        # the one range (api.check_alternatives)
    return range_int(ALTERNATIVES, "alternatives")(text)


def range_int(allowed: Range, name: str):
    """The argparse type of an integer option with its range (not a Config or DecodeSpec
    field: those are add_dataclass_args's)."""
    return _int_in(allowed.lo, allowed.hi, f"{name} must be {allowed}")


# how the command line writes the request schema's two start fields, for its messages
START_FLAGS = {"start": "--start NODE", "start_pose": "--start-pose X,Y,YAW"}


def check_start_args(args, *, needed: bool = True) -> None:
    """One of --start and --start-pose (where ``needed``; never both): the request schema's
    rule (navplan.apps.request_schema.start_problem), said before a map or a model loads."""
    # the schema reads the request's modules (maps, the tokenizer): only where a start is taken
    from ..request_schema import start_problem
    why = start_problem(args.start, args.start_pose, START_FLAGS, needed=needed)
    if why is not None:
        raise NavplanError(why)


def add_start_args(p: argparse.ArgumentParser, start_help: str) -> None:
    """--start NODE and --start-pose X,Y,YAW: where the robot is (one of them)."""
    p.add_argument("--start", metavar="NODE", help=start_help)
    p.add_argument("--start-pose", metavar="X,Y,YAW", type=start_pose_arg, dest="start_pose",
                   help="the robot's pose in the map frame of a layout map (metres, radians): "
                        "the start is the room or corridor slot it stands at or faces (a "
                        "negative x: --start-pose=-1.5,2,0)")


def add_closed_arg(p: argparse.ArgumentParser) -> None:
    """--closed TOKEN[,TOKEN...], repeatable: the closures every plan avoids
    (navplan.maps.closures; each token is checked against the map)."""
    p.add_argument("--closed", metavar="TOKEN", action="append", default=None,
                   help=CLOSURE_HELP + "; several: repeat the flag or separate them by commas")


def write_whole(text: str) -> None:
    """Write ``text`` to standard output, whole, and flush it. A write that blocks on a full
    pipe (a reader slower than the answers) is where a Ctrl-C lands; there it cut the answer
    being written in half, and Python's buffered writer even dropped what it had not written
    yet while saying it had (128 KiB of a 135 KB chunk arrived). Here the bytes go to the file
    descriptor in a loop that counts them, and the first Ctrl-C takes effect once ``text`` is
    out (a KeyboardInterrupt then); a second one stops at once."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):    # not a file (a test's capture, a StringIO)
        fd = None
    main = threading.current_thread() is threading.main_thread()
    if fd is None or not main or signal.getsignal(signal.SIGINT) is not \
            signal.default_int_handler:
        sys.stdout.write(text)     # signals are the main thread's; another handler is its own
        sys.stdout.flush()
        return
    data = memoryview(text.encode(sys.stdout.encoding or "utf-8", sys.stdout.errors or "strict"))
    pending: list[int] = []     # the SIGINT that came while writing

    def later(signum, frame):
        if pending:
            raise KeyboardInterrupt
        pending.append(signum)
    sys.stdout.flush()         # what was printed before goes first
    signal.signal(signal.SIGINT, later)
    try:
        while data:
            data = data[os.write(fd, data):]
    finally:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    if pending:
        raise KeyboardInterrupt
