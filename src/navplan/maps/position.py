"""A corridor position of a layout map's position graph: one slot of a corridor, facing one
way, written ``C-1 nt O-4 K-0 N``: the corridor, ``nt`` ("next to"), the places at the slot
(its doors, then the corridors that meet there, or ``@<slot>`` where none is) and the heading
(one of domain.HEADINGS). The name is made (:meth:`CorridorPosition.name`) and read
(:meth:`CorridorPosition.parse`) here only; the graph encoder reads it as its parts
(graph.node_parts: every word but ``nt``). What a room's or corridor's name may be, to be one
of a position's words, is said here too (:func:`bad_name`).
"""
from __future__ import annotations

import functools
import re
from dataclasses import dataclass

from ..core.domain import BEHAVIOR_SET, HEADINGS

NEXT_TO = "nt"      # the word between a position's corridor and its places
MAX_NAME_CHARS = 200   # of a room, corridor or node id (a request's start node has as many)
ONE_WORD = re.compile(r"^[^\s;()]+$")     # a name's (and a landmark's) one word


@dataclass(frozen=True)
class CorridorPosition:
    corridor: str
    places: tuple[str, ...]     # at the slot, as the name lists them
    heading: int                # index into domain.HEADINGS

    @staticmethod
    def parse(node: str) -> "CorridorPosition | None":
        """The position a node names, or None for any other node (a room, a bare corridor)."""
        return _parse(node)

    @property
    def slot(self) -> str:
        """The name without the heading (``C-1 nt O-4``): the two headings of a slot share it."""
        return " ".join([self.corridor, NEXT_TO, *self.places])

    @property
    def name(self) -> str:
        """The node's name: ``C-1 nt O-4 K-0 N``."""
        return f"{self.slot} {HEADINGS[self.heading]}"

    def __str__(self) -> str:
        return self.name


@functools.lru_cache(maxsize=1 << 16)
def _parse(node: str) -> CorridorPosition | None:
    """CorridorPosition.parse, kept per name (a position is immutable): reading a map's layout
    back, its walks and its poses parse the same names hundreds of times an answer, and
    maps share them (every dataset map has its ``C-1 nt O-4 N``)."""
    parts = node.split()
    if len(parts) >= 3 and parts[1] == NEXT_TO and parts[-1] in HEADINGS:
        return CorridorPosition(parts[0], tuple(parts[2:-1]), HEADINGS.index(parts[-1]))
    return None


def is_position(node: str) -> bool:
    """Whether ``node`` is a corridor position (``C-1 nt O-4 N``)."""
    return CorridorPosition.parse(node) is not None


def bad_name(name: str) -> str | None:
    """Why a room or corridor name cannot be a node part, or None. Names are one word: a position
    node is the corridor, ``nt``, its places and a heading, separated by spaces."""
    if len(name) > MAX_NAME_CHARS:
        return f"is {len(name):,} characters long (a name has at most {MAX_NAME_CHARS})"
    if not ONE_WORD.match(name):
        return "must be one word without spaces, ';', '(' or ')'"
    if name in BEHAVIOR_SET or name == NEXT_TO or name in HEADINGS:
        return "must not be a behavior, 'nt' or a heading letter (N, W, S, E)"
    if name.startswith("@") or "@" in name:
        return "must not contain '@' (it marks a slot: C-1@3)"
    return None
