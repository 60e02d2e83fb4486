"""Answers on a building of several storeys (navplan.maps.building): the shortest plan to a
place on any storey (:func:`building_route`) and an instruction translated across storeys
(:func:`translate_across`), each an answer of the shape every interface sends
(:class:`~navplan.translate.answer.Result`).

A plan across storeys is single-storey segments joined by link steps (``lift:1``); its nodes
are each segment's walk, the link's node once on each side of the step, and each pose says
its storey (``level``). An instruction is split at its storey change
(:func:`navplan.routes.storeys.split_at_storey_change`) and each part is translated with the
single-storey answer on its storey's map: the first part's plan ends in the link (where the
words do not get it there, the shortest way to the link fills in, and the answer says so),
the second starts inside the link on the new storey.
"""
from __future__ import annotations

from .answer import ROUTE_DECODER, Result
from .describe import plan_in_words
from .request import NO_ENDING_WORD
from ..core.domain import link_step, parse_link_step
from ..core.errors import NavplanError
from ..maps.building import Building, building_closures, link_order, route_across
from ..maps.graph import node_name
from ..maps.poses import locate, plan_poses
from ..maps.route import shortest_plan
from ..routes.storeys import split_at_storey_change


def building_route(b: Building, to: str, start: str | None, start_pose=None,
                   closed=None) -> Result:
    """:func:`navplan.api.route` on a building: the fewest steps to ``to`` on any storey,
    crossing by the link that gives the fewest (lifts before stairs on a tie)."""
    start, level, located = start_of(b, start, start_pose)
    closures = building_closures(b, closed, start if start not in b.links else None)
    walk_on = closures.walk_on() if closures else None
    shut = closures.links if closures else frozenset()
    steps, how, notes = route_across(b, start, to, walk_on, shut, level=level)
    if closures:
        direct = route_across(b, start, to, level=level)[0]
        if direct != steps:
            notes = notes + [f"the shortest way is closed ({closures.describe()}): the plan "
                             "goes around it"]
    return plan_answer(b, start, steps, instruction="", decoder=ROUTE_DECODER, confidence=1.0,
                       warnings=notes, destination=how, level=level, start_pose=located)


def start_of(b: Building, start: str | None, start_pose: dict | None
             ) -> tuple[str, int, dict | None]:
    """(the start node, its storey's level, the pose it came from as
    :func:`~navplan.maps.poses.locate` says it, with its level, or None). A start pose on a
    building says its storey: ``{x, y, yaw, level}``."""
    if start_pose is None:
        if start is None or start == "":
            raise NavplanError("the start node is missing (give a start node, or a start pose "
                               "{x, y, yaw, level} on a building)")
        return start, b.level_of(start), None
    if start not in (None, ""):
        raise NavplanError("give a start node or a start pose, not both")
    level = start_pose.get("level") if isinstance(start_pose, dict) else None
    if isinstance(level, bool) or not isinstance(level, int) or level not in b.storeys:
        raise NavplanError("a start pose on a building says its storey: {x, y, yaw, level}, "
                           f"level one of the building's ({b.describe_storeys()})",
                           token=None if level is None else str(level))
    located = locate(b.storeys[level].map, {k: v for k, v in start_pose.items()
                                            if k != "level"})
    return located["node"], level, {**located, "level": level}


