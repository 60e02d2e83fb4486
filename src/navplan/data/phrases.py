"""Phrase fragments mined from the train instructions, aligned with their plans, for the
generated walks' instructions (:mod:`navplan.data.generate`).

A plan is a sequence of *moves* a writer names: leaving the start room (``ool``/``oor``, or
``oio`` across), a run of ``cf``, a turn (``lt``/``rt``), going straight through an
intersection (``sp``), crossing a hall (``chl``/``chr``/``chs``), entering the goal
(``iol``/``ior``). An instruction is cut into clauses (at sentence marks, commas and "then");
each clause is read as one move by its cue words ("exit", "turn", "hall", "enter", ...) and
its side word. Where an instruction's clauses read, in order, exactly as its plan's moves
(runs may go unnamed, as writers leave them), every clause is a fragment of its move, with
the words that depend on the walk made into slots:

- ``{side}``: the move's side ("left" / "right"), ``{ord}``: the goal's ordinal ("second"),
- ``{start}`` / ``{goal}``: the start or goal room as written ("office 12", "the kitchen"),
- ``{kind}``: the start or goal room's kind word ("office").

A fragment with any other number, room name, landmark or count stays out (the generated map
cannot ground it). Each move's fragments are kept with their train frequency, so the generated
language is as varied as the writers' and in their proportions. ``situation`` tags say where a
fragment may be used: an ENTER fragment with an ordinal only where the goal is counted, one
saying "end" / "last" only where the goal is the last door, a TURN fragment saying "end" only
at a corridor's end.
"""
from __future__ import annotations

import re
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from typing import Iterable, Sequence

from .counting import ORDINAL_WORDS, ordinals, relative
from .landmarks import landmark_words
from .tokenize import tokenize
from ..core.domain import (DOOR_ENTRIES, DOOR_EXITS, DOOR_SIDES, FOLLOW, HALL_BEHAVIORS, ROOM_KINDS,
                           TURNS, node_kind)

MOVES = ("exit", "across", "run", "turn", "straight", "hall", "enter")
_SPLIT = re.compile(r"\s*(?:[.;!?]+|,|\bthen\b|\band then\b)\s*")
_KIND_WORDS = {*ROOM_KINDS, "restroom", "toilet", "washroom", "lobby", "lounge"}
_CARDINALS = {"one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
              "once", "twice"}
_ENDS = {"end", "ends", "ending", "last", "corner", "dead", "final", "anymore", "furthest",
         "farthest"}
_EXIT = {"exit", "leave", "leaving", "exiting", "out"}
_ENTER = {"enter", "entering", "into", "door", "doorway", "destination", "arrive", "reach",
          "is", *ROOM_KINDS}
_TURN = {"turn", "take", "make", "go", "head", "bear", "hang"}
_HALL = {"hall", "lobby", "foyer", "atrium"}
_RUN = {"walk", "go", "continue", "proceed", "follow", "head", "keep", "move", "down", "along",
        "straight", "forward", "past", "pass", "through"}


def move_of(behavior: str) -> str:
    """The kind of move a behavior is: exit, across, run, turn, straight, hall or enter."""
    if behavior in DOOR_EXITS:
        return "exit"
    if behavior in DOOR_ENTRIES:
        return "enter"
    if behavior in HALL_BEHAVIORS:
        return "hall"
    if behavior in TURNS:
        return "turn" if TURNS[behavior] else "straight"
    return {"oio": "across", "cf": "run"}[behavior]


def side_of(behavior: str) -> str | None:
    """'left' / 'right' / 'straight' (halls), None for moves without a side."""
    if behavior in DOOR_SIDES:
        return ("left", "right")[DOOR_SIDES[behavior]]
    if behavior in TURNS and (TURNS[behavior] or behavior in HALL_BEHAVIORS):
        return {1: "left", -1: "right", 0: "straight"}[TURNS[behavior]]
    return None


@dataclass(frozen=True)
class Move:
    move: str              # one of MOVES
    side: str | None       # left / right / straight (halls) / None
    k: int = 0             # cf steps of a run


def moves(behaviors: Sequence[str]) -> list[Move]:
    """The moves of a plan: each behavior one move, a run of cf one move."""
    out: list[Move] = []
    for b in behaviors:
        if b == FOLLOW and out and out[-1].move == "run":
            out[-1] = Move("run", None, out[-1].k + 1)
        else:
            out.append(Move(move_of(b), side_of(b), 1 if b == FOLLOW else 0))
    return out


