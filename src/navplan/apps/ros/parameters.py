"""The ROS node's parameters, declared once, as config.option fields of
:class:`NodeParameters` (the help, the choices, the range: the words Config's and DecodeSpec's
fields use, checked by config.value_problem): the node (node.py) declares each with its
default, its description and whether it may change while the node runs, and `navplan ros`
(apps/cli/cmd_ros.py) makes a flag of each, whose value is the parameter's default there
(``--ros-args -p name:=value`` overrides both). Beam search's three are DecodeSpec's own option
fields (:func:`beam_parameters`): their defaults are the checkpoint's, so the node declares
them once the model is loaded.

No rclpy here: the command reads this without ROS installed.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Mapping

from ...core.config import DECODERS, DEFAULT_DECODER, option, value_problem
from ...core.devices import DEFAULT_DEVICE, DEVICES
from ...decode.dispatch import BEAM_SETTINGS, DecodeSpec
from ...maps.closures import CLOSURE_HELP
from ...translate.alternatives import ALTERNATIVES, DEFAULT_ALTERNATIVES


def parameter(default, help: str, *, read_only: bool = False, metavar: str | None = None,
              default_text: str | None = None, **option_args):
    """A field of :class:`NodeParameters`: :func:`navplan.core.config.option`'s field (``help``,
    ``choices``, ``range``) and what a ROS parameter adds: ``read_only`` (read once at start:
    the model, the map), the flag's ``metavar`` and ``default_text``, how the help says the
    default where not as it is."""
    made = option(default, help, **option_args)
    return dataclasses.field(default=default, metadata={
        **made.metadata, "read_only": read_only, "metavar": metavar,
        "default_text": default_text})


@dataclass(frozen=True)
class NodeParameters:
    """The node's parameters, in the order the node declares them and the parameters file
    lists them; each field's type is the ROS one."""
    model: str = parameter("", "checkpoint", default_text="the bundled model", read_only=True,
                           metavar="CKPT")
    device: str = parameter(DEFAULT_DEVICE, "where the model runs: cpu, cuda, or auto (CUDA "
                            "when present)", read_only=True, choices=DEVICES)
    map: str = parameter("", "map file (.json, .yaml, .graph)", default_text="none: it is "
                         "required", read_only=True, metavar="FILE")
    start: str = parameter("", "the robot's current node, e.g. O-0; also set by ~/start and the "
                           "pose topic", default_text="unknown", metavar="NODE")
    decoder: str = parameter(DEFAULT_DECODER, "the decoder", choices=DECODERS)
    frame_id: str = parameter("map", "frame of ~/plan_markers, ~/path and ~/goal (on a "
                              "building each storey's is FRAME_level<L>)", metavar="FRAME")
    alternatives: int = parameter(DEFAULT_ALTERNATIVES, "plans each answer lists, the plan "
                                  "itself first", metavar="K", range=ALTERNATIVES)
    pose_topic: str = parameter("~/initialpose", "PoseWithCovarianceStamped topic whose poses "
                                "set the start from the robot's pose (e.g. /initialpose, "
                                "/amcl_pose; '' none)", read_only=True, metavar="TOPIC")
    tf_base_frame: str = parameter("", "take each instruction's start from the TF transform "
                                   "frame_id -> this frame (e.g. base_link; needs tf2_ros from "
                                   "a ROS 2 distribution)", default_text="none", read_only=True,
                                   metavar="FRAME")
    closed: str = parameter("", CLOSURE_HELP + "; several separated by commas; a change plans "
                            "the last instruction again", default_text="none", metavar="TOKENS")
    publish_guesses: bool = parameter(False, "send plans that are mostly a guess (too few known "
                                      "words say where to go) on ~/path and ~/goal too")


@dataclass(frozen=True)
class NodeParameter:
    """One parameter of the node and its flag (``--<name with dashes>``), read off its option
    field (of NodeParameters, or DecodeSpec for beam search's)."""
    name: str
    type: str                        # the field's: "str", "int", "float" or "bool"
    help: str                        # the flag's help and the parameter's description
    default: Any                     # the node's where no flag gives one; its type is the ROS one
    meta: Mapping                    # the field's metadata: config.option's and parameter()'s

    @classmethod
    def of(cls, f: dataclasses.Field, default=dataclasses.MISSING, help: str | None = None
           ) -> "NodeParameter":
        return cls(f.name, str(f.type), help or f.metadata["help"],
                   f.default if default is dataclasses.MISSING else default, f.metadata)

    choices = property(lambda self: self.meta.get("choices"))
    range = property(lambda self: self.meta.get("range"))
    read_only = property(lambda self: self.meta.get("read_only", False))
    metavar = property(lambda self: self.meta.get("metavar"))
    default_text = property(lambda self: self.meta.get("default_text"))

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
        """Why ``value`` may not be this parameter's, or None. rclpy keeps each parameter's
        type, so what is left to check is its choices and its range (config.value_problem)."""
        why = value_problem(self.type, self.meta, value) if self.choices or self.range else None
        if why is None:
            return None
        if self.choices:
            return f"unknown {self.name} {value!r} (expected one of {', '.join(self.choices)})"
        return f"parameter {self.name} {why}, not {value}"


PARAMETERS = tuple(NodeParameter.of(f) for f in dataclasses.fields(NodeParameters))


def closed_tokens(value: str) -> list[str] | None:
    """The closed parameter's tokens (None: none)."""
    tokens = [t.strip() for t in (value or "").split(",") if t.strip()]
    return tokens or None


def beam_parameters(chosen: DecodeSpec) -> tuple[NodeParameter, ...]:
    """Beam search's settings as parameters, from DecodeSpec's option fields (their help and
    range), with the ``chosen`` spec's values (the flags', else the checkpoint's) as
    defaults."""
    fields = {f.name: f for f in dataclasses.fields(DecodeSpec)}
    out = []
    for name in BEAM_SETTINGS:
        f = fields[name]
        value = getattr(chosen, name)
        out.append(NodeParameter.of(f, float(value) if f.type == "float" else value,
                                    f"{f.metadata['help']} (decoder beam)"))
    return tuple(out)