def plan_answer(b: Building, start: str, steps: list[str], *, instruction: str, decoder: str,
                confidence: float, warnings: list[str], log_prob: float = 0.0,
                step_confidence: float | None = None, destination: str | None = None,
                tokens=(), clarify: str | None = None, level: int | None = None,
                start_pose: dict | None = None) -> Result:
    """A plan across storeys as an answer: its walk, its poses (each with its ``level``), its
    named places, and the plan in words segment by segment. ``confidence``: the product of
    its parts' (each the chance that part is right); ``step_confidence``, where not given,
    ``confidence``. ``level``: the start's storey, where the start is a link."""
    walk = b.walk(start, steps, level)
    poses, route, places, words = [], [], [], []
    node_at = 0              # where the segment's walk starts in walk.nodes
    step_at = 0              # and its first step in steps
    for on, seg_start, behaviors in b.segments(start, steps, level):
        m = b.storeys[on].map
        p, r, pl = plan_poses(m, walk.nodes[node_at:node_at + len(behaviors) + 1])
        poses += [{**x, "level": on} for x in p or []]
        route += r or []
        places += [{**x, "level": on} for x in pl]
        said = plan_in_words(m, seg_start, behaviors)
        if said:
            words.append(said)
        node_at += len(behaviors) + 1
        step_at += len(behaviors)
        link = parse_link_step(steps[step_at]) if step_at < len(steps) else None
        if link is not None:                     # the link step after it
            kind, to = link
            words.append(f"Take the {kind} to the {b.storey_named(to)}.")
            step_at += 1
    ends = walk.end_nodes
    alt = {"behaviors": list(steps), "end_nodes": ends,
           "end_room": node_name(ends[0]) if len(ends) == 1 else None,
           "probability": confidence, "log_prob": log_prob, "in_words": " ".join(words)}
    return Result(
        instruction=instruction, start=start, behaviors=list(steps), nodes=list(walk.nodes),
        executable=walk.executable, failed_at=walk.failed_at, end_nodes=ends,
        confidence=confidence, log_prob=log_prob, decoder=decoder, tokens=list(tokens),
        warnings=list(warnings), poses=poses, route=route, places=places, in_words=" ".join(words),
        step_confidence=confidence if step_confidence is None else step_confidence,
        alternatives=[alt], clarify=clarify, destination=destination, start_pose=start_pose)


def translate_across(nav, b: Building, instruction: str, start: str | None, *,
                     decoder, start_pose=None, alternatives=None, closed=None,
                     level: int | None = None, **settings) -> Result:
    """``nav``'s answer to ``instruction`` on building ``b``: each part of it (split at its
    storey change) translated by ``nav.translate`` on its storey's map, joined by the link
    step. An instruction that names no other storey is the start storey's answer.
    ``level``: the start's storey, where the start is a link (on several)."""
    located = None
    if level is None:
        start, level, located = start_of(b, start, start_pose)
    if start is None:
        raise NavplanError("a start is needed: a start node, or a start pose on a layout map")
    closures = building_closures(b, closed, start if start not in b.links else None)

    def on(lv, text, at):
        tokens = (closures.per_level.get(lv).items if closures and lv in closures.per_level
                  else None)
        return nav.translate(text, b.storeys[lv].map, at, decoder=decoder,
                             closed=[c.token for c in tokens] if tokens else None, **settings)

    change = split_at_storey_change(instruction, b, level)
    if change is None:
        r = on(level, instruction, start)
        if located is not None:
            r.start_pose = located
        return r
    steps, warnings, confidence, tokens, log_prob, per_step = [], [], 1.0, [], 0.0, []
    link, first, meant = _first_part(nav, b, level, start, change, closures, on)
    steps += first.behaviors
    warnings += first.warnings
    confidence *= first.confidence
    tokens += first.tokens
    log_prob += first.log_prob
    per_step.append(first.step_confidence)
    steps.append(link_step(b.links[link].kind, change.level))
    clarify = first.clarify
    if change.after:
        # from the link the words take: where it is closed, their goal is reached from the
        # one the plan took instead
        second = translate_across(nav, b, change.after, meant or link, decoder=decoder,
                                  closed=closed, level=change.level, **settings) \
            if _names_storey(change.after, b, change.level) \
            else on(change.level, change.after, meant or link)
        if not second.executable:
            raise NavplanError(f"the words after the storey change ({change.after!r}) give no "
                               f"executable plan on the {b.storey_named(change.level)}")
        behaviors = second.behaviors
        if meant is not None:
            behaviors = _around(b, closures, change.level, link, second)
            warnings.append(f"the plan goes around {meant} to "
                            f"{node_name(second.end) if second.end else 'its end'}")
        steps += behaviors
        warnings += second.warnings
        confidence *= second.confidence
        tokens += second.tokens
        log_prob += second.log_prob
        per_step.append(second.step_confidence)
        clarify = second.clarify or clarify
    return plan_answer(b, start, steps, instruction=instruction,
                       decoder=getattr(decoder, "name", decoder),
                       confidence=confidence, warnings=list(dict.fromkeys(warnings)),
                       log_prob=log_prob, step_confidence=min(per_step), tokens=tokens,
                       clarify=clarify, level=level, start_pose=located)


