"""``/v1/goals``: submit a goal (PDDL facts) and follow it."""

from __future__ import annotations

from fastapi import APIRouter, Depends, HTTPException, status
from pydantic import Field

from schemas import GoalAccepted, GoalView, parse_fact
from schemas.base import Message
from services.core.goals import GoalError, check_goal
from services.gateway.bridge import GatewayBridge
from services.gateway.deps import bridge
from services.gateway.views import goal_view

router = APIRouter(prefix="/v1/goals", tags=["goals"])


class GoalBody(Message):
    schema_name = "smmp.rest.GoalBody"
    facts: list[str] = Field(
        min_length=1, max_length=64, examples=[["(on tea_can tea_table)", "(closed cabinet)"]]
    )


@router.post(
    "",
    status_code=status.HTTP_202_ACCEPTED,
    response_model=GoalAccepted,
    responses={
        422: {"description": "a fact names an unknown predicate or object"},
        503: {"description": "the task planner does not answer"},
    },
)
def submit_goal(body: GoalBody, b: GatewayBridge = Depends(bridge)) -> GoalAccepted:
    try:
        for fact in body.facts:
            parse_fact(fact)
        facts = check_goal(b.scene, body.facts)
    except (GoalError, ValueError) as err:
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, str(err)) from None
    accepted = b.submit_goal(facts)
    if not accepted.accepted:
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, accepted.reason)
    return accepted


@router.get("/{goal_id}", response_model=GoalView, responses={404: {"description": "no such goal"}})
def get_goal(goal_id: str, b: GatewayBridge = Depends(bridge)) -> GoalView:
    goal = b.goal(goal_id)
    if goal is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"unknown goal {goal_id!r}")
    return goal_view(goal)
