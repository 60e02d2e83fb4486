"""The floors users' instructions are said on (:mod:`navplan.data.forms`): generated buildings
with longer corridors, landmarks of users' floors and some rooms named by words; the words that
name each room; and what is where along a stretch of a walk (a corridor opening on a side, the
corridor's end, a junction).
"""
from __future__ import annotations

import random

from .counting import Stretch
from .floorplan import Floor
from .generate import Settings, building
from ..core.domain import BARE_KINDS, KIND_WORDS, node_kind
from ..maps.graph import Map
from ..maps.layoutdoc import LayoutDoc, layout_map

# Corridors long enough for a tenth door; more landmarks, some rooms named by words.
FORM_SETTINGS = Settings(corridors=(2, 6), length=(3, 11), landmark=0.2)
PLACE_SHARE = 0.3
# landmark a map holds -> what people call it (every phrase holds the map's word, so a reader
# matches it by its own words)
USER_LANDMARKS = {
    "copier": ("copier", "copier"), "cooler": ("water cooler", "cooler"),
    "fountain": ("water fountain", "drinking fountain"), "elevator": ("elevator", "elevators"),
    "stairs": ("stairs", "stairs"), "vending": ("vending machine", "vending area"),
    "extinguisher": ("fire extinguisher", "extinguisher"), "printer": ("printer", "printers"),
    "window": ("window", "big window"), "sofa": ("sofa", "couch"), "clock": ("clock", "clock"),
    "plant": ("plant", "big plant"), "bench": ("bench", "bench"), "piano": ("piano", "piano"),
    "statue": ("statue", "statue"), "aquarium": ("aquarium", "big aquarium"),
    "tv": ("tv", "television"), "fridge": ("fridge", "fridge"), "lockers": ("lockers", "lockers"),
    "noticeboard": ("noticeboard", "noticeboard"),
}
PLACE_NAMES = ("library", "reception", "mail room", "copy room", "server room",
               "conference room", "lounge", "break room", "storage room", "archive",
               "meeting room", "staff room", "cafeteria", "gym", "studio", "workshop",
               "nurse's office", "print shop", "front desk", "music room")
# words of domain.KIND_WORDS that a person asking the way seldom names a room by
ODD_NAMES = frozenset({"lobby", "lavatory", "wc", "kitchens", "bathrooms", "labs", "restrooms"})


def form_floor(rng: random.Random, known=(), settings: Settings = FORM_SETTINGS,
               name: str = "forms") -> tuple[Floor, Map]:
    """A generated building with users' landmarks (each at most once, so it singles a slot
    out) and some rooms named by words; its Map carries its layout document (the names)."""
    floor = building(rng, known, settings, name=name)
    slots = sorted(floor.landmarks)
    keys = rng.sample(sorted(USER_LANDMARKS), min(len(slots), len(USER_LANDMARKS)))
    floor.landmarks = {slot: (key,) for slot, key in zip(slots, keys)}
    rooms = sorted(floor.layout.rooms)
    named = rng.sample(rooms, min(len(PLACE_NAMES), round(PLACE_SHARE * len(rooms))))
    places: dict[str, tuple[str, int | None]] = {
        pname: (room, None) for pname, room in zip(rng.sample(PLACE_NAMES, len(named)), named)}
    doc = LayoutDoc(floor.layout, dict(floor.kinds), dict(floor.landmarks), places=places)
    m = layout_map(doc)
    m.layout = doc
    return floor, m


class RoomNames:
    """The words that single each room of a floor out: its place name, its kind where no other
    room has it ("the kitchen"), its kind and number ("office 12")."""

    def __init__(self, floor: Floor, m: Map):
        doc = m.layout
        assert isinstance(doc, LayoutDoc)       # form_floor's maps carry their layout document
        self.place = {room: pname for pname, (room, _) in doc.places.items()}
        kinds: dict[str, list[str]] = {}
        for room, kind in floor.kinds.items():
            kinds.setdefault(kind, []).append(room)
        self.only_of_kind = {rooms[0]: kind for kind, rooms in kinds.items()
                             if len(rooms) == 1 and kind in BARE_KINDS}
        self.kind = dict(floor.kinds)

    def say(self, room: str, rng: random.Random) -> tuple[str, bool]:
        """(words naming the room, whether they are a place name)."""
        options = []
        if room in self.place:
            options += [(f"the {self.place[room]}", True)] * 3
        if room in self.only_of_kind:
            kind = self.only_of_kind[room]
            words = sorted(w for w, k in KIND_WORDS.items() if k == kind and w not in ODD_NAMES)
            options += [(f"the {rng.choice(words)}", False)] * 2
        kind = self.kind.get(room) or node_kind(room)
        number = room.split("-", 1)[1]
        form = rng.choice(("{k} {n}", "{k} {n}", "{K} {n}", "{k}-{n}", "{k} #{n}",
                           "{k} number {n}"))
        options.append((form.format(k=kind, K=kind.capitalize(), n=number), False))
        return rng.choice(options)


# -------------------------------------------------------------------------- what is where

def left_of(heading: int, side: int) -> int:
    """The heading that points to ``side`` (0 left, 1 right) of ``heading``."""
    return (heading + (1 if side == 0 else 3)) % 4


def opens(floor: Floor, st: Stretch, slot: int, side: int) -> bool:
    """Whether the floor has a way out to ``side`` (0 left, 1 right) of the stretch at
    ``slot``."""
    return left_of(st.heading, side) in floor.ways_out(st.corridor, slot)


def at_end(floor: Floor, st: Stretch, slot: int) -> bool:
    """The slot is the corridor's end ahead, and nothing goes on straight from it."""
    cor = floor.layout.corridors[st.corridor]
    end = cor.length if cor.direction == st.heading else 0
    return slot == end and st.heading not in floor.ways_out(st.corridor, slot)


def is_junction(floor: Floor, st: Stretch, slot: int) -> bool:
    """Whether the floor has a way out to either side of the stretch at ``slot``."""
    return opens(floor, st, slot, 0) or opens(floor, st, slot, 1)
