"""Walk counters (Config.walk_counters): where the robot is on its walk, as a few
small integers any robot can compute from its own walk, fed to the decoder at every step.

Two in three exact-match errors are a wrong number of ``cf`` steps: the decoder must count the
doors it has passed to stop at "the second door on the right", and nothing in its input says
how many it has passed. At each step, from the walk so far on the map:

- doors passed on the left / on the right, and junctions passed, since the robot entered the
  corridor it is in (a turn, a hall or leaving a room starts a new corridor), counted as the
  dataset's writers count (measured on train, scripts/counting_rule.py): after leaving a room
  the position where it came out is not passed (the door it came out of, or the one straight
  across, is not what people call "the first door"), while after a turn or a hall crossing a
  door at the corridor's first slot is the first door; the junction it turned at is never
  counted as passed;
- whether the position it is at now has a door on the left, on the right, and a junction.

A door on the left is a ``iol`` triplet leaving the position, on the right ``ior``; a junction is
a turn or straight-on leaving it (``lt``, ``rt``, ``sp``, ``chl``, ``chr``, ``chs``). On layout graphs
a walk is at one position; on coarse graphs (a corridor is one node) the counts mean little, and
the features of a frontier of several nodes are their union. Counts are capped at ``CAP``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from ..core.domain import ENTER_LEFT, ENTER_RIGHT, FOLLOW, TURN_BEHAVIORS
from ..maps.graph import Map

CAP = 4
# (name, number of values): passed counts 0..CAP, then the three "here" flags
FEATURES = (("left_passed", CAP + 1), ("right_passed", CAP + 1), ("junctions_passed", CAP + 1),
            ("door_left_here", 2), ("door_right_here", 2), ("junction_here", 2))


def here(m: Map, frontier) -> tuple[int, int, int]:
    """(door on the left, door on the right, junction) at ``frontier``, each 0 or 1."""
    left = right = junction = 0
    for node in frontier:
        out = m.outgoing(node)
        left |= ENTER_LEFT in out
        right |= ENTER_RIGHT in out
        junction |= any(b in out for b in TURN_BEHAVIORS)
    return left, right, junction


@dataclass(frozen=True)
class WalkCount:
    """The counters of a walk so far; ``after`` gives the next one (immutable, so beam
    hypotheses can share a prefix's count)."""
    left: int = 0
    right: int = 0
    junctions: int = 0
    at_entry: bool = True     # still at the position where the robot entered this corridor
    turned_in: bool = False   # it entered by a turn or a hall (not out of a room)

    def after(self, m: Map, frontier, behavior: str) -> "WalkCount":
        """The count once ``behavior`` is taken from ``frontier``."""
        if behavior != FOLLOW:
            return WalkCount(turned_in=behavior in TURN_BEHAVIORS)
        if self.at_entry and not self.turned_in:
            return WalkCount(self.left, self.right, self.junctions, at_entry=False)
        left, right, junction = here(m, frontier)
        if self.at_entry:    # the first slot after a turn: its doors count, its junction not
            junction = 0
        return WalkCount(self.left + left, self.right + right, self.junctions + junction, False)

    def door_number(self, side: int) -> int:
        """Which door on ``side`` (0 left, 1 right) one at the walk's place is, as the writers
        number them: the doors passed on that side plus this one."""
        return (self.left if side == 0 else self.right) + 1

    def features(self, m: Map, frontier) -> tuple[int, ...]:
        """The feature values at ``frontier`` (the node(s) the robot is at now)."""
        return (min(self.left, CAP), min(self.right, CAP), min(self.junctions, CAP),
                *here(m, frontier))


def gold_features(m: Map, start: str, behaviors: Sequence[str]) -> list[tuple[int, ...]]:
    """The features at each step of a plan taken from ``start``: ``len(behaviors) + 1`` rows,
    row t being where the robot is after t behaviors (what the decoder reads at step t). A step
    the map cannot take leaves an empty frontier, whose "here" flags are 0."""
    frontier = frozenset([start])
    count = WalkCount()
    rows = [count.features(m, frontier)]
    for b in behaviors:
        count = count.after(m, frontier, b)
        frontier = m.step(frontier, b)
        rows.append(count.features(m, frontier))
    return rows
