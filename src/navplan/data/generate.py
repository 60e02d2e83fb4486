"""Generated complete floors: buildings with every door, walks on them with exact gold
plans, and instructions in the writers' language, as a seeded stream of training examples.

A building (:func:`building`) grows from one corridor: corners (L), tees (T) and crossings at
corridor ends or partway along, side corridors and dead ends leaving a corridor mid-way, halls
with corridors leaving them, or two parallel corridors joined by rungs (junctions or halls);
then a door on most free sides of every slot (rooms at corridor ends too), landmarks on some
slots, and fresh ids of the dataset's forms, some unseen (``O-107``). Every edit keeps the
floor drawable to scale (:class:`navplan.data.floorplan.Floor`).

A walk (:func:`walk`) goes from a room to another by the fewest behaviors on the floor's
position graph, so its plan is exact and ends in one room; its length is drawn near the
dataset's (mean 7 behaviors, at most 22).

Its instruction (:func:`instruction`) names the walk's moves with fragments mined from the
train instructions (:class:`navplan.data.phrases.PhraseBank`), each drawn in its train
proportion among those that fit the move's situation (a turn at a corridor's end may say "at
the end of the hall"; "the next door" only where the goal is the first on its side), names
the goal and counts it with an ordinal as often as the writers do, and counts as they do
(:mod:`navplan.data.counting`, rates :func:`navplan.data.counting.writer_rates` measured on
train and kept in WRITER_RATES). Where no mined fragment fits a situation (a turn at the second
opening on its side, which the dataset's maps never show), a few hand-written ones
(FALLBACK) stand in.
"""
from __future__ import annotations

import math
import random
from collections import deque
from dataclasses import dataclass
from typing import Iterator

from .counting import ORDINAL_WORDS, LayoutWalk, doors_on, walk_layout
from .dataset import Example
from .floorplan import Floor, Names
from .landmarks import LANDMARKS
from .phrases import PhraseBank, moves
from .tokenize import tokenize
from ..core.domain import DOOR_SIDES
from ..maps.graph import Map
from ..maps.layout import Corridor, Junction, Layout
from ..maps.position import is_position

# writer_rates(train) on the leak-free layout graphs (scripts/complete_floors.py prints them
# again; tests/test_complete_floors.py checks these against train where the data is present)
WRITER_RATES = {"after_room_counts_across": 0.014, "after_turn_skips_first": 0.054,
                "off_by": {-2: 0.003, -1: 0.009, 1: 0.006}}
MAX_BEHAVIORS = 22          # the dataset's longest plan
MEAN_BEHAVIORS = 7.1
FALLBACK = {
    ("turn", "ord"): ["take the {tord} {side}", "turn {side} at the {tord} corridor",
                      "take the {tord} corridor on your {side}"],
    ("straight", "plain"): ["go straight through the intersection",
                            "continue straight past the intersection"],
    ("hall", "side"): ["cross the hall and take the exit on your {side}"],
    ("hall", "straight"): ["cross the hall and go straight on"],
    ("across", "plain"): ["exit and enter the room straight across the hall"],
    ("exit", "plain"): ["exit and turn {side}"],
    ("enter", "plain"): ["enter the door on your {side}"],
    ("turn", "plain"): ["turn {side}"],
}
SEPARATORS = ((". ", 0.5), (", ", 0.3), (" and ", 0.1), (" then ", 0.1))


@dataclass
class Settings:
    """What the buildings may look like (defaults: the sizes of the dataset's floors and a
    little more)."""
    corridors: tuple[int, int] = (1, 4)       # growth steps after the first corridor
    length: tuple[int, int] = (2, 7)          # segments of a corridor
    door: float = 0.85                        # a free slot side has a door
    landmark: float = 0.12                    # a slot has a landmark
    unseen: float = 0.25                      # a room id past the dataset's ranges


# ------------------------------------------------------------------------------ buildings

def building(rng: random.Random, known=(), settings: Settings = Settings(),
             name: str = "generated") -> Floor:
    """A complete floor; see the module's doc."""
    names = Names((), rng, known=known, unseen=settings.unseen)
    lay = Layout(name, {}, [], [], [])
    floor = Floor(lay)
    first = names.fresh("C")
    lay.corridors[first] = Corridor(first, rng.randint(*settings.length), rng.randrange(4))
    no_doors: set[str] = set()
    if rng.random() < 0.2:
        _ladder(floor, first, rng, names)
    for _ in range(rng.randint(*settings.corridors)):
        op = rng.choices(("corner", "tee", "side", "cross", "hall", "dead_end"),
                         weights=(3, 2, 3, 1, 4, 1))[0]
        made = _grow(floor, op, rng, names, settings)
        if op == "dead_end":
            no_doors.update(made)
    for c, cor in sorted(lay.corridors.items()):
        if c in no_doors:
            continue
        for s in range(cor.length + 1):
            for side in (0, 1):
                if floor.free_side(c, s, side) and rng.random() < settings.door:
                    floor.add_door(c, s, side, *names.room())
            if rng.random() < settings.landmark:
                floor.landmarks[(c, s)] = (rng.choice(LANDMARKS),)
    return floor


