"""bridge: the gaits on the MuJoCo body through ros2_control's topics against the same gaits on
the body in-process, on the same seeds.

    bridge [--strategies tripod ccn] [--seeds 10] [--slices 300] [--realtime-factor 1]
           [--controller forward_command_controller] [--trajectory step] [--efforts measured]

Through the bridge, each run is two processes over DDS, as a user with a robot runs them:
``ros2_control_body`` (the MuJoCo body behind its controller manager, at ``--realtime-factor``
times realtime, the ``--controller`` active, its efforts as ``--efforts`` says: ``absent``, a
robot without effort readings, which the driver then walks on its joints' positions) and
``driver_node -p hardware:=ros2_control`` (on the paper's random-heading scenario, the seed's),
commanded by this process slice by slice over the
contract with the strategy's steps; in-process, the same strategy on the same seed walks
``MujocoHardware`` (``physics``). Per strategy, mean and spread over the seeds: the advance the
driver measured through the bridge (leg odometry, its reward), the body's true advance there (its
ground-truth pose along each slice's heading), the in-process advance (the body's pose), falls
and driver stops on either side; and the bridge's timing: the wall time of a slice against its
duration over the realtime factor, the gaps between the joint states the driver received
(median, 95th percentile, largest), from each to the command that answered it, and the share of
the commands streamed (one a control tick) that came too late for their tick (the body's ticks
that reused the one before).
"""

from __future__ import annotations

import argparse
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import rclpy
from ament_index_python.packages import get_package_prefix
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node

from freegait_driver.controller_manager import BROADCASTER, FORWARD, TRAJECTORY
from freegait_driver.mujoco_hardware import MujocoHardwareParams
from freegait_driver.ros2_control_body import DIAGNOSTIC_NAME as BODY
from freegait_driver.ros2_control_body import EFFORTS, GROUND_TRUTH
from freegait_gait.launcher import child_setup
from freegait_lab.physics import strategy_of, walk
from freegait_msgs import contract
from freegait_msgs.msg import LegStates, Reward, StepCommand

SLICE = MujocoHardwareParams.slice_duration + MujocoHardwareParams.landing_duration
"""A slice's duration on the body, its landing included [s]."""
CONTROLLERS = {"forward_command_controller": FORWARD, "joint_trajectory_controller": TRAJECTORY}
"""The stand-in's position controllers, by their type (its controllers.yaml's names)."""
QUANTILES = ("median", "p95", "max")
"""The driver's timing figures of each run (ros2_control.Ros2ControlJoints.status)."""


def spread(values: np.ndarray) -> str:
    """Runs' (median, p95, largest) [ms] as one: the median of the medians, the largest p95
    and the largest of all."""
    median, p95, top = np.nanmedian(values[:, 0]), np.nanmax(values[:, 1]), np.nanmax(values[:, 2])
    return f"{median:.1f}, {p95:.1f}, {top:.1f}"


def _executable(package: str, name: str) -> str:
    return str(Path(get_package_prefix(package)) / "lib" / package / name)


def _start(cmd: list[str], domain: int) -> subprocess.Popen:
    env = os.environ | {"ROS_DOMAIN_ID": str(domain), "PYTHONUNBUFFERED": "1"}
    return subprocess.Popen(
        cmd,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
        preexec_fn=child_setup,
    )


def _stop(proc: subprocess.Popen) -> str:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        return proc.communicate(timeout=30)[0]
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        return proc.communicate()[0]


