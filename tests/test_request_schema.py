"""The request every interface takes, declared once (navplan.apps.request_schema): the HTTP
bodies, the MCP tools' arguments and the ROS node's JSON messages have the schema's fields and
its limits, the CLI and the node say a missing or doubled start by its rule, and a bad field's
error names the field and the value. No model is loaded: each check runs before one would."""
from __future__ import annotations

import json
import math

import pytest
from pydantic import ValidationError

from navplan.apps.cli import main
from navplan.apps.request_schema import (ALPHA, ALTERNATIVES, BEAM, CLOSED, DECODER, MESSAGE,
                                         NAME_CHARS, ROUTE, START, START_POSE, TO, TRANSLATE,
                                         field_problem, names, start_problem, unknown_keys)
from navplan.core.errors import NavplanError

from conftest import EXAMPLES

FLOOR = EXAMPLES / "floor.json"


@pytest.mark.parametrize("field, value, says", [
    (START, 3, '"start" must be a node name such as "O-0", not 3'),
    (TO, ["kitchen"], "\"to\" must be a place to route to (a room, a named place, \"kitchen\"), "
                      "not ['kitchen']"),
    (ALTERNATIVES, 99, '"alternatives" must be an integer from 1 to'),
    (ALTERNATIVES, True, "not True"),           # strict: no true for 1
    (BEAM, 33, '"beam" must be an integer between 1 and 32, not 33'),
    (BEAM, "3", "not '3'"),                     # strict: no "3" for 3
    (ALPHA, math.inf, '"alpha" must be a number >= 0 and <= 10, not inf'),
    (DECODER, "magic", "\"decoder\" must be one of greedy, masked"),
    (CLOSED, ["C-2@3"] * 201, '"closed" is too long: 201 items (at most 200)'),
    (CLOSED, "C-2@3", "not 'C-2@3'"),           # a list, not one token
    (START, "O" * (NAME_CHARS + 1), f'"start" is too long: {NAME_CHARS + 1} characters'),
    (START_POSE, {"x": 1.0, "y": 0.0}, "missing yaw"),
    (START_POSE, {"x": 1.0, "y": 0.0, "yaw": math.nan}, "start pose yaw must be a finite"),
])
def test_a_bad_field_is_said_with_its_name_and_value(field, value, says):
    assert says in field_problem(field, value)


@pytest.mark.parametrize("field, value", [
    (START, "O-1"), (ALTERNATIVES, 6), (ALPHA, 1), (ALPHA, 0.5), (BEAM, 1),
    (CLOSED, ["C-2@3", "O-4"]), (START_POSE, {"x": 1, "y": 0.0, "yaw": -1.5}),
])
def test_a_good_value_passes(field, value):
    assert field_problem(field, value) is None


def test_a_start_is_one_of_a_node_and_a_pose():
    pose = {"x": 0.0, "y": 0.0, "yaw": 0.0}
    assert start_problem("O-1", None) is None and start_problem(None, pose) is None
    assert start_problem("O-1", pose) == 'give "start" or "start_pose", not both'
    assert start_problem(None, None) == 'give "start" or "start_pose" (where the robot starts)'
    assert start_problem("", None, needed=False) is None
    flags = {"start": "--start NODE", "start_pose": "--start-pose X,Y,YAW"}
    assert start_problem("O-1", pose, flags) == "give --start NODE or --start-pose X,Y,YAW, " \
                                                "not both"
    # the rule's one home is the request the Navigator checks, which says it in words
    from navplan.api import route
    with pytest.raises(NavplanError, match="^give a start node or a start pose, not both$"):
        route(FLOOR, "kitchen", "O-0", start_pose=pose)


def test_the_command_line_says_the_start_rule(capsys):
    for args in (["route", "--map", str(FLOOR), "--to", "kitchen"],
                 ["translate", "--map", str(FLOOR), "go out"]):
        assert main(args) == 2
        assert "give --start NODE or --start-pose X,Y,YAW (where the robot starts)" in \
            capsys.readouterr().err
    assert main(["route", "--map", str(FLOOR), "--to", "kitchen", "--start", "O-0",
                 "--start-pose", "0,0,0"]) == 2
    assert "give --start NODE or --start-pose X,Y,YAW, not both" in capsys.readouterr().err


def test_unknown_keys_are_named_with_the_fields_expected():
    assert unknown_keys({"instruction": "go", "goal": "K-0"}, MESSAGE) == \
        "unknown key(s) 'goal' (expected instruction, to, start, start_pose, alternatives, id)"
    assert unknown_keys({"to": "kitchen"}, MESSAGE) is None


