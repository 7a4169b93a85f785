"""Dependencies of the routes: the bridge to the bus and the bearer-token check."""

from __future__ import annotations

import secrets

from fastapi import Header, HTTPException, Request, status

from services.gateway.bridge import GatewayBridge
from services.gateway.settings import GatewaySettings

__all__ = ["bridge", "require_token"]


def bridge(request: Request) -> GatewayBridge:
    return request.app.state.bridge


def require_token(request: Request, authorization: str | None = Header(default=None)) -> None:
    settings: GatewaySettings = request.app.state.settings
    if not settings.requires_token:
        return
    expected = settings.token
    given = authorization.removeprefix("Bearer ").strip() if authorization else ""
    if not expected or not secrets.compare_digest(given, expected):
        raise HTTPException(
            status.HTTP_401_UNAUTHORIZED,
            "a valid bearer token is required",
            headers={"WWW-Authenticate": "Bearer"},
        )
