"""The ROS 2 node, on localhost only: the node in-process (its own rclpy context, a random domain)
and a second node that publishes instructions and reads ~/plan and ~/plan_markers; then the
`python -m navplan.apps.ros` process, stopped by SIGTERM and SIGINT.

Every plan is compared with what navplan.api.Navigator answers for the same input (no plan is
asserted by hand). Without rclpy the module is skipped."""
from __future__ import annotations

import contextlib
import json
import math
import os
import queue
import random
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip(
    "rclpy", reason="ROS 2 tests need rclpy: pip install -e '.[test,ros]' (make test "
                    "installs it)")

from rclpy.context import Context  # noqa: E402
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor  # noqa: E402
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402
from std_msgs.msg import String  # noqa: E402
from visualization_msgs.msg import MarkerArray  # noqa: E402
from geometry_msgs.msg import PoseStamped  # noqa: E402
from nav_msgs.msg import Path as PathMsg  # noqa: E402

import rclpy  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from navplan.api import BUNDLED_MODEL, Navigator, as_map, plan_json  # noqa: E402
from navplan.apps.ros.node import NavplanNode, node_xy, path_problem  # noqa: E402
from navplan.maps.poses import geometry_of  # noqa: E402
from navplan.apps.draw.show import path_edges  # noqa: E402
from navplan.core.config import DEFAULT_DECODER  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FLOOR = ROOT / "src" / "navplan" / "examples" / "floor.json"
TEXT = "Exit the office and turn right. Walk down the corridor and go into the kitchen on your right."
# upper bounds only (a run takes seconds): generous because a loaded 2-core machine starves
# a niced test run by a factor of ten or more
TIMEOUT = 60.0
START_TIMEOUT = 180.0


@pytest.fixture(scope="module")
def ros_env(tmp_path_factory):
    """Localhost-only discovery, logs in a temporary folder, and two random domains (one for
    the in-process node, one for the process) so parallel runs and the two never meet."""
    mp = pytest.MonkeyPatch()
    a = random.SystemRandom().randint(1, 99)
    mp.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    mp.delenv("ROS_STATIC_PEERS", raising=False)
    mp.setenv("ROS_DOMAIN_ID", str(a))
    mp.setenv("ROS_LOG_DIR", str(tmp_path_factory.mktemp("roslog")))
    yield {"node": a, "process": a % 99 + 1}
    mp.undo()


@pytest.fixture(scope="module")
def api():
    return Navigator.load(BUNDLED_MODEL)


def expected(api, text, start, decoder=DEFAULT_DECODER):
    """The API's answer, through JSON as the node sends it; a plan that cannot be executed
    is also said not to go out on ~/path and ~/goal."""
    m = as_map(FLOOR)
    out = json.loads(json.dumps(plan_json(m.name, api.translate(text, m, start, decoder))))
    if not out["executable"]:
        out["error"] = "not sent on ~/path and ~/goal: the plan is not executable on the map"
    elif out["guess"]:
        out["error"] = ("not sent on ~/path and ~/goal: too few known words say where to go, "
                        "so the plan is mostly a guess (set publish_guesses to send such plans)")
    return out


def same(a, b, rel: float = 1e-5) -> bool:
    """Two answers alike, their floats to ``rel``: the node's navigator and the test's decode
    on different threads, and a float sum's last bits follow the CPU's kernels."""
    if isinstance(a, float) or isinstance(b, float):
        return isinstance(a, (int, float)) and isinstance(b, (int, float)) and \
            math.isclose(a, b, rel_tol=rel, abs_tol=1e-9)
    if isinstance(a, dict) and isinstance(b, dict):
        return list(a) == list(b) and all(same(a[k], b[k], rel) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y, rel) for x, y in zip(a, b))
    return a == b


class Client:
    """The robot's side: publishes on ~/instruction and ~/start, collects ~/plan and
    ~/plan_markers."""

    def __init__(self, context, prefix="/navplan"):
        self.node = rclpy.create_node("navplan_test_client", context=context)
        self.answers: queue.Queue = queue.Queue()
        self.markers: list[MarkerArray] = []
        self.node.create_subscription(String, f"{prefix}/plan",
                                      lambda m: self.answers.put(json.loads(m.data)), 10)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.node.create_subscription(MarkerArray, f"{prefix}/plan_markers",
                                      self.markers.append, latched)
        self.paths: queue.Queue = queue.Queue()
        self.goals: queue.Queue = queue.Queue()
        self.node.create_subscription(PathMsg, f"{prefix}/path", self.paths.put, 10)
        self.node.create_subscription(PoseStamped, f"{prefix}/goal", self.goals.put, 10)
        self.instruction = self.node.create_publisher(String, f"{prefix}/instruction", 10)
        self.start = self.node.create_publisher(String, f"{prefix}/start", 10)
        self.prefix = prefix

    def wait_connected(self):
        wait_for(lambda: self.instruction.get_subscription_count() > 0
                 and self.start.get_subscription_count() > 0
                 and self.node.count_publishers(f"{self.prefix}/plan") > 0
                 and self.markers, "the node's topics to match")

    def send(self, data: str) -> None:
        self.instruction.publish(String(data=data))

    def ask(self, data: str) -> dict:
        self.send(data)
        return self.answers.get(timeout=TIMEOUT)


def wait_for(cond, what: str, timeout: float = TIMEOUT):
    deadline = time.time() + timeout
    while not cond():
        if time.time() > deadline:
            pytest.fail(f"timed out waiting for {what}")
        time.sleep(0.02)


def spin_in_thread(executor) -> threading.Thread:
    def spin():
        try:
            executor.spin()
        except ExternalShutdownException:
            pass
    t = threading.Thread(target=spin, daemon=True)
    t.start()
    return t


@pytest.fixture(scope="module")
def ros(ros_env):
    ctx = Context()
    rclpy.init(context=ctx, domain_id=ros_env["node"],
               signal_handler_options=SignalHandlerOptions.NO)
    # threads=None: leave torch's thread count alone for the tests that run after these
    node = NavplanNode(map=str(FLOOR), start="O-0", context=ctx, threads=None)
    client = Client(ctx)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    ex.add_node(client.node)
    spinner = spin_in_thread(ex)
    client.wait_connected()
    yield node, client
    node.stop_worker(timeout=10)    # its last publications first, while the executor spins
    ex.shutdown()
    spinner.join(10)
    node.close()
    client.node.destroy_node()
    rclpy.shutdown(context=ctx)