def _ends(floor: Floor, c: str) -> list[tuple[int, int]]:
    """(slot, outward heading) of the corridor's ends that no corridor meets."""
    cor = floor.layout.corridors[c]
    taken = floor.junction_ends(c)
    return [(s, h) for s, h in ((0, (cor.direction + 2) % 4), (cor.length, cor.direction))
            if s not in taken]


def _grow(floor: Floor, op: str, rng: random.Random, names: Names, settings: Settings
          ) -> list[str]:
    """One growth step somewhere on the floor; the corridors it made (none where nothing fit)."""
    corridors = sorted(floor.layout.corridors)
    rng.shuffle(corridors)
    for c in corridors[:4]:
        cor = floor.layout.corridors[c]
        length = rng.randint(*settings.length)
        if op in ("corner", "tee", "hall"):
            ends = _ends(floor, c)
            if not ends:
                continue
            s, out = rng.choice(ends)
            if op == "hall":
                exits = [((out + t) % 4, rng.randint(*settings.length), names.fresh("C"))
                         for t in rng.sample((0, 1, 3), rng.randint(1, 3))]
                made = floor.attach_hall(c, s, exits)
            else:
                turns = [rng.choice((1, 3))] if op == "corner" else [1, 3]
                made = _attach_all(floor, c, s, [(out + t) % 4 for t in turns], length, names)
        else:
            if cor.length < 2:
                continue
            s = rng.randint(1, cor.length - 1)
            if floor.is_junction(c, s) or floor.layout.doors_at(c, s):
                continue
            if op == "dead_end":
                length = rng.randint(1, 2)
            ways = [floor.side_direction(c, side) for side in (0, 1)]
            if op != "cross":
                ways = [rng.choice(ways)]
            made = _attach_all(floor, c, s, ways, length, names)
        if made:
            return made
    return []


def _attach_all(floor: Floor, c: str, s: int, headings: list[int], length: int,
                names: Names) -> list[str]:
    """Corridors leaving ``c`` slot ``s`` on each heading; corridors meeting at one point all
    meet each other (a tee's two arms go straight on into each other)."""
    made: list[str] = []
    for h in headings:
        if h in floor.ways_out(c, s):
            continue
        name = names.fresh("C")
        if floor.attach(c, s, h, length, name):
            for other in made:
                floor.layout.junctions.append(Junction("junction", other, 0, name, 0))
            made.append(name)
    return made


def _ladder(floor: Floor, c: str, rng: random.Random, names: Names) -> None:
    """A corridor parallel to ``c`` joined to it by two or three rungs (junctions or halls)."""
    lay = floor.layout
    cor = lay.corridors[c]
    gap = rng.randint(3, 6)
    side = rng.choice((0, 1))
    out = floor.side_direction(c, side)
    twin = names.fresh("C")
    slots = sorted(rng.sample(range(cor.length + 1), min(cor.length + 1, rng.randint(2, 3))))
    lay.corridors[twin] = Corridor(twin, cor.length, cor.direction)
    for s in slots:
        rung = names.fresh("C")
        lay.corridors[rung] = Corridor(rung, gap, out)
        kind = "hall" if rng.random() < 0.3 else "junction"
        lay.junctions.append(Junction(kind, c, s, rung, 0))
        lay.junctions.append(Junction(kind, rung, gap, twin, s))


# ---------------------------------------------------------------------------------- walks

def shortest_plans(m: Map, start: str) -> dict[str, list[str]]:
    """Room -> the fewest behaviors from ``start`` to it (breadth first, in triplet order)."""
    back: dict[str, tuple[str, str] | None] = {start: None}
    queue = deque([start])
    while queue:
        n = queue.popleft()
        for b, dsts in m.outgoing(n).items():
            for d in dsts:
                if d not in back:
                    back[d] = (n, b)
                    queue.append(d)
    out = {}
    for node in back:
        if node == start or is_position(node):
            continue
        bs = []
        x = node
        step = back[x]
        while step is not None:
            x, b = step
            bs.append(b)
            step = back[x]
        out[node] = bs[::-1]
    return out


