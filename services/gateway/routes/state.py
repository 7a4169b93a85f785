"""``/v1/state``: facts, tracked objects, the robot and the pedestrians."""

from __future__ import annotations

from fastapi import APIRouter, Depends

from schemas import StateView
from services.gateway.bridge import GatewayBridge
from services.gateway.deps import bridge

router = APIRouter(prefix="/v1/state", tags=["state"])


@router.get("", response_model=StateView)
def get_state(b: GatewayBridge = Depends(bridge)) -> StateView:
    tracked, facts = b.tracked, b.facts
    return StateView(
        stamp=tracked.stamp if tracked else None,
        facts=facts.facts if facts else [],
        objects=tracked.objects if tracked else [],
        robot=tracked.robot if tracked else None,
        pedestrians=tracked.pedestrians if tracked else [],
    )
