"""``/v1/map``: the household from above at the latest tracked state (the console's map)."""

from __future__ import annotations

from fastapi import APIRouter, Depends

from schemas import MapView
from services.gateway.bridge import GatewayBridge
from services.gateway.deps import bridge
from services.gateway.views import map_view

router = APIRouter(prefix="/v1/map", tags=["state"])


@router.get("", response_model=MapView)
def get_map(b: GatewayBridge = Depends(bridge)) -> MapView:
    return map_view(b.scene, b.robot, b.tracked)
