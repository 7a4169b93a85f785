"""``/v1/events``: server-sent events of plans, replans, actions, interventions, collisions
and goal status."""

from __future__ import annotations

import asyncio
import json

from fastapi import APIRouter, Depends, Request
from fastapi.responses import StreamingResponse

from services.gateway.bridge import GatewayBridge
from services.gateway.deps import bridge

router = APIRouter(prefix="/v1/events", tags=["events"])


@router.get(
    "", response_class=StreamingResponse, responses={200: {"content": {"text/event-stream": {}}}}
)
async def events(request: Request, b: GatewayBridge = Depends(bridge)) -> StreamingResponse:
    queue = b.add_listener()

    async def stream():
        try:
            yield ": connected\n\n"
            while not await request.is_disconnected():
                try:
                    event = await asyncio.wait_for(queue.get(), timeout=5.0)
                except TimeoutError:
                    yield ": keep-alive\n\n"
                    continue
                yield f"event: {event.get('kind', 'message')}\ndata: {json.dumps(event)}\n\n"
        finally:
            b.remove_listener(queue)

    return StreamingResponse(
        stream(), media_type="text/event-stream", headers={"Cache-Control": "no-cache"}
    )