def _around(b: Building, closures, level: int, link: str, second: Result) -> list[str]:
    """The shortest plan from ``link`` to where ``second`` ends, on the storey's map without
    its closed steps."""
    if any(parse_link_step(x) for x in second.behaviors):
        raise NavplanError("a closed link on the way to another storey change: give the "
                           "instruction in parts")
    walk_on = closures.walk_on().get(level) or b.storeys[level].map
    plan = shortest_plan(walk_on, link, [second.end])
    if plan is None:
        raise NavplanError(f"no executable plan from {link} reaches {second.end} on the "
                           f"{b.storey_named(level)} with the closures ({closures.describe()})")
    return plan


def _names_storey(text: str, b: Building, level: int) -> bool:
    try:
        return split_at_storey_change(text, b, level) is not None
    except NavplanError:
        return True          # said again, with its error, by the translation of that part


def _first_part(nav, b: Building, level: int, start: str, change, closures, on):
    """(the link, the answer whose plan ends in it, the closed link the words meant or None)
    for the words before the storey change: their own plan where it ends in a link to
    ``change.level`` (of the kind they say), else the shortest way to such a link, with a
    warning that the route filled it in. Where the link the words take is closed, the
    shortest way to another (of the same kind where one is open, else of any kind)."""
    shut = closures.links if closures else frozenset()
    joins = [lk for lk in b.links.values() if level in lk.at and change.level in lk.at]
    said = [lk for lk in joins if change.kind is None or lk.kind == change.kind]
    usable = [lk for lk in said if lk.id not in shut] or [lk for lk in joins
                                                          if lk.id not in shut]
    if not usable:
        kind = change.kind or "lift or stairs"
        raise NavplanError(f"no {kind} of building {b.name or '?'} joins the "
                           f"{b.storey_named(level)} and the {b.storey_named(change.level)}"
                           + (f" (closed: {closures.describe()})" if closures else ""),
                           token=change.said)
    words = on(level, change.before, start) if _has_words(change.before) else None
    ended = words.end if words is not None and words.executable else None
    if words is not None and ended in {lk.id for lk in usable}:
        # "take the lift" says where the part ends, though not as a room is entered
        words.warnings = [w for w in words.warnings if w != NO_ENDING_WORD]
        return ended, words, None
    meant = ended if ended in shut and any(lk.id == ended for lk in joins) else None
    if meant is None and said and all(lk.id in shut for lk in said):
        meant = _nearest(b.storeys[level].map, start, said)[1].id    # the kind said: closed
    walk_on = closures.walk_on().get(level) if closures else None
    found = _nearest(walk_on or b.storeys[level].map, start, usable)
    if found is None:
        raise NavplanError(f"no executable plan from {start} reaches a "
                           f"{change.kind or 'lift or stairs'} on the {b.storey_named(level)}")
    plan, lk = found
    if meant is not None:
        why = (f"the way the instruction describes takes {meant}, which is closed: the plan "
               f"goes around it by {lk.id} ({lk.kind}, {len(plan)} steps to it)")
    else:
        how = ("do not say how to reach" if words is None else "do not lead to")
        why = (f"the instruction changes storey ({change.said!r}), but the words before it "
               f"{how} the {lk.kind}: the plan takes the shortest way to {lk.id} "
               f"({len(plan)} steps)")
    return lk.id, Result(instruction=change.before, start=start, behaviors=plan, nodes=[],
                         executable=True, failed_at=None, end_nodes=[lk.id],
                         confidence=words.confidence if words is not None else 1.0,
                         log_prob=0.0, decoder=words.decoder if words is not None
                         else ROUTE_DECODER, tokens=list(words.tokens) if words else [],
                         step_confidence=1.0, warnings=[why]), meant


def _nearest(m, start: str, links):
    """(the shortest plan, the link) to the nearest of ``links`` (lifts first on a tie), or
    None where none is reachable."""
    ways = [(p, lk) for lk in links for p in [shortest_plan(m, start, [lk.id])] if p is not None]
    return min(ways, key=lambda w: (len(w[0]), link_order(w[1].kind), w[1].id), default=None)


def _has_words(text: str) -> bool:
    return any(ch.isalpha() for ch in text)


__all__ = ["building_route", "plan_answer", "start_of", "translate_across"]