class Commander(Node):
    """This process's side: the strategy's steps out, the slices' rewards, leg states and the
    body's true pose in, the body's and the driver's diagnostics."""

    def __init__(self, strategy, **kwargs) -> None:
        super().__init__("bridge", **kwargs)
        self.strategy = strategy
        self.states: dict[int, LegStates] = {}
        self.rewards: dict[int, Reward] = {}
        self.poses: dict[int, tuple[float, float, float]] = {}  # the true pose opening slice k
        self.wall: dict[int, float] = {}  # when the leg states opening slice k came
        self.pose: tuple[float, float, float] | None = None
        self.diagnostics: dict[str, dict[str, str]] = {}
        self.cmd = self.create_publisher(StepCommand, contract.STEP_COMMAND, contract.HISTORY_QOS)
        self.create_subscription(LegStates, contract.LEG_STATES, self.on_states,
                                 contract.TAKE_ALL_QOS)  # fmt: skip
        self.create_subscription(Reward, contract.REWARD, self.on_reward, contract.HISTORY_QOS)
        self.create_subscription(Odometry, GROUND_TRUTH, self.on_pose, contract.STREAM_QOS)
        self.create_subscription(DiagnosticArray, contract.DIAGNOSTICS, self.on_diagnostics,
                                 contract.STREAM_QOS)  # fmt: skip

    def on_pose(self, msg: Odometry) -> None:
        q = msg.pose.pose.orientation
        self.pose = (msg.pose.pose.position.x, msg.pose.pose.position.y,
                     2.0 * math.atan2(q.z, q.w))  # fmt: skip
        self.answer()

    def on_states(self, msg: LegStates) -> None:
        self.states.setdefault(msg.slice, msg)
        self.answer()

    def answer(self) -> None:
        """Command the newest slice not yet commanded, once the body's true pose is known (the
        body stands still between slices: the pose now is the one that opens the slice)."""
        if not self.states or self.pose is None:
            return
        k = max(self.states)
        if k in self.poses:
            return
        msg = self.states[k]
        self.poses[k], self.wall[k] = self.pose, time.monotonic()
        up = self.strategy.decide(k, list(msg.lifted), np.asarray(msg.rear_margin)).up
        self.cmd.publish(StepCommand(slice=k, up=list(up), strategy="bridge"))

    def on_reward(self, msg: Reward) -> None:
        self.rewards.setdefault(msg.slice, msg)

    def on_diagnostics(self, msg: DiagnosticArray) -> None:
        for status in msg.status:
            self.diagnostics[status.name] = {kv.key: kv.value for kv in status.values}

    def true_advance(self, k: int) -> float:
        """The body's true advance in slice k along its heading [m]."""
        (x0, y0, yaw), (x1, y1, _) = self.poses[k], self.poses[k + 1]
        heading = yaw + self.states[k].heading
        return max((x1 - x0) * math.cos(heading) + (y1 - y0) * math.sin(heading), 0.0)