def walk(floor: Floor, m: Map, rng: random.Random) -> LayoutWalk | None:
    """A walk between two rooms of the floor, its length drawn near the dataset's."""
    rooms = sorted(floor.layout.rooms)
    if len(rooms) < 2:
        return None
    start = rng.choice(rooms)
    plans = {r: p for r, p in shortest_plans(m, start).items() if 1 <= len(p) <= MAX_BEHAVIORS}
    if not plans:
        return None
    across = [g for g, p in plans.items() if p == ["oio"]]
    if across and rng.random() < 0.06:          # the dataset's share of plans that are oio
        return walk_layout(floor.layout, start, ["oio"], m)
    goals = sorted(plans)
    weights = [math.exp(-((len(plans[g]) - MEAN_BEHAVIORS) ** 2) / 18.0) for g in goals]
    goal = rng.choices(goals, weights=weights)[0]
    return walk_layout(floor.layout, start, plans[goal], m)


# --------------------------------------------------------------------------- instructions

@dataclass
class _Said:
    move: str
    tags: set            # the situation tags a fragment may carry here
    fill: dict           # slot -> words
    need: set            # tags a fragment must carry (the goal named or counted)
    fallback: tuple | None = None


def _room_words(room: str, rng: random.Random) -> str:
    kind = {"O": "office", "R": "room", "K": "kitchen", "B": "bathroom", "L": "lab"}.get(
        room.split("-")[0], "room")
    number = room.split("-", 1)[1]
    form = rng.choice(("{k} {n}", "{k}-{n}", "{K}-{n}", "{K} {n}"))
    return form.format(k=kind, K=kind.capitalize(), n=number)


def _kind(room: str) -> str:
    return {"O": "office", "R": "room", "K": "kitchen", "B": "bathroom", "L": "lab"}.get(
        room.split("-")[0], "room")


def writer_count(w: LayoutWalk, rng: random.Random, rates=WRITER_RATES) -> tuple[int, bool]:
    """The N a writer says for the goal ("the Nth door on its side"), with the writers'
    conventions and slips at their measured rates; and whether the goal is the last door on
    its side of the corridor ahead."""
    st = w.stretches()[-1]
    side = w.travel_side(st, DOOR_SIDES[w.behaviors[-1]])
    entry_has = bool(doors_on(w.layout, st.corridor, st.slots[0], side)) and len(st.slots) > 1
    slots = list(st.slots)
    if st.after_room and not (entry_has and rng.random() < rates["after_room_counts_across"]):
        slots = slots[1:] or slots
    elif not st.after_room and entry_has and rng.random() < rates["after_turn_skips_first"]:
        slots = slots[1:]
    n = sum(len(doors_on(w.layout, st.corridor, s, side)) for s in slots)
    if not entry_has:
        r = rng.random()
        for delta, p in rates["off_by"].items():
            if r < p:
                n = max(1, n + delta)
                break
            r -= p
    cor = w.layout.corridors[st.corridor]
    up = cor.direction == st.heading
    ahead = range(st.slots[-1] + 1, cor.length + 1) if up else range(st.slots[-1] - 1, -1, -1)
    last = not any(doors_on(w.layout, st.corridor, s, side) for s in ahead)
    return n, last


def _opening(w: LayoutWalk, floor: Floor, st, side: int) -> int:
    """Which opening on ``side`` (0 left, 1 right) of the walk the stretch's last slot is: 1
    for the first corridor leaving that way since the stretch began."""
    heading = (st.heading + (1 if side == 0 else 3)) % 4
    return sum(heading in floor.ways_out(st.corridor, s) for s in st.slots)


