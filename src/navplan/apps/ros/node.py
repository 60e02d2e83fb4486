"""The ROS 2 node: navplan where a robot's stack already listens (``navplan ros``).

Node ``navplan`` (rename or namespace it with ``--ros-args -r __node:=... -r __ns:=...``).

Parameters (declared once, in :mod:`navplan.apps.ros.parameters`, with the ``navplan ros``
flags made from them; the flags set their defaults, ``--ros-args -p name:=value`` overrides):
    model     checkpoint path; "" = the bundled model. Read-only: the model loads once.
    device    where the model runs: cpu | cuda | auto (default cpu). Read-only.
    map       the map file (.json, .yaml or .graph), or a building of several storeys
              (navplan.apps.ros.storeys: a frame a storey). Read-only; required.
    start     the robot's current node, e.g. O-0; "" = unknown. Also set by ``~/start``.
    decoder   one of config.DECODERS: greedy | masked | masked-zang | beam | masked-names | routes
              (default routes).
    beam, alpha, require_room
              beam search's width (integer), length normalisation (double >= 0) and whether
              a plan must end in a room (bool); default: the ones the checkpoint records as
              chosen on dev (the bundled model's: 3, 1.0, false). Read with decoder beam.
    frame_id  the frame of the markers, ~/path and ~/goal (default ``map``).
    alternatives  how many plans each answer lists, the plan first (default 3).
    pose_topic    a PoseWithCovarianceStamped topic whose poses set the start: the room or
              corridor slot the robot stands at or faces (default ``~/initialpose``; e.g.
              ``/initialpose`` for RViz's 2D Pose Estimate, ``/amcl_pose``; "" none). Read-only.
    tf_base_frame  where set (e.g. ``base_link``), every instruction takes its start from the
              TF transform frame_id -> tf_base_frame (needs tf2_ros: a ROS 2 distribution).
              Read-only.
    closed    closures every plan avoids, comma-separated (``C-2@3-5,O-4``: a corridor's slots,
              a room's door, ``hall:C-2@end``; navplan.maps.closures); "" none. A change is
              checked against the map and plans the last message on ~/instruction again.
    publish_guesses
              send plans that are mostly the model's guess (the answer's ``guess``: too few
              known words say where to go, "left") on ~/path and ~/goal too (default false).

Topics (names relative to the node, so ``/navplan/...`` by default):
    ~/instruction   in   std_msgs/String  the instruction text, or a JSON object
                                          {"instruction": "...", "start": "O-0", "id": ...}
                                          (start and id optional; id is echoed back; or
                                          "start_pose": {x, y, yaw}; "alternatives": k; or
                                          "to": "kitchen" instead of "instruction": the
                                          shortest plan there)
    ~/start         in   std_msgs/String  the node where the robot is now (sets ``start``)
    ~/initialpose   in   geometry_msgs/PoseWithCovarianceStamped  the robot's pose (the
                                          ``pose_topic`` parameter; sets ``start``)
    ~/plan          out  std_msgs/String  per instruction, the JSON of the HTTP service's
                                          POST /translate answer; or {"error": reason, ...}
    ~/plan_markers  out  visualization_msgs/MarkerArray  the map and the latest plan's path
    ~/path          out  nav_msgs/Path     the plan's poses (layout maps), frame ``frame_id``
    ~/goal          out  geometry_msgs/PoseStamped  the pose of the room the plan ends in

~/path and ~/goal carry only plans that a robot may follow (:func:`path_problem`): executable,
ending at one room, every pose finite and inside the map's bounds, and not a guess unless
``publish_guesses`` is set. Any other plan's answer on
~/plan gets an "error" saying why, and nothing goes out on ~/path or ~/goal. A map without
geometry (a graph map) has no poses: those two topics stay silent.

QoS: ~/instruction and ~/plan are reliable, volatile, keep-last 1000 (BURST_DEPTH: a burst of
instructions is answered in full, one answer or error each, where the client's publisher and
subscription are as deep as its bursts); ~/start, ~/path and ~/goal are reliable, volatile,
keep-last 10 (a volatile subscription accepts volatile and transient-local publishers alike; a
follower started later must not drive an old plan, so ~/path and ~/goal are not latched).
~/plan_markers is reliable, transient-local, keep-last 1: every message is the whole scene, so
an RViz started later still gets the map and the last plan.

Threads: subscription callbacks only queue the message (with the start in force when it
arrived); one worker thread translates, so the executor keeps serving ``~/start``, parameters
and new instructions while torch works. Instructions that queue up while one is decoded are
decoded together as a batch, like the HTTP service does. Bad input never stops the node: it
gets an error object on ~/plan naming the problem.
"""
from __future__ import annotations

