"""Dependencies of the routes: the bridge to the bus and the bearer-token check."""

from __future__ import annotations

from fastapi import Depends, HTTPException, Request, status
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from services.gateway.bridge import GatewayBridge
from services.gateway.guard import token_ok

__all__ = ["bearer", "bridge", "require_token"]

# declares the scheme in OpenAPI; the check itself is token_ok, here and in the EdgeGuard
bearer = HTTPBearer(auto_error=False, description="SMMP_GATEWAY_TOKEN; required off loopback")


def bridge(request: Request) -> GatewayBridge:
    return request.app.state.bridge


def require_token(
    request: Request, credentials: HTTPAuthorizationCredentials | None = Depends(bearer)
) -> None:
    header = f"Bearer {credentials.credentials}" if credentials else None
    if not token_ok(request.app.state.settings, header):
        raise HTTPException(
            status.HTTP_401_UNAUTHORIZED,
            "a valid bearer token is required",
            headers={"WWW-Authenticate": "Bearer"},
        )
