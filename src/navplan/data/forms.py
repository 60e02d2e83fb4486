"""Instructions in the forms and registers people use, on generated complete floors.

The dataset's writers almost never count doors ("pass three doors and take the next one"),
rarely go past the third ordinal, seldom count from a landmark or a named room, seldom count
side corridors, and never only name a place ("take me to the library"). A user says all of
these. This module makes walks with exact gold plans on generated buildings
(:func:`navplan.data.generate.building`, with longer corridors, landmarks of users' floors and
rooms named by words) and says each in one of these *forms*, in one of these *registers*.

Forms (an example records every form its words use, :data:`FORMS`):

- the goal door: ``ordinal`` ("the second door on your left"), ``ordinal-high`` (the fourth to
  the tenth), ``door-count`` ("pass three doors on your left and go into the next one"),
  ``next`` ("the next door on the right"), ``last`` ("the last door on the left"), ``end``
  ("at the end, the door on your right"), ``landmark-after`` ("the first door after the
  copier"), ``landmark-by`` ("the door by the water cooler"), ``room-anchor`` ("two doors
  past the kitchen"), ``named-goal`` (the room's id or name: "office 12", "the library");
- the way there: ``exit``, ``across`` (the room straight across), ``turn``, ``counted-turn``
  ("take the second corridor on your right"), ``pass-corridor`` ("walk past the corridor on
  your left"), ``straight`` (straight through a junction), ``hall`` (crossing a hall);
- ``goal-only`` ("take me to the library", "where is room 12?", "kitchen please"): the gold is
  the one shortest plan there (walks with two shortest plans are not said so);
- ``place-name`` (a room named by a word), ``digits`` (numbers written as digits: "3rd",
  "pass 2 doors").

Registers (:data:`REGISTERS`), one per example, on top of any form: ``plain``, ``terse``
("out L, 3rd R"), ``polite``, ``lowercase``, ``typos`` (a letter dropped, swapped or doubled
in a few words), ``long`` (several sentences), ``spoken`` (fillers, restarts, no
punctuation) and ``non-native`` ("you go out from the office and turn to right side").

The gold plans follow data/floors/README.md's conventions: one ``cf`` per slot moved; only
doors on the said side count; after leaving a room the door straight across is not counted,
after a turn or a hall crossing the door at the new corridor's first slot is
(:func:`navplan.data.counting.goal_count`); "the first door after the copier" is the first door
on that side past the landmark's slot, "the door by the copier" the door at its slot. A turn
is located only where the words single it out: "take the second left" counts the corridors
leaving that side after the run's first slot, and is said only where none leaves that side at
the first slot (where "the first" would be read two ways).

:func:`form_examples` is the seeded stream; each :class:`FormExample` holds the
:class:`navplan.data.dataset.Example`, its forms, its register and what its words mean
(:class:`Meant`, what a reader of the words should get back: ``scripts/generator_readback.py``
compares the route reader's sketch with it).

The generator in parts: :mod:`.forms_floors` (the floors, the rooms' names, what is where
along a walk), :mod:`.forms_clauses` (the exit, the turns, a request; :class:`Say` and
:class:`Meant`), :mod:`.forms_goals` (the goal door's forms), :mod:`.forms_registers` (the
clauses made one instruction in a register); this module samples the walks and says them.
"""
from __future__ import annotations

import random
from collections import deque
from dataclasses import dataclass
from typing import Iterator

from .counting import LayoutWalk, walk_layout
from .dataset import Example
from .floorplan import Floor
from .forms_clauses import Meant, Say, exit_clause, request_clause, turn_clause
from .forms_floors import FORM_SETTINGS, RoomNames, form_floor, is_junction
from .forms_goals import goal_options
from .forms_registers import REGISTERS, render
from .generate import MAX_BEHAVIORS, Settings, shortest_plans
from .tokenize import tokenize
from ..core.domain import ACROSS
from ..maps.graph import Map

__all__ = ["FORMS", "GOAL_FORMS", "REGISTERS", "ROUTE_FORMS", "FormExample", "Meant",
           "form_examples", "take_forms"]

GOAL_FORMS = ("ordinal", "ordinal-high", "door-count", "next", "last", "end", "landmark-after",
              "landmark-by", "room-anchor", "named-goal", "goal-only")
ROUTE_FORMS = ("exit", "across", "turn", "counted-turn", "pass-corridor", "straight", "hall")
FORMS = GOAL_FORMS + ROUTE_FORMS + ("place-name", "digits")
# how often each form is aimed at (the rarer a form on the floors, the more it is tried
# for); where a few walks cannot say the aimed form, one says the forms it can
AIM_WEIGHTS = {"ordinal": 2, "ordinal-high": 2, "door-count": 2, "next": 1, "last": 1.5,
               "end": 1, "landmark-after": 1.5, "landmark-by": 1, "room-anchor": 1.5,
               "named-goal": 1.5, "goal-only": 1.5, "across": 0.4, "counted-turn": 1.5,
               "pass-corridor": 1, "straight": 0.7, "hall": 0.7}
TRIES = 24            # walks tried for an aimed form


@dataclass
class FormExample:
    example: Example
    forms: tuple[str, ...]
    register: str
    meant: Meant


def _shortest_count(m: Map, start: str, goal: str) -> tuple[int, int]:
    """(length, number) of the shortest plans from ``start`` to ``goal``."""
    dist = {start: 0}
    ways = {start: 1}
    queue = deque([start])
    while queue:
        n = queue.popleft()
        for _, dsts in m.outgoing(n).items():
            for d in dsts:
                if d not in dist:
                    dist[d] = dist[n] + 1
                    ways[d] = ways[n]
                    queue.append(d)
                elif dist[d] == dist[n] + 1:
                    ways[d] += ways[n]
    return dist.get(goal, -1), ways.get(goal, 0)


