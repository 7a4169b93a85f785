"""``/v1/interventions``: what a person does to the world (Fig. 6)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Depends, HTTPException, status

from schemas import InterventionReply
from schemas.interventions import Intervention, RemovePedestrian
from services.gateway.bridge import GatewayBridge
from services.gateway.deps import bridge

router = APIRouter(prefix="/v1/interventions", tags=["interventions"])


@router.post(
    "",
    response_model=InterventionReply,
    responses={
        404: {"description": "no such object"},
        409: {"description": "the world refuses it (the reason says why)"},
        503: {"description": "the simulator does not answer"},
    },
)
def intervene(
    # Annotated keeps Intervention's discriminator: a 422 names the fields of its own kind
    intervention: Annotated[Intervention, Body()],
    b: GatewayBridge = Depends(bridge),
) -> InterventionReply:
    if not isinstance(intervention, RemovePedestrian) and hasattr(intervention, "object"):
        name = intervention.object
        if name not in b.scene.objects:
            raise HTTPException(
                status.HTTP_404_NOT_FOUND,
                f"unknown object {name!r}; the scene has {', '.join(sorted(b.scene.objects))}",
            )
    reply = b.intervene(intervention)
    if not reply.accepted:
        raise HTTPException(status.HTTP_409_CONFLICT, reply.reason)
    return reply
