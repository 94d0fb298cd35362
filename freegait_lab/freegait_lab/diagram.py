"""step_diagram: the step sequence diagram of the paper's Fig. 2, as a PNG.

From one initial posture and seed, two (or more) strategies side by side, one row per slice: the
six workspaces, each foot (green: on the ground; red: stepping in this slice, with an arrow to
where it is carried), the heading, the gait state and the body position along the heading.
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from freegait_lab.experiment import (
    SCENARIOS,
    Trace,
    add_agent_arguments,
    agents_of,
    learn,
    run,
    scenario_params,
)
from freegait_learner.learned import Greedy
from freegait_msgs.robot import LEGS
from freegait_sim.hexapod import HexapodParams

FIG2_FRACTIONS = np.array([6.0, 16.0, -14.0, -4.0, 26.0, -24.0]) / 30.0
"""The posture of the paper's Fig. 2: gait state 1>2<4<6>5<3>1 (CCN 3), legs nearest their rear
border first 6, 3, 4, 1, 2, 5. The figure's foot positions (29, 11, 20, 4, 30, 13 ... with the rear
border at -30) read, on a 30 mm disc, as offsets along the heading (+x) of 6, 16, -14, -4, 26, -24
mm for legs 1 to 6; here each is that fraction of its own workspace's half chord straight ahead
(legs 1 to 6), so each foot sits as far along its own workspace as in the figure."""


def fig2_offsets(params: HexapodParams) -> np.ndarray:
    """shape (6, 2): the Fig. 2 posture in the workspaces of ``params`` [m]: each foot on the
    line through its nominal point along +x, at ``FIG2_FRACTIONS`` of the workspace's boundary
    straight ahead (with the 30 mm discs: 6, 16, -14, -4, 26, -24 mm)."""
    ahead = params.workspaces().boundary(np.tile([1.0, 0.0], (6, 1)))
    return FIG2_FRACTIONS[:, None] * ahead


def draw(traces: dict[str, Trace], params: HexapodParams, slices: int, path: str) -> None:
    """Write the diagram of the first ``slices`` slices of each trace to ``path`` (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    nominal = params.nominal_points()
    outlines = nominal[:, None, :] + params.workspaces().outline()
    r = max(params.semi_axes())
    fig, axes = plt.subplots(
        slices, len(traces), figsize=(3.2 * len(traces), 2.6 * slices), squeeze=False
    )
    for col, (name, t) in enumerate(traces.items()):
        for k in range(slices):
            ax = axes[k][col]
            h = np.array([math.cos(t.heading[k]), math.sin(t.heading[k])])
            for i, leg in enumerate(LEGS):
                ax.plot(*outlines[i].T, color="0.6", lw=0.8)
                foot = t.feet[k, i]
                stepping = bool(t.up[k, i])
                ax.plot(*foot, "o", color="tab:red" if stepping else "tab:green", ms=6)
                if stepping and k + 1 < len(t.feet):
                    ax.annotate("", t.feet[k + 1, i], foot, arrowprops={"arrowstyle": "->"})
                ax.text(*(nominal[i] + [0.0, 1.35 * r]), str(leg), ha="center", fontsize=7)
            ax.annotate("", h * 0.05, (0.0, 0.0), arrowprops={"arrowstyle": "->", "color": "k"})
            steps = ",".join(str(leg) for i, leg in enumerate(LEGS) if t.up[k, i]) or "-"
            along = float((t.position[k] - t.position[0]) @ h) * 1000
            ax.set_title(
                f"slice {k}: {_state(t.relations[k])}  step {steps}\n"
                f"position {along:.0f} mm, advance {t.advance[k] * 1000:.0f} mm",
                fontsize=7,
            )
            ax.set_aspect("equal")
            ax.set_xlim(nominal[:, 0].min() - 2 * r, nominal[:, 0].max() + 2 * r)
            ax.set_ylim(nominal[:, 1].min() - 2 * r, nominal[:, 1].max() + 2 * r)
            ax.set_xticks([])
            ax.set_yticks([])
        axes[0][col].annotate(
            name, (0.5, 1.35), xycoords="axes fraction", ha="center", fontsize=11, weight="bold"
        )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _state(relations: str) -> str:
    from freegait_gait.rules import state_string

    return state_string(relations)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="step_diagram", description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--strategies",
        nargs="+",
        default=["basic", "ccn", "learned"],
        help="names of the gait strategies; learned: partial rules trained from the same "
        "posture (--episodes of --slices each), then run on the winners' q",
    )
    parser.add_argument("--episodes", type=int, default=1000, help="training of learned")
    parser.add_argument("--slices", type=int, default=6)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--posture",
        choices=["fig2", "random"],
        default="fig2",
        help="fig2: the paper's initial posture 1>2<4<6>5<3>1; random: drawn from --seed",
    )
    parser.add_argument("--scenario", choices=SCENARIOS, default="straight")
    parser.add_argument(
        "--workspace-shape",
        choices=["ellipse", "disc"],
        help="workspace model (default: the sim's, ellipse)",
    )
    add_agent_arguments(parser)
    parser.add_argument("--out", default="step_diagram.png")
    args = parser.parse_args(argv)
    switches = agents_of(parser, args, ["partial_rules"])["partial_rules"]
    params = scenario_params(args.scenario, args.workspace_shape)
    offsets = fig2_offsets(params) if args.posture == "fig2" else None
    traces = {}
    for name in args.strategies:
        strategy = name
        if name == "learned":
            trained = learn(
                "partial_rules", params, args.seed, args.episodes * args.slices, offsets,
                episode=args.slices, **switches,
            )  # fmt: skip
            strategy = Greedy(trained.learner)
        traces[name] = run(strategy, params, args.seed, args.slices + 1, offsets)
    for name, t in traces.items():
        steps = " ".join(
            ",".join(str(leg) for i, leg in enumerate(LEGS) if t.up[k, i]) or "-"
            for k in range(args.slices)
        )
        total = t.advance[: args.slices].sum() * 1000
        print(f"{name}: {total:.1f} mm in {args.slices} slices; steps {steps}")
    draw(traces, params, args.slices, args.out)
    print(f"step_diagram: wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
