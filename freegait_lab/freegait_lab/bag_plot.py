"""bag_plot: what happened in a recorded run, drawn from its bag (``record``, rosbags): the advance
of each slice with its moving mean, the slices a rear border cut, and the CCN the gait saw."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from freegait_gait.record import summarize
from freegait_lab.learning_curve import moving


def series(summary: dict, window: int) -> dict[str, np.ndarray]:
    """The plotted curves: ``slices`` and ``advance`` [mm] of the rewarded slices, its moving mean
    over ``window`` (``mean``, ending at ``slices[window - 1:]``), the ``blocked`` slices, and
    the slices and values of the ``ccn`` the gait saw (``ccn_slices``)."""
    slices = np.array(summary["slices"], dtype=np.int64)
    advance = np.array([summary["rewards"][k] for k in slices]) * 1000
    ccn_slices = np.array(sorted(summary["ccn"]), dtype=np.int64)
    return {
        "slices": slices,
        "advance": advance,
        "mean": moving(advance, window) if len(advance) >= window else np.empty(0),
        "blocked": np.array(summary["blocked"], dtype=np.int64),
        "ccn_slices": ccn_slices,
        "ccn": np.array([summary["ccn"][k] for k in ccn_slices], dtype=np.int64),
    }


def plot(curves: dict[str, np.ndarray], window: int, title: str, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (top, bottom) = plt.subplots(
        2, 1, sharex=True, figsize=(8, 5), gridspec_kw={"height_ratios": [3, 1]}
    )
    top.plot(curves["slices"], curves["advance"], color="0.75", lw=0.6, label="per slice")
    if curves["mean"].size:
        x = curves["slices"][window - 1 :]
        top.plot(x, curves["mean"], color="C0", label=f"moving mean over {window}")
    top.plot(
        curves["blocked"], np.zeros(len(curves["blocked"])), "|", color="C3", ms=8,
        label="cut by a rear border",
    )  # fmt: skip
    top.set_ylabel("advance [mm]")
    top.set_title(title)
    top.legend(fontsize=8, loc="upper left")
    bottom.step(curves["ccn_slices"], curves["ccn"], where="post", color="C2", lw=0.8)
    bottom.set_ylabel("CCN")
    bottom.set_xlabel("slice")
    bottom.set_yticks(range(7))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bag_plot", description=__doc__.split("\n\n")[0])
    parser.add_argument("bag")
    parser.add_argument("--out", required=True, help="PNG to write")
    parser.add_argument("--window", type=int, default=50, help="moving mean window [slices]")
    args = parser.parse_args(argv)
    if args.window < 1:
        parser.error("--window must be at least 1")
    summary = summarize(args.bag)
    if not summary["slices"]:
        print(f"bag_plot: {args.bag} holds no rewards", file=sys.stderr)
        return 1
    first, last = summary["slices"][0], summary["slices"][-1]
    mean = summary["advance"] / len(summary["slices"]) * 1000
    title = f"{Path(args.bag).name}: slices {first}..{last}, {mean:.2f} mm/slice"
    plot(series(summary, args.window), args.window, title, Path(args.out))
    print(f"bag_plot: wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
