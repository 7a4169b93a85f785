"""Dependencies of the routes: the bridge to the bus, and the bearer scheme as OpenAPI
declares it (the token itself is checked by :class:`services.gateway.guard.EdgeGuard`, on every
route, before any body is read)."""

from __future__ import annotations

from fastapi import Request
from fastapi.security import HTTPBearer

from services.gateway.bridge import GatewayBridge

__all__ = ["bearer", "bridge"]

bearer = HTTPBearer(auto_error=False, description="SMMP_GATEWAY_TOKEN; required off loopback")


def bridge(request: Request) -> GatewayBridge:
    return request.app.state.bridge
