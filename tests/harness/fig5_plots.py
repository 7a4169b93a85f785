"""``python -m tests.harness.fig5_plots OUTDIR``: the plots of Fig. 5c-f for both scenarios, as PNG:
the trajectory and the velocity commands over time, and each sphere's distance to the
pedestrian (with the MPC, and for plain tracking)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.mpc.controller import Controller
from tests.harness.fig5 import Run, run_scenario

LABELS = ["vx", "vy", "wz", "q1", "q2", "q3", "q4", "q5", "q6"]


def kinematics_plot(run: Run, path: Path, title: str) -> None:
    t = np.array(run.times)
    Z, U = np.array(run.states), np.array(run.commands)
    fig, (a, b) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for i, name in enumerate(["x", "y", "theta"]):
        a.plot(t, Z[:, i], label=name)
    for i in range(3, 9):
        a.plot(t, Z[:, i], lw=0.8, alpha=0.7, label=f"q{i - 2}")
    a.set_ylabel("position (m, rad)")
    a.legend(ncol=5, fontsize=7)
    a.set_title(title)
    for i, name in enumerate(LABELS):
        b.plot(t, U[:, i], lw=1.0 if i < 3 else 0.7, label=name)
    b.axhline(0.5, ls=":", c="k", lw=0.6)
    b.axhline(-0.5, ls=":", c="k", lw=0.6)
    b.set_ylabel("command (m/s, rad/s)")
    b.set_xlabel("t (s)")
    b.legend(ncol=5, fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def distance_plot(run: Run, plain: Run, path: Path, title: str) -> None:
    fig, ax = plt.subplots(figsize=(9, 4))
    D = np.array(run.sphere_distances)
    for k in range(D.shape[1]):
        ax.plot(run.times, D[:, k], lw=0.8, label=f"sphere {k}" if k < 4 else None)
    ax.plot(
        plain.times,
        np.array(plain.sphere_distances).min(axis=1),
        "k--",
        lw=1.2,
        label="plain tracking (closest sphere)",
    )
    ax.axhline(0.0, c="r", lw=0.8)
    ax.set_ylim(-0.8, 3.0)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("distance to the pedestrian (m)")
    ax.set_title(title)
    ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_plots(outdir: Path) -> list[Path]:
    outdir.mkdir(parents=True, exist_ok=True)
    controller = Controller(load_robot(), load_scene("closet"))
    written = []
    for action, (kin, dist) in {"pick": ("fig5c", "fig5e"), "place": ("fig5d", "fig5f")}.items():
        run = run_scenario(action, controller, "mpc")
        plain = run_scenario(action, None, "plain", limit_s=run.times[-1])
        k_path, d_path = (
            outdir / f"{kin}_{action}_kinematics.png",
            outdir / f"{dist}_{action}_distance.png",
        )
        kinematics_plot(run, k_path, f"{action}: trajectory and velocity commands (MPC)")
        distance_plot(run, plain, d_path, f"{action}: distance from each sphere to the pedestrian")
        written += [k_path, d_path]
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tests.harness.fig5_plots", description=__doc__)
    parser.add_argument("outdir", type=Path)
    args = parser.parse_args(argv)
    for path in write_plots(args.outdir):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