@pytest.fixture
def at_start(ros):
    """Each test starts with start O-0 and no answer left over."""
    node, client = ros
    node.set_parameters([Parameter("start", value="O-0")])
    for q in (client.answers, client.paths, client.goals):
        while not q.empty():
            q.get_nowait()
    return node, client


# ------------------------------------------------------------------------------ plans

def test_plain_text_plan_is_the_apis(at_start, api):
    node, client = at_start
    assert node.navigator.path == str(BUNDLED_MODEL)
    got = client.ask(TEXT)
    assert "error" not in got
    assert same(got, expected(api, TEXT, "O-0"))
    assert got["map"] == "example-floor" and got["start"] == "O-0"


def test_plan_has_the_keys_and_values_of_the_cli_json_and_http_answers(at_start):
    from conftest import cli_and_http_answers
    got = at_start[1].ask(TEXT)
    others = cli_and_http_answers(BUNDLED_MODEL, TEXT, "O-0")
    assert list(got) == list(others["cli"]) == list(others["http"])
    assert same(got, others["cli"]) and same(got, others["http"])


def test_json_instruction_with_start_and_id(at_start, api):
    node, client = at_start
    for line in (ROOT / "src" / "navplan" / "examples" / "instructions.txt").read_text(
            ).splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        start, text = line.split("\t", 1)
        got = client.ask(json.dumps({"instruction": text, "start": start, "id": [start, 1]}))
        assert got.pop("id") == [start, 1]
        assert same(got, expected(api, text, start))
    # a JSON start is for that instruction only
    assert node.get_parameter("start").value == "O-0"


@pytest.mark.parametrize("data, reason", [
    ("", "the instruction is empty"),
    ("   ", "the instruction is empty"),
    ('{"instruction": "go out", "start": "X-9"}', "start node is not in map example-floor"),
    ('{"instruction": 5}', 'needs "instruction"'),
    ('{"instruction": "go out", "goal": "K-0"}', "unknown key(s) 'goal'"),
    ('{"instruction": "go out", "start": 3}', '"start" must be a node name'),
    ('{"instruction": "go out"', "is not JSON"),
    ("turn " * 400, "the instruction is too long: 400 tokens"),
])
def test_bad_instruction_gets_an_error_object_and_the_node_goes_on(at_start, api, data, reason):
    node, client = at_start
    got = client.ask(data)
    assert set(got) >= {"error", "instruction", "start"} and "behaviors" not in got
    assert reason in got["error"], got["error"]
    assert same(client.ask(TEXT), expected(api, TEXT, "O-0"))


@pytest.mark.parametrize("data", ["[1,2,3]", "1 2 3", "... !!! 42", '{"instruction": "3 4"}'])
def test_digits_and_punctuation_alone_are_refused(at_start, data):
    got = at_start[1].ask(data)
    assert "no word of the instruction is known" in got["error"] and "behaviors" not in got


def test_a_guess_is_answered_but_not_sent_to_the_robot_unless_asked(at_start, api):
    """"left" alone has one word that says where to go: its plan (9 steps) is mostly the
    model's guess, flagged in the answer and kept off ~/path and ~/goal unless
    publish_guesses is set."""
    node, client = at_start
    got = client.ask("left")
    assert got["guess"] is True and got["executable"] and got["poses"]
    assert "mostly a guess" in got["error"] and same(got, expected(api, "left", "O-0"))
    time.sleep(0.5)
    assert client.paths.empty() and client.goals.empty()
    try:
        assert node.set_parameters([Parameter("publish_guesses", value=True)])[0].successful
        sent = client.ask("left")
        assert "error" not in sent and sent["guess"] is True
        assert [p.pose.position.x for p in client.paths.get(timeout=TIMEOUT).poses] == \
            [p["x"] for p in sent["poses"]]
    finally:
        node.set_parameters([Parameter("publish_guesses", value=False)])
    ok = client.ask(TEXT)     # a real instruction is sent as before
    assert ok["guess"] is False and "error" not in ok
    assert client.paths.get(timeout=TIMEOUT).poses


@pytest.mark.parametrize("data, says", [
    ("a" * 20_000, "a word of the instruction is too long: 20,000 characters"),
    ("a" * 30_000, "the message is too long: 30,000 characters"),
    (("go to office-12 and turn left. " * 1000)[:20_000], "too long: "),
    ("a" * 1_000_000, "the message is too long: 1,000,000 characters"),
])
def test_a_long_message_is_refused_at_once(at_start, api, data, says):
    node, client = at_start
    t0 = time.monotonic()
    got = client.ask(data)
    assert time.monotonic() - t0 < 5.0          # it took 21 s for 30,000 characters
    assert says in got["error"] and len(json.dumps(got)) < 3000, got["error"][:300]
    assert same(client.ask(TEXT), expected(api, TEXT, "O-0"))


def test_error_echoes_the_id(at_start):
    got = at_start[1].ask('{"instruction": "", "id": "req-7"}')
    assert got["id"] == "req-7" and "empty" in got["error"]


def test_start_topic_changes_the_start(at_start, api):
    node, client = at_start
    client.start.publish(String(data="O-6"))
    wait_for(lambda: node.get_parameter("start").value == "O-6", "start O-6")
    text = "Leave the office, turn left and enter the second door on your left."
    got = client.ask(text)
    assert got["start"] == "O-6" and same(got, expected(api, text, "O-6"))
    # an unknown node is refused with a reason on ~/plan; the start stays
    client.start.publish(String(data="X-9"))
    err = client.answers.get(timeout=TIMEOUT)
    assert err["start"] == "X-9" and "not in map example-floor" in err["error"]
    assert node.get_parameter("start").value == "O-6"
    # an empty ~/start message is refused too (it would silently forget where the robot is)
    client.start.publish(String(data="  "))
    err = client.answers.get(timeout=TIMEOUT)
    assert "empty ~/start message" in err["error"] and "unchanged: O-6" in err["error"]
    assert node.get_parameter("start").value == "O-6"
    # no start at all (the parameter cleared): the instruction is refused, the node says how
    node.set_parameters([Parameter("start", value="")])
    assert "no start node" in client.ask(text)["error"]


