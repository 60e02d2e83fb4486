"""A ~/instruction message read into a :class:`Request`: the instruction text alone, or a
JSON object whose fields the request schema checks (navplan.apps.request_schema.MESSAGE); and
the error answer on ~/plan for a message that cannot be translated (:func:`error_json`)."""
from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

from ..request_schema import MESSAGE, field_problem, start_problem, unknown_keys
from ...api import DEFAULT_ALTERNATIVES, MAX_CHARS
from ...core.errors import NavplanError

# characters; longer messages are refused before parsing: an instruction's own limit and room
# for the JSON around it (start, id)
MAX_MESSAGE = MAX_CHARS + 2_000
ECHOED_CHARS = 1000         # of an instruction, in the error answer that repeats it


@dataclass
class Request:
    instruction: str
    start: str | None
    id: Any = None
    has_id: bool = False
    start_pose: dict | None = None       # {x, y, yaw}: the start is where the robot stands
    alternatives: int = DEFAULT_ALTERNATIVES
    has_k: bool = False                  # the message said how many alternatives
    to: str | None = None                # a route to this place, instead of an instruction


def parse_request(data: str, start: str | None, start_pose: dict | None = None) -> Request:
    """A ~/instruction message -> Request. ``start`` is the node's current start and
    ``start_pose`` the pose it came from (``~/initialpose``, a TF lookup), if it did; a JSON
    message's own "start" or "start_pose" wins. Raises NavplanError naming what is wrong."""
    if len(data) > MAX_MESSAGE:
        raise NavplanError(f"the message is too long: {len(data):,} characters (at most "
                           f"{MAX_MESSAGE:,})")
    text = data.strip()
    if not text.startswith("{"):
        req = Request(data, start, start_pose=start_pose)
    else:
        obj = message_fields(text)
        req = Request(obj.get("instruction", ""), start, obj.get("id"), "id" in obj,
                      start_pose, obj.get("alternatives", DEFAULT_ALTERNATIVES),
                      "alternatives" in obj, obj.get("to"))
        if obj.get("start"):
            req.start, req.start_pose = obj["start"], None
        elif "start_pose" in obj:
            req.start, req.start_pose = None, obj["start_pose"]
    if not req.start and req.start_pose is None:
        raise NavplanError("no start node: publish the robot's node on ~/start or its pose on "
                           "~/initialpose, set the start parameter, or send "
                           '{"instruction": ..., "start": ...}')
    if req.start_pose is not None:
        req.start = None
    return req


def message_fields(text: str) -> dict:
    """A JSON message's fields, each checked by the request schema (MESSAGE): NavplanError
    naming the first that is wrong."""
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as e:
        raise NavplanError(f"the message starts with '{{' but is not JSON: {e.msg} at "
                           f"column {e.colno}") from None
    if (why := unknown_keys(obj, MESSAGE)) is not None:
        raise NavplanError(why)
    if "to" in obj:
        if "instruction" in obj:
            raise NavplanError('"to" is a place to route to (a room, a named place, '
                               '"kitchen"), instead of an "instruction"')
    elif not isinstance(obj.get("instruction"), str):
        raise NavplanError('a JSON message needs "instruction": the instruction text (or '
                           '"to": a place to route to)')
    for field in MESSAGE:
        if field.name in obj and (why := field_problem(field, obj[field.name])) is not None:
            raise NavplanError(why)
    if (why := start_problem(obj.get("start"), obj.get("start_pose"), needed=False)):
        raise NavplanError(why)
    return obj


def error_json(reason: str, data: str, req: Request | None = None, start: str | None = None
               ) -> dict:
    """The answer on ~/plan for input that cannot be translated."""
    out: dict[str, Any] = {"error": reason}
    if req is not None:
        # an overlong instruction is echoed cut (its error says how long it was)
        out.update(instruction=req.instruction[:ECHOED_CHARS], start=req.start)
        if req.start_pose is not None:
            out["start_pose"] = req.start_pose
        if req.has_id:
            out["id"] = req.id
    else:
        out.update(instruction=data[:ECHOED_CHARS], start=start or None)
    return out