import dataclasses
import json
import os
import queue
import signal
import sys
import tempfile
import threading
import traceback
from dataclasses import dataclass
from typing import Any

import rclpy
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.exceptions import InvalidParameterTypeException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.time import Time
from std_msgs.msg import String
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Path
from visualization_msgs.msg import MarkerArray

from ...api import MAX_ALTERNATIVES, Navigator, as_map_or_building, plan_json, route
from ...data.tokenize import shown as shown_token
from ...core.config import BEAM
from ...decode.dispatch import BEAM_SETTINGS
from ...core.errors import NavplanError
from ...maps.building import Building
from .parameters import PARAMETERS, NodeParameter, beam_parameters, closed_tokens
from .markers import node_xy  # noqa: F401  (imported from here: the markers' coordinates)
from .pose_messages import path_problem, pose_of, yaw_of  # noqa: F401  (and the check)
from .storeys import (check_closures, has_geometry, markers_of, nodes_of, problem_of,
                      start_from_pose, storey_paths, xy_of)
from .request_message import Request, error_json, parse_request

NODE_NAME = "navplan"
MAX_BATCH = 32              # most queued instructions decoded together

# Instructions may come in bursts (a planner queues a mission's legs at once): the executor
# takes them off the DDS queue only as fast as it spins, so that queue is deep enough for a
# burst, and so is the answers' one (a client reads them as fast as it spins too). Past the
# internal queue (unbounded) nothing is dropped; a publisher must be as deep as its bursts.
BURST_DEPTH = 1000
QOS_INSTRUCTION = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=BURST_DEPTH,
                             reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.VOLATILE)
QOS_PLAN = QOS_INSTRUCTION
QOS_START = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,   # only the latest matters
                       reliability=ReliabilityPolicy.RELIABLE,
                       durability=DurabilityPolicy.VOLATILE)
QOS_PATH = QOS_START       # ~/path, ~/goal: commands, not a backlog to drive through later
QOS_MARKERS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)


# ---------------------------------------------------------------------------- the node

@dataclass
class _Job:
    data: str
    start: str
    decoder: Any     # a DecodeSpec: the decoder and its settings when the message arrived
    start_pose: dict | None = None   # the pose the start came from, when it came from one
    error: str | None = None         # why no start could be had (a TF lookup that failed)
    closed: list | None = None       # the closures in force when the message arrived