def clauses(instruction: str) -> list[str]:
    """Lower-cased clauses of an instruction, as the tokenizer's words joined by spaces."""
    text = " ".join(tokenize(instruction))
    return [c.strip() for c in _SPLIT.split(text) if c and c.strip()]


def read_clause(words: Sequence[str]) -> tuple[str, str | None] | None:
    """(move, side) a clause names, by its cue words; None where it names none clearly."""
    ws = set(words)
    sides = [w for w in words if w in ("left", "right")]
    side = sides[0] if len(set(sides)) == 1 else None
    if len(set(sides)) > 1:
        return None
    if ws & {"across", "opposite"} and ws & {"door", "room", "office", "enter", "into"}:
        return "across", None
    if ws & _EXIT and not ws & {"enter", "into"}:
        return "exit", side
    if ws & _HALL and ws & {"cross", "through", "across", "into", "enter", "reach", "turn",
                            "go", "walk"} and not ws & {"door", "doorway"}:
        return "hall", side or ("straight" if ws & {"straight", "through", "across"} else None)
    if ws & {"enter", "destination", "arrive", "door", "doorway"} or \
            (ws & _KIND_WORDS and side and ws & {"on", "into", "is"}):
        return "enter", side
    if side and ws & _TURN:
        return "turn", side
    if ws & {"intersection", "straight"} and ws & {"through", "past", "cross", "across"}:
        return "straight", None
    if ws & _RUN:
        return "run", None
    return None


def room_words(node: str) -> list[list[str]]:
    """How a writer names a room, as tokens: ``O-12`` -> [office, 12], [office]."""
    kind = node_kind(node)
    number = node.split("-", 1)[1] if "-" in node else ""
    return [[kind, number], [kind]] if number.isdigit() else [[kind]]


@dataclass
class PhraseBank:
    """Fragments by (move, situation): Counter of template -> how many train clauses gave it."""
    fragments: dict[tuple[str, str], Counter] = field(default_factory=lambda: defaultdict(Counter))
    aligned: int = 0       # train instructions that gave at least one fragment
    seen: int = 0
    rates: dict = field(default_factory=dict)   # how often writers name things (see mine)

    def add(self, move: str, situation: str, template: str) -> None:
        self.fragments[(move, situation)][template] += 1

    def choices(self, move: str, situation: str) -> Counter:
        return self.fragments.get((move, situation), Counter())

    @classmethod
    def mine(cls, examples: Iterable) -> "PhraseBank":
        """Fragments of ``examples`` (train), and the writers' rates: of the plans that end
        entering a room, how many name the goal ("office 12") and how many count it with an
        ordinal (``goal_named``, ``goal_ordinal``, and both); of the runs of cf, how many a
        clause names (``run_named``)."""
        bank = cls()
        ends = named = counted = both = runs = run_clauses = 0
        for ex in examples:
            bank.seen += 1
            got = align(ex.instruction, ex.plan)
            bank.aligned += bool(got)
            for move, situation, template in got:
                bank.add(move, situation, template)
            mvs = moves(ex.behaviors)
            runs += sum(m.move == "run" for m in mvs)
            read = [read_clause(c.split()) for c in clauses(ex.instruction)]
            run_clauses += sum(r is not None and r[0] == "run" for r in read)
            if ex.behaviors and ex.behaviors[-1] in ("iol", "ior"):
                ends += 1
                toks = [t.lower() for t in ex.tokens]
                form = room_words(ex.goal)[0]
                is_named = any(toks[i:i + len(form)] == form for i in range(len(toks)))
                o = ordinals(toks)
                is_counted = bool(o) and not relative(toks, o[-1]) and \
                    o[-1].side == DOOR_SIDES[ex.behaviors[-1]]
                named += is_named
                counted += is_counted
                both += is_named and is_counted
        bank.rates = {"goal_named": named / max(1, ends), "goal_ordinal": counted / max(1, ends),
                      "goal_named_and_ordinal": both / max(1, ends),
                      "run_named": min(1.0, run_clauses / max(1, runs))}
        return bank


