"""The executive, the motion planner and the MPC in one process over a simulated world: the
executive's ports as :class:`~tests.doubles.replay_ports.ReplayPorts` has them (the real
planner, the real tracker and validator rules), except that an action is executed by the real
MPC controller in closed loop with the simulator (``closed_loop.track``), not replayed."""

from __future__ import annotations

from schemas import ActionResult, Trajectory
from services.core.scene import Scene
from services.mpc.controller import Controller
from services.sim.world import World
from tests.doubles.replay_ports import ReplayPorts
from tests.harness.closed_loop import track

__all__ = ["InProcessPorts"]


class InProcessPorts(ReplayPorts):
    """Ports whose ``execute`` runs the MPC in closed loop; ``contacts`` collects every contact
    the simulator reported during the actions."""

    def __init__(self, scene: Scene, controller: Controller | None = None) -> None:
        super().__init__(scene)
        self.sim = World(scene, check_contacts=True)
        self.controller = controller or Controller(self.planner.robot, scene)
        self.contacts: list[str] = []

    def execute(self, action_id: str, trajectory: Trajectory) -> ActionResult:
        label = self.current
        self.runs[label] = self.runs.get(label, 0) + 1
        out = track(self.sim, self.controller, trajectory, limit_s=trajectory.times[-1] + 30.0)
        self.contacts += out.contacts
        return ActionResult(
            action_id=action_id,
            stamp=self.sim.time,
            success=out.success,
            reason=None if out.success else out.reason,
            position_error=out.position_error,
        )
