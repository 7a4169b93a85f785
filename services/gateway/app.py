"""The REST front door: FastAPI, versioned under /v1, OpenAPI at /openapi.json."""

from __future__ import annotations

from fastapi import Depends, FastAPI, Request
from fastapi.encoders import jsonable_encoder
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, RedirectResponse
from fastapi.staticfiles import StaticFiles

from services.bus import RemoteError
from services.gateway.bridge import GatewayBridge, ServiceUnavailable
from services.gateway.deps import bearer
from services.gateway.guard import CONSOLE_DIR, EdgeGuard
from services.gateway.routes import events, floor_plan, goals, health, interventions, state
from services.gateway.settings import GatewaySettings

__all__ = ["create_app"]

MAX_MESSAGE = 200  # characters of one validation message: a huge input is not echoed back


def create_app(bridge: GatewayBridge, settings: GatewaySettings) -> FastAPI:
    app = FastAPI(
        title="smmp",
        version="1",
        description="Dynamic sequential mobile manipulation on Virtual Kinematic Chains: goals, "
        "interventions, state and events.",
        max_body_size=settings.max_body_bytes,
    )
    app.state.bridge = bridge
    app.state.settings = settings
    app.add_middleware(EdgeGuard, settings=settings)
    for module in (goals, interventions, state, floor_plan, events, health):
        # the EdgeGuard checks the token on every route; this declares it in OpenAPI
        app.include_router(module.router, dependencies=[Depends(bearer)])

    # the console: static files, no data in them (the data routes want the token)
    app.mount("/console", StaticFiles(directory=CONSOLE_DIR), name="console")

    @app.get("/", include_in_schema=False)
    def console() -> FileResponse:
        return FileResponse(CONSOLE_DIR / "index.html")

    @app.get("/console", include_in_schema=False)
    def console_folder() -> RedirectResponse:
        return RedirectResponse("/")

    @app.exception_handler(RequestValidationError)
    async def named_validation_error(_request: Request, exc: RequestValidationError):
        # name every offending field in one sentence; never echo the input (it may be huge,
        # or a NaN that JSON cannot carry)
        fields = [".".join(str(p) for p in e["loc"] if p != "body") or "body" for e in exc.errors()]
        message = (
            "invalid "
            + ", ".join(dict.fromkeys(fields))[:MAX_MESSAGE]
            + ": "
            + "; ".join(e["msg"][:MAX_MESSAGE] for e in exc.errors()[:3])
        )
        errors = [
            {"loc": e["loc"], "msg": e["msg"][:MAX_MESSAGE], "type": e["type"]}
            for e in exc.errors()[:10]
        ]
        return JSONResponse(
            status_code=422, content=jsonable_encoder({"detail": message, "errors": errors})
        )

    @app.exception_handler(ServiceUnavailable)
    async def service_unavailable(_request: Request, exc: ServiceUnavailable):
        # any route whose answer needs a service that does not answer
        return JSONResponse(status_code=503, content={"detail": str(exc)})

    @app.exception_handler(RemoteError)
    async def service_refused(_request: Request, exc: RemoteError):
        # a service answered with an error the route did not expect: theirs, not the client's
        return JSONResponse(status_code=502, content={"detail": exc.message[:MAX_MESSAGE]})

    return app
