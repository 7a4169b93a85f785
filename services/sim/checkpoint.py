"""The simulated world survives its own restart: a checkpoint of everything that moves.

The simulator stands in for a real world, which does not jump back to the scene file when a
process dies. So it writes the robot, every object's pose and joints, what the gripper holds
(and how), the pedestrians, the clock and the run's *epoch* to one JSON file, atomically and
durably, at a steady rate and after every attach, detach and intervention. A simulator that
restarts within the same run (``SMMP_RUN_ID``, set by the launcher) resumes from it with the
next epoch, so that every consumer can tell a state from before the restart from a new one.
"""

from __future__ import annotations

import contextlib
import logging
import os
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from schemas import GroundTruth
from services.core.se3 import pose_to_se3, se3_to_pose_lists
from services.sim.attachments import Attachment
from services.sim.pedestrians import Pedestrian
from services.sim.world import World

__all__ = ["WorldCheckpoint", "load_checkpoint", "restore", "save_checkpoint", "snapshot"]

log = logging.getLogger("smmp.sim.checkpoint")


class HeldState(BaseModel):
    """The grasp: ``link`` of ``object`` at ``offset`` (xyz, quaternion xyzw) in the TCP frame."""

    model_config = ConfigDict(extra="forbid")
    object: str
    link: str
    position: list[float] = Field(min_length=3, max_length=3)
    orientation: list[float] = Field(min_length=4, max_length=4)
    articulated: bool


class WorldCheckpoint(BaseModel):
    """Everything that moves, as of ``truth.stamp``; version 1 of the file format."""

    model_config = ConfigDict(extra="forbid")
    format: int = 1
    scene: str
    run_id: str
    epoch: int = Field(ge=0)
    truth: GroundTruth
    held: HeldState | None = None
    pedestrian_speeds: dict[str, float] = Field(default_factory=dict)


def snapshot(world: World, scene: str, run_id: str, epoch: int) -> WorldCheckpoint:
    held = None
    if (att := world.attachment) is not None:
        position, orientation = se3_to_pose_lists(att.offset)
        held = HeldState(
            object=att.object,
            link=att.link,
            position=position,
            orientation=orientation,
            articulated=att.articulated,
        )
    return WorldCheckpoint(
        scene=scene,
        run_id=run_id,
        epoch=epoch,
        truth=world.ground_truth(),
        held=held,
        pedestrian_speeds={p.id: p.speed for p in world.pedestrians.values()},
    )


def save_checkpoint(checkpoint: WorldCheckpoint, path: Path) -> None:
    """Write beside, fsync, rename over, fsync the folder: the old file or the new, never half."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    try:
        with tmp.open("wb") as f:
            f.write(checkpoint.model_dump_json().encode())
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
        folder = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(folder)
        finally:
            os.close(folder)
    except OSError:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise


def load_checkpoint(path: Path, scene: str, run_id: str) -> WorldCheckpoint | None:
    """The checkpoint of this scene and run, or None (none yet, another run, unreadable)."""
    if not path.exists():
        return None
    try:
        checkpoint = WorldCheckpoint.model_validate_json(path.read_text())
    except (OSError, ValueError) as err:
        log.warning("checkpoint %s is unreadable (%s): starting from the scene", path, err)
        return None
    if checkpoint.scene != scene or checkpoint.run_id != run_id:
        return None
    return checkpoint


def restore(world: World, checkpoint: WorldCheckpoint) -> None:
    """Put ``world`` back where the checkpoint says it was."""
    truth = checkpoint.truth
    world.time, world.step_index = truth.stamp, truth.step
    world.base = np.array(truth.robot.base, float)
    world.arm = np.array(truth.robot.arm, float)
    # the drives were moving; they ramp down from there unless the controller commands again
    world.base_velocity = np.array(truth.robot.base_velocity, float)
    world.arm_velocity = np.array(truth.robot.arm_velocity, float)
    world.set_command(np.zeros(3), np.zeros(6))
    for obj in truth.objects:
        world.poses[obj.name] = pose_to_se3(obj.pose.position, obj.pose.orientation)
        world.joints[obj.name] = dict(obj.joints)
        world._moved(obj.name)
    world.pedestrians = {
        p.id: Pedestrian(
            p.id,
            np.array(p.position, float),
            np.array(p.velocity, float),
            radius=p.radius,
            height=p.height,
            waypoints=[np.array(w, float) for w in p.waypoints],
            speed=checkpoint.pedestrian_speeds.get(p.id, 0.5),
        )
        for p in truth.pedestrians
    }
    held = checkpoint.held
    world.attachment = None
    if held is not None:
        offset = pose_to_se3(held.position, held.orientation)
        world.attachment = Attachment(held.object, held.link, offset, held.articulated)
