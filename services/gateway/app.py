"""The REST front door: FastAPI, versioned under /v1, OpenAPI at /openapi.json."""

from __future__ import annotations

from fastapi import FastAPI, Request
from fastapi.encoders import jsonable_encoder
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse

from services.gateway.bridge import GatewayBridge, ServiceUnavailable
from services.gateway.routes import events, goals, health, interventions, state
from services.gateway.settings import GatewaySettings

__all__ = ["create_app"]


def create_app(bridge: GatewayBridge, settings: GatewaySettings) -> FastAPI:
    app = FastAPI(
        title="smmp",
        version="1",
        description="Dynamic sequential mobile manipulation on Virtual Kinematic Chains: goals, "
        "interventions, state and events.",
    )
    app.state.bridge = bridge
    app.state.settings = settings
    for module in (goals, interventions, state, events, health):
        app.include_router(module.router)

    @app.exception_handler(RequestValidationError)
    async def named_validation_error(_request: Request, exc: RequestValidationError):
        # name every offending field in one sentence, as well as the structured detail
        fields = [".".join(str(p) for p in e["loc"] if p != "body") or "body" for e in exc.errors()]
        message = (
            "invalid "
            + ", ".join(dict.fromkeys(fields))
            + ": "
            + "; ".join(e["msg"] for e in exc.errors()[:3])
        )
        errors = [{k: v for k, v in e.items() if k != "ctx"} for e in exc.errors()]
        return JSONResponse(
            status_code=422, content=jsonable_encoder({"detail": message, "errors": errors})
        )

    @app.exception_handler(ServiceUnavailable)
    async def service_unavailable(_request: Request, exc: ServiceUnavailable):
        # any route whose answer needs a service that does not answer
        return JSONResponse(status_code=503, content={"detail": str(exc)})

    return app
