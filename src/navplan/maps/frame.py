"""A layout map's frame: how its slots become metres in a robot's map frame (a SLAM map's
``map`` frame), and the names of places. What the setting means is told in
:mod:`navplan.maps.poses`, which turns it into poses; the layout document reads it
(:func:`parse_frame`, problems into a :class:`~navplan.maps.problems.Problems`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .problems import Problems

SLOT_M = 2.0          # metres a slot: about a door's width plus the wall between two doors
ROOM_DEPTH_M = 1.0    # a room's pose from the corridor's centre line: past a 2 m corridor's wall
FRAME_KEYS = ("slot_m", "origin", "rotation_deg", "room_depth_m")


@dataclass(frozen=True)
class Frame:
    """A layout map's frame setting (see the module docstring); the defaults are the one
    definition of each."""
    slot_m: float = SLOT_M
    origin: tuple[float, float] = (0.0, 0.0)
    rotation_deg: float = 0.0
    room_depth_m: float = ROOM_DEPTH_M

    def is_default(self) -> bool:
        return self == Frame()

    def to_obj(self) -> dict:
        """Only the settings that differ from the defaults (a document without them means
        the defaults)."""
        out: dict = {}
        d = Frame()
        for k in FRAME_KEYS:
            v = getattr(self, k)
            if v != getattr(d, k):
                out[k] = [_num(x) for x in v] if k == "origin" else _num(v)
        return out


def _num(x: float):
    return int(x) if float(x).is_integer() else float(x)


def parse_frame(value, ck: Problems) -> Frame:
    """A document's ``frame`` object -> Frame; problems go to ``ck`` with their path."""
    if value is None:
        return Frame()
    if not isinstance(value, dict):
        ck.error("'frame' must be an object {slot_m, origin, rotation_deg, room_depth_m}",
                 ("frame",))
        return Frame()
    kw: dict = {}
    for key, v in value.items():
        path = ("frame", key)
        if key not in FRAME_KEYS:
            ck.error("unknown frame setting (expected " + ", ".join(FRAME_KEYS) + ")", path,
                     token=str(key))
            continue
        if key == "origin":
            if not (isinstance(v, list) and len(v) == 2 and all(_finite(x) for x in v)):
                ck.error("'origin' must be [x, y] in metres (two finite numbers)", path,
                         token=str(v))
                continue
            kw[key] = (float(v[0]), float(v[1]))
            continue
        if not _finite(v):
            ck.error(f"'{key}' must be a finite number", path, token=str(v))
            continue
        if key in ("slot_m", "room_depth_m") and not v > 0:
            ck.error(f"'{key}' must be more than 0 metres", path, token=str(v))
            continue
        kw[key] = float(v)
    return Frame(**kw)


def _finite(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def place_target(target: tuple[str, int | None]) -> str:
    c, s = target
    return c if s is None else f"{c}@{s}"
