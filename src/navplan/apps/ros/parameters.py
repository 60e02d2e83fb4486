"""The ROS node's parameters, declared once: the node (node.py) declares each with its default,
its description and whether it may change while the node runs, and `navplan ros`
(apps/cli/cmd_ros.py) makes a flag of each, whose value is the parameter's default there
(``--ros-args -p name:=value`` overrides both). Beam search's three are DecodeSpec's fields
(:func:`beam_parameters`): their defaults are the checkpoint's, so the node declares them once
the model is loaded.

No rclpy here: the command reads this without ROS installed.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from ...alternatives import ALTERNATIVES, DEFAULT_ALTERNATIVES
from ...config import DECODERS, DEFAULT_DECODER, Range
from ...decode.dispatch import BEAM_SETTINGS, DecodeSpec
from ...devices import DEFAULT_DEVICE, DEVICES
from ...maps.closures import CLOSURE_HELP


@dataclass(frozen=True)
class NodeParameter:
    """One parameter of the node and its flag (``--<name with dashes>``)."""
    name: str
    help: str                        # the flag's help and the parameter's description
    default: Any                     # the node's where no flag gives one; its type is the ROS one
    default_text: str | None = None  # how the help says the default, where not as it is
    read_only: bool = False          # read once at start (the model, the map)
    metavar: str | None = None
    choices: tuple | None = None
    range: Range | None = None       # of a number: the one range every interface checks

    @property
    def flag(self) -> str:
        return "--" + self.name.replace("_", "-")

    @property
    def kind(self) -> str | None:
        """What a value of another type is told it must be (None: text)."""
        return {bool: "true or false", int: "an integer",
                float: "a number such as 1.0"}.get(type(self.default))

    def described(self) -> str:
        """The help with its default (and range): the flag's help, the parameter's description."""
        shown = self.default_text or (("on" if self.default else "off")
                                      if isinstance(self.default, bool) else self.default)
        return (f"{self.help} (default: {shown}"
                + (f"; {self.range}" if self.range else "") + ")")

    def value(self, given):
        """The parameter's default: what a flag gave, else the declared one."""
        return self.default if given is None else given

    def problem(self, value) -> str | None:
        """Why ``value`` may not be this parameter's (its choices, its range), or None."""
        if self.choices and value not in self.choices:
            return f"unknown {self.name} {value!r} (expected one of {', '.join(self.choices)})"
        why = self.range.problem(value) if self.range else None
        return f"parameter {self.name} {why}, not {value}" if why else None


PARAMETERS = (
    NodeParameter("model", "checkpoint", "", "the bundled model", read_only=True,
                  metavar="CKPT"),
    NodeParameter("device", "where the model runs: cpu, cuda, or auto (CUDA when present)",
                  DEFAULT_DEVICE, read_only=True, choices=DEVICES),
    NodeParameter("map", "map file (.json, .yaml, .graph)", "", "none: it is required",
                  read_only=True, metavar="FILE"),
    NodeParameter("start", "the robot's current node, e.g. O-0; also set by ~/start and the "
                  "pose topic", "", "unknown", metavar="NODE"),
    NodeParameter("decoder", "the decoder", DEFAULT_DECODER, choices=DECODERS),
    NodeParameter("frame_id", "frame of ~/plan_markers, ~/path and ~/goal", "map",
                  metavar="FRAME"),
    NodeParameter("alternatives", "plans each answer lists, the plan itself first",
                  DEFAULT_ALTERNATIVES, metavar="K", range=ALTERNATIVES),
    NodeParameter("pose_topic", "PoseWithCovarianceStamped topic whose poses set the start "
                  "from the robot's pose (e.g. /initialpose, /amcl_pose; '' none)",
                  "~/initialpose", read_only=True, metavar="TOPIC"),
    NodeParameter("tf_base_frame", "take each instruction's start from the TF transform "
                  "frame_id -> this frame (e.g. base_link; needs tf2_ros from a ROS 2 "
                  "distribution)", "", "none", read_only=True, metavar="FRAME"),
    NodeParameter("closed", CLOSURE_HELP + "; several separated by commas; a change plans "
                  "the last instruction again", "", "none", metavar="TOKENS"),
    NodeParameter("publish_guesses", "send plans that are mostly a guess (too few known words "
                  "say where to go) on ~/path and ~/goal too", False),
)


def beam_parameters(chosen: DecodeSpec) -> tuple[NodeParameter, ...]:
    """Beam search's settings as parameters, from DecodeSpec's fields (their help and range),
    with the ``chosen`` spec's values (the flags', else the checkpoint's) as defaults."""
    fields = {f.name: f for f in dataclasses.fields(DecodeSpec)}
    out = []
    for name in BEAM_SETTINGS:
        f = fields[name]
        value = getattr(chosen, name)
        out.append(NodeParameter(name, f"{f.metadata['help']} (decoder beam)",
                                 float(value) if f.type == "float" else value,
                                 range=f.metadata["range"]))
    return tuple(out)
