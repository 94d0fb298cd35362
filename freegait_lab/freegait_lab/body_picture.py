"""body_picture: the hexapod walking on the MuJoCo body, drawn with matplotlib from its poses (no
OpenGL): a PNG of snapshots and an animated GIF, seen from above.

    body_picture [--strategy tripod] [--scenario headings] [--seed 0] [--slices 6]
                 [--out body.png] [--gif body.gif]

Each frame shows the body's outline, each leg from its hip through its knee to its foot, the feet
that carry load (filled) and those in the air (open), the support polygon of the loaded feet and
the ground projection of the centre of mass (a cross: green inside the polygon, red outside).
Frames are the body's poses at every control step (``MujocoHardware.watch``), in the world.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from freegait_driver.mujoco_body import Body
from freegait_gait.strategies import STRATEGIES
from freegait_lab.experiment import SCENARIOS, make_robot, run

GIF_FPS = 20
"""Frames per second of the GIF; it shows every ``GIF_EVERY``-th control step (real time at
10 ms control steps)."""
GIF_EVERY = 5


@dataclass(frozen=True)
class Frame:
    """The body at one instant, in the world [m]: ``outline`` (5, 2) the body box's corners
    (closed), ``legs`` (6, 3, 2) hip, knee and foot of each leg, ``contact`` (6,) the feet that
    carry load, ``com`` (2,) and its ``margin`` [m] (the stability margin)."""

    time: float
    outline: np.ndarray
    legs: np.ndarray
    contact: np.ndarray
    com: np.ndarray
    margin: float


class Recorder:
    """Keeps a ``Frame`` each time the hardware's ``watch`` is told."""

    def __init__(self) -> None:
        self.frames: list[Frame] = []

    def __call__(self, body: Body, contact: np.ndarray) -> None:
        d = body.data
        rot = d.xmat[body.base].reshape(3, 3)[:2, :2]
        hx, hy = body.model.geom_size[body.body_geom][:2]
        corners = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy], [hx, hy]])
        outline = corners @ rot.T + d.xpos[body.base][:2]
        legs = np.stack(
            [
                d.xpos[body.links[:, 0], :2],
                d.xpos[body.links[:, 2], :2],
                d.site_xpos[body.sites][:, :2],
            ],
            axis=1,
        )
        self.frames.append(
            Frame(
                time=float(d.time),
                outline=outline,
                legs=legs,
                contact=contact.copy(),
                com=d.subtree_com[body.base][:2].copy(),
                margin=body.stability_margin(contact),
            )
        )


def record(strategy: str, scenario: str, seed: int, slices: int) -> list[Frame]:
    """Walk ``slices`` slices of ``strategy`` on the body and keep its frames."""
    robot = make_robot("mujoco", SCENARIOS[scenario])
    robot.watch = Recorder()
    run(strategy, SCENARIOS[scenario], seed, slices, hexapod=robot)
    return robot.watch.frames


def draw(ax, frame: Frame, view: tuple[np.ndarray, np.ndarray]) -> None:
    """One frame on ``ax``, within ``view`` (lower and upper corner [m])."""
    ax.clear()
    ax.set_aspect("equal")
    ax.set_xlim(view[0][0], view[1][0])
    ax.set_ylim(view[0][1], view[1][1])
    ax.set_xticks([])
    ax.set_yticks([])
    feet = frame.legs[:, 2]
    if frame.contact.sum() >= 3:
        loaded = feet[frame.contact]
        centre = loaded.mean(axis=0)
        order = np.argsort(np.arctan2(*(loaded - centre).T[::-1]))
        polygon = np.vstack([loaded[order], loaded[order][:1]])
        ax.fill(polygon[:, 0], polygon[:, 1], color="tab:green", alpha=0.15, lw=0)
    ax.plot(*frame.outline.T, color="0.2", lw=1.5)
    for leg, points in enumerate(frame.legs):
        ax.plot(*points.T, color="0.35", lw=1.2)
        face = "black" if frame.contact[leg] else "white"
        ax.plot(*points[2], "o", ms=5, mfc=face, mec="black")
        ax.annotate(str(leg + 1), points[2], xytext=(4, 4), textcoords="offset points", fontsize=7)
    inside = frame.margin > 0
    ax.plot(*frame.com, "+", ms=10, mew=2, color="tab:green" if inside else "tab:red")
    ax.set_title(f"t = {frame.time:.2f} s, margin {frame.margin * 1000:.0f} mm", fontsize=8)


def view_of(frames: list[Frame], pad: float = 0.04) -> tuple[np.ndarray, np.ndarray]:
    points = np.concatenate([np.concatenate([f.outline, f.legs.reshape(-1, 2)]) for f in frames])
    return points.min(axis=0) - pad, points.max(axis=0) + pad


def snapshots(frames: list[Frame], path: Path, panels: int = 6) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, panels // 2, figsize=(3.2 * panels // 2, 6.4))
    picks = np.linspace(0, len(frames) - 1, panels).round().astype(int)
    view = view_of(frames)
    for ax, k in zip(axes.ravel(), picks, strict=True):
        draw(ax, frames[k], view)
    fig.suptitle(
        "the hexapod on the MuJoCo body, from above: feet loaded (filled) and in the air, support "
        "polygon, centre of mass",
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def animation(frames: list[Frame], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    fig, ax = plt.subplots(figsize=(4, 4))
    shown = frames[::GIF_EVERY]
    view = view_of(frames)
    anim = FuncAnimation(fig, lambda k: draw(ax, shown[k], view), frames=len(shown))
    anim.save(path, writer=PillowWriter(fps=GIF_FPS), dpi=80)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="body_picture", description=__doc__.split("\n\n")[0])
    parser.add_argument("--strategy", default="tripod", choices=sorted(STRATEGIES))
    parser.add_argument("--scenario", default="headings", choices=SCENARIOS)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--slices", type=int, default=6)
    parser.add_argument("--out", default="body.png")
    parser.add_argument("--gif", default="body.gif")
    args = parser.parse_args(argv)
    frames = record(args.strategy, args.scenario, args.seed, args.slices)
    snapshots(frames, Path(args.out))
    animation(frames, Path(args.gif))
    print(f"body_picture: {len(frames)} frames; wrote {args.out} and {args.gif}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