def test_the_node_declares_the_parameters_the_command_has_flags_for(at_start):
    """One declaration (navplan.apps.ros.parameters): the node's parameters are its entries and
    beam search's settings, and `navplan ros` has a flag for each."""
    from navplan.apps.cli import build_parser
    from navplan.apps.ros.parameters import PARAMETERS
    from navplan.decode.dispatch import BEAM_SETTINGS
    node, _ = at_start
    names = [p.name for p in PARAMETERS] + list(BEAM_SETTINGS)
    assert set(node._parameters) - {"use_sim_time", "start_type_description_service"} == set(names)
    args = build_parser().parse_args(["ros"])
    chosen = {p.name: p.default for p in PARAMETERS if p.choices}   # --device, --decoder
    assert {n: getattr(args, n) for n in names} == {**dict.fromkeys(names), **chosen}
    described = node.describe_parameters(["beam", "alpha", "map"])
    assert "between 1 and 32" in described[0].description and described[2].read_only


def test_parameters_are_checked(at_start):
    node, _ = at_start
    P = Parameter
    bad = node.set_parameters([P("decoder", value="sampling")])[0]
    assert not bad.successful and "unknown decoder 'sampling'" in bad.reason
    assert not node.set_parameters([P("map", value="other.json")])[0].successful  # read-only
    assert not node.set_parameters([P("start", value="Q-1")])[0].successful


def test_decoder_parameter(at_start, api):
    node, client = at_start
    P = Parameter
    try:
        assert node.set_parameters([P("decoder", value="greedy")])[0].successful
        got = client.ask(TEXT)
        assert got["decoder"] == "greedy" and same(got, expected(api, TEXT, "O-0", "greedy"))
    finally:
        node.set_parameters([P("decoder", value=DEFAULT_DECODER)])


def test_beam_parameters_default_to_the_checkpoints_and_steer_the_beam(at_start, api):
    node, client = at_start
    P = Parameter
    # the bundled model's dev-chosen settings (its checkpoint's ``decoding``)
    from navplan.translate.checkpoint import decode_settings
    chosen = decode_settings(api.ckpt)
    assert [node.get_parameter(n).value for n in ("beam", "alpha", "require_room")] == \
        [chosen["beam"], chosen["alpha"], chosen["require_room"]]
    try:
        assert node.set_parameters([P("decoder", value="beam")])[0].successful
        assert same(client.ask(TEXT), expected(api, TEXT, "O-0", "beam"))
        assert node.set_parameters([P("beam", value=1), P("alpha", value=0.0),
                                    P("require_room", value=True)])[0].successful
        got = client.ask(TEXT)
        want = expected(api, TEXT, "O-0", api.decode_spec("beam", beam=1, alpha=0.0,
                                                          require_room=True))
        assert same(got, want)
        bad = node.set_parameters([P("beam", value=0)])[0]
        assert not bad.successful and "beam must be between 1 and 32" in bad.reason
        assert not node.set_parameters([P("alpha", value=-1.0)])[0].successful
        for name, value in (("beam", 10**9), ("beam", 33), ("alpha", 1e308), ("alpha", 500.0),
                            ("alpha", math.inf)):   # the bounds of every interface
            bad = node.set_parameters([P(name, value=value)])[0]
            assert not bad.successful and f"parameter {name} must be" in bad.reason
    finally:
        node.set_parameters([P("decoder", value=DEFAULT_DECODER), P("beam", value=3),
                             P("alpha", value=1.0), P("require_room", value=False)])


@pytest.mark.parametrize("kw, reason", [
    ({}, "navplan ros needs a map"),
    ({"map": "no-such-floor.json"}, "map file not found"),
    ({"map": str(FLOOR), "start": "Z-1"}, "start node 'Z-1' is not in map example-floor"),
    ({"map": str(FLOOR), "decoder": "sampling"}, "unknown decoder 'sampling'"),
    ({"map": str(FLOOR), "parameter_overrides": [Parameter("start", value=3)]},
     "parameter start must be text"),
    ({"map": str(FLOOR), "parameter_overrides": [Parameter("alpha", value="x")]},
     "parameter alpha must be a number"),
    ({"map": str(FLOOR), "beam": 0}, "the beam width must be an integer between 1 and 32"),
    ({"map": str(FLOOR), "beam": 10**9}, "the beam width must be an integer between 1 and 32"),
    ({"map": str(FLOOR), "alpha": 1e308}, "alpha must be a number >= 0 and <= 10"),
])
def test_bad_parameters_stop_the_start_with_the_reason(ros_env, kw, reason):
    from navplan.core.errors import NavplanError
    ctx = Context()
    rclpy.init(context=ctx, domain_id=ros_env["process"],
               signal_handler_options=SignalHandlerOptions.NO)
    try:
        with pytest.raises(NavplanError, match=re.escape(reason)):
            NavplanNode(context=ctx, **kw)
    finally:
        rclpy.shutdown(context=ctx)


# ------------------------------------------------------------------------------ markers

def _latest_markers(client, behaviors):
    def found():
        return client.markers and any(
            mk.ns == "plan_text" and mk.text.startswith(" ".join(behaviors))
            for mk in client.markers[-1].markers)
    wait_for(found, "markers of the plan")
    return {mk.ns: mk for mk in client.markers[-1].markers}


