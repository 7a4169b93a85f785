"""``/healthz`` against a crash loop: a token that keeps coming back is not a service that is up."""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from services.bus import Bus, BusSettings
from services.core.scene import load_scene
from services.gateway.app import create_app
from services.gateway.bridge import GatewayBridge
from services.gateway.liveness import LivenessTracker
from services.gateway.settings import GatewaySettings
from tests.conftest import wait_for

LOOPBACK = "http://127.0.0.1:8080"


class FakeClock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_a_token_back_after_a_loss_counts_only_once_it_has_stayed_up():
    clock = FakeClock()
    tracker = LivenessTracker(stable_after=10.0, clock=clock)
    assert tracker.status(["mpc"])["mpc"].state == "down"
    tracker.on_change("mpc", True)
    assert tracker.status(["mpc"])["mpc"].healthy  # a first start counts at once
    for crash in range(1, 4):  # crash, restart, crash again 2 s later...
        tracker.on_change("mpc", False)
        clock.now += 1.0
        assert not tracker.status(["mpc"])["mpc"].up
        tracker.on_change("mpc", True)
        clock.now += 2.0
        status = tracker.status(["mpc"])["mpc"]
        assert status.up and not status.healthy and status.lost == crash
        assert status.state.startswith(f"restarting: token lost {crash} times")
    clock.now += 8.0  # stayed up 10 s: up again, the losses remembered
    assert tracker.status(["mpc"])["mpc"].healthy
    tracker.on_change("mpc", True)  # a repeated report does not restart the clock
    assert tracker.status(["mpc"])["mpc"].healthy


@pytest.mark.service
def test_healthz_names_a_service_whose_token_keeps_coming_back(router, client):
    bridge = GatewayBridge(client, load_scene("household"), stable_after=1.5)
    with TestClient(create_app(bridge, GatewaySettings()), base_url=LOOPBACK) as http:

        def perception() -> dict:
            body = http.get("/healthz").json()
            return {"up": body["services"]["perception"], "state": body["states"]["perception"]}

        for _ in range(3):  # a process that starts, declares its token, and dies
            fake = Bus(BusSettings(mode="client", connect=router.listen), "perception")
            fake.declare_token("perception")
            wait_for(lambda: not perception()["state"].startswith("down"), 5, "the token")
            fake.close()
            wait_for(lambda: perception()["state"].startswith("down"), 5, "the token to go")
        fake = Bus(BusSettings(mode="client", connect=router.listen), "perception")
        try:
            fake.declare_token("perception")
            wait_for(lambda: perception()["state"].startswith("restarting"), 5, "restarting")
            resp = http.get("/healthz")
            assert resp.status_code == 503 and resp.json()["services"]["perception"] is False
            assert "token lost 3 times" in resp.json()["states"]["perception"]
            # it stays up: it is up again
            wait_for(lambda: perception() == {"up": True, "state": "up"}, 10, "stable")
        finally:
            fake.close()
