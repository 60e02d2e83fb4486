"""Where an instruction changes storey: "take the lift to the second floor", "go up one
floor", "down the stairs to the ground floor", "second floor", "upstairs".

:func:`split_at_storey_change` finds the first such clause and splits the instruction there:
the words before it (the way to the link on the start storey, "take the lift" included, as it
names where that part ends), the storey it leads to and by what kind of link where the words
say, and the words after it (the way on the new storey, from inside the link). Each part is
then translated as a single-storey instruction (navplan.translate.across_storeys).

A storey is named by its own name in the map ("ground floor", "x-ray floor"), by an ordinal
floor ("second floor", "2nd floor": that level, 0 the ground floor), by "level 2" / "floor 2",
by "basement" (level -1) or "top floor", or relatively ("up one floor", "two floors down",
"upstairs", "downstairs", "up the stairs"); "take the stairs" with no storey named is the
other storey of a building of two. A storey the building lacks is a NavplanError naming it.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from .words import ORDINALS, UNITS
from ..core.domain import LINK_KINDS
from ..core.errors import NavplanError
from ..maps.building import Building

# the words that name a kind of link (domain.LINK_KINDS)
LINK_WORDS = {"lift": "lift", "lifts": "lift", "elevator": "lift", "elevators": "lift",
              "stairs": "stairs", "stair": "stairs", "staircase": "stairs",
              "stairway": "stairs", "stairwell": "stairs", "steps": "stairs"}
assert set(LINK_WORDS.values()) == set(LINK_KINDS)
_FLOOR = r"(?:floor|storey|story|level)"
_ORDINAL = "|".join(sorted(ORDINALS, key=len, reverse=True))
_COUNT = "|".join(["a", "an"] + sorted(UNITS, key=len, reverse=True)) + r"|\d+"
_KIND = "|".join(sorted(LINK_WORDS, key=len, reverse=True))
_VERB = r"(?:go|going|head|walk|come|get|take|took|ride|climb|move|travel|then)"
# a storey named absolutely: "the second floor", "the 2nd floor", "level 2", "the basement"
_ABSOLUTE = (rf"(?:(?P<ord>{_ORDINAL}|ground|top|\d+(?:st|nd|rd|th))\s+{_FLOOR}"
             rf"|(?:{_FLOOR})\s+(?P<num>-?\d+)|(?P<basement>basement))")
# relative: "up one floor", "one floor up", "two floors down", "upstairs", "up the stairs"
_RELATIVE = (rf"(?:(?P<way1>up|down)\s+(?P<n1>{_COUNT})\s+{_FLOOR}s?"
             rf"|(?P<n2>{_COUNT})\s+{_FLOOR}s?\s+(?P<way2>up|down|higher|lower)"
             rf"|(?P<way3>up|down)stairs"
             rf"|(?P<way4>up|down)\s+(?:the|a)\s+(?:{_KIND})(?!\s+(?:to|until|onto)\b))")
_MENTION = re.compile(rf"\b(?:{_RELATIVE}|{_ABSOLUTE})\b", re.IGNORECASE)
# what ties a part to the storey phrase and means nothing once it is cut out of it
_DANGLING_BEFORE = re.compile(rf"(?:[\s,]|\b(?:to|the|up|down|until|onto|on|reach|and|"
                              rf"{_VERB})\b)+$", re.IGNORECASE)
# "... up one floor by the stairs, and ...": the link named after the change rode it
_DANGLING_AFTER = re.compile(rf"^(?:[\s,.;:!]|\b(?:and|please)\b|\b(?:by|using|via|in|with|on)"
                             rf"\s+(?:the\s+)?(?:{_KIND})\b)+", re.IGNORECASE)
_KIND_WORD = re.compile(rf"\b(?P<kind>{_KIND})\b", re.IGNORECASE)
_CLAUSE_END = re.compile(r"[.;!?]")
# riding a link with no storey named: "take the stairs", "use the lift"
_RIDE = re.compile(rf"\b(?:take|ride|use|catch|board)\s+(?:the\s+|a\s+|an\s+)?"
                   rf"(?P<kind>{_KIND})\b", re.IGNORECASE)
_RIDE_END = re.compile(r"[,.;!?]|\b(?:then|and)\b", re.IGNORECASE)
_UP, _DOWN = ("up", "higher"), ("down", "lower")


@dataclass(frozen=True)
class StoreyChange:
    """An instruction split at its storey change."""
    before: str                 # the words up to the change ("... take the lift")
    after: str                  # the words after it, on the new storey
    level: int                  # the storey it leads to
    kind: str | None            # lift or stairs, where the words say
    said: str                   # the words that named the storey ("the second floor")


def split_at_storey_change(instruction: str, b: Building, level: int) -> StoreyChange | None:
    """The first storey change of ``instruction`` from storey ``level`` of ``b``, or None
    where the words name no other storey. NavplanError where they name one ``b`` lacks."""
    named = _storey_names(b)
    hit, to = None, None
    for pattern in (named, _MENTION):
        if pattern is None:
            continue
        for m in pattern.finditer(instruction):
            target = _target(m, b, level, named_pattern=pattern is named)
            if target == level:
                continue          # "the ground floor's lobby" on the ground floor: no change
            hit, to = m, target
            break
        if hit is not None:
            break
    if hit is None or to is None:
        return _ride_only(instruction, b, level)
    before = _DANGLING_BEFORE.sub("", instruction[:hit.start()])
    after = _DANGLING_AFTER.sub("", instruction[hit.end():])
    clause_start = max((c.end() for c in _CLAUSE_END.finditer(instruction, 0, hit.start())),
                       default=0)
    end = _CLAUSE_END.search(instruction, hit.end())
    clause = instruction[clause_start:end.start() if end else len(instruction)]
    kinds = [LINK_WORDS[k.group("kind").lower()] for k in _KIND_WORD.finditer(clause)]
    return StoreyChange(before.strip(), after.strip(), to, kinds[0] if kinds else None,
                        hit.group(0))


def _ride_only(instruction: str, b: Building, level: int) -> StoreyChange | None:
    """"Take the stairs, then ..." with no storey named: in a building of two storeys, the
    other one; in a taller one a NavplanError (the words do not say which)."""
    m = _RIDE.search(instruction)
    if m is None:
        return None
    others = [lv for lv in b.storeys if lv != level]
    if len(others) != 1:
        raise NavplanError(f"the instruction takes the {LINK_WORDS[m.group('kind').lower()]} "
                           f"but does not say to which storey (building {b.name or '?'} has "
                           f"{b.describe_storeys()})", token=m.group(0))
    # the way to the link may go on after its name ("take the lift on your left, then ...")
    ride_end = _RIDE_END.search(instruction, m.end())
    cut = ride_end.start() if ride_end else len(instruction)
    after = _DANGLING_AFTER.sub("", re.sub(r"^\s*then\b", "", instruction[cut:]))
    return StoreyChange(instruction[:cut].strip(), after.strip(), others[0],
                        LINK_WORDS[m.group("kind").lower()], m.group(0))


def _storey_names(b: Building):
    """The storeys' own names ("ground floor") as one pattern, longest first; None where
    every name is a plain ordinal floor the general pattern reads the same."""
    names = sorted((s.name for s in b.storeys.values()), key=len, reverse=True)
    words = "|".join(r"\s+".join(map(re.escape, n.split())) for n in names)
    return re.compile(rf"\b(?:the\s+)?(?P<name>{words})\b", re.IGNORECASE) if words else None


def _target(m: re.Match, b: Building, level: int, named_pattern: bool) -> int:
    """The level a mention names; NavplanError where the building has no such storey."""
    said = " ".join(m.group(0).split())
    if named_pattern:
        low = " ".join(m.group("name").lower().split())
        return next(lv for lv, s in b.storeys.items() if s.name.lower() == low)
    g = m.groupdict()
    way = g["way1"] or g["way2"] or g["way3"] or g["way4"]
    if way is not None:
        n = g["n1"] or g["n2"] or "one"
        steps = int(n) if n.isdigit() else 1 if n.lower() in ("a", "an") else UNITS[n.lower()]
        target = level + (steps if way.lower() in _UP else -steps)
    elif g["basement"]:
        target = -1
    elif g["num"] is not None:
        target = int(g["num"])
    else:
        o = g["ord"].lower()
        target = (0 if o == "ground" else max(b.storeys) if o == "top"
                  else int(o[:-2]) if o[:-2].isdigit() else ORDINALS[o])
    if target not in b.storeys:
        raise NavplanError(f"the instruction names a storey building {b.name or '?'} does not "
                           f"have: {said!r} (level {target}; its storeys: "
                           f"{b.describe_storeys()})", token=said)
    return target