def test_a_burst_of_200_instructions_gets_200_answers(ros):
    """Published back to back, with nothing between them: the node once kept 10 (its queue's
    depth) and dropped the rest silently. A client as deep as its burst (docs/ros.md's table)
    gets one answer or one error per instruction, each with its id."""
    from navplan.apps.ros.node import QOS_INSTRUCTION, QOS_PLAN
    node, _ = ros
    n = 200
    assert QOS_INSTRUCTION.depth >= n and QOS_PLAN.depth >= n
    robot = rclpy.create_node("navplan_test_burst", context=node.context)
    got: queue.Queue = queue.Queue()
    robot.create_subscription(String, "/navplan/plan", lambda m: got.put(json.loads(m.data)),
                              QOS_PLAN)
    pub = robot.create_publisher(String, "/navplan/instruction", QOS_INSTRUCTION)
    ex = SingleThreadedExecutor(context=node.context)
    ex.add_node(robot)
    spinner = spin_in_thread(ex)
    try:
        wait_for(lambda: pub.get_subscription_count() > 0
                 and robot.count_publishers("/navplan/plan") > 0, "the burst client to match")
        texts = [TEXT, "Go out and turn left.", ""]     # the empty one: an error, with its id
        for i in range(n):
            pub.publish(String(data=json.dumps({"instruction": texts[i % 3], "id": i})))
        answers = [got.get(timeout=TIMEOUT * 2) for _ in range(n)]
        time.sleep(0.5)
        assert got.empty(), "more answers than instructions"
    finally:
        ex.shutdown()
        spinner.join(10)
        robot.destroy_node()
    assert sorted(a["id"] for a in answers) == list(range(n))
    assert all(("error" in a) == (a["id"] % 3 == 2) for a in answers)


def test_markers_hold_the_map_and_the_plan_path(at_start):
    node, client = at_start
    got = client.ask(TEXT)
    m = as_map(FLOOR)
    xy = node_xy(m)
    by_ns = _latest_markers(client, got["behaviors"])
    assert client.markers[-1].markers[0].action == 3          # DELETEALL: the whole scene
    nodes = by_ns["map_nodes"]
    assert nodes.header.frame_id == "map"
    assert [(p.x, p.y) for p in nodes.points] == [xy[n] for n in m.nodes]

    def segments(marker):
        pts = [(p.x, p.y) for p in marker.points]
        return {frozenset(pts[i:i + 2]) for i in range(0, len(pts), 2)}
    want = {frozenset((xy[u], xy[v])) for _, u, _, v in path_edges(m, "O-0", got["behaviors"])
            if u != v}
    assert want and segments(by_ns["plan_path"]) == want
    on_plan = {n for step in got["nodes"] for n in ([step] if isinstance(step, str) else step)}
    assert {(p.x, p.y) for p in by_ns["plan_nodes"].points} == {xy[n] for n in on_plan}
    assert segments(by_ns["plan_path"]) <= segments(by_ns["map_edges"])


def test_node_xy_is_the_poses_on_layout_maps_and_the_drawing_on_graphs():
    from navplan.apps.ros.markers import MAP_SCALE_M
    from navplan.apps.draw.show import layout
    m = as_map(FLOOR)                       # a layout map: markers stand at the nodes' poses
    xy, geo = node_xy(m), geometry_of(m)
    assert set(xy) == set(m.nodes)
    assert all(xy[n] == (geo.pose(n).x, geo.pose(n).y) for n in m.nodes)
    from navplan.maps.graph import parse_graph_line
    bare = parse_graph_line("O-1 ool C-1 ; C-1 iol O-2")     # no geometry: the drawing layout
    assert all(node_xy(bare)[n] == pytest.approx((x * MAP_SCALE_M, y * MAP_SCALE_M))
               for n, (x, y) in layout(bare).items())


# ------------------------------------------------------------------------------ ~/path, ~/goal

def _xyyaw(ps: PoseStamped):
    import math
    q = ps.pose.orientation
    return (ps.pose.position.x, ps.pose.position.y, 2 * math.atan2(q.z, q.w))


def test_path_and_goal_are_the_answers_poses(at_start, api):
    node, client = at_start
    got = client.ask(TEXT)
    assert same(got, expected(api, TEXT, "O-0")) and got["executable"] and "error" not in got
    path = client.paths.get(timeout=TIMEOUT)
    goal = client.goals.get(timeout=TIMEOUT)
    assert path.header.frame_id == "map" and goal.header.frame_id == "map"
    assert len(path.poses) == len(got["nodes"]) == len(got["poses"])
    for ps, want in zip(path.poses, got["poses"]):
        assert _xyyaw(ps) == pytest.approx((want["x"], want["y"], want["yaw"]), abs=1e-9)
    end = geometry_of(as_map(FLOOR)).pose(got["end_room"])       # the room's own pose
    assert _xyyaw(goal) == pytest.approx((end.x, end.y, end.yaw), abs=1e-4)


def test_an_invalid_plan_gets_an_error_and_nothing_on_path_or_goal(at_start, api):
    """Unmasked greedy decoding of this instruction from O-6 walks into a door that is not
    there: the answer says why, ~/path and ~/goal stay silent; the next valid plan goes out."""
    node, client = at_start
    bad = json.dumps({"instruction": "Go out and turn left.", "start": "O-6"})
    try:
        assert node.set_parameters([Parameter("decoder", value="greedy")])[0].successful
        got = client.ask(bad)
        want = expected(api, "Go out and turn left.", "O-6", "greedy")
        assert not want["executable"]                  # what makes this test's point
        assert got["error"] == ("not sent on ~/path and ~/goal: the plan is not "
                                "executable on the map")
        assert same(got, want)
    finally:
        node.set_parameters([Parameter("decoder", value=DEFAULT_DECODER)])
    good = client.ask(TEXT)          # the same publisher, in order: a path after the bad
    path = client.paths.get(timeout=TIMEOUT)  # plan's would arrive first
    assert [_xyyaw(p)[:2] for p in path.poses] == [(p["x"], p["y"]) for p in good["poses"]]
    assert client.paths.empty() and client.goals.get(timeout=TIMEOUT) and client.goals.empty()


@pytest.mark.parametrize("change, reason", [
    ({"executable": False}, "not executable"),
    ({"end_nodes": ["C-0 nt O-2 E"]}, "does not end at one room"),
    ({"end_nodes": ["K-0", "O-3"]}, "does not end at one room"),
    ({"pose": {"x": float("nan")}}, "is not finite"),
    ({"pose": {"yaw": float("inf")}}, "is not finite"),
    ({"pose": {"x": 1e4}}, "outside the map's bounds"),
    ({"pose": {"y": -1e4}}, "outside the map's bounds"),
])
def test_path_problem_refuses_what_a_robot_must_not_be_sent(api, change, reason):
    m = as_map(FLOOR)
    answer = plan_json(m.name, api.translate(TEXT, m, "O-0"))
    assert path_problem(m, answer) is None
    if "pose" in change:
        answer["poses"][1].update(change.pop("pose"))
    answer.update(change)
    assert reason in path_problem(m, answer)


