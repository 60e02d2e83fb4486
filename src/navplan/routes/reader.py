"""The route reader: an instruction's words into a :class:`~navplan.routes.sketch.Sketch`.

People do not write one grammar: the dataset's writers type careful sentences, a speech
recogniser returns one long clause without punctuation, a terse user types ``L, 3rd R``. So
the reader is a scanner, not a parser: it finds *items* wherever they stand (an exit, a turn,
a count of doors, a landmark a count starts from, the goal's name), attaches the side words
near them, and orders them into the sketch. What each item reads is listed in docs/routes.md;
what it cannot place is kept in :attr:`Sketch.unread` and said in the answer's warnings.

Why hand-written: a grammar (lark's Earley parser was tried on paper) needs every word of an
instruction to belong to a rule, and the registers people use (fillers, restarts, dropped
articles, telegraphic lists) break that on most inputs; the items below need only the few words
that carry the route, and everything else is skipped.

The reader in parts, in the order it reads: :mod:`.words` makes the words regular,
:mod:`.map_words` finds the map's names and landmarks in them, :mod:`.scan` finds the items
(:mod:`.items`, with the words of :mod:`.vocabulary`), and :mod:`.assemble` orders them into
the sketch, with the clause-level readings of :mod:`.clauses` and the goal door of
:mod:`.goal`.
"""
from __future__ import annotations

import re

from ..maps.graph import Map
from .assemble import assemble
from .map_words import MapWords
from .scan import scan_items
from .sketch import Sketch
from .vocabulary import join_apostrophes
from .words import regularize


class Reader:
    """Reads instructions on one map (its names and landmarks). :func:`read_route` is the
    way in."""

    def __init__(self, m: Map):
        self.map_words = MapWords(m)

    def read(self, instruction: str, start: str | None = None) -> Sketch:
        words, notes = regularize(instruction, self.map_words.protected,
                                  self.map_words.targets)
        words = join_apostrophes(words)
        words = self.map_words.numbers_in_names(words)
        texts = [w.text for w in words]
        capitals = frozenset(w.lower() for w in re.findall(r"\b[A-Z]{2,}\b", instruction))
        sketch = assemble(scan_items(self.map_words, texts, capitals), texts, start)
        sketch.notes = notes
        return sketch


def read_route(instruction: str, m: Map, start: str | None = None) -> Sketch:
    """The route sketch of ``instruction`` on map ``m`` from ``start`` (a room)."""
    reader = m.__dict__.get("_route_reader")
    if reader is None:
        reader = m.__dict__["_route_reader"] = Reader(m)
    return reader.read(instruction, start)