class NavplanNode(Node):
    """Loads the model and the map once, then answers ~/instruction on ~/plan."""

    def __init__(self, *, threads: int | None = 1, **given):
        """``given``: a value for any of the parameters (parameters.PARAMETERS and beam
        search's, navplan.decode.dispatch.BEAM_SETTINGS; None: the default), the rest rclpy's
        Node options (context, parameter_overrides, ...)."""
        values = {p.name: given.pop(p.name, None) for p in PARAMETERS}
        beam = {name: given.pop(name, None) for name in BEAM_SETTINGS}
        super().__init__(NODE_NAME, **given)
        self._declared: dict[str, NodeParameter] = {}
        for param in PARAMETERS:
            self._declare(param, values[param.name])

        map_path = self.get_parameter("map").value
        if not map_path:
            raise NavplanError("navplan ros needs a map: --map FILE (or --ros-args -p "
                               "map:=FILE)")
        # a big map and the model take seconds: say what is being loaded
        self.get_logger().info(f"loading: map {map_path}, model "
                               f"{self.get_parameter('model').value or 'bundled'}")
        self.map = as_map_or_building(map_path)     # a map, or a building (storeys.py)
        self.xy = xy_of(self.map)
        self._check_parameters(PARAMETERS)
        self.navigator = Navigator.load(self.get_parameter("model").value or None,
                                        threads=threads,
                                        device=self.get_parameter("device").value)
        # beam settings: the flags', else the checkpoint's dev-chosen ones
        beam_params = beam_parameters(self.navigator.decode_spec("beam", **beam))
        for param in beam_params:
            self._declare(param, None)
        self._check_parameters(beam_params)
        self._pose_start: tuple[dict, str] | None = None   # (pose, node) of ~/initialpose
        self._last_job: _Job | None = None    # planned again when the closures change
        self.add_on_set_parameters_callback(self._on_set_parameters)

        self.plan_pub = self.create_publisher(String, "~/plan", QOS_PLAN)
        self.markers_pub = self.create_publisher(MarkerArray, "~/plan_markers", QOS_MARKERS)
        self.path_pub = self.create_publisher(Path, "~/path", QOS_PATH)
        self.goal_pub = self.create_publisher(PoseStamped, "~/goal", QOS_PATH)
        # ~/start first: when both are waiting, the executor serves them in creation order
        self.create_subscription(String, "~/start", self._on_start, QOS_START)
        self.create_subscription(String, "~/instruction", self._on_instruction, QOS_INSTRUCTION)
        # the start from the robot's pose: the latest one resolved to a node (maps.poses.locate)
        if self.get_parameter("pose_topic").value:
            self.create_subscription(PoseWithCovarianceStamped,
                                     self.get_parameter("pose_topic").value, self._on_pose,
                                     QOS_START)
        self._tf = self._tf_listener(self.get_parameter("tf_base_frame").value)
        if self._tf is not None and isinstance(self.map, Building):
            raise NavplanError("tf_base_frame on a building of several storeys: not yet (which "
                               "storey's frame to look up?); publish the pose on pose_topic in "
                               "its storey's frame instead")

        self.translated = 0
        self._jobs: queue.Queue[_Job | None] = queue.Queue()
        self._worker = threading.Thread(target=self._work, name="navplan-translate",
                                        daemon=True)
        self._worker.start()
        # loaded: from here a signal only sets _STOP, and run() closes this node
        _STARTING.clear()
        self._publish_markers(None)
        self.get_logger().info(
            f"ready: model {self.navigator.path}, map {self.map.name or map_path} "
            f"({len(nodes_of(self.map))} nodes), start {self.get_parameter('start').value or '-'}; "
            f"publish on {self.resolve_topic_name('~/instruction')}, answers on "
            f"{self.resolve_topic_name('~/plan')}"
            + ("" if has_geometry(self.map) else
               " (a graph map without geometry: ~/path and ~/goal stay silent)"))

    # -------------------------------------------------------------- parameters, ~/start

    def _declare(self, param: NodeParameter, given) -> None:
        """Declare ``param`` with the value ``given`` (None: its default)."""
        self._declared[param.name] = param
        name, kind = param.name, param.kind
        try:
            self.declare_parameter(name, param.value(given), ParameterDescriptor(
                description=param.described(), read_only=param.read_only))
        except InvalidParameterTypeException:   # e.g. -p start:=3 reads as an integer
            if kind is not None:
                raise NavplanError(f"parameter {name} must be {kind}") from None
            raise NavplanError(f"parameter {name} must be text (quote it: -p '{name}:=\"...\"')"
                               ) from None

    def _check_parameters(self, params) -> None:
        """The values ``params`` start with, checked as a change would be: NavplanError."""
        for param in params:
            problem = self._problem(param.name, self.get_parameter(param.name).value)
            if problem:
                raise NavplanError(problem)

    def _problem(self, name: str, value) -> str | None:
        nodes = nodes_of(self.map)
        if name == "start" and value and value not in nodes:
            shown = ", ".join(shown_token(n) for n in nodes[:12]) + \
                (" ..." if len(nodes) > 12 else "")
            return (f"start node {value!r} is not in map {shown_token(str(self.map.name or '?'))} "
                    f"(its nodes: {shown})")
        if name == "closed":
            try:
                check_closures(self.map, closed_tokens(value))
            except NavplanError as e:
                return f"parameter closed: {e}"
            return None
        # the choices and bounds every interface has (decode.dispatch, navplan.translate.alternatives)
        param = self._declared.get(name)
        return param.problem(value) if param is not None else None

    def decode_spec(self):
        """The decoder and beam settings the parameters say now."""
        decoder = self.get_parameter("decoder").value
        if decoder != BEAM:
            return self.navigator.decode_spec(decoder)
        return self.navigator.decode_spec(decoder, **{
            name: self.get_parameter(name).value for name in BEAM_SETTINGS})

    def _on_set_parameters(self, params) -> SetParametersResult:
        for p in params:
            problem = self._problem(p.name, p.value)
            if problem:
                return SetParametersResult(successful=False, reason=problem)
        if any(p.name == "start" for p in params):
            self._pose_start = None     # a start set now is no longer the pose's (_on_pose)
        for p in params:
            # the building changed: the last instruction is planned again around the closures
            if p.name == "closed" and self._last_job is not None and \
                    closed_tokens(p.value) != self._last_job.closed:
                self._last_job = dataclasses.replace(self._last_job,
                                                     closed=closed_tokens(p.value))
                self._jobs.put(self._last_job)
        return SetParametersResult(successful=True)

    def _on_start(self, msg: String) -> None:
        value = msg.data.strip()
        if not value:   # an empty message is a broken publisher, not "the robot is nowhere"
            self._publish_answer({"error": "empty ~/start message: publish the robot's node, "
                                           "e.g. O-0 (the start is unchanged: "
                                           f"{self.get_parameter('start').value or '-'})",
                                  "start": msg.data})
            return
        result = self.set_parameters([Parameter("start", value=value)])[0]
        if not result.successful:
            self._publish_answer({"error": result.reason, "start": value})
        else:
            self.get_logger().info(f"start is now {value or '-'}")

    def _on_pose(self, msg: PoseWithCovarianceStamped) -> None:
        """The robot's pose (RViz's 2D Pose Estimate, AMCL): the start is the room or slot it
        stands at or faces; a pose off the map, or in another frame, gets an error on ~/plan
        and the start stays."""
        pose = pose_of(msg.pose.pose)
        try:
            node, pose = start_from_pose(self.map, pose, msg.header.frame_id,
                                         self.get_parameter("frame_id").value)
        except NavplanError as e:
            self._publish_answer({"error": f"{e} (the start is unchanged: "
                                           f"{self.get_parameter('start').value or '-'})",
                                  "start_pose": pose})
            return
        self.set_parameters([Parameter("start", value=node)])
        self._pose_start = (pose, node)       # after the set, which clears an older one
        self.get_logger().info(f"start is now {node} (from the pose {pose})")

    def _tf_listener(self, base_frame: str):
        """A TF buffer and listener where ``tf_base_frame`` asks for lookups, else None.
        tf2_ros comes with a ROS 2 distribution (it is no wheel on the package index)."""
        if not base_frame:
            return None
        try:
            import tf2_ros      # only where a TF lookup is asked for: a distribution's package
        except ImportError:
            raise NavplanError("tf_base_frame needs tf2_ros, which comes with a ROS 2 "
                               "distribution; without one, publish the pose on "
                               "~/initialpose (pose_topic) instead") from None
        buffer = tf2_ros.Buffer()
        return buffer, tf2_ros.TransformListener(buffer, self)

    def _tf_pose(self) -> dict:
        """The robot's pose now: the transform frame_id -> tf_base_frame."""
        buffer, _ = self._tf
        frame, base = (self.get_parameter("frame_id").value,
                       self.get_parameter("tf_base_frame").value)
        try:
            t = buffer.lookup_transform(frame, base, Time())
        except Exception as e:     # tf2's LookupException, ExtrapolationException, ...
            raise NavplanError(f"no transform {frame} -> {base} to take the start from: "
                               f"{e}") from None
        tr, q = t.transform.translation, t.transform.rotation
        return {"x": tr.x, "y": tr.y, "yaw": yaw_of(q)}

    # -------------------------------------------------------------- instructions

    def _on_instruction(self, msg: String) -> None:
        # the start and decoder in force when the instruction arrived, not when it is decoded
        start = self.get_parameter("start").value
        pose, error = None, None
        if self._tf is not None:
            try:
                pose = self._tf_pose()
            except NavplanError as e:
                error = str(e)
        elif self._pose_start is not None and self._pose_start[1] == start:
            pose = self._pose_start[0]
        self._last_job = _Job(msg.data, start, self.decode_spec(), pose, error,
                              closed_tokens(self.get_parameter("closed").value))
        self._jobs.put(self._last_job)

    def _work(self) -> None:
        while True:
            job = self._jobs.get()
            if job is None:
                return
            jobs = [job]
            stop = False
            while len(jobs) < MAX_BATCH:
                try:
                    nxt = self._jobs.get_nowait()
                except queue.Empty:
                    break
                if nxt is None:
                    stop = True
                    break
                jobs.append(nxt)
            try:
                answers, last = self.translate_jobs(jobs)
                for a in answers:
                    assert a is not None        # (translate_jobs answers every job)
                    self._publish_answer(a)
                if last is not None:
                    self._publish_markers(last)
            except Exception as e:   # the context went away under us (shutdown): stop quietly
                if rclpy.ok(context=self.context):
                    self.get_logger().error(f"could not publish: {e}")
            if stop:
                return

    def translate_jobs(self, jobs: list[_Job]) -> tuple[list[dict | None], Any]:
        """Answers in the order the instructions came, and the last plan (for the markers)."""
        answers: list[dict | None] = [None] * len(jobs)
        groups: dict[str, list] = {}
        last = None
        for i, job in enumerate(jobs):
            req = None
            try:
                req = parse_request(job.data, job.start, job.start_pose)
                if job.error and req.start_pose is job.start_pose and req.start == job.start:
                    raise NavplanError(job.error)     # the lookup this request relied on
                if req.to is not None:                # a route: no model runs
                    answers[i] = answer = plan_json(self.map.name, route(
                        self.map, req.to, req.start, start_pose=req.start_pose,
                        closed=job.closed))
                    self._route_answered(answer, req)
                    continue
                if isinstance(self.map, Building):    # each part on its storey, one by one
                    answers[i], r = self._translate_across(req, job)
                    last = r or last
                    continue
                prepared = self.navigator.prepare(req.instruction, self.map, req.start,
                                                  req.start_pose, job.decoder, job.closed)
            except NavplanError as e:
                answers[i] = error_json(str(e), job.data, req, job.start)
                continue
            groups.setdefault(job.decoder, []).append((i, req, prepared))
        for decoder, group in groups.items():
            try:
                results = self.navigator.run([g[2] for g in group], decoder,
                                             alternatives=MAX_ALTERNATIVES)
            except Exception as e:   # a bug must not take the node down: say so, keep going
                if not isinstance(e, NavplanError):
                    self.get_logger().error("translation failed:\n" + traceback.format_exc())
                for i, req, _ in group:
                    answers[i] = error_json(f"translation failed: {e}", jobs[i].data, req)
                continue
            for (i, req, _), r in zip(group, results):
                answers[i] = self._answered(req, r)
                last = r
        return answers, last

    def _translate_across(self, req: Request, job: _Job) -> tuple[dict, Any]:
        """(the answer, the plan or None) of an instruction on a building; a NavplanError
        goes to the caller, a bug is said on ~/plan and the node goes on."""
        try:
            r = self.navigator.translate(req.instruction, self.map, req.start, job.decoder,
                                         start_pose=req.start_pose,
                                         alternatives=MAX_ALTERNATIVES, closed=job.closed)
        except NavplanError:
            raise
        except Exception as e:
            self.get_logger().error("translation failed:\n" + traceback.format_exc())
            return error_json(f"translation failed: {e}", job.data, req), None
        return self._answered(req, r), r

    def _answered(self, req: Request, r) -> dict:
        """The answer on ~/plan of a translation, with why it does not go out on ~/path and
        ~/goal where it must not."""
        # decoded with every alternative (the confidence reads them all): list k
        k = req.alternatives if req.has_k else self.get_parameter("alternatives").value
        r.alternatives = r.alternatives[:k]
        answer = plan_json(self.map.name, r)
        problem = problem_of(self.map, answer)
        if problem is None and r.guess and not self.get_parameter("publish_guesses").value:
            problem = ("too few known words say where to go, so the plan is mostly a guess "
                       "(set publish_guesses to send such plans)")
        if problem is not None and r.poses is not None:
            answer["error"] = f"not sent on ~/path and ~/goal: {problem}"
        if req.has_id:
            answer["id"] = req.id
        self.translated += 1
        return answer

    def _route_answered(self, answer: dict, req: Request) -> None:
        problem = problem_of(self.map, answer)
        if problem is not None and answer.get("poses") is not None:
            answer["error"] = f"not sent on ~/path and ~/goal: {problem}"
        if req.has_id:
            answer["id"] = req.id
        self.translated += 1

    # -------------------------------------------------------------- output

    def _publish_answer(self, answer: dict) -> None:
        self.plan_pub.publish(String(data=json.dumps(answer)))
        # checked again right before sending: nothing reaches a robot unchecked
        if answer.get("poses") and "error" not in answer and \
                problem_of(self.map, answer) is None:
            paths, goal = storey_paths(self.map, answer, self.get_parameter("frame_id").value,
                                       self.get_clock().now().to_msg())
            for path in paths:         # on a building one a storey segment, in turn
                self.path_pub.publish(path)
            self.goal_pub.publish(goal)

    def _publish_markers(self, result) -> None:
        self.markers_pub.publish(markers_of(
            self.map, self.xy, result, frame_id=self.get_parameter("frame_id").value,
            stamp=self.get_clock().now().to_msg()))

    def busy(self) -> bool:
        """The worker thread is still translating."""
        return self._worker.is_alive()

    def stop_worker(self, timeout: float | None = None) -> None:
        """Let the worker finish the instructions it holds (up to ``timeout`` seconds, by
        default ``CLOSE_WAIT_S``) and stop: before the executor shuts down, so nothing it
        publishes wakes an executor that is gone."""
        self._jobs.put(None)
        self._worker.join(timeout=CLOSE_WAIT_S if timeout is None else timeout)

    def close(self) -> None:
        """Give the worker ``CLOSE_WAIT_S`` to finish the instruction in hand (a decode on a big
        map can take minutes; it is a daemon thread and dies with the process), then leave the
        graph."""
        self.stop_worker()
        self.destroy_node()


