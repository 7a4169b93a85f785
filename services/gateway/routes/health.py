"""``/healthz``: each service, and whether its liveliness token is up."""

from __future__ import annotations

from fastapi import APIRouter, Depends

from schemas import HealthView
from services.gateway.bridge import GatewayBridge
from services.gateway.deps import bridge

router = APIRouter(tags=["health"])


@router.get("/healthz", response_model=HealthView)
def healthz(b: GatewayBridge = Depends(bridge)) -> HealthView:
    services = b.health()
    return HealthView(ok=all(services.values()), services=services)