class Follower:
    """A simulated robot (pure Python): it subscribes to ~/path, drives to each pose in turn in
    steps of at most STEP_M metres (turning on the spot to each pose's yaw), and reports where
    it stopped."""
    STEP_M = 0.25

    def __init__(self, context, start_pose, prefix="/navplan"):
        self.node = rclpy.create_node("simulated_follower", context=context)
        self.x, self.y, self.yaw = start_pose
        self.travelled = 0.0
        self.stops: queue.Queue = queue.Queue()
        self.node.create_subscription(PathMsg, f"{prefix}/path", self._drive, 10)

    def _drive(self, path: PathMsg) -> None:
        import math
        for ps in path.poses:
            tx, ty, tyaw = _xyyaw(ps)
            while math.hypot(tx - self.x, ty - self.y) > 1e-9:
                d = math.hypot(tx - self.x, ty - self.y)
                step = min(self.STEP_M, d)
                self.x += (tx - self.x) * step / d
                self.y += (ty - self.y) * step / d
                self.travelled += step
            self.yaw = tyaw
        self.stops.put((self.x, self.y, self.yaw))


def test_closed_loop_a_simulated_follower_ends_in_the_room_the_plan_names(at_start):
    """The instruction goes in on ~/instruction; the follower drives the ~/path it gets and
    stops at the pose of the room the answer names, facing into it."""
    import math
    node, client = at_start
    m = as_map(FLOOR)
    geo = geometry_of(m)
    start = geo.pose("O-6")
    follower = Follower(node.context, (start.x, start.y, start.yaw))
    ex = SingleThreadedExecutor(context=node.context)
    ex.add_node(follower.node)
    spinner = spin_in_thread(ex)
    try:
        wait_for(lambda: node.path_pub.get_subscription_count() >= 2, "the follower to match")
        text = "Leave the office, turn left and enter the second door on your left."
        got = client.ask(json.dumps({"instruction": text, "start": "O-6"}))
        x, y, yaw = follower.stops.get(timeout=TIMEOUT)
    finally:
        ex.shutdown()
        spinner.join(10)
        follower.node.destroy_node()
    assert got["executable"] and got["end_room"] and "error" not in got
    end = geo.pose(got["end_room"])
    assert (x, y) == pytest.approx((end.x, end.y), abs=1e-6)
    assert math.cos(yaw - end.yaw) == pytest.approx(1.0)
    assert follower.travelled > geo.frame.slot_m      # it drove along the corridor


def test_cli_http_and_ros_answers_carry_the_same_poses(at_start, api, tmp_path):
    """One plan, four interfaces: the API's Result, `navplan translate --json`, POST /translate
    and ~/plan give the same poses, route ids, places and nodes."""
    from fastapi.testclient import TestClient
    from navplan.apps.http.serve import create_app
    node, client = at_start
    keys = ("nodes", "behaviors", "poses", "route", "places", "poses_note")
    ros_answer = client.ask(TEXT)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(ROOT / "src"), os.environ.get("PYTHONPATH", "")]))
    cli = subprocess.run([sys.executable, "-m", "navplan.apps.cli", "translate", "--map",
                          str(FLOOR), "--start", "O-0", "--json", TEXT], env=env,
                         capture_output=True, text=True, timeout=START_TIMEOUT)
    assert cli.returncode == 0, cli.stderr[-2000:]
    cli_answer = json.loads(cli.stdout)
    with TestClient(create_app(api, {"floor": FLOOR})) as http:
        r = http.post("/translate", json={"instruction": TEXT, "map": "floor", "start": "O-0"})
    assert r.status_code == 200, r.text
    api_answer = api.translate(TEXT, as_map(FLOOR), "O-0").to_dict()
    assert api_answer["poses"] and api_answer["route"] == [p["id"] for p in api_answer["poses"]]
    for other in (cli_answer, r.json(), ros_answer):
        assert {k: other[k] for k in keys} == {k: api_answer[k] for k in keys}


def test_show_and_the_page_draw_the_ros_path(at_start, api):
    """`navplan show` draws a plan through, and the page places its nodes at, the poses ~/path
    carries: the drawing is the layout's frame at floorplan.SLOT units a slot."""
    from navplan.apps.draw.floorplan import SLOT, Plan, _path_points
    from navplan.apps.http.webui import map_drawing
    node, client = at_start
    got = client.ask(TEXT)
    path = [_xyyaw(p) for p in client.paths.get(timeout=TIMEOUT).poses]
    m = as_map(FLOOR)
    geo = geometry_of(m)
    plan = Plan(geo.doc)
    drawn, _ = _path_points(plan, m, "O-0", got["behaviors"], 0.0)      # what show draws
    assert len(drawn) == len(path)
    for ((x, y), _, _), (px, py, _) in zip(drawn, path):
        p = geo.to_map(x / SLOT, y / SLOT)
        assert (p.x, p.y) == pytest.approx((px, py), abs=1e-4)
    page = {n["id"]: (n["x"], n["y"]) for n in map_drawing(m)["nodes"]}
    for step, (px, py, _) in zip(got["nodes"], path):
        x, y = page[step]
        if step not in geo.doors:          # the page draws a heading a lane to its right
            x, y = plan.point(step, 0.0)
        p = geo.to_map(x / SLOT, y / SLOT)
        assert (p.x, p.y) == pytest.approx((px, py), abs=1e-4)


# ------------------------------------------------------------------------------ threads

