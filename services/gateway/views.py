"""What the REST routes show, built from what the bridge latched: a goal as its view, the
household from above (``/v1/map``), and the robot's intentions for ``/v1/state``."""

from __future__ import annotations

import numpy as np

from schemas import (
    FootprintView,
    GoalStatus,
    GoalView,
    MapView,
    PlanView,
    PredicateView,
    SceneObjectView,
    SurfaceView,
    SwingView,
    TrackedState,
)
from services.core.floor_plan import floor_plan
from services.core.goals import GOAL_PREDICATES
from services.core.robot_model import RobotModel
from services.core.scene import Scene
from services.core.se3 import pose_to_se3

__all__ = ["goal_view", "map_view"]


def goal_view(goal: GoalStatus) -> GoalView:
    plans = [
        PlanView(
            version=p.version,
            actions=[str(a) for a in p.actions],
            reason=p.reason,
            planning_time=p.planning_time,
        )
        for p in goal.plans
    ]
    return GoalView(
        id=goal.id,
        facts=goal.facts,
        status=goal.status,
        reason=goal.reason,
        plans=plans,
        current_action=goal.current_action,
        step=goal.action_index,
        progress=goal.progress,
    )


def map_view(scene: Scene, robot: RobotModel, tracked: TrackedState | None) -> MapView:
    """The floor plan at ``tracked`` (the scene file's poses for what is not tracked yet)."""
    poses, joints, spheres = {}, {}, None
    if tracked is not None:
        for o in tracked.objects:
            poses[o.name] = pose_to_se3(o.pose.position, o.pose.orientation)
            joints[o.name] = dict(o.joints)
        if tracked.robot is not None:
            q = np.concatenate([tracked.robot.base, tracked.robot.arm])
            spheres = (robot.sphere_centers(q), robot.sphere_radii)
    plan = floor_plan(scene, poses, joints, spheres)
    return MapView(
        scene=scene.name,
        stamp=tracked.stamp if tracked is not None else None,
        bounds=list(plan.bounds),
        footprints=[
            FootprintView(
                owner=f.owner,
                link=f.link,
                role=f.role,
                top=f.top,
                polygon=[list(p) for p in f.polygon],
                circle=list(f.circle) if f.circle is not None else None,
            )
            for f in plan.footprints
        ],
        surfaces=[
            SurfaceView(
                owner=s.owner, name=s.name, height=s.height, polygon=[list(p) for p in s.polygon]
            )
            for s in plan.surfaces
        ],
        swings=[
            SwingView(
                object=w.object,
                joint=w.joint,
                closed=w.closed,
                open=w.open,
                value=w.value,
                path=[list(p) for p in w.path],
            )
            for w in plan.swings
        ],
        objects=[
            SceneObjectView(
                name=name,
                kinds=obj.affordances,
                half_height=obj.movable.half_height if obj.movable else None,
            )
            for name, obj in scene.objects.items()
        ],
        predicates=[PredicateView(name=n, arity=a) for n, a in GOAL_PREDICATES.items()],
    )