def _template(words: list[str], mv: Move, start: str, goal: str,
              ordinal_word: str | None) -> str | None:
    t = _slots(words, mv, start, goal, ordinal_word)
    if t is None or t.count("{side}") > 1 or {"again", "another", "back"} & set(t.split()):
        return None       # two sides, or "again": the clause names more than one move
    found = landmark_words(t.split())
    if found:
        if mv.move != "run" or len(found) > 1 or "{side}" in t:
            return None
        t = " ".join("{landmark}" if landmark_words([w]) else w for w in t.split())
    needs_side = mv.move in ("exit", "turn") or (mv.move == "hall" and mv.side != "straight") \
        or (mv.move == "enter" and "{goal}" not in t)
    if needs_side and "{side}" not in t:
        return None
    if (mv.move == "hall" and mv.side == "straight" and "{side}" in t) or \
            (mv.move == "exit" and "{goal}" in t):
        return None
    return t


def _slots(words: list[str], mv: Move, start: str, goal: str,
           ordinal_word: str | None) -> str | None:
    """The clause with its walk-dependent words as slots; None where it says something the
    generated map cannot ground."""
    out: list[str] = []
    i = 0
    rooms = {"start": room_words(start), "goal": room_words(goal)}
    while i < len(words):
        w = words[i]
        matched = False
        for slot, forms in rooms.items():
            for form in forms:
                if len(form) == 2 and words[i:i + 2] == form:
                    out.append("{%s}" % slot)
                    i += 2
                    matched = True
                    break
            if matched:
                break
        if matched:
            continue
        if w.isdigit() or w in _CARDINALS:
            return None
        if w in ("left", "right"):
            if mv.side not in ("left", "right") or w != mv.side:
                return None
            out.append("{side}")
        elif ordinal_word is not None and w == ordinal_word:
            out.append("{ord}")
        elif w in ORDINAL_WORDS or w in ("1st", "2nd", "3rd", "4th", "5th"):
            return None
        elif w in _KIND_WORDS and w in (node_kind(start), node_kind(goal)):
            out.append("{kind}")
        elif w in _KIND_WORDS and w not in ("room",):
            return None        # another kind of room than the move's: not groundable
        else:
            out.append(w)
        i += 1
    return " ".join(out)


def align(instruction: str, plan: Sequence[str]) -> list[tuple[str, str, str]]:
    """(move, situation, template) for the clauses of an instruction that read as one of its
    plan's moves: in order, each to the next move of its kind and side (runs to any run)."""
    mvs = moves(plan[1::2])
    cls_ = [c.split() for c in clauses(instruction)]
    read = [read_clause(c) for c in cls_]
    # "Go out, turn left": a leaving without a side, then the turn that is its side
    if len(read) > 1 and read[0] == ("exit", None) and read[1] is not None and \
            read[1][0] == "turn":
        cls_[:2] = [cls_[0] + [","] + cls_[1]]
        read[:2] = [("exit", read[1][1])]
    tokens = tokenize(instruction)
    goal_ord = None
    found = ordinals(tokens)
    if found and not relative(tokens, found[-1]) and found[-1].n <= len(ORDINAL_WORDS):
        goal_ord = ORDINAL_WORDS[found[-1].n - 1]
    out = []
    j = 0
    for words, r in zip(cls_, read):
        if r is None:
            continue
        move, side = r
        k = j
        while k < len(mvs) and not (mvs[k].move == move and (
                side is None and move in ("run", "hall", "straight", "across")
                or side == mvs[k].side or (move == "exit" and side is None and k == 0))):
            k += 1
        if k >= len(mvs):
            continue
        mv = mvs[k]
        if move != "run":
            j = k + 1
        t = _template(words, mv, plan[0], plan[-1],
                      goal_ord if k == len(mvs) - 1 else None)
        if t is not None and (move != "exit" or k == 0):
            out.append((move, situation_of(move, words, t, mv), t))
    return out


def situation_of(move: str, words: Sequence[str], template: str, mv: Move) -> str:
    """Where a fragment may be used (see the module's doc)."""
    ws = set(words)
    tags = []
    if ws & _ENDS:
        tags.append("end")
    if "{ord}" in template:
        tags.append("ord")
    if "{goal}" in template:
        tags.append("named")
    if "{landmark}" in template:
        tags.append("landmark")
    if "next" in ws or "immediately" in ws or "immediate" in ws:
        tags.append("next")
    if move == "hall":
        tags.append("straight" if mv.side == "straight" else "side")
    return "+".join(tags) or "plain"