def test_translation_runs_off_the_executor_thread(at_start, api):
    """While a translation is blocked, the executor still serves ~/start; instructions that
    queued up meanwhile are decoded together and answered in order."""
    node, client = at_start
    release, entered = threading.Event(), threading.Event()
    real_run, calls = node.navigator.run, []

    def slow_run(prepared, *a, **k):
        calls.append((threading.current_thread().name, len(prepared)))
        entered.set()
        assert release.wait(TIMEOUT)
        return real_run(prepared, *a, **k)
    node.navigator.run = slow_run
    try:
        client.send(TEXT)
        assert entered.wait(TIMEOUT)
        client.start.publish(String(data="O-6"))       # served while the translation waits
        wait_for(lambda: node.get_parameter("start").value == "O-6", "start O-6 while busy")
        client.send("go out and turn left")
        client.send('{"instruction": "go out and turn right", "start": "O-0"}')
        time.sleep(0.5)   # let both reach the queue behind the blocked translation
        release.set()
        answers = [client.answers.get(timeout=TIMEOUT) for _ in range(3)]
    finally:
        release.set()
        node.navigator.run = real_run
    assert [a["instruction"] for a in answers] == [TEXT, "go out and turn left",
                                                   "go out and turn right"]
    assert [a["start"] for a in answers] == ["O-0", "O-6", "O-0"]
    assert calls == [("navplan-translate", 1), ("navplan-translate", 2)]
    assert same(answers[0], expected(api, TEXT, "O-0"))
    for a in answers[1:]:   # batched: the same plan; the probability to float rounding
        e = expected(api, a["instruction"], a["start"])
        for key in ("confidence", "step_confidence", "log_prob"):
            assert a.pop(key) == pytest.approx(e.pop(key), rel=1e-4, abs=1e-6)
        for x, y in zip(a["alternatives"], e["alternatives"]):
            for key in ("probability", "log_prob"):
                assert x.pop(key) == pytest.approx(y.pop(key), rel=1e-4, abs=1e-6)
        assert a == e


# ------------------------------------------------------------------------------ the process

