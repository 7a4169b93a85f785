"""The OCP's terms, one per paper equation, each in its own file: its stage parameters'
width, their numeric values from the world (:meth:`~OcpTerm.values`), and its casadi
residuals (:meth:`~OcpTerm.stage`, :meth:`~OcpTerm.terminal`). The OCP's parameter layout is
the list of terms: adding a term, or sizing a count by the scene, touches one file.

- :class:`Tracking`: Eq. 4, tracking, input smoothness and the terminal term;
- :class:`Pedestrians`: Eq. 5-7, predicted pedestrians' cylinders;
- :class:`Walls`: Eq. 8, the walls' planes;
- :class:`Furniture`: the furniture's footprints (and a held door's);
- :class:`Attachment`: Eq. 9, the held handle within reach (the base-only OCP of Alg. 1).
"""

from services.mpc.options import MpcOptions
from services.mpc.terms.attachment import ATTACH_BAND, Attachment
from services.mpc.terms.base import BarrierSlots, OcpTerm, StageSymbols, StageWorld
from services.mpc.terms.furniture import Furniture, door_footprints
from services.mpc.terms.pedestrians import Pedestrians
from services.mpc.terms.prediction import FAR, predict_pedestrians
from services.mpc.terms.tracking import Tracking
from services.mpc.terms.walls import Walls

__all__ = [
    "ATTACH_BAND",
    "FAR",
    "Attachment",
    "BarrierSlots",
    "Furniture",
    "OcpTerm",
    "Pedestrians",
    "StageSymbols",
    "StageWorld",
    "Tracking",
    "Walls",
    "door_footprints",
    "predict_pedestrians",
    "terms_for",
]


def terms_for(opts: MpcOptions, base_only: bool) -> list[OcpTerm]:
    """The whole-body OCP's terms (9 states), or the base-only one's of Alg. 1 (3 states, with
    the attachment term)."""
    nz = 3 if base_only else 9
    terms: list[OcpTerm] = [Tracking(opts, nz), Pedestrians(opts), Walls(opts), Furniture(opts)]
    if base_only:
        terms.append(Attachment(opts))
    return terms
