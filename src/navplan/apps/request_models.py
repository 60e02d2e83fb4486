"""The request schema's fields (:mod:`navplan.apps.request_schema`) as pydantic types: the HTTP
service's request bodies and the MCP tools' arguments are made here, from the one declaration,
so a limit or a description changed there changes both. Types are strict (``"attention":
"yes"``, ``1`` or ``"true"`` is an error, not a guess that it means true) and a key the request
does not have is an error.

The ROS node never imports this module (nor pydantic): it checks its messages with the
schema's plain checks.
"""
from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, WithJsonSchema, create_model

from .request_schema import START_POSE, Kind, RequestField, inline_map_schema

STRICT = ConfigDict(extra="forbid", strict=True)


class StartPose(BaseModel):
    model_config = STRICT
    x: float = Field(..., allow_inf_nan=False, description="metres, map frame")
    y: float = Field(..., allow_inf_nan=False, description="metres, map frame")
    yaw: float = Field(..., allow_inf_nan=False, description="radians, counter-clockwise "
                                                            "from +x")
    level: int | None = Field(None, description="the storey the pose is on, on a building of "
                                                "several storeys (its map frame); left out on "
                                                "a map of one storey")


StartPose.__doc__ = START_POSE.description

# The runtime type stays a plain object so that navplan's own map checker gives the error
# messages (with JSON paths); the schema documents the same shape.
InlineMap = Annotated[dict[str, Any], WithJsonSchema(inline_map_schema())]


def _value_type(field: RequestField):
    """The pydantic type of a present value of ``field`` (its limits are :func:`_limits`'s)."""
    if field.kind == Kind.TOKENS:
        return list[Annotated[str, Field(max_length=field.item_length)]]
    if field.kind == Kind.CHOICE:
        return Literal[field.choices]
    return {Kind.TEXT: str, Kind.MAP_NAME: str, Kind.MAP: Union[str, InlineMap],
            Kind.INTEGER: int, Kind.NUMBER: float, Kind.BOOLEAN: bool, Kind.POSE: StartPose,
            Kind.ANY: Any}[field.kind]


def _limits(field: RequestField) -> dict:
    """pydantic's Field arguments for ``field``'s limits."""
    out: dict[str, Any] = {}
    if field.max_length is not None:
        out["max_length"] = field.max_length
    r = field.range
    if r is not None:
        out["gt" if r.lo_open else "ge"] = r.lo
        if r.hi is not None:
            out["lt" if r.hi_open else "le"] = r.hi
    if field.kind == Kind.NUMBER:
        out["allow_inf_nan"] = False
    return out


def field_type(field: RequestField, description: str | None = None):
    """``field`` as an annotated pydantic type (optional where the field is), for a model's
    field or a function's argument (an MCP tool's); ``description`` where an interface says
    more than the schema's (the default when left out)."""
    tp = _value_type(field)
    if not field.required and field.default is None and field.kind != Kind.ANY:
        tp = tp | None
    return Annotated[tp, Field(description=description or field.description, **_limits(field))]


def default_of(field: RequestField):
    """What a function's argument of ``field`` defaults to (``...``: required)."""
    return ... if field.required else field.default


def request_model(name: str, fields, descriptions: dict[str, str] | None = None
                  ) -> type[BaseModel]:
    """A strict pydantic model of the request ``fields``, in their order; ``descriptions``: an
    interface's own words for some of them."""
    said = descriptions or {}
    # (fields given at run time: pydantic's overloads of create_model cannot see them)
    return create_model(name, __config__=STRICT, **{  # type: ignore[call-overload]
        f.name: (field_type(f, said.get(f.name)), default_of(f)) for f in fields})
