"""``/v1/events``: server-sent events of plans, replans, actions, interventions, collisions
and goal status. Each event has an id; a client that reconnects with ``Last-Event-ID``
first gets what it missed (as far as the gateway remembers), then the live stream."""

from __future__ import annotations

import json
from collections.abc import AsyncIterator

from fastapi import APIRouter, Depends, Header
from fastapi.sse import EventSourceResponse, ServerSentEvent

from services.gateway.bridge import GatewayBridge, StreamItem
from services.gateway.deps import bridge

router = APIRouter(prefix="/v1/events", tags=["events"])

RETRY_MS = 1000  # how soon a browser's EventSource reconnects


def _sse(item: StreamItem) -> ServerSentEvent:
    return ServerSentEvent(raw_data=json.dumps(item.data), event=item.kind, id=item.id)


@router.get("", response_class=EventSourceResponse)
async def events(
    last_event_id: str | None = Header(default=None, max_length=64),
    b: GatewayBridge = Depends(bridge),
) -> AsyncIterator[ServerSentEvent]:
    queue, backlog = b.add_listener(last_event_id)
    try:
        yield ServerSentEvent(comment="connected", retry=RETRY_MS)
        for item in backlog:
            yield _sse(item)
        while True:
            yield _sse(await queue.get())
    finally:
        b.remove_listener(queue)
