"""``/healthz``: each service, and whether it is up: 200 when all are, 503 (naming which are
not, and why: down, or restarting in a loop) otherwise, so a probe or a load balancer can read
the status."""

from __future__ import annotations

from fastapi import APIRouter, Depends
from fastapi.responses import JSONResponse

from schemas import HealthView
from services.gateway.bridge import GatewayBridge
from services.gateway.deps import bridge

router = APIRouter(tags=["health"])


@router.get(
    "/healthz",
    response_model=HealthView,
    responses={503: {"model": HealthView, "description": "a service is down"}},
)
def healthz(b: GatewayBridge = Depends(bridge)) -> HealthView | JSONResponse:
    services = b.health()
    view = HealthView(
        ok=all(s.healthy for s in services.values()),
        services={name: s.healthy for name, s in services.items()},
        states={name: s.state for name, s in services.items()},
    )
    if view.ok:
        return view
    return JSONResponse(status_code=503, content=view.model_dump(mode="json"))
