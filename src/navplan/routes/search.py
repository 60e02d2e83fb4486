"""The route search: an instruction's sketch, and the map's walks ranked by how well they fit it.

:func:`search_routes` is the one way in: it reads the words (:mod:`navplan.routes.reader`),
lists the executable walks from the start (:mod:`navplan.routes.walks`) and ranks them by cost
(:mod:`navplan.routes.score`). A request that only names a place ("take me to the library")
gets the plan :func:`navplan.maps.route.route_to` finds, the same one ``navplan route`` gives,
first and at no cost. The reranker (:mod:`navplan.routes.rerank`) weighs these candidates
against the learnt model's.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

from .reader import read_route
from .score import Fit, ranked_walks
from .sketch import Sketch
from .walks import Walk, corridor_view, walks_from
from ..core.errors import NavplanError
from ..maps.graph import Map
from ..maps.route import route_to

MAX_TURNS = 3            # turns and hall crossings a walk may make (gold within: 99.9% of dev)
CANDIDATES = 5           # the cheapest walks handed on to the reranker


@dataclass
class RouteCandidate:
    """One walk and its fit under the sketch."""
    behaviors: tuple[str, ...]
    fit: Fit
    rank: int                         # 0: the cheapest


@dataclass
class RouteSearch:
    """A sketch and the walks that fit it best, cheapest first."""
    sketch: Sketch
    candidates: list[RouteCandidate] = field(default_factory=list)
    destination: str | None = None    # a goal-only request: the place, as route_to read it
    walks: int = 0                    # how many walks were weighed
    # the map is a layout document drawn with every door (a user's floor), not a graph rebuilt
    # from the plans that happened to walk it, where doors nobody walked past are missing and
    # a count of doors is only as good as those plans
    drawn: bool = False
    # every walk weighed and its fit: a model's plan is looked up here
    fits: dict[tuple[str, ...], Fit] = field(default_factory=dict, repr=False)

    def fit_of(self, behaviors) -> Fit | None:
        """The fit of a plan that may not be among the candidates (a model's): None where it is
        not a walk the search lists (it turns too often, or does not end in a room)."""
        return self.fits.get(tuple(behaviors))


def search_routes(instruction: str, m: Map, start: str, k: int = CANDIDATES
                  ) -> RouteSearch | None:
    """The sketch of ``instruction`` and the ``k`` walks from ``start`` that fit it best; None
    on a map without corridor positions (a graph map: nothing to count on).

    ``m`` may be a map with closures (:meth:`navplan.maps.closures.Closures.closed_map`): the
    words are read and the doors counted on the map as built (a closed door is still a door
    one passes), and the walks through a closure are dropped."""
    closed = m if getattr(m, "closures", None) is not None else None
    if closed is not None:
        m = closed.open_map  # type: ignore[attr-defined]  # (set on it by Closures.closed_map)
    view = corridor_view(m)
    if view is None or (start not in view.exits and start not in view.stops):
        return None
    sketch = read_route(instruction, m, start)
    walks: Sequence[Walk] = walks_from(view, start, max_turns=MAX_TURNS)
    if closed is not None:
        walks = [w for w in walks if closed.walk(start, w.behaviors).executable]
    ranked = ranked_walks(sketch, walks, view)
    out = RouteSearch(sketch, walks=len(walks), fits={w.behaviors: f for w, f in ranked},
                      drawn=getattr(m, "layout", None) is not None)
    if sketch.destination:
        planned = _route_to_goal(sketch, m, start, closed)
        if planned is not None:
            behaviors, how = planned
            out.destination = how
            fit = out.fits.get(behaviors) or Fit(0.0, {})
            out.candidates.append(RouteCandidate(behaviors, Fit(0.0, fit.parts), 0))
    for w, f in ranked:
        if len(out.candidates) >= k:
            break
        if any(c.behaviors == w.behaviors for c in out.candidates):
            continue
        out.candidates.append(RouteCandidate(w.behaviors, f, len(out.candidates)))
    return out


def _route_to_goal(sketch: Sketch, m: Map, start: str, closed: Map | None = None
                   ) -> tuple[tuple[str, ...], str] | None:
    """The shortest plan to the place a goal-only request names, as ``navplan route`` plans it
    (on ``closed``, the map without its closed steps, where there are closures)."""
    goal = sketch.goal
    rooms = sorted(r for r in goal.rooms if r != start)
    to = rooms[0] if len(rooms) == 1 else (goal.kind if not rooms and goal.kind else None)
    if to is None:
        return None
    try:
        behaviors, how, _ = route_to(m, start, to, walk_on=closed)
    except NavplanError:
        return None
    return tuple(behaviors), how
