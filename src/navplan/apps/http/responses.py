"""The HTTP service's answers as pydantic models, for the OpenAPI schema and FastAPI's
filtering: a plan's answer (:data:`TranslateResponse`, made from the one list of answer fields)
and the error bodies of every status (:data:`ERROR_RESPONSES`)."""
from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, Field, create_model

from ...api import answer_types


class Issue(BaseModel):
    loc: str
    msg: str
    type: str


class ErrorResponse(BaseModel):
    detail: str = Field(..., description="what is wrong, in one line")
    errors: list[Issue] | None = Field(None, description="each schema violation (422 only)")


class Attention(BaseModel):
    heads: list[list[list[float]]] = Field(..., description="[head][triplet][word] weights")
    words: list[str]
    triplets: list[str] = Field(..., description="the triplets shown, 'node behavior node'")
    total_triplets: int = Field(..., description="triplets of the map")
    truncated: bool = Field(..., description="only the most attended triplets are shown")
    triplet_index: list[int] | None = Field(
        None, description="when truncated: the shown triplets' positions in the map")


class NodePose(BaseModel):
    node: str
    id: int = Field(..., description="the node's id in the map's Route Server graph "
                                     "(`navplan map export --format nav2-route`)")
    x: float = Field(..., description="metres, map frame")
    y: float = Field(..., description="metres, map frame")
    yaw: float = Field(..., description="radians, counter-clockwise from +x")


class PlacePose(BaseModel):
    name: str
    step: int = Field(..., description="the index in nodes where the plan passes the place")
    node: str
    x: float
    y: float
    yaw: float


# On a building of several storeys every pose says its storey: the same shapes with a level.
# A map of one storey's poses have no level key, so its answers are as they always were.
LEVEL = Field(..., description="the storey (its level) the pose is on: a building's answers "
                               "only; x and y are in that storey's map frame")


class NodePoseOnStorey(NodePose):
    level: int = LEVEL


class PlacePoseOnStorey(PlacePose):
    level: int = LEVEL


def either(on_storey, plain):
    """A pose with a level where it has one, else the plain pose (tried in this order, so a
    building's level is kept and a storey's answer has none)."""
    return Annotated[Union[on_storey, plain], Field(union_mode="left_to_right")]


class Alternative(BaseModel):
    behaviors: list[str]
    end_nodes: list[str]
    end_room: str | None
    probability: float = Field(..., description="the calibrated chance this plan is the right "
                                                "one")
    log_prob: float
    in_words: str


class StartPoseAnswer(BaseModel):
    x: float
    y: float
    yaw: float
    node: str = Field(..., description="the start node the pose resolved to")
    distance_m: float = Field(..., description="from the pose to that node's pose")
    how: Literal["in room", "at slot", "facing slot"]


class StartPoseAnswerOnStorey(StartPoseAnswer):
    level: int = LEVEL


def _response_model() -> type[BaseModel]:
    """The answer's schema, built from the one list of answer fields (api.answer_types), so a
    field the Result gains is in the HTTP answer too (FastAPI drops keys its model lacks).
    Only the types JSON can say more precisely than the dataclass are refined here."""
    refined = {
        "nodes": (list[Union[str, list[str]]],
                  "per step the node, or the sorted candidates where the map is ambiguous"),
        "attention": (Attention | None, "the fusion's attention weights (with attention: true)"),
        "behaviors": (list[str], "the plan: the model's behaviors (ool cf iol ...); on a "
                                 "building of several storeys also link steps KIND:LEVEL "
                                 "(lift:1: ride the lift to level 1) between the storeys' "
                                 "segments"),
        # (either() makes an Annotated union at run time, which mypy cannot read as a type)
        "poses": (list[either(NodePoseOnStorey, NodePose)] | None,  # type: ignore[misc]
                  "per node of the walk its pose in the map frame (layout maps only); on a "
                  "building each with its storey's level"),
        "route": (list[int] | None, "the walk's node ids in the map's Route Server graph"),
        "places": (list[either(PlacePoseOnStorey, PlacePose)],  # type: ignore[misc]
                   "the map's named places the walk passes (on a building with their level)"),
        "poses_note": (str | None, "why there are no poses, where there are none"),
        "in_words": (str, "the plan in words, step by step (for a person to check it)"),
        "confidence": (float, "the chance that the plan is exactly right, calibrated on dev "
                              "(GET /healthz model.calibration)"),
        "alternatives": (list[Alternative], "the plan and the next best distinct executable "
                                            "plans, the plan first"),
        "clarify": (str | None, "a question to ask where the best two plans are close "
                                "('Do you mean office 6 or office 7?'), else null"),
        "start_pose": (either(StartPoseAnswerOnStorey, StartPoseAnswer) | None,
                       "where the start came from a pose: the node it resolved to and how far "
                       "(on a building with the pose's level)"),
        "destination": (str | None, "a route's destination as it was read (POST /route)"),
        "guess": (bool, "too few known words say where to go: the plan is mostly the model's "
                        "guess (warnings says which)"),
    }
    fields: dict[str, Any] = {}
    for name, (tp, doc) in answer_types().items():
        tp, doc = refined.get(name, (tp, doc))
        # every key is always sent, null where there is nothing
        fields[name] = (tp, Field(..., description=doc))
    return create_model("TranslateResponse", **fields)


TranslateResponse = _response_model()


class LaneBudgetResponse(ErrorResponse):
    budget_s: float = Field(description="the large lane's budget for one request, seconds")
    triplets: int = Field(description="the map's size: about how many triplets it makes")


ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {
    400: {"model": ErrorResponse, "description": "the body could not be parsed at all"},
    503: {"model": ErrorResponse, "description": "the server was told to stop while working on "
                                                 "the request"},
    504: {"model": LaneBudgetResponse,
          "description": "a big inline map's request ran past the large lane's time budget "
                         "(the server's --large-timeout) and was stopped"},
    404: {"model": ErrorResponse, "description": "no registered map of that name"},
    408: {"model": ErrorResponse, "description": "the body did not all arrive in time (the "
                                                 "server's --body-timeout); the connection "
                                                 "is closed"},
    413: {"model": ErrorResponse, "description": "the body is over the size limit"},
    415: {"model": ErrorResponse, "description": "the body is said to be something other than "
                                                 "JSON (its Content-Type)"},
    422: {"model": ErrorResponse,
          "description": "the body breaks the schema, or the request cannot be translated "
                         "(unknown start node, no known word, a map with undeclared nodes, ...)"},
}
