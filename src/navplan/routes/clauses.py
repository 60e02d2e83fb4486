"""The route reader's readings across items and clauses: where a clause begins, what a negation
covers, which side word goes with which item (the door's, the hall's way out, the exit's, the
goal's), and the small looks at the words around an item ("opposite it", "is the next door",
"on the same side", "the one after", "the corridor to the lifts", "up to the").
"""
from __future__ import annotations

from .items import Item
from .vocabulary import BREAKS, DOOR_NOUNS, LAST_WORDS, NEXT_WORDS, SKIPPABLE


def clause_numbers(texts: list[str]) -> list[int]:
    """The clause index of each word: a new clause at punctuation and at "then"."""
    out, c = [], 0
    for t in texts:
        if t in BREAKS or t in ("then",):
            c += 1
        out.append(c)
    return out


def mark_negations(items: list[Item], clause: list[int]) -> None:
    """A negation covers the items after it in its clause until "but" / "instead" (``don't
    take the first left``, ``not the kitchen``, ``ignore the first corridor``)."""
    for k, it in enumerate(items):
        if it.kind != "negate":
            continue
        for other in items[k + 1:]:
            if clause[min(other.start, len(clause) - 1)] != clause[it.start]:
                break
            if other.kind in ("negate",):
                break
            other.negated = True
            if other.kind in ("turn", "turn_nth", "nth", "side", "next", "name", "door",
                              "last"):
                j = items.index(other) + 1
                if other.kind == "name" and j < len(items) and items[j].kind == "side" and \
                        items[j].start - other.end <= 3:
                    items[j].negated = True     # "not the freight office on the left"
                break


def attach_sides(items: list[Item], texts: list[str], clause: list[int]) -> None:
    """Give each item that needs a side the side word said with it: after it in its clause
    (``the second door on your left``, ``exit to the right``), or right before it (``the left
    door``). A side word so used is no item of its own."""
    needs = ("nth", "next", "last", "count", "door", "enter", "hall", "exit", "turn_nth",
             "relation", "across", "junction", "straight", "end", "corridor", "name",
             "landmark")
    for k, it in enumerate(items):
        if it.kind not in needs or it.side is not None:
            continue
        # the words of a name or landmark said between do not part an item from its side
        # ("exit office 408 to the left")
        spoken = {x for o in items[k + 1:k + 4] if o.kind in ("name", "landmark", "relation")
                  for x in range(o.start, o.end)}
        if it.kind == "exit":
            spoken |= {x for x in range(it.end, min(len(texts), it.end + 6))
                       if texts[x] in ("from", "out")}      # "exit from room 116 to the right"
        for other in items[k + 1:k + 4]:
            if other.kind == "side" and not other.extra.get("taken") and \
                    clause[other.start] == clause[it.start] and other.start - it.end <= 6 and \
                    all(texts[x] in SKIPPABLE or texts[x] in DOOR_NOUNS or x in spoken
                        for x in range(it.end, other.start)):
                if it.kind in ("exit",) or it.kind in ("hall", "junction", "straight",
                                                        "end"):
                    # "exit left", "cross the hall to the left": the side is the exit's or
                    # the hall's way out; after the end: a turn there
                    if it.kind == "end":
                        other.extra["at_end"] = True
                        break
                    if it.kind == "hall":
                        it.side = other.side
                        other.extra["taken"] = True
                    elif it.kind == "exit":
                        other.kind = "turn"        # the exit's side, read as its first turn
                    break
                it.side = other.side
                if it.kind in ("name", "landmark"):
                    break             # "the kitchen on your left": noted, still the door's
                other.extra["taken"] = True
                other.kind = "taken-side"
                break
            if other.kind not in ("side",):
                if other.kind in ("landmark", "relation", "name"):
                    continue
                break
        if it.kind == "hall" and not it.extra.get("straight") and it.side is None and \
                any(o.kind == "straight" and o.start - it.end <= 1 for o in items[k + 1:k + 2]):
            it.extra["straight"] = True         # "cross the waiting area straight"
        if it.kind == "straight":
            # "straight through the intersection", "straight across the hall"
            for other in items[k + 1:k + 4]:
                if other.kind == "junction":
                    other.extra["straight"] = True
                    break
                if other.kind == "hall":
                    other.extra["straight"] = True
                    break
                if other.kind not in ("across", "corridor"):
                    break   # "straight across the main corridor at the crossroads" reads on
    _mark_goal_sides(items, texts, clause)


