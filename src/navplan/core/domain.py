"""The words of the domain, each defined once: behaviors and what they mean, node and room
kinds, headings and the way each points, and the names of the graph modes, protocols and model
architectures. Every other module (and, through ``GET /behaviors``, the web page) reads them
here; nothing else spells a list of them out.

This module imports nothing of navplan: every stage may read it.
"""
from __future__ import annotations

# ------------------------------------------------------------------------------- behaviors

# Zang et al.'s behaviors, in their order (a map's triplets sort by it), and what each means.
BEHAVIOR_MEANINGS: dict[str, str] = {
    "ool": "exit the room and turn left",
    "oor": "exit the room and turn right",
    "iol": "enter the room on the left",
    "ior": "enter the room on the right",
    "oio": "exit and enter the room across",
    "cf": "follow the corridor",
    "lt": "turn left",
    "rt": "turn right",
    "sp": "go straight through the intersection",
    "chl": "cross the hall and leave it left",
    "chr": "cross the hall and leave it right",
    "chs": "cross the hall and leave it straight",
}
BEHAVIORS: tuple[str, ...] = tuple(BEHAVIOR_MEANINGS)
BEHAVIOR_SET = frozenset(BEHAVIORS)
# The behaviors other modules name one at a time (groups of them are the sets below), so no
# module compares a behavior with a string of its own.
FOLLOW = "cf"                               # follow the corridor
ACROSS = "oio"                              # exit and enter the room across
ENTER_LEFT, ENTER_RIGHT = "iol", "ior"      # enter the room on the left / right
TURN_LEFT, STRAIGHT = "lt", "sp"            # at an intersection

# Leaving and entering a room through its door: the door's side of the heading, 0 left, 1 right.
DOOR_EXITS = {"ool": 0, "oor": 1}
DOOR_ENTRIES = {"iol": 0, "ior": 1}
DOOR_SIDES = {**DOOR_EXITS, **DOOR_ENTRIES}
DOOR_BEHAVIORS = frozenset(DOOR_SIDES)
# Turns at a junction or across a hall: quarter turns to the left (counter-clockwise).
TURNS = {"lt": 1, "rt": -1, "sp": 0, "chl": 1, "chr": -1, "chs": 0}
HALL_BEHAVIORS = frozenset({"chl", "chr", "chs"})
TURN_BEHAVIORS = frozenset(TURNS)                 # junction and hall turns alike
# (where corridors meet: "junction" or "hall", quarter turns counter-clockwise) -> behavior
TURN_OF = {("junction", 1): "lt", ("junction", 3): "rt", ("junction", 0): "sp",
           ("hall", 1): "chl", ("hall", 3): "chr", ("hall", 0): "chs"}

# ------------------------------------------------------------------------------ node kinds

# A node id's prefix says its kind (O-3 is an office); user maps may name nodes freely.
NODE_KINDS = {"O": "office", "R": "room", "K": "kitchen", "B": "bathroom", "C": "corridor",
              "H": "hall", "L": "lab"}
KINDS = ("office", "room", "corridor", "hall", "kitchen", "bathroom", "lab")
# Places one enters and a plan may sensibly end in; the rest (PASSAGE_KINDS) one walks along.
ROOM_KINDS = ("office", "room", "kitchen", "bathroom", "lab")
PASSAGE_KINDS = ("corridor", "hall")

# The words people call each kind by in instructions (data/names.py reads them); "room" names
# any room kind.
KIND_WORDS = {
    "office": "office", "offices": "office",
    "room": "room", "rooms": "room",
    "kitchen": "kitchen", "kitchens": "kitchen", "kitchenette": "kitchen",
    "bathroom": "bathroom", "bathrooms": "bathroom", "restroom": "bathroom",
    "restrooms": "bathroom", "washroom": "bathroom", "toilet": "bathroom", "toilets": "bathroom",
    "lavatory": "bathroom", "wc": "bathroom",
    "lab": "lab", "labs": "lab", "laboratory": "lab", "lobby": "lab",
    "hall": "hall", "halls": "hall",
    "corridor": "corridor", "corridors": "corridor", "hallway": "corridor",
}
# kinds people name without a number ("the kitchen"); "the office" or "the room" is where one
# stands or any room, so those only name a place together with a number
BARE_KINDS = frozenset({"kitchen", "bathroom", "lab"})


def node_kind(node: str) -> str:
    """'O-3' -> 'office'. Unknown prefixes give 'unknown' (user maps may name nodes freely)."""
    return NODE_KINDS.get(node.split("-", 1)[0], "unknown")


# -------------------------------------------------------------------------------- headings

HEADINGS = ("N", "W", "S", "E")          # index = quarter turns counter-clockwise from north
HEADING_WORDS = ("north", "west", "south", "east")
# heading index -> the unit vector it points along: x east, y north
HEADING_UNIT: dict[int, tuple[float, float]] = {0: (0.0, 1.0), 1: (-1.0, 0.0), 2: (0.0, -1.0),
                                                3: (1.0, 0.0)}

# ------------------------------------------------------------------- graphs and models

GRAPH_MODES = ("layout", "coarse")       # how a map is rebuilt from plans (navplan.maps.rebuild)
PROTOCOLS = ("leak-free", "all-plans")   # which plans build an example's graph
MODELS = ("baseline", "multihead")       # the architectures (navplan.model.fusion)

# --------------------------------------------------------------------- storeys and links

# What joins the storeys of a building (navplan.maps.building): a lift or stairs. A link is
# entered through a door like a room; riding it is a plan's *link step*, written
# ``KIND:LEVEL`` (``lift:2``: take the lift to level 2). A link step is not one of the
# model's BEHAVIORS: a plan across storeys is single-storey plans joined by link steps.
LINK_KINDS = ("lift", "stairs")
LINK_STEP_SEPARATOR = ":"


def link_step(kind: str, level: int) -> str:
    """The link step that takes ``kind`` (lift, stairs) to storey ``level``: ``lift:2``."""
    return f"{kind}{LINK_STEP_SEPARATOR}{level}"


def parse_link_step(step: str) -> tuple[str, int] | None:
    """``'lift:2'`` -> ``('lift', 2)``; None for anything that is not a link step (a behavior)."""
    kind, sep, level = step.partition(LINK_STEP_SEPARATOR)
    if not sep or kind not in LINK_KINDS:
        return None
    try:
        return kind, int(level)
    except ValueError:
        return None
