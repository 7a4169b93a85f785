"""The gateway node: the FastAPI app on uvicorn, in a thread beside the node's loop."""

from __future__ import annotations

import threading

import uvicorn

from services.core.scene import load_scene
from services.gateway.app import create_app
from services.gateway.bridge import GatewayBridge
from services.gateway.settings import GatewaySettings
from services.node import Node

__all__ = ["SHUTDOWN_GRACE", "GatewayNode"]

SHUTDOWN_GRACE = 1  # s an open request (an event stream) may hold up the shutdown


class GatewayNode(Node):
    name = "gateway"
    description = "REST front door (FastAPI): goals, interventions, state, events, health."

    @classmethod
    def add_arguments(cls, parser) -> None:
        parser.add_argument("--host", help="bind address (env SMMP_GATEWAY_HOST)")
        parser.add_argument("--port", type=int, help="port (env SMMP_GATEWAY_PORT)")

    def setup(self) -> None:
        over = {k: getattr(self.options, k, None) for k in ("host", "port")}
        self.gateway_settings = GatewaySettings(**{k: v for k, v in over.items() if v})
        s = self.gateway_settings
        if s.requires_token and not s.token:
            raise SystemExit(
                f"bound to {s.host}: set SMMP_GATEWAY_TOKEN for the mutating endpoints"
            )
        bridge = GatewayBridge(self.bus, load_scene(self.settings.scene))
        app = create_app(bridge, s)
        config = uvicorn.Config(
            app,
            host=s.host,
            port=s.port,
            log_level="warning",
            access_log=False,
            # an event stream never ends by itself: on shutdown, cancel what is still open
            # after this long (s) instead of waiting for every client to hang up (the demo
            # waited out the 5 s join below on its own story's stream)
            timeout_graceful_shutdown=SHUTDOWN_GRACE,
        )
        self.server = uvicorn.Server(config)
        self.thread = threading.Thread(target=self.server.run, name="uvicorn", daemon=True)
        self.thread.start()
        self.detail.update(url=f"http://{s.host}:{s.port}")
        self.log.info("REST on http://%s:%d (docs at /docs)", s.host, s.port)

    def teardown(self) -> None:
        self.server.should_exit = True
        self.thread.join(timeout=5)