def test_the_http_bodies_are_the_schemas_requests():
    from navplan.apps.http.serve import RouteRequest, TranslateRequest
    assert tuple(TranslateRequest.model_fields) == names(TRANSLATE)
    assert tuple(RouteRequest.model_fields) == names(ROUTE)
    body = {"instruction": "go out", "map": "floor", "start": "O" * (NAME_CHARS + 1)}
    with pytest.raises(ValidationError) as e:
        TranslateRequest.model_validate(body)
    assert [err["loc"] for err in e.value.errors()] == [("start",)]
    with pytest.raises(ValidationError):       # strict, as the schema says
        TranslateRequest.model_validate({**body, "start": "O-0", "attention": "yes"})


def _mcp_tools():
    pytest.importorskip("mcp", reason="the MCP server needs the mcp SDK")
    import anyio
    from navplan.apps.mcp.server import build_server

    class NoModel:      # the arguments are checked before a tool calls the navigator
        vocabs = None
    server = build_server(NoModel(), {"floor": FLOOR})

    async def go():
        return {t.name: t.input_schema for t in await server.list_tools()}, server
    return anyio.run(go)


def test_the_mcp_tools_take_the_schemas_fields_with_its_limits():
    from navplan.apps.http.serve import TranslateRequest
    tools, _ = _mcp_tools()
    assert set(tools["translate"]["properties"]) <= set(names(TRANSLATE))
    assert tuple(tools["route"]["properties"]) == names(ROUTE)
    http = TranslateRequest.model_json_schema()["properties"]

    def limits(prop):
        """A property's constraints, wherever pydantic puts them (an anyOf with null)."""
        found = {}
        for part in [prop, *prop.get("anyOf", [])]:
            found.update({k: v for k, v in part.items()
                          if k in ("maxLength", "maxItems", "minimum", "maximum", "enum",
                                   "items")})
        return found
    for name in tools["translate"]["properties"]:
        if name != "map":                # MCP takes the server's maps by name only
            assert limits(tools["translate"]["properties"][name]) == limits(http[name]), name


def test_the_ros_messages_are_checked_by_the_schema():
    """The node's messages, without ROS: the module that reads them imports no rclpy."""
    from navplan.apps.ros.request_message import parse_request

    def error(msg: dict) -> str:
        with pytest.raises(NavplanError) as e:
            parse_request(json.dumps(msg), "O-0")
        return str(e.value)
    assert error({"instruction": "go", "start": "O" * (NAME_CHARS + 1)}) == \
        f'"start" is too long: {NAME_CHARS + 1} characters (at most {NAME_CHARS})'
    assert "\"alternatives\" must be an integer from 1 to" in \
        error({"instruction": "go", "alternatives": 0})
    assert "\"closed\"" not in names(MESSAGE) and "unknown key(s) 'closed'" in \
        error({"instruction": "go", "closed": ["C-2"]})
    assert error({"instruction": "go", "start": "O-0", "start_pose": {"x": 0, "y": 0, "yaw": 0}}
                 ) == 'give "start" or "start_pose", not both'
    req = parse_request(json.dumps({"to": "kitchen", "id": 7, "alternatives": 2}), "O-1")
    assert (req.to, req.id, req.has_id, req.alternatives, req.has_k, req.start) == \
        ("kitchen", 7, True, 2, True, "O-1")


@pytest.mark.parametrize("pose", [
    {"x": 1.0, "y": 0.0, "yaw": 0.5}, {"x": 1, "y": 0, "yaw": 0}, {"x": 1.0, "y": 0.0},
    {"x": 1.0, "y": 0.0, "yaw": 0.0, "z": 0.0}, {"x": True, "y": 0.0, "yaw": 0.0},
    {"x": math.nan, "y": 0.0, "yaw": 0.0}, {"x": "1", "y": 0.0, "yaw": 0.0}, [1.0, 0.0, 0.0],
])
def test_the_plain_and_the_pydantic_pose_agree(pose):
    """The node's check of a start pose (maps.poses.pose_problem) and the service's model
    refuse the same poses."""
    from navplan.apps.request_models import StartPose
    try:
        StartPose.model_validate(pose)
        model_ok = True
    except ValidationError:
        model_ok = False
    assert (field_problem(START_POSE, pose) is None) == model_ok
