"""The gateway stops although a client still holds its event stream open: uvicorn cancels
what is still open after the node's grace instead of waiting for every client to hang up.
(The demo's own story kept its stream open; the gateway's uvicorn thread outlived the node's
5 s join, every run.)"""

from __future__ import annotations

import argparse
import threading

import httpx

from services.gateway.node import GatewayNode
from services.launcher import free_endpoint
from services.settings import BusSettings, ServiceSettings
from tests.conftest import wait_for


def test_the_gateway_stops_with_an_event_stream_still_open(router):
    port = int(free_endpoint().rsplit(":", 1)[1])
    node = GatewayNode(
        ServiceSettings(scene="household"),
        BusSettings(mode="client", connect=router.listen),
        argparse.Namespace(host="127.0.0.1", port=port),
    )
    running = threading.Thread(target=node.run, daemon=True)
    running.start()
    url = f"http://127.0.0.1:{port}"
    wait_for(lambda: _answers(url), 30, "the gateway's /healthz")
    connected = threading.Event()

    def listen() -> None:  # a client that never hangs up
        try:
            with httpx.stream("GET", f"{url}/v1/events", timeout=None) as stream:
                for _line in stream.iter_lines():
                    connected.set()
        except httpx.HTTPError:
            pass  # the server ended the stream

    threading.Thread(target=listen, daemon=True).start()
    assert connected.wait(10), "the event stream did not open"
    node.stop()
    running.join(timeout=20)
    assert not running.is_alive(), "the node did not stop"
    assert not node.thread.is_alive(), "uvicorn still waits for the open stream"


def _answers(url: str) -> bool:
    try:
        return httpx.get(f"{url}/healthz", timeout=1).status_code in (200, 503)
    except httpx.HTTPError:
        return False
