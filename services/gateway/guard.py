"""The gateway's edge: every request's headers are checked before any body is read.

In order: the Host header (on loopback only loopback names, against DNS rebinding), the
bearer token (every route, documentation included, when bound off loopback; only the
console's static files, which hold no data, load without it: the page then asks for the
token and sends it on every call), and for a
request that changes something, its Origin (a page of another site may not) and its
Content-Type (``application/json`` only: a page can POST ``text/plain`` without a CORS
preflight, and FastAPI would parse it as JSON all the same). A pure ASGI middleware, so the
server-sent event stream passes through untouched.
"""

from __future__ import annotations

import secrets
from pathlib import Path

from starlette.datastructures import Headers
from starlette.responses import JSONResponse
from starlette.types import ASGIApp, Receive, Scope, Send

from services.gateway.settings import LOOPBACK_NAMES, GatewaySettings

__all__ = ["CONSOLE_DIR", "EdgeGuard", "token_ok"]

UNSAFE_METHODS = frozenset({"POST", "PUT", "PATCH", "DELETE"})
CONSOLE_DIR = Path(__file__).parent / "console"
CONSOLE_FILES = frozenset({"/", *(f"/console/{p.name}" for p in CONSOLE_DIR.iterdir())})


def token_ok(settings: GatewaySettings, authorization: str | None) -> bool:
    """Whether ``authorization`` (``Bearer <token>``) carries the gateway's token. Compared as
    the bytes that were sent: ASGI decodes a header as latin-1, so encoding it back gives them
    exactly, whatever they are (a non-ASCII str would make compare_digest raise)."""
    if not settings.requires_token:
        return True
    if not settings.token or not authorization:
        return False
    scheme, _, given = authorization.partition(" ")
    if scheme.lower() != "bearer":
        return False
    return secrets.compare_digest(
        given.strip().encode("latin-1", "replace"), settings.token.encode("utf-8")
    )


def _host_name(host: str) -> str:
    """``name[:port]`` -> name (IPv6 keeps its brackets)."""
    if host.startswith("["):
        return host.split("]", 1)[0] + "]"
    return host.rsplit(":", 1)[0] if host.count(":") == 1 else host


class EdgeGuard:
    def __init__(self, app: ASGIApp, settings: GatewaySettings) -> None:
        self.app, self.settings = app, settings
        self.hosts = {*LOOPBACK_NAMES, *settings.allowed_hosts}

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        refusal = self.refuse(scope["method"], Headers(scope=scope), scope["path"])
        if refusal is None:
            return await self.app(scope, receive, send)
        status, detail = refusal
        extra = {"WWW-Authenticate": "Bearer"} if status == 401 else None
        await JSONResponse({"detail": detail}, status, headers=extra)(scope, receive, send)

    def refuse(self, method: str, headers: Headers, path: str = "") -> tuple[int, str] | None:
        """(status, reason) for a request to turn away, or None."""
        host = headers.get("host", "")
        if self.settings.loopback and _host_name(host) not in self.hosts:
            return 400, f"this gateway answers to {', '.join(sorted(self.hosts))}, not {host!r}"
        static = method in ("GET", "HEAD") and path in CONSOLE_FILES
        if not static and not token_ok(self.settings, headers.get("authorization")):
            return 401, "a valid bearer token is required"
        if method not in UNSAFE_METHODS:
            return None
        origin = headers.get("origin")
        own = {f"http://{host}", f"https://{host}"}
        if origin is not None and origin not in own | set(self.settings.allowed_origins):
            return 403, f"requests from origin {origin[:100]!r} may not change anything"
        content_type = headers.get("content-type", "").split(";")[0].strip().lower()
        if content_type != "application/json":
            return 415, "the body must be application/json"
        return None