def _start_process(ros_env, *extra):
    env = dict(os.environ, ROS_DOMAIN_ID=str(ros_env["process"]), PYTHONUNBUFFERED="1")
    proc = subprocess.Popen([sys.executable, "-m", "navplan.apps.ros", "--map", str(FLOOR),
                             "--start", "O-0", *extra], env=env, cwd=ROOT,
                            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    lines: list[str] = []
    ready = threading.Event()

    def read():
        for line in proc.stderr:
            lines.append(line)
            if "ready:" in line:
                ready.set()
    threading.Thread(target=read, daemon=True).start()
    deadline = time.time() + START_TIMEOUT
    while not ready.wait(0.1):
        if proc.poll() is not None or time.time() > deadline:
            proc.kill()
            pytest.fail("navplan ros did not start:\n" + "".join(lines)[-3000:])
    return proc, lines


@contextlib.contextmanager
def process_client(ros_env):
    """A client node, in a context of its own, connected to a `navplan ros` process."""
    ctx = Context()
    rclpy.init(context=ctx, domain_id=ros_env["process"],
               signal_handler_options=SignalHandlerOptions.NO)
    client = Client(ctx)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(client.node)
    spinner = spin_in_thread(ex)
    try:
        client.wait_connected()
        yield client
    finally:
        ex.shutdown()
        spinner.join(10)
        client.node.destroy_node()
        rclpy.shutdown(context=ctx)


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_process_answers_and_stops_cleanly_on_signal(ros_env, api, sig):
    proc, lines = _start_process(ros_env, "--ros-args", "-p", "decoder:=greedy")
    try:
        if sig == signal.SIGTERM:   # once is enough for the round trip through the command
            with process_client(ros_env) as client:
                assert same(client.ask(TEXT), expected(api, TEXT, "O-0", "greedy"))
        proc.send_signal(sig)
        rc = proc.wait(TIMEOUT)
    finally:
        if proc.poll() is None:
            proc.kill()
    out = "".join(lines)
    assert rc == 0, out[-3000:]
    assert "navplan: stopped after" in out and "Traceback" not in out, out[-3000:]


@pytest.mark.parametrize("state", ["loading", "translating"])
def test_process_stops_within_2_s_on_sigterm_while_busy(ros_env, tmp_path, state):
    """SIGTERM ends `navplan ros` within 2 s while it loads a 20,000-room map (signalled as
    soon as it says it is loading) and while it decodes on it (the translation in hand is not
    waited for; the first decode encodes the whole map). Both take seconds even on a quiet
    machine: on one, a 5,000-room map loaded in 1.5 s and a 2,000-room decode was over within
    1.5 s, so the test could not tell the node was busy."""
    from conftest import big_layout_yaml, tiny_checkpoint
    big = tmp_path / "big.yaml"
    big.write_text(big_layout_yaml(20000))
    env = dict(os.environ, ROS_DOMAIN_ID=str(ros_env["process"]), PYTHONUNBUFFERED="1")
    proc = subprocess.Popen([sys.executable, "-m", "navplan.apps.ros", "--map", str(big), "--start",
                             "O-1", "--model", str(tiny_checkpoint(tmp_path / "tiny.pt"))],
                            env=env, cwd=ROOT, stdin=subprocess.DEVNULL,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    lines: list[str] = []
    ready, loading = threading.Event(), threading.Event()

    def read():
        for line in proc.stderr:
            lines.append(line)
            if "loading:" in line:
                loading.set()
            if "ready:" in line:
                ready.set()
    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        if state == "loading":
            assert loading.wait(START_TIMEOUT), "".join(lines)[-2000:]   # past the imports
            assert not ready.is_set() and proc.poll() is None, "".join(lines)[-2000:]
        else:
            assert ready.wait(START_TIMEOUT), "".join(lines)[-3000:]
            with process_client(ros_env) as client:
                client.send("go out and turn left")
                time.sleep(1.0)      # the first decode on this map takes seconds
                assert client.answers.empty()
        t0 = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        rc = proc.wait(30)
        took = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            proc.kill()
    reader.join(5)
    out = "".join(lines)
    assert took < 2.0, (took, out[-3000:])
    assert rc == 0 and "Traceback" not in out, out[-3000:]
    assert "navplan: stopped after 0 translation(s)" in out or state == "loading", out[-3000:]


def test_readme_ros_section_runs_as_written(ros_env, api):
    """docs/ros.md's commands, verbatim, in the project's venv (as `make test` and CI run, with
    the default extras): its `make install` is then a no-op, and what it prints is the API's
    answer."""
    # the Makefile's default extras name the stamp `make install` leaves (and then skips on)
    extras = re.search(r"^EXTRAS \?= (\S+)$", (ROOT / "Makefile").read_text(), re.M)[1]
    if Path(sys.prefix).resolve() != (ROOT / ".venv").resolve() \
            or not (ROOT / ".venv" / f".installed-{extras}").exists():
        pytest.skip("docs/ros.md's ROS 2 commands run from the project's venv as `make test` "
                    f"installs it (its default extras: {extras})")
    page = (ROOT / "docs" / "ros.md").read_text()
    section = page.split("## Trying it out\n", 1)[1].split("\n## ", 1)[0]
    script = section.split("```sh\n", 1)[1].split("\n```", 1)[0]
    env = dict(os.environ, ROS_DOMAIN_ID=str(ros_env["process"]))
    proc = subprocess.run(["bash", "-e", "-c", script], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=2 * START_TIMEOUT, stdin=subprocess.DEVNULL)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    m = as_map(FLOOR)
    want = []
    for rid, text, start in [(None, "Exit the office and turn left. Office 2 is the first door "
                              "on your left.", "O-0"), (2, "Go out and turn left.", "O-6")]:
        r = api.translate(text, m, start)
        want.append(f"{rid} {start} {r.behaviors} {r.end_nodes} {r.executable} "
                    f"{round(r.confidence, 3)}")
    assert proc.stdout.splitlines()[-2:] == want, proc.stdout + proc.stderr[-2000:]


# ------------------------------------------------------------------------------ robots, agents

# requests of the example floor the default answer may hesitate on (between two doors): the
# test takes the first that asks, so a refitted reranker moves it, not the test's point
CLOSE_CALLS = [("Go out and take the first right.", s) for s in
               ("R-0", "O-4", "B-1", "K-1", "O-11")] + \
    [("Go out, turn left and take the door on the right.", "O-0"),
     ("Go out and turn left, then enter the office.", "O-0")]


def close_call(api):
    """(instruction, start, decoder) of the first close call that asks: with the default answer
    where one of CLOSE_CALLS asks there, else with the model's own decoder (the reranker may be
    sure of every one of them on this floor)."""
    for decoder in (DEFAULT_DECODER, "masked"):
        for text, start in CLOSE_CALLS:
            if api.translate(text, as_map(FLOOR), start, decoder).clarify:
                return text, start, decoder
    raise AssertionError("none of CLOSE_CALLS gets a clarify question: add one that does")


def test_alternatives_clarify_and_confidence_agree_on_every_interface(at_start, api):
    """One close call (the bundled model hesitates between two doors), five interfaces: the
    API's Result, `navplan translate --json`, POST /translate, ~/plan and the MCP tool answer
    with the same alternatives, clarify question and calibrated confidence."""
    import anyio
    from conftest import cli_and_http_answers
    mcp = pytest.importorskip("mcp", reason="the MCP server's side needs the mcp SDK")
    from navplan.apps.mcp.server import build_server
    node, client = at_start
    keys = ("behaviors", "confidence", "alternatives", "clarify", "end_nodes")
    CLOSE_CALL, CLOSE_START, decoder = close_call(api)
    want = api.translate(CLOSE_CALL, as_map(FLOOR), CLOSE_START, decoder).to_dict()
    assert want["clarify"] and want["clarify"].startswith("Do you mean")
    assert len(want["alternatives"]) == 3 and api.calibration.method != "none"
    asked = {"decoder": decoder} if decoder != DEFAULT_DECODER else {}
    others = cli_and_http_answers(BUNDLED_MODEL, CLOSE_CALL, CLOSE_START, **asked)

    async def over_mcp():
        async with mcp.Client(build_server(api, {"floor": FLOOR})) as c:
            return (await c.call_tool("translate", {"instruction": CLOSE_CALL, "map": "floor",
                                                    "start": CLOSE_START, **asked})
                    ).structured_content
    before = node.get_parameter("decoder").value
    if asked:
        node.set_parameters([Parameter("decoder", value=decoder)])
    try:
        ros = client.ask(json.dumps({"instruction": CLOSE_CALL, "start": CLOSE_START}))
    finally:
        node.set_parameters([Parameter("decoder", value=before)])
    answers = {"cli": others["cli"], "http": others["http"], "ros": ros,
               "mcp": anyio.run(over_mcp)}
    want = json.loads(json.dumps({k: want[k] for k in keys}))
    for name, got in answers.items():
        assert same({k: got[k] for k in keys}, want), name


def test_a_start_pose_in_a_message_and_on_initialpose(at_start, api):
    from geometry_msgs.msg import PoseWithCovarianceStamped
    node, client = at_start
    geo = geometry_of(as_map(FLOOR))
    o3 = geo.pose("O-3")
    pose = {"x": o3.x, "y": o3.y + 0.3, "yaw": o3.yaw}
    got = client.ask(json.dumps({"instruction": TEXT, "start_pose": pose}))
    assert got["start"] == "O-3" and got["start_pose"]["distance_m"] == pytest.approx(0.3)
    want = json.loads(json.dumps(plan_json("example-floor", api.translate(
        TEXT, as_map(FLOOR), start_pose=pose))))
    assert same(got, want)
    off = client.ask(json.dumps({"instruction": TEXT, "start_pose": {"x": 99.0, "y": 0.0,
                                                                     "yaw": 0.0}}))
    assert "off the map" in off["error"]
    # the robot's pose on ~/initialpose (RViz's 2D Pose Estimate): between two slots of C-0
    pub = client.node.create_publisher(PoseWithCovarianceStamped, "/navplan/initialpose", 10)
    wait_for(lambda: pub.get_subscription_count() > 0, "~/initialpose to match")
    msg = PoseWithCovarianceStamped()
    msg.header.frame_id = "map"
    msg.pose.pose.position.x, msg.pose.pose.position.y = 2.8, 0.0
    msg.pose.pose.orientation.w = 1.0                       # yaw 0: facing east
    pub.publish(msg)
    wait_for(lambda: node.get_parameter("start").value == "C-0 nt K-0 E", "the pose's start")
    got = client.ask(TEXT)
    assert got["start"] == "C-0 nt K-0 E" and got["start_pose"]["how"] == "facing slot"
    # off the map: an error on ~/plan and the start stays
    msg.pose.pose.position.x = 300.0
    pub.publish(msg)
    err = client.answers.get(timeout=TIMEOUT)
    assert "off the map" in err["error"] and "the start is unchanged" in err["error"]
    assert node.get_parameter("start").value == "C-0 nt K-0 E"
    msg.header.frame_id = "odom"
    pub.publish(msg)
    assert "not 'map'" in client.answers.get(timeout=TIMEOUT)["error"]
    client.node.destroy_publisher(pub)


def test_a_route_message_answers_the_shortest_plan(at_start):
    from navplan.api import route
    node, client = at_start
    got = client.ask(json.dumps({"to": "kitchen", "id": 7}))
    assert got.pop("id") == 7
    assert got == json.loads(json.dumps(plan_json("example-floor",
                                                  route(as_map(FLOOR), "kitchen", "O-0"))))
    assert "no place 'attic'" in client.ask(json.dumps({"to": "attic"}))["error"]


def test_the_closed_parameter_is_checked_and_plans_the_last_instruction_again(at_start):
    node, client = at_start
    bad = node.set_parameters([Parameter("closed", value="C-0@9")])[0]
    assert not bad.successful and "slot 9 is outside corridor C-0" in bad.reason
    text = "Exit the office and turn left. Office 2 is the first door on your left."
    first = client.ask(text)
    assert first["end_room"] == "O-2" and first["executable"]
    # the door closes: the last instruction is answered again, with no plan to O-2
    assert node.set_parameters([Parameter("closed", value="O-2")])[0].successful
    again = client.answers.get(timeout=TIMEOUT)
    assert again["instruction"] == text and not again["executable"]
    assert any("the door of O-2 (O-2), which is closed" in w for w in again["warnings"])
    assert "not sent on ~/path and ~/goal" in again["error"]
    # and opens again: the first answer
    assert node.set_parameters([Parameter("closed", value="")])[0].successful
    assert same(client.answers.get(timeout=TIMEOUT), first)


# ------------------------------------------------------------- a building of several storeys

CLINIC = ROOT / "data" / "buildings" / "clinic.map.yaml"
ACROSS = ("Leave the office and turn left. Take the lift on your left up to the first floor, "
          "turn right out of it and go into the bathroom, the first door on your left.")


@pytest.fixture(scope="module")
def clinic_ros(ros_env):
    """The node on the two-storey clinic, in a namespace of its own (its own context)."""
    ctx = Context()
    rclpy.init(context=ctx, domain_id=ros_env["node"],
               signal_handler_options=SignalHandlerOptions.NO)
    node = NavplanNode(map=str(CLINIC), start="O-2", context=ctx, threads=None,
                       namespace="clinic")
    client = Client(ctx, prefix="/clinic/navplan")
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    ex.add_node(client.node)
    spinner = spin_in_thread(ex)
    client.wait_connected()
    yield node, client
    node.stop_worker(timeout=10)
    ex.shutdown()
    spinner.join(10)
    node.close()
    client.node.destroy_node()
    rclpy.shutdown(context=ctx)


def test_a_building_plans_across_storeys_a_path_a_storey_in_its_frame(clinic_ros, api):
    node, client = clinic_ros
    got = client.ask(ACROSS)
    want = json.loads(json.dumps(plan_json("clinic", api.translate(ACROSS, CLINIC, "O-2"))))
    assert "error" not in got and same(got, want)
    assert "lift:1" in got["behaviors"]
    paths = [client.paths.get(timeout=TIMEOUT), client.paths.get(timeout=TIMEOUT)]
    goal = client.goals.get(timeout=TIMEOUT)
    assert [p.header.frame_id for p in paths] == ["map_level0", "map_level1"]
    levels = [p["level"] for p in got["poses"]]
    assert [len(p.poses) for p in paths] == [levels.count(0), levels.count(1)]
    for ps, pose in zip(paths[0].poses + paths[1].poses, got["poses"]):
        assert _xyyaw(ps) == pytest.approx((pose["x"], pose["y"], pose["yaw"]), abs=1e-9)
    assert goal.header.frame_id == "map_level1"
    assert _xyyaw(goal) == pytest.approx(tuple(got["poses"][-1][k] for k in "x y yaw".split()),
                                         abs=1e-9)
    # the scene: each storey's map and segment in its frame, its own namespaces
    wait_for(lambda: any(mk.ns == "level1/plan_path" for mk in client.markers[-1].markers),
             "the plan's markers")
    by_ns = {mk.ns: mk for mk in client.markers[-1].markers}
    assert by_ns["level0/map_nodes"].header.frame_id == "map_level0"
    assert by_ns["level1/plan_path"].header.frame_id == "map_level1"
    assert by_ns["level1/plan_text"].text == "oor cf iol"


def test_a_building_takes_the_start_pose_in_its_storeys_frame(clinic_ros, api):
    from geometry_msgs.msg import PoseWithCovarianceStamped
    from navplan.api import route
    node, client = clinic_ros
    lift = next(p for p in route(CLINIC, "O-14", "O-1").poses
                if p["node"] == "lift-A" and p["level"] == 1)
    pose = {k: lift[k] for k in ("x", "y", "yaw")}
    got = client.ask(json.dumps({"to": "O-14", "start_pose": {**pose, "level": 1}}))
    assert got["start"] == "lift-A" and got["behaviors"] == ["ool", "cf", "cf", "iol"]
    assert "says its storey" in client.ask(json.dumps({"to": "O-14",
                                                       "start_pose": pose}))["error"]
    pub = client.node.create_publisher(PoseWithCovarianceStamped, "/clinic/navplan/initialpose",
                                       10)
    wait_for(lambda: pub.get_subscription_count() > 0, "~/initialpose to match")
    msg = PoseWithCovarianceStamped()
    msg.header.frame_id = "map"
    msg.pose.pose.position.x, msg.pose.pose.position.y = pose["x"], pose["y"]
    msg.pose.pose.orientation.z = math.sin(pose["yaw"] / 2)
    msg.pose.pose.orientation.w = math.cos(pose["yaw"] / 2)
    pub.publish(msg)
    err = client.answers.get(timeout=TIMEOUT)
    assert "map_level0, map_level1" in err["error"] and "the start is unchanged" in err["error"]
    msg.header.frame_id = "map_level1"
    pub.publish(msg)
    wait_for(lambda: node.get_parameter("start").value == "lift-A", "the pose's start")
    got = client.ask(json.dumps({"to": "O-14"}))
    assert got["start_pose"]["level"] == 1 and got["behaviors"] == ["ool", "cf", "cf", "iol"]
    client.node.destroy_publisher(pub)
    node.set_parameters([Parameter("start", value="O-2")])
