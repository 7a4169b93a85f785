"""Plots of a recorded run (read back from its MCAP): the base's path over the room with the
furniture, and the velocity commands over time with the actions marked."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from mcap.reader import make_reader

from services import topics

__all__ = ["write_run_plots"]

PLOTTED = (topics.GROUND_TRUTH, topics.MPC_COMMAND, topics.EVENTS)


def _read(path: Path, root: str) -> dict[str, list[dict]]:
    """The recorded messages of the three topics the plots draw, each by its table key."""
    wanted = {f"{root}/{t.key}": t.key for t in PLOTTED}
    out: dict[str, list[dict]] = {t.key: [] for t in PLOTTED}
    with path.open("rb") as f:
        for _schema, channel, message in make_reader(f).iter_messages(topics=list(wanted)):
            out[wanted[channel.topic]].append(json.loads(message.data))
    return out


def write_run_plots(mcap: Path, outdir: Path, root: str = "smmp") -> list[Path]:
    """The run's plots from ``mcap`` (recorded under the bus root ``root``) into ``outdir``."""
    data = _read(mcap, root)
    truths, commands, events = (data[t.key] for t in PLOTTED)
    written = []
    if truths:
        fig, ax = plt.subplots(figsize=(7, 6))
        base = np.array([t["robot"]["base"] for t in truths])
        ax.plot(base[:, 0], base[:, 1], lw=1.2, label="base path")
        last = truths[-1]
        for obj in last["objects"]:
            x, y = obj["pose"]["position"][:2]
            ax.plot(x, y, "s", ms=8)
            ax.annotate(obj["name"], (x, y), fontsize=8)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.legend()
        ax.set_title("Fig. 6 run: the robot's base path")
        p = outdir / "fig6_base_path.png"
        fig.tight_layout()
        fig.savefig(p, dpi=110)
        plt.close(fig)
        written.append(p)
    if commands:
        fig, ax = plt.subplots(figsize=(10, 4))
        t = np.array([c["stamp"] for c in commands])
        u = np.array([c["base"] + c["arm"] for c in commands])
        for i, name in enumerate(["vx", "vy", "wz"]):
            ax.plot(t, u[:, i], lw=1.0, label=name)
        ax.plot(t, np.abs(u[:, 3:]).max(axis=1), lw=0.8, label="max |arm|")
        for e in events:
            if e.get("kind") == "action_start":
                ax.axvline(e["stamp"], c="gray", lw=0.5)
                ax.text(
                    e["stamp"],
                    ax.get_ylim()[1] * 0.9,
                    e["data"].get("action", ""),
                    rotation=90,
                    fontsize=6,
                    va="top",
                )
        ax.set_xlabel("t (s)")
        ax.set_ylabel("command (m/s, rad/s)")
        ax.legend(fontsize=7)
        p = outdir / "fig6_commands.png"
        fig.tight_layout()
        fig.savefig(p, dpi=110)
        plt.close(fig)
        written.append(p)
    return written