def _mark_goal_sides(items: list[Item], texts: list[str], clause: list[int]) -> None:
    """A bare side word after "enter", a door noun or "it's on" is the goal's side."""
    for k, it in enumerate(items):
        if it.kind != "side" or it.extra.get("taken"):
            continue
        prev = items[k - 1] if k > 0 else None
        before = texts[max(0, it.start - 3):it.start]
        if prev is not None and prev.kind in ("door", "enter", "name") and \
                clause[prev.start] == clause[it.start] and ("on" in before or "to" in before
                                                            or prev.kind == "enter"):
            it.extra["role"] = "goal"
        elif "on" in before[-2:] or ("is" in before and "on" in before):
            it.extra["role"] = "goal"
        # "the hall on the left" / "at the end turn left": turns are the default


def walked_to(texts: list[str], i: int) -> bool:
    """Whether the words before ``texts[i]`` walk there: "up to the", "down to the main",
    "walk to the main", "towards the main"."""
    before = texts[max(0, i - 4):i]
    return any(before[j] in ("up", "down", "along", "through", "walk", "go", "head", "get",
                             "carry", "continue") and before[j + 1] == "to"
               for j in range(len(before) - 1)) or \
        any(w in ("towards", "toward") for w in before)


def says_the_one_after(texts: list[str], j: int) -> bool:
    """Whether ``texts[j:]`` goes on to the door after one taken back: "the one after (it)",
    "the next one", "the one after that"."""
    rest = texts[j:j + 12]
    return any(rest[k] in ("one", "door") and k + 1 < len(rest) and rest[k + 1] in
               ("after", "past", "beyond") for k in range(len(rest))) or \
        any(rest[k] in NEXT_WORDS for k in range(len(rest)))


def describes_corridor(items, k: int, texts: list[str]) -> bool:
    """Whether item ``k`` (a room or a landmark) only says where the side corridor said just
    before it leads: "the hallway to the server room", "the corridor for the lifts"."""
    if k == 0 or items[k - 1].kind != "corridor":
        return False
    between = texts[items[k - 1].end:items[k].start]
    return bool(between) and between[0] in ("to", "for", "towards", "toward", "into") and \
        all(w in ("to", "for", "towards", "toward", "into", "the", "a") for w in between)


def refers_back(texts: list[str], j: int) -> bool:
    """Whether the words at ``texts[j]`` point back at what was said before: "(opposite) it",
    "(across) from it", "(facing) that one"."""
    rest = texts[j:j + 2]
    if rest[:1] in (["from"], ["of"]):
        rest = rest[1:]
    return bool(rest) and rest[0] in ("it", "that", "this")


def is_subject(texts: list[str], j: int) -> bool:
    """Whether the name ending at ``texts[j]`` is the subject of "is the ... door" (the goal
    said first: "the registry is the first door on your left after that")."""
    rest = texts[j:j + 6]
    if not rest or rest[0] not in ("is", "are", "will", "s", "should", "would"):
        return False
    return any(w in DOOR_NOUNS or w.startswith("#") or w in NEXT_WORDS or w in LAST_WORDS
               for w in rest[1:])


def says_same_side(texts: list[str]) -> bool:
    return any(texts[k] == "same" and k + 1 < len(texts) and texts[k + 1] in ("side", "wall")
               for k in range(len(texts)))

