"""A route sketch: what an instruction says about its walk, as typed constraints.

The route reader (:mod:`navplan.routes.reader`) fills one from the words; the route search
(:mod:`navplan.routes.score`) weighs every executable walk against it. Each part is optional:
where the words say nothing, the walk is free there and the learnt model decides.

- :attr:`Sketch.exit`: the side the walk leaves the start room to (``0`` left, ``1`` right), or
  straight across into the room opposite (:data:`ACROSS_EXIT`).
- :attr:`Sketch.turns`: the turns and hall crossings, in order, each with where it happens
  (:class:`TurnSpec`: the Nth opening on a side, the corridor's end, after a landmark).
- :attr:`Sketch.goal`: which door the walk enters (:class:`DoorSpec`: a side; the Nth door
  on it counted from the run's entry or from an anchor, "the last", "at the end"; the room's
  name or kind).
- :attr:`Sketch.passes`: landmarks, rooms and side corridors the walk passes before a turn or
  the goal.
- :attr:`Sketch.destination`: a request that only names a place ("take me to the pharmacy"):
  the plan is the shortest one there.
"""
from __future__ import annotations

from dataclasses import dataclass, field

ACROSS_EXIT = "across"
SIDE_NAMES = ("left", "right")


@dataclass(frozen=True)
class Anchor:
    """Something the words place a door or a turn by: a landmark at a slot, a room (named or
    of a kind), or a corridor leaving the run."""
    said: str                                   # the words, as read
    landmark: str | None = None                 # a landmark's key (data.landmarks.landmark_key)
    rooms: frozenset[str] = frozenset()         # the rooms of the map it names
    kind: str | None = None                     # a kind of room ("the kitchen")
    corridor: bool = False                      # a side corridor ("the hallway on the left")
    side: int | None = None                     # the side it is said to be on

    def __str__(self) -> str:
        return self.said


@dataclass
class DoorSpec:
    """The goal door. ``nth``: the Nth door on ``side`` counted from the run's entry, or from
    ``anchor`` when ``relation`` is ``after``; ``relation`` ``at`` / ``before`` / ``across``:
    the door at, just before, or across from the anchor."""
    side: int | None = None
    nth: int | None = None
    last: bool = False
    at_end: bool = False
    relation: str | None = None
    anchor: Anchor | None = None
    rooms: frozenset[str] = frozenset()         # the room(s) the goal is named as
    kind: str | None = None                     # the kind of room named ("the kitchen")
    same_side: bool = False                     # "on the same side" as the anchor's door

    @property
    def said(self) -> bool:
        return (self.side is not None or self.nth is not None or self.last or self.at_end
                or self.relation is not None or bool(self.rooms) or self.kind is not None)

    def describe(self) -> str:
        parts = []
        if self.nth is not None:
            parts.append(f"door {self.nth}")
        if self.last:
            parts.append("the last door")
        if self.at_end:
            parts.append("at the end")
        if self.side is not None:
            parts.append(f"on the {SIDE_NAMES[self.side]}")
        if self.relation is not None and self.anchor is not None:
            parts.append(f"{self.relation} {self.anchor}")
        if self.rooms:
            parts.append("named " + "/".join(sorted(self.rooms)))
        elif self.kind:
            parts.append(f"a {self.kind}")
        return "enter " + " ".join(parts) if parts else "enter a room"


@dataclass
class TurnSpec:
    """One turn (``left``, ``right``, ``straight`` through a crossing) or hall crossing
    (``hall``: leaving the hall that way, ``None`` where unsaid), and where it happens:
    at the ``nth`` corridor opening on its side, at the corridor's end, after an anchor."""
    direction: str | None
    hall: bool = False
    nth: int | None = None
    at_end: bool = False
    after: Anchor | None = None
    plain: bool = False          # said "cross the hall", which may be the corridor itself

    def describe(self) -> str:
        what = ("cross the hall" + (f" and go {self.direction}" if self.direction else "")
                if self.hall else
                "go straight through" if self.direction == "straight" else
                f"turn {self.direction or '?'}")
        if self.nth:
            what += f" at opening {self.nth}"
        if self.at_end:
            what += " at the end"
        if self.after is not None:
            what += f" after {self.after}"
        return what


@dataclass
class Sketch:
    """What the words say of the walk (see the module's docstring)."""
    exit: int | str | None = None
    turns: list[TurnSpec] = field(default_factory=list)
    goal: DoorSpec = field(default_factory=DoorSpec)
    # (index of the turn the anchor is passed before, len(turns) for the goal's run, anchor)
    passes: list[tuple[int, Anchor]] = field(default_factory=list)
    destination: bool = False          # a request that only names where to go
    start_named: frozenset[str] = frozenset()
    notes: list[str] = field(default_factory=list)     # how words were regularised
    unread: list[str] = field(default_factory=list)    # route words the reader could not place

    @property
    def empty(self) -> bool:
        return self.exit is None and not self.turns and not self.goal.said and not self.passes

    def describe(self) -> list[str]:
        """The constraints, in words, in order: what the answer reports it met."""
        out = []
        if self.destination:
            out.append("go to " + ("/".join(sorted(self.goal.rooms)) or str(self.goal.kind)))
            return out
        if self.exit == ACROSS_EXIT:
            out.append("the room across")
        elif isinstance(self.exit, int):
            out.append(f"exit to the {SIDE_NAMES[self.exit]}")
        for i, t in enumerate(self.turns):
            out += [f"pass {a}" for j, a in self.passes if j == i]
            out.append(t.describe())
        out += [f"pass {a}" for j, a in self.passes if j == len(self.turns)]
        if self.goal.said:
            out.append(self.goal.describe())
        return out