_STOP = threading.Event()   # set by SIGINT / SIGTERM
SPIN_TIMEOUT_S = 0.2        # how long a missed signal can go unnoticed
CLOSE_WAIT_S = 0.5          # what the translation in hand gets on a stop: SIGTERM ends us in 2 s
_STARTING = threading.Event()   # set while the node loads its map and model


class _Stopped(BaseException):
    """A signal while the node starts: leave the loading (a 5,000-room map, the model) at
    once. A BaseException, like KeyboardInterrupt, so that no ``except Exception`` keeps it."""


def _stop(signum, frame) -> None:
    _STOP.set()
    if _STARTING.is_set():
        _STARTING.clear()
        raise _Stopped()


def _init_rclpy(ros_args, default_hook) -> None:
    """rclpy.init, with --ros-args it cannot parse (``-p :::``) as one NavplanError line: rcl
    also logs its own line on file descriptor 2, which is kept back unless init succeeds."""
    with tempfile.TemporaryFile() as held:
        sys.stderr.flush()
        saved = os.dup(2)
        os.dup2(held.fileno(), 2)
        try:
            rclpy.init(args=["navplan", "--ros-args", *ros_args] if ros_args else ["navplan"])
        except RuntimeError as e:   # rclpy's RCLError
            sys.unraisablehook = default_hook
            reason = str(e).split(", at ")[0]
            raise NavplanError(f"--ros-args {' '.join(ros_args)}: {reason}") from None
        else:
            held.seek(0)
            os.write(saved, held.read())
        finally:
            os.dup2(saved, 2)
            os.close(saved)


