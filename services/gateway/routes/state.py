"""``/v1/state``: facts, tracked objects, the robot, the pedestrians, the latest goal, and the
executed action's planned and predicted base paths."""

from __future__ import annotations

from fastapi import APIRouter, Depends

from schemas import StateView
from services.gateway.bridge import GatewayBridge
from services.gateway.deps import bridge
from services.gateway.views import goal_view

router = APIRouter(prefix="/v1/state", tags=["state"])


@router.get("", response_model=StateView)
def get_state(b: GatewayBridge = Depends(bridge)) -> StateView:
    tracked, facts, goal, prediction = b.tracked, b.facts, b.goal_status, b.prediction
    predicted = []
    if prediction is not None and prediction.action_id == b.action_id and b.action_id:
        predicted = [[row[0], row[1]] for row in prediction.states]
    return StateView(
        stamp=tracked.stamp if tracked else None,
        facts=facts.facts if facts else [],
        objects=tracked.objects if tracked else [],
        robot=tracked.robot if tracked else None,
        pedestrians=tracked.pedestrians if tracked else [],
        goal=goal_view(goal) if goal is not None else None,
        action_id=b.action_id,
        plan_path=b.plan_path,
        prediction=predicted,
    )