# ------------------------------------------------------------------------------ examples

def _said_walk(w: LayoutWalk, floor: Floor, names: RoomNames, aim: str, register: str,
               rng: random.Random) -> tuple[list[Say], Meant, str] | None:
    """The clauses of a walk and their meaning, the goal said in form ``aim`` where it can be
    (else in another form the walk allows); None where no words single the walk out."""
    meant = Meant()
    digits = rng.random() < 0.3
    says = [exit_clause(w, names, rng, meant)]
    if w.behaviors == [ACROSS]:
        return says, meant, "across"
    stretches = w.stretches()
    if any(kind == "hall" for st in stretches for x in st.slots[1:-1]
           for kind, _, _ in floor.layout.junctions_at(st.corridor, x)):
        return None        # a hall passed on the way: "cross the hall" would be read there
    for st in stretches[:-1]:
        assert st.exit is not None      # every stretch but the last ends in a turn or a hall
        clause = turn_clause(floor, st, st.exit, rng, digits, meant)
        if clause is None:
            return None
        says += clause
    options = goal_options(w, floor, names, rng, digits)
    if not options:
        return None
    form = aim if aim in options else rng.choice(sorted(options))
    say, goal = options[form]
    # the run to the goal passes a junction straight: sometimes said ("straight on")
    last = stretches[-1]
    through = [x for x in last.slots[1:-1] if is_junction(floor, last, x)]
    # (not before a count from the run's entry: "go straight on, the third door" counts after)
    if len(through) == 1 and goal.get("nth") is None and rng.random() < 0.5:
        meant.optional_turns.add(len(meant.turns))
        meant.turns.append(("straight", False, None, False))
        says.append(Say(("straight",), [
            "go straight through the junction", "keep going straight at the crossing",
            "continue straight past the intersection"],
            ["straight at junction", "straight thru crossing"],
            ["continue straight in the crossing"]))
    if form != "named-goal" and rng.random() < 0.2:
        said, place = names.say(w.states[-1], rng)
        say = Say(say.forms + ("named-goal",) + (("place-name",) if place else ()),
                  [f"{p}, {said}" for p in say.plain], [f"{p} ({said})" for p in say.terse],
                  [f"{p}, is {said}" for p in say.nonnative])
        goal = dict(goal, rooms=frozenset({w.states[-1]}))
    says.append(say)
    for key, value in goal.items():
        setattr(meant, key, value)
    return says, meant, form


def _plan(w: LayoutWalk) -> list[str]:
    plan = [w.states[0]]
    for b, state in zip(w.behaviors, w.states[1:]):
        plan += [b, state if isinstance(state, str) else state.corridor]
    return plan


def form_examples(seed: int, known=(), settings: Settings = FORM_SETTINGS,
                  walks_per_floor: int = 8, split: str = "forms") -> Iterator[FormExample]:
    """An endless, seeded stream of examples in users' forms and registers (see the module)."""
    rng = random.Random(seed)
    index = floors = 0
    aims, aim_weights = list(AIM_WEIGHTS), list(AIM_WEIGHTS.values())
    while True:
        floors += 1
        floor, m = form_floor(rng, known, settings, name=f"forms{seed}-{floors}")
        if m.ambiguous_steps():
            continue
        names = RoomNames(floor, m)
        rooms = sorted(floor.layout.rooms)
        if len(rooms) < 2:
            continue
        plans_from: dict[str, dict[str, list[str]]] = {}
        for _ in range(walks_per_floor):
            aim = rng.choices(aims, aim_weights)[0]
            register = rng.choice(REGISTERS)
            made = _one(floor, m, names, rooms, plans_from, aim, register, rng)
            if made is None:
                continue
            says, meant, start, behaviors, plan = made
            parts = [s.pick(register, rng) for s in says]
            text = render(parts, register, rng)
            forms = sorted({f for s in says for f in s.forms})
            ex = Example(split, index, text, tokenize(text), m.name, start, plan[-1], plan, m)
            yield FormExample(ex, tuple(forms), register, meant)
            index += 1


def _one(floor, m, names, rooms, plans_from, aim, register, rng):
    """One walk said with form ``aim`` where a few tries find one: (clauses, meaning, start,
    behaviors, plan), or None."""
    fallback = None
    for _ in range(TRIES):
        start = rng.choice(rooms)
        if start not in plans_from:
            plans_from[start] = {r: p for r, p in shortest_plans(m, start).items()
                                 if 1 <= len(p) <= MAX_BEHAVIORS}
        plans = plans_from[start]
        goals = sorted(g for g, p in plans.items() if (p == [ACROSS]) == (aim == "across"))
        if not goals:
            continue
        goal = rng.choice(goals)
        w = walk_layout(floor.layout, start, plans[goal], m)
        if w is None:
            continue
        if aim == "goal-only":
            if _shortest_count(m, start, goal)[1] != 1:
                continue          # two shortest plans: the words cannot choose
            say, meant = request_clause(goal, names, rng)
            return [say], meant, start, plans[goal], _plan(w)
        said = _said_walk(w, floor, names, aim, register, rng)
        if said is None:
            continue
        says, meant, _ = said
        made = (says, meant, start, plans[goal], _plan(w))
        if any(aim in s.forms for s in says):
            return made
        fallback = fallback or made
    return fallback


def take_forms(stream: Iterator[FormExample], n: int) -> list[FormExample]:
    return [next(stream) for _ in range(n)]