def plan_moves(w: LayoutWalk, floor: Floor, rng: random.Random, bank: PhraseBank,
               rates=WRITER_RATES) -> list[_Said]:
    """What the instruction says of each move, with the situation facts that pick fragments."""
    stretches = w.stretches()
    said: list[_Said] = []
    mvs = moves(w.behaviors)
    i = 0                      # behavior index
    goal = w.states[-1]
    br = bank.rates
    for k, mv in enumerate(mvs):
        cur = next((s for s in stretches if s.start <= i < s.start + len(s.slots)), None)
        fill = {"side": mv.side or "", "start": _room_words(w.states[0], rng),
                "goal": _room_words(goal, rng) if isinstance(goal, str) else "",
                "kind": _kind(w.states[0] if mv.move in ("exit", "across") else goal)}
        if mv.move in ("exit", "across"):
            said.append(_Said(mv.move, {"plain", "next", "named"}, fill, set()))
        elif mv.move == "run":
            run_st = cur
            tags = {"plain"}
            if k and mvs[k - 1].move in ("hall", "straight"):
                tags.add("next")
            passed = [s for s in run_st.slots[:-1] if (run_st.corridor, s) in floor.landmarks] \
                if run_st else []
            need = set()
            if passed and run_st is not None and rng.random() < 0.5:
                fill["landmark"] = floor.landmarks[(run_st.corridor, passed[-1])][0]
                tags.add("landmark")
                need = {"landmark"}
            if run_st and _at_end(floor, run_st):
                tags.add("end")
            if need or rng.random() < br.get("run_named", 0.3):
                said.append(_Said("run", tags, fill, need))
        elif mv.move in ("turn", "straight", "hall"):
            tags = {"plain", "next"}
            if cur is not None and _at_end(floor, cur):
                tags.add("end")
            fb = None
            if mv.move == "turn" and cur is not None:
                nth = _opening(w, floor, cur, 0 if mv.side == "left" else 1)
                if nth > 1:
                    tags = set()
                    fill["tord"] = ORDINAL_WORDS[min(nth, len(ORDINAL_WORDS)) - 1]
                    fb = ("turn", "ord")
            if mv.move == "hall":
                tags |= {"straight"} if mv.side == "straight" else {"side"}
            said.append(_Said(mv.move, tags, fill, set(), fb))
        elif mv.move == "enter":
            n, last = writer_count(w, rng, rates)
            tags = {"plain"}
            need = set()
            r = rng.random()
            both, named, counted = (br.get("goal_named_and_ordinal", 0.12),
                                    br.get("goal_named", 0.53), br.get("goal_ordinal", 0.24))
            if r < both:
                need = {"named", "ord"}
            elif r < named:
                need = {"named"}
            elif r < named + counted - both:
                need = {"ord"}
            tags |= need
            if n == 1:
                tags.add("next")
            if last:
                tags.add("end")
            if "ord" in need or n <= len(ORDINAL_WORDS):
                fill["ord"] = ORDINAL_WORDS[min(n, len(ORDINAL_WORDS)) - 1]
            if n > 1 and not need:
                # the words must single the goal out: "the last door", its ordinal, its name
                # (writers also use landmarks, which these instructions do not yet)
                need = {"end"} if last else {"ord"} if n <= 5 else {"named"}
                tags |= need
            said.append(_Said("enter", tags, fill, need))
        i += mv.k if mv.move == "run" else 1
    return said


def _at_end(floor: Floor, st) -> bool:
    cor = floor.layout.corridors[st.corridor]
    end = cor.length if cor.direction == st.heading else 0
    return st.slots[-1] == end


def _pick(bank: PhraseBank, s: _Said, rng: random.Random) -> str:
    pool: dict[str, int] = {}
    if s.fallback is None:
        for (move, situation), templates in bank.fragments.items():
            tags = set(situation.split("+"))
            if move == s.move and tags <= s.tags and s.need <= tags:
                for t, c in templates.items():
                    pool[t] = pool.get(t, 0) + c
    if not pool:
        key = s.fallback or (s.move, "side" if "side" in s.tags else
                             "straight" if "straight" in s.tags else "plain")
        return rng.choice(FALLBACK.get(key, FALLBACK[(s.move, "plain")] if (s.move, "plain")
                                       in FALLBACK else ["go on"]))
    ts = sorted(pool)
    return rng.choices(ts, weights=[pool[t] for t in ts])[0]


def instruction(w: LayoutWalk, floor: Floor, bank: PhraseBank, rng: random.Random,
                rates=WRITER_RATES) -> str:
    parts = []
    for s in plan_moves(w, floor, rng, bank, rates):
        t = _pick(bank, s, rng)
        for slot, words in s.fill.items():
            t = t.replace("{%s}" % slot, words)
        parts.append(t)
    text = ""
    for k, p in enumerate(parts):
        sep = rng.choices([x for x, _ in SEPARATORS], weights=[w for _, w in SEPARATORS])[0] \
            if k else ". "
        if sep != ", " and p.startswith("and "):
            p = p[4:]               # "and enter ..." is a fragment's tail: no sentence starts so
        if sep == ". ":
            p = p[:1].upper() + p[1:]
        text += (sep if k else "") + p
    return text + "."


# -------------------------------------------------------------------------------- stream

def generated_examples(seed: int, bank: PhraseBank, known=(), settings: Settings = Settings(),
                       walks_per_floor: int = 8, split: str = "generated") -> Iterator[Example]:
    """An endless, seeded stream of examples on generated floors (``walks_per_floor`` walks
    share a floor and its Map, as the dataset's examples share their map)."""
    rng = random.Random(seed)
    index = 0
    floors = 0
    while True:
        floors += 1
        floor = building(rng, known, settings, name=f"gen{seed}-{floors}")
        m = floor.to_map()
        if m.ambiguous_steps():
            continue
        for _ in range(walks_per_floor):
            w = walk(floor, m, rng)
            if w is None:
                continue
            text = instruction(w, floor, bank, rng)
            plan = [w.states[0]]
            for b, st in zip(w.behaviors, w.states[1:]):
                plan += [b, st if isinstance(st, str) else st.corridor]
            yield Example(split, index, text, tokenize(text), m.name, plan[0], plan[-1], plan, m)
            index += 1


def take(stream: Iterator[Example], n: int) -> list[Example]:
    return [next(stream) for _ in range(n)]