def run(*, threads=1, ros_args=(), **given) -> int:
    """Start rclpy and spin the node until SIGINT or SIGTERM, then close it cleanly.
    ``given``: the parameters' values (:class:`NavplanNode`), None where not given."""
    # rclpy.init installs handlers that shut the context down (spin then raises
    # ExternalShutdownException) and afterwards call the handler that was there before. With
    # Python's own SIGINT handler that would also raise KeyboardInterrupt at whatever line runs
    # next, the cleanup included; with these flag-setters both signals take the one path below.
    _STOP.clear()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, _stop)
    # A signal during SingleThreadedExecutor() leaves a half-built executor (or its signal
    # guard condition) whose __del__ then prints a traceback for an attribute it never set:
    # drop those, keep every other report.
    default_hook = sys.unraisablehook
    half_built = ("_sigint_gc", "_GuardCondition__gc")

    def quiet_half_built_executor(u):
        if not (isinstance(u.exc_value, AttributeError)
                and any(name in str(u.exc_value) for name in half_built)):
            default_hook(u)
    sys.unraisablehook = quiet_half_built_executor
    _init_rclpy(ros_args, default_hook)
    node = None
    try:
        _STARTING.set()
        if _STOP.is_set():    # a signal during rclpy.init
            raise _Stopped()
        node = NavplanNode(threads=threads, **given)
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        try:
            # Not executor.spin(): a signal that lands between the node's start and the first
            # wait can be missed by that wait, which then blocks for good (1 in 10 tries with
            # SIGINT just after "ready:"). Short waits re-check the flag and the context.
            while rclpy.ok() and not _STOP.is_set():
                executor.spin_once(timeout_sec=SPIN_TIMEOUT_S)
        except ExternalShutdownException:
            pass
    except _Stopped:
        pass            # a signal while starting
    except Exception:
        if rclpy.ok():
            raise       # a bad parameter (NavplanError: one line, exit 2) or a bug
        # else: stopped by a signal while starting; rclpy calls on the dead context fail
    finally:
        _STARTING.clear()
        if node is not None:
            node.close()
            # the context is already shut down: not through the ROS logger (/rosout is gone)
            print(f"navplan: stopped after {node.translated} translation(s)", file=sys.stderr,
                  flush=True)
        rclpy.try_shutdown()
    if node is not None and node.busy():
        # A decode still running in the worker thread: the interpreter's exit would tear
        # torch down under it ("terminate called without an active exception", SIGABRT).
        # Nothing is left to save; leave now.
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(0)
    return 0