def through_bridge(name: str, seed: int, slices: int, rules: str | None, args, domain: int) -> dict:
    """One run of ``name`` on ``seed`` through the bridge."""
    controller = CONTROLLERS[args.controller]
    body = _start([_executable("freegait_driver", "ros2_control_body"), "--ros-args",
                   "-p", f"realtime_factor:={args.realtime_factor}",
                   "-p", f"efforts:={args.efforts}",
                   "-p", f"active_controllers:={BROADCASTER},{controller}"], domain)  # fmt: skip
    driver = _start([_executable("freegait_driver", "driver_node"), "--ros-args",
                     "-p", "hardware:=ros2_control", "-p", f"seed:={seed}",
                     "-p", "initial_posture:=random", "-p", "heading_mean_slices:=20.0",
                     "-p", f"controller_name:={controller}", "-p", f"trajectory:={args.trajectory}",
                     "-p", "start_timeout:=30.0"], domain)  # fmt: skip
    context = Context()
    rclpy.init(context=context, domain_id=domain)
    executor = SingleThreadedExecutor(context=context)
    node = Commander(strategy_of(name, rules, seed), context=context)
    executor.add_node(node)
    try:
        last, deadline = -1, time.monotonic() + 120.0
        while len(node.rewards) < slices and driver.poll() is None:
            executor.spin_once(timeout_sec=0.05)
            if len(node.rewards) != last:
                last, deadline = len(node.rewards), time.monotonic() + 60.0
            elif time.monotonic() > deadline:
                break
        done = sorted(k for k in node.rewards if k + 1 in node.poses and k < slices)
        for _ in range(40):  # the last diagnostics (1 Hz)
            executor.spin_once(timeout_sec=0.05)
        stopped = driver.poll() is not None
    finally:
        driver_out = _stop(driver)
        _stop(body)
        executor.remove_node(node)
        node.destroy_node()
        executor.shutdown()
        rclpy.try_shutdown(context=context)
    driver_diag = next(
        (v for k, v in node.diagnostics.items() if k.endswith(contract.ROBOT_STATUS)), {}
    )
    body_diag = node.diagnostics.get(BODY, {})
    wall = np.diff([node.wall[k] for k in done] + ([node.wall[done[-1] + 1]] if done else []))
    return {
        "measured": np.array([node.rewards[k].advance for k in done]),
        "true": np.array([node.true_advance(k) for k in done]),
        "stopped": stopped,
        "why": next((line for line in driver_out.splitlines() if "stopped:" in line), ""),
        "falls": int(body_diag.get("falls", 0)),
        "wall": wall,
        "gaps": [float(driver_diag.get(f"joint_state_gap_{q}_s", "nan")) for q in QUANTILES],
        "answers": [float(driver_diag.get(f"answer_{q}_s", "nan")) for q in QUANTILES],
        "fresh": int(body_diag.get("ticks with a new command", 0)),
        "reused": int(body_diag.get("ticks in a stream of commands without a new one", 0)),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bridge", description=__doc__.split("\n\n")[0])
    parser.add_argument("--strategies", nargs="+", default=["tripod", "ccn"])
    parser.add_argument("--rules", help="rule file of the learned strategy")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--slices", type=int, default=300)
    parser.add_argument("--realtime-factor", type=float, default=1.0)
    parser.add_argument(
        "--controller",
        default="forward_command_controller",
        choices=list(CONTROLLERS),
    )
    parser.add_argument("--trajectory", default="step", choices=["step", "motion"])
    parser.add_argument("--efforts", default="measured", choices=EFFORTS)
    parser.add_argument("--domain", type=int, default=120 + os.getpid() % 50)
    args = parser.parse_args(argv)
    if "learned" in args.strategies and not args.rules:
        parser.error("the learned strategy needs --rules")
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    print(f"the random-heading scenario, seeds {seeds.start}-{seeds.stop - 1} x {args.slices} "
          f"slices; the bridge: {args.controller}" + (f" ({args.trajectory})" if
          args.controller == "joint_trajectory_controller" else "") +
          f", efforts {args.efforts}, the body at {args.realtime_factor:g} x "
          "realtime\n")  # fmt: skip
    print("| strategy | bridge: driver's advance [mm/slice] | bridge: true advance | in-process "
          "advance | bridge / in-process (true) | falls: bridge, in-process | driver stopped: "
          "bridge, in-process | wall time a slice / its duration | joint-state gaps [ms]: "
          "median, p95, largest | from a joint state to its command [ms]: median, p95, largest | "
          "late commands (of the commands streamed) |")  # fmt: skip
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name in args.strategies:
        bridged, inside = [], []
        for k, seed in enumerate(seeds):
            bridged.append(
                through_bridge(name, seed, args.slices, args.rules, args, args.domain + k % 2)
            )
            inside.append(walk(name, "headings", seed, args.slices, args.rules, {}))
            b, i = bridged[-1], inside[-1]
            print(f"  seed {seed}: bridge {b['measured'].mean() * 1000:.2f} (true "
                  f"{b['true'].mean() * 1000:.2f}) over {len(b['measured'])} slices, in-process "
                  f"{i['measured'].mean() * 1000:.2f}; {b['why']}", file=sys.stderr)  # fmt: skip
        measured, true, own = (np.array([r[key].mean() * 1000 for r in runs])
                               for runs, key in ((bridged, "measured"), (bridged, "true"),
                                                 (inside, "measured")))  # fmt: skip
        wall = np.concatenate([b["wall"] for b in bridged]) / (SLICE / args.realtime_factor)
        gaps = np.array([b["gaps"] for b in bridged]) * 1000
        answers = np.array([b["answers"] for b in bridged]) * 1000
        reused = sum(b["reused"] for b in bridged)
        late = reused / max(reused + sum(b["fresh"] for b in bridged), 1)
        print(f"| {name} | {measured.mean():.2f} ± {measured.std():.2f} | {true.mean():.2f} ± "
              f"{true.std():.2f} | {own.mean():.2f} ± {own.std():.2f} | "
              f"{(true / own).mean():.3f} ({(true / own).min():.3f} to {(true / own).max():.3f}) | "
              f"{sum(b['falls'] for b in bridged)}, {sum(i['falls'] for i in inside)} | "
              f"{sum(b['stopped'] for b in bridged)} of {len(bridged)}, "
              f"{sum(i['stopped'] for i in inside)} of {len(inside)} | "
              f"{np.median(wall):.2f} (p95 {np.percentile(wall, 95):.2f}) | "
              f"{spread(gaps)} | {spread(answers)} | {late:.2%} |")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
