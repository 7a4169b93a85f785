"""Plots of a recorded run, from its MCAP alone (``smmp plot RECORDING.mcap``).

- ``room.png``: the room from above as the planners see it (walls, furniture footprints, the
  surfaces things stand on, each door's swing), the base path coloured by action with the
  robot's footprint where each action starts and ends, interventions and replans numbered
  where the robot was when they happened, and the pedestrians' tracks;
- ``commands.png`` (Fig. 5c-d): the base pose and arm joints over time, and the velocity
  commands against Table I's limits, the actions shaded;
- ``distances.png`` (Fig. 5e-f, when people were in the room): each robot sphere's distance
  to the nearest pedestrian over time.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle, Polygon
from mcap.reader import make_reader

from services import topics
from services.core.floor_plan import floor_plan
from services.core.robot_model import RobotModel, load_robot
from services.core.scene import Scene, load_scene
from services.core.se3 import pose_to_se3
from services.core.table1 import TABLE_I

__all__ = ["Recording", "read_recording", "write_run_plots"]

PLOTTED = (topics.GROUND_TRUTH, topics.MPC_COMMAND, topics.EVENTS)
MARKED = {"intervention": ("v", "tab:red"), "replan": ("D", "tab:purple")}
ROLE_STYLE = {
    "wall": {"facecolor": "#90a4ae", "edgecolor": "none"},
    "furniture": {"facecolor": "#d7ccc8", "edgecolor": "#8d6e63"},
    "articulated": {"facecolor": "#bcaaa4", "edgecolor": "#5d4037"},
    "movable": {"facecolor": "#2e7d32", "edgecolor": "none"},
}
JOINTS = ["q1", "q2", "q3", "q4", "q5", "q6"]


@dataclass
class Recording:
    """What the plots read of a recording: ground truth, commands and events (JSON dicts), and
    the scene it was made in."""

    scene: str
    truths: list[dict] = field(default_factory=list)
    commands: list[dict] = field(default_factory=list)
    events: list[dict] = field(default_factory=list)

    def spans(self) -> list[tuple[str, float, float]]:
        """(action, start, end) of each action, in simulation time (s)."""
        out, open_ = [], {}
        for e in self.events:
            ident = e.get("data", {}).get("action_id")
            if e["kind"] == "action_start":
                open_[ident] = (e["data"].get("action", e["message"]), e["stamp"])
            elif e["kind"] == "action_end" and ident in open_:
                name, start = open_.pop(ident)
                out.append((name, start, e["stamp"]))
        end = self.truths[-1]["stamp"] if self.truths else 0.0
        out += [(name, start, end) for name, start in open_.values()]
        return sorted(out, key=lambda s: s[1])


def read_recording(path: Path, scene: str | None = None) -> Recording:
    """The recording at ``path``; ``scene`` overrides the one its metadata names."""
    with Path(path).open("rb") as f:
        reader = make_reader(f)
        meta = {m.name: m.metadata for m in reader.iter_metadata()}.get("smmp", {})
    root = meta.get("root", "smmp")
    where = meta.get("scene_file")
    name = scene or (where if where and Path(where).exists() else meta.get("scene", "household"))
    rec = Recording(name)
    wanted = {f"{root}/{t.key}": t for t in PLOTTED}
    lists = {
        topics.GROUND_TRUTH: rec.truths,
        topics.MPC_COMMAND: rec.commands,
        topics.EVENTS: rec.events,
    }
    with Path(path).open("rb") as f:
        for _schema, channel, message in make_reader(f).iter_messages(topics=list(wanted)):
            lists[wanted[channel.topic]].append(json.loads(message.data))
    for items in lists.values():
        items.sort(key=lambda m: m.get("stamp", 0.0))
    return rec


def _at(truths: list[dict], stamps: np.ndarray, t: float) -> dict:
    return truths[min(int(np.searchsorted(stamps, t)), len(truths) - 1)]


def _q(truth: dict) -> np.ndarray:
    return np.concatenate([truth["robot"]["base"], truth["robot"]["arm"]])


def _draw_room(ax, scene: Scene, truth: dict) -> None:
    poses = {
        o["name"]: pose_to_se3(o["pose"]["position"], o["pose"]["orientation"])
        for o in truth["objects"]
    }
    joints = {o["name"]: o.get("joints", {}) for o in truth["objects"]}
    plan = floor_plan(scene, poses, joints)
    for f in sorted(plan.footprints, key=lambda f: (f.role == "movable", f.top)):
        style = ROLE_STYLE[f.role]
        if f.circle is not None:
            ax.add_patch(Circle(f.circle[:2], f.circle[2], lw=0.8, zorder=2, **style))
        else:
            ax.add_patch(Polygon(f.polygon, closed=True, lw=0.8, zorder=1, **style))
    for s in plan.surfaces:
        ax.add_patch(Polygon(s.polygon, closed=True, fill=False, ls="--", lw=0.6, ec="#6d4c41"))
    for w in plan.swings:
        xy = np.array(w.path)
        ax.plot(xy[:, 0], xy[:, 1], ":", c="#5d4037", lw=1.0)
    named = set()
    for f in plan.footprints:
        if f.role in ("wall", "robot") or f.owner in named:
            continue
        named.add(f.owner)
        at = f.circle[:2] if f.circle else np.mean(f.polygon, axis=0)
        ax.annotate(f.owner, at, fontsize=7, ha="center", va="center", zorder=5)
    x0, y0, x1, y1 = plan.bounds
    ax.set_xlim(x0 - 0.2, x1 + 0.2)
    ax.set_ylim(y0 - 0.2, y1 + 0.2)


def _footprint(ax, robot: RobotModel, truth: dict, color, ls: str) -> None:
    """The robot's spheres seen from above, as outlines (``ls``: solid at an action's end)."""
    centers = robot.sphere_centers(_q(truth))
    for c, r in zip(centers, robot.sphere_radii, strict=True):
        ax.add_patch(Circle(c[:2], r, fill=False, ec=color, ls=ls, lw=0.5, alpha=0.6, zorder=3))


def room_plot(rec: Recording, scene: Scene, robot: RobotModel, path: Path) -> None:
    fig, ax = plt.subplots(figsize=(8, 7))
    truths = rec.truths
    stamps = np.array([t["stamp"] for t in truths])
    base = np.array([t["robot"]["base"] for t in truths])
    _draw_room(ax, scene, truths[0])
    ax.plot(base[:, 0], base[:, 1], c="0.6", lw=0.8, label="base path (idle)")
    colors = plt.get_cmap("tab10")
    for k, (name, start, end) in enumerate(rec.spans()):
        inside = (stamps >= start) & (stamps <= end)
        if not inside.any():
            continue
        c = colors(k % 10)
        ax.plot(base[inside, 0], base[inside, 1], c=c, lw=2.0, label=f"{k + 1}. {name}", zorder=4)
        _footprint(ax, robot, _at(truths, stamps, start), c, ":")
        _footprint(ax, robot, _at(truths, stamps, end), c, "-")
    for o in truths[-1]["objects"]:  # where the things that moved ended
        first = next(f for f in truths[0]["objects"] if f["name"] == o["name"])
        x, y = o["pose"]["position"][:2]
        if np.hypot(x - first["pose"]["position"][0], y - first["pose"]["position"][1]) > 0.05:
            ax.plot(x, y, "o", mfc="none", mec="#2e7d32", ms=9, mew=1.5, zorder=6)
            ax.annotate(
                f"{o['name']} (end)",
                (x, y),
                xytext=(6, -10),
                fontsize=7,
                textcoords="offset points",
                color="#2e7d32",
            )
    tracks: dict[str, list] = {}
    for t in truths:
        for p in t.get("pedestrians", []):
            tracks.setdefault(p["id"], []).append(p["position"])
    for ident, xy in tracks.items():
        xy = np.array(xy)
        ax.plot(xy[:, 0], xy[:, 1], "--", c="tab:red", lw=1.0, zorder=4)
        ax.plot(*xy[0], "o", c="tab:red", ms=4)
        ax.annotate(ident, xy[0], fontsize=7, color="tab:red")
    counts = dict.fromkeys(MARKED, 0)
    for e in rec.events:
        if e["kind"] in MARKED:
            counts[e["kind"]] += 1
            marker, c = MARKED[e["kind"]]
            x, y = _at(truths, stamps, e["stamp"])["robot"]["base"][:2]
            ax.plot(x, y, marker, c=c, ms=8, zorder=6)
            ax.annotate(
                f"{e['kind'][0].upper()}{counts[e['kind']]}",
                (x, y),
                xytext=(5, 5),
                fontsize=8,
                textcoords="offset points",
                color=c,
                zorder=6,
            )
    for kind, (marker, c) in MARKED.items():
        ax.plot([], [], marker, c=c, ls="none", label=f"{kind} (where the robot was)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{scene.name}: the run from above ({stamps[-1]:.0f} s simulated)")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def _shade(ax, rec: Recording) -> None:
    for k, (_name, start, end) in enumerate(rec.spans()):
        ax.axvspan(start, end, color=plt.get_cmap("tab10")(k % 10), alpha=0.08, lw=0)
        ax.text(start, 0.01, f"{k + 1}", transform=ax.get_xaxis_transform(), fontsize=7)


def commands_plot(rec: Recording, path: Path) -> None:
    """Fig. 5c-d: the trajectory and the velocity commands, with Table I's limits."""
    fig, (a, b, c) = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    t = np.array([s["stamp"] for s in rec.truths])
    z = np.array([_q(s) for s in rec.truths])
    for i, name in enumerate(["x (m)", "y (m)", "theta (rad)"]):
        a.plot(t, z[:, i], label=name)
    for i, name in enumerate(JOINTS):
        a.plot(t, z[:, 3 + i], lw=0.7, alpha=0.7, label=name)
    a.set_ylabel("position")
    a.legend(ncol=5, fontsize=7)
    if rec.commands:
        tc = np.array([s["stamp"] for s in rec.commands])
        u = np.array([s["base"] + s["arm"] for s in rec.commands])
        for i, name in enumerate(["vx", "vy"]):
            b.plot(tc, u[:, i], lw=1.0, label=name)
        b.plot(tc, u[:, 2], lw=1.0, label="wz (rad/s)")
        for i, name in enumerate(JOINTS):
            c.plot(tc, u[:, 3 + i], lw=0.8, label=name)
    for limit, label in ((TABLE_I.linear_pick, "pick"), (TABLE_I.linear_place, "place")):
        for sign in (1, -1):
            b.axhline(sign * limit, ls=":", c="k", lw=0.7)
        b.text(
            t[-1],
            limit,
            f"Table I linear ({label}) {limit} m/s",
            fontsize=6,
            va="bottom",
            ha="right",
        )
    for sign in (1, -1):
        c.axhline(sign * TABLE_I.angular, ls=":", c="k", lw=0.7)
    c.text(
        t[-1],
        TABLE_I.angular,
        f"Table I angular {TABLE_I.angular} rad/s",
        fontsize=6,
        va="bottom",
        ha="right",
    )
    b.set_ylabel("base (m/s, rad/s)")
    c.set_ylabel("arm (rad/s)")
    c.set_xlabel("t (s, simulated)")
    for ax in (a, b, c):
        _shade(ax, rec)
    b.legend(ncol=3, fontsize=7)
    c.legend(ncol=6, fontsize=7)
    a.set_title("the trajectory and the velocity commands (Fig. 5c-d)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def distances_plot(rec: Recording, robot: RobotModel, path: Path) -> bool:
    """Fig. 5e-f: each sphere's distance to the nearest pedestrian; False if nobody came."""
    t, rows = [], []
    for s in rec.truths:
        people = s.get("pedestrians", [])
        if not people:
            continue
        centers = robot.sphere_centers(_q(s))[:, :2]
        gaps = [
            np.linalg.norm(centers - np.array(p["position"]), axis=1)
            - robot.sphere_radii
            - p.get("radius", 0.25)
            for p in people
        ]
        t.append(s["stamp"])
        rows.append(np.min(gaps, axis=0))
    if not rows:
        return False
    d = np.array(rows)
    fig, ax = plt.subplots(figsize=(10, 4))
    for k in range(d.shape[1]):
        ax.plot(t, d[:, k], ".", ms=1.5, label=f"sphere {k}" if k < 6 else None)
    ax.plot(t, d.min(axis=1), "k-", lw=1.0, label="closest sphere")
    ax.axhline(0.0, c="r", lw=0.8)
    ax.set_xlabel("t (s, simulated)")
    ax.set_ylabel("distance to the nearest pedestrian (m)")
    ax.set_title("each sphere of the robot and the people (Fig. 5e-f)")
    _shade(ax, rec)
    ax.legend(fontsize=7, ncol=4)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def write_run_plots(mcap: Path, outdir: Path, scene: str | None = None) -> list[Path]:
    """The run's plots from ``mcap`` into ``outdir``; the paths written."""
    rec = read_recording(mcap, scene)
    if not rec.truths:
        return []
    loaded = load_scene(rec.scene)
    robot = load_robot(loaded.robot.urdf, loaded.robot.spheres)
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    written = [outdir / "room.png", outdir / "commands.png"]
    room_plot(rec, loaded, robot, written[0])
    commands_plot(rec, written[1])
    if distances_plot(rec, robot, outdir / "distances.png"):
        written.append(outdir / "distances.png")
    return written
