"""graph_bench: how fast the graph runs in lockstep over DDS, against a bare rclpy ping-pong
measured in the same run (issue: the lockstep graph should run near the DDS limit).

    graph_bench [--seconds 10] [--out out/bench.json]
    graph_bench --soak 200000        # the learning graph for that many slices: memory, rate
    graph_bench --fleet 1 2 4        # one learner, N robots: learning against slices and time
    graph_bench --fleet 1 2 4 --period 0.02   # the same, robots in realtime mode (50 Hz)
    graph_bench --fleet 1 2 4 8 --period 0.1 --runs 3   # at 10 Hz, three runs each: medians

A lockstep slice is one round trip: the robot publishes its leg states, the gait answers with a
step command. The baseline is exactly that round trip between two bare rclpy processes, with the
contract's message types and QoS (``--pong`` is its second process). Then the hand-coded graph
(sim + gait) and the learning graph (sim + gait acting with the learned rules + learner), in
lockstep and free-running (graph_fleet.yaml with one robot: the robot does not wait for the
learner), run as processes, started by launch_graph as users start them, and their slices are
counted by the robot's own count on ``diagnostics`` (1 Hz), so that the count costs nothing per
slice. Each figure is slices (or round trips) per second over ``--seconds`` after a warm-up, with
each process's CPU time per slice and the learner's rule traffic (the serialized bytes of its
increments and snapshots on DDS) per slice over the same window: where a slice's time goes.
``--runs`` repeats the whole set; the table gives each graph's median rate and the median of its
ratios to the ping-pong of the same run (a machine that slows between runs moves both).

``--fleet`` starts graph_fleet.yaml with each robot count in turn (robot i on seed i, the paper's
scenario) and records every robot's rewards until the robots together have executed
``--learned`` slices: the advance against the total slices learned (the moving mean over the
fleet's last ``--window`` slices, in the order the robots executed them), and the time, from the
first slice, until that mean first reaches ``--level``, with how old the rules were that the gaits
acted on (``rule_age``); ``--runs`` repeats each robot count and the table gives the medians. In
lockstep (the default) every robot runs as fast as the machine lets it, so on a machine with fewer
cores than processes robots share the CPU; ``--period`` runs them in realtime mode, as real
robots run, each at its own fixed rate. ``--params`` layers parameter files on every graph it
starts, after the scenario's (e.g. freegait_learner's ``config/learner_paper.yaml``: the learner
of the paper preset).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import rclpy
from ament_index_python.packages import get_package_prefix, get_package_share_directory
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.context import Context
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.qos import QoSProfile

from freegait_gait.launcher import robot_names
from freegait_msgs.contract import (
    COMMAND_QOS,
    DIAGNOSTICS,
    HISTORY_QOS,
    LATCHED_QOS,
    LEG_STATES,
    REWARD,
    ROBOT_STATUS,
    RULES,
    RULES_QOS,
    RULES_SNAPSHOT,
    STEP_COMMAND,
    STREAM_QOS,
    TAKE_ALL_QOS,
)
from freegait_msgs.msg import LegStates, Reward, RuleSet, StepCommand
from freegait_msgs.node_main import QUIET, QUIET_SUBSCRIPTION, run_node

CONFIG = Path(get_package_share_directory("freegait_gait")) / "config"
SLICE_DEADLINE = 60.0
"""How long a measurement waits for its count to move [s]: only a graph that never runs waits it
out (on a loaded machine a graph can take seconds to start)."""


def _seconds(stamp) -> float:
    """A message stamp in seconds."""
    return stamp.sec + stamp.nanosec * 1e-9


class Ping(Node):
    """The robot's side of the bare round trip: leg states out, a step command back, next. Its
    publisher and subscription have no QoS event handlers, as the graph nodes' have none."""

    def __init__(self, **kwargs) -> None:
        super().__init__("bench_ping", **kwargs)
        self.trips = 0
        self.pub = self.create_publisher(LegStates, LEG_STATES, LATCHED_QOS, event_callbacks=QUIET)
        self.create_subscription(
            StepCommand, STEP_COMMAND, self.on_command, COMMAND_QOS,
            event_callbacks=QUIET_SUBSCRIPTION,
        )  # fmt: skip

    def on_command(self, msg: StepCommand) -> None:
        if msg.slice == self.trips:
            self.trips += 1
            self.pub.publish(LegStates(slice=self.trips))


class Pong(Node):
    """The gait's side: a step command for each leg states."""

    def __init__(self, **kwargs) -> None:
        super().__init__("bench_pong", **kwargs)
        self.pub = self.create_publisher(
            StepCommand, STEP_COMMAND, HISTORY_QOS, event_callbacks=QUIET
        )
        self.create_subscription(
            LegStates, LEG_STATES, self.on_states, TAKE_ALL_QOS, event_callbacks=QUIET_SUBSCRIPTION
        )

    def on_states(self, msg: LegStates) -> None:
        self.pub.publish(StepCommand(slice=msg.slice))


class RobotClock(Node):
    """The robot's own slice count, from its status on ``diagnostics`` (1 Hz): (stamp [s], slice)
    pairs. It costs the graph nothing per slice, where an outside subscriber to every leg state
    would be one more process taking every slice, competing with the graph for the CPU (the
    ping-pong has no such third process)."""

    def __init__(self, namespace: str = "", **kwargs) -> None:
        super().__init__("bench_clock", **kwargs)
        self.ticks: list[tuple[float, int]] = []
        topic = f"/{namespace}/{DIAGNOSTICS}" if namespace else DIAGNOSTICS  # a fleet's robot
        self.create_subscription(DiagnosticArray, topic, self.on_diagnostics, STREAM_QOS)

    def on_diagnostics(self, msg: DiagnosticArray) -> None:
        for status in msg.status:
            if status.name.endswith(ROBOT_STATUS):
                stamp = _seconds(msg.header.stamp)
                slice_ = next(int(kv.value) for kv in status.values if kv.key == "slice")
                self.ticks.append((stamp, slice_))


class RuleTraffic(Node):
    """The learner's rule traffic as it goes over DDS: the serialized bytes of every increment
    and snapshot (rclpy's raw subscriptions: the bytes, not deserialized)."""

    def __init__(self, **kwargs) -> None:
        super().__init__("bench_rules", **kwargs)
        self.bytes = 0
        for topic, qos in ((RULES, RULES_QOS), (RULES_SNAPSHOT, LATCHED_QOS)):
            self.create_subscription(RuleSet, f"/{topic}", self.on_rules, qos, raw=True)

    def on_rules(self, data: bytes) -> None:
        self.bytes += len(data)

    def matched(self) -> bool:
        """Whether both subscriptions have found the learner's publishers (discovery can take
        seconds here: bytes sent before are not counted)."""
        return all(sub.get_publisher_count() > 0 for sub in self.subscriptions)


class FleetRewards(Node):
    """An outside subscriber to every robot's rewards: (time, robot, advance [m], held, slice) of
    each slice, once; to the learner's rule increments: (time, slices taken in all); and to its
    count of slices lost (diagnostics: the count a second before the run ends). The times are
    the messages' stamps, when the robot executed the slice and when the learner published (by
    arrival, the slices a late subscriber gets from the history would all count as arriving at
    once)."""

    def __init__(self, names: list[str], **kwargs) -> None:
        super().__init__("bench_fleet", **kwargs)
        self.log: list[tuple[float, int, float, bool, int]] = []
        self.rules: list[tuple[float, int]] = []
        self.lost: dict[str, int] = {}  # the learner's count of each robot's slices lost
        self.seen: set[tuple[int, int]] = set()
        self.create_subscription(RuleSet, f"/{RULES}", self.on_rules, RULES_QOS)
        self.create_subscription(DiagnosticArray, DIAGNOSTICS, self.on_diagnostics, STREAM_QOS)
        qos = QoSProfile(depth=1000, reliability=HISTORY_QOS.reliability,
                         durability=HISTORY_QOS.durability)  # fmt: skip
        for i, name in enumerate(names):
            self.create_subscription(
                Reward, f"/{name}/{REWARD}", lambda m, i=i: self.on_reward(i, m), qos
            )

    def on_diagnostics(self, msg: DiagnosticArray) -> None:
        for status in msg.status:
            for kv in status.values:
                if kv.key.endswith(": slices lost"):  # the learner's, per robot (1 Hz)
                    self.lost[kv.key] = int(kv.value)

    def on_rules(self, msg: RuleSet) -> None:
        self.rules.append((_seconds(msg.header.stamp), msg.slice))

    def on_reward(self, robot: int, msg: Reward) -> None:
        if (robot, msg.slice) not in self.seen:
            self.seen.add((robot, msg.slice))
            self.log.append((_seconds(msg.header.stamp), robot, msg.advance, msg.held, msg.slice))


def _run(cmd: list[str], domain: int) -> subprocess.Popen:
    """``cmd`` as a process on ``domain``, with a ROS home of its own (removed by ``_stop``): a
    learner it starts keeps its rules there, and starts from the initial controller."""
    home = tempfile.mkdtemp(prefix="graph_bench-")
    env = os.environ | {"ROS_DOMAIN_ID": str(domain), "ROS_HOME": home}
    proc = subprocess.Popen(
        cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    proc.ros_home = home
    return proc


def _stop(proc: subprocess.Popen) -> None:
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    shutil.rmtree(proc.ros_home, ignore_errors=True)


class Session:
    """A DDS domain of the benchmark's own, with one executor for its nodes."""

    def __init__(self, domain: int) -> None:
        self.domain = domain
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain)
        self.executor = EventsExecutor(context=self.context)  # the nodes' (node_main.spin)

    def add(self, cls) -> Node:
        node = cls(context=self.context)
        self.executor.add_node(node)
        return node

    def spin_for(self, seconds: float, until=lambda: False) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end and not until():
            self.executor.spin_once(timeout_sec=0.01)

    def close(self) -> None:
        for node in list(self.executor.get_nodes()):
            self.executor.remove_node(node)
            node.destroy_node()
        self.executor.shutdown()
        rclpy.try_shutdown(context=self.context)


def _cpu_s(pid: int) -> float:
    """CPU time (user + system) the process ``pid`` has used so far [s]."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def measure(
    session: Session,
    progress,
    pids: dict[str, int],
    seconds: float,
    warmup: float,
    traffic: RuleTraffic | None = None,
) -> dict:
    """Slices (or round trips) per second and each process's CPU time per slice [us], over
    ``seconds`` after ``warmup`` seconds, and with ``traffic`` the rules' bytes per slice.
    ``progress()`` is (time [s], count) of the newest count; the window starts and ends when it
    moves, and the CPU and the bytes are read there."""
    session.spin_for(warmup)
    before = progress()[1]
    # the window opens when the count moves (a graph still starting on a loaded machine counts
    # nothing yet) and closes at its first move ``seconds`` later; each wait has a deadline
    session.spin_for(SLICE_DEADLINE, until=lambda: progress()[1] != before)
    (t0, n0), cpu0 = progress(), {name: _cpu_s(pid) for name, pid in pids.items()}
    bytes0 = traffic.bytes if traffic else 0
    session.spin_for(
        seconds + SLICE_DEADLINE,
        until=lambda: progress()[0] - t0 >= seconds and progress()[1] != n0,
    )
    (t1, n1), cpu1 = progress(), {name: _cpu_s(pid) for name, pid in pids.items()}
    if n1 <= n0:
        raise RuntimeError(f"no slice in {t1 - t0:.1f} s")
    cpu = {name: round((cpu1[name] - cpu0[name]) / (n1 - n0) * 1e6) for name in pids}
    out = {"per_s": (n1 - n0) / (t1 - t0), "cpu_us_per_slice": cpu}
    if traffic:
        out["rule_bytes_per_slice"] = round((traffic.bytes - bytes0) / (n1 - n0))
    return out


def pingpong(domain: int, seconds: float, warmup: float) -> dict:
    """Round trips per second of the bare two-process ping-pong, and each side's CPU."""
    pong = _run([sys.executable, "-m", "freegait_lab.graph_bench", "--pong"], domain)
    session = Session(domain)
    try:
        ping = session.add(Ping)
        session.spin_for(60.0, until=lambda: ping.pub.get_subscription_count() > 0)
        ping.pub.publish(LegStates(slice=0))
        pids = {"ping (graph_bench)": os.getpid(), "pong": pong.pid}
        return measure(session, lambda: (time.monotonic(), ping.trips), pids, seconds, warmup)
    finally:
        session.close()
        _stop(pong)


def launch(graph: str, params: list[Path], domain: int, extra: tuple[str, ...] = ()):
    exe = Path(get_package_prefix("freegait_gait")) / "lib" / "freegait_gait" / "launch_graph"
    cmd = [str(exe), "--graph", str(CONFIG / graph), *extra]
    for p in params:
        cmd += ["--params", str(p)]
    return _run(cmd, domain)


def graph_rate(
    graph: str,
    domain: int,
    seconds: float,
    warmup: float,
    params: list[Path],
    extra: tuple[str, ...] = (),
    namespace: str = "",
) -> dict:
    """Slices per second of a graph (launch_graph's ``extra`` arguments) on the paper's
    scenario (``params`` layered on top), by the count of the robot in ``namespace``, each
    node's CPU, and the rules' bytes per slice where a learner publishes them."""
    launcher = launch(graph, [CONFIG / "experiment.yaml", *params], domain, extra)
    session = Session(domain)
    try:
        clock = session.add(lambda **kw: RobotClock(namespace, **kw))
        traffic = session.add(RuleTraffic)
        session.spin_for(60.0, until=lambda: clock.ticks)
        if not clock.ticks:
            raise RuntimeError(f"{graph}: no slice count within 60 s")
        pids = _node_pids(launcher)
        if "learner_node" in pids:  # its rules counted from the window's start
            session.spin_for(60.0, until=traffic.matched)
            if not traffic.matched():
                raise RuntimeError(f"{graph}: the learner's rules not matched within 60 s")
        return measure(session, lambda: clock.ticks[-1], pids, seconds, warmup, traffic)
    finally:
        session.close()
        _stop(launcher)


def fleet_run(domain: int, robots: int, learned: int, params: list[Path]) -> tuple:
    """The rewards of a fleet of ``robots`` until ``learned`` slices in all, the learner's rule
    increments over the same time and its slices lost (``FleetRewards``)."""
    session = Session(domain)
    recorder = session.add(lambda **kw: FleetRewards(robot_names(robots), **kw))
    launcher = launch("graph_fleet.yaml", [CONFIG / "experiment.yaml", *params], domain,
                      ("--robots", str(robots)))  # fmt: skip
    try:
        deadline = time.monotonic() + 120.0
        last = 0
        while len(recorder.log) < learned:
            session.spin_for(1.0)
            if len(recorder.log) > last:
                last, deadline = len(recorder.log), time.monotonic() + 120.0
            elif time.monotonic() > deadline:
                raise RuntimeError(f"fleet of {robots} stalled at {last} slices")
        # in the order the robots executed them
        return sorted(recorder.log)[:learned], sorted(recorder.rules), sum(recorder.lost.values())
    finally:
        session.close()
        _stop(launcher)


def rule_age(log, rules: list[tuple[float, int]]) -> np.ndarray:
    """For each slice of the fleet's ``log`` (in the order executed), how many of the fleet's
    slices before it the newest rules published by then had not learned: the robots' slices
    executed before it (each robot's slice number counts them, whether or not this log saw them
    all) minus the newest increment's count of slices taken (none before the first). Its gait
    acted on rules at least that old (and older by the increments' way to it)."""
    stamps = np.array([t for t, _ in rules])
    taken = np.array([0] + [n for _, n in rules])
    ran: dict[int, int] = {}  # each robot's slices executed so far
    total, before = 0, []  # the fleet's: sum(ran.values())
    for _, robot, _, _, slice_ in log:
        before.append(total)
        now = max(ran.get(robot, 0), slice_ + 1)
        total, ran[robot] = total + now - ran.get(robot, 0), now
    newest = np.searchsorted(stamps, [t for t, *_ in log], side="right")
    return np.array(before) - taken[newest]


def fleet_summary(run, window: int, level: float, marks: list[int]) -> dict:
    """A fleet run's curve at ``marks`` total slices, its rate, the rules' age (``rule_age``)
    and where it first reaches ``level`` [m/slice] (the moving mean over ``window`` slices):
    slices learned and seconds."""
    log, rules, lost = run
    age = rule_age(log, rules)
    times = np.array([t for t, *_ in log]) - log[0][0]
    advance = np.array([a for _, _, a, *_ in log])
    moving = np.convolve(advance, np.ones(window) / window, mode="valid")  # ends at slice window-1
    hits = np.flatnonzero(moving >= level)
    reached = int(hits[0]) + window if hits.size else None
    robots = np.array([r for _, r, *_ in log])
    return {
        "slices_per_robot": np.bincount(robots).tolist(),
        "slices_per_s": len(log) / times[-1],
        "curve": {m: float(moving[m - window]) for m in marks if window <= m <= len(log)},
        "slices_to_level": reached,
        "seconds_to_level": float(times[reached - 1]) if reached else None,
        "rule_age_median": float(np.median(age)),
        "rule_age_p95": float(np.percentile(age, 95)),
        "slices_lost": lost,
        "slices_held": sum(held for *_, held, _ in log),
    }


def _median(values: list) -> float | None:
    """The median of a robot count's runs; None (never) when half or more never reached it."""
    reached = [v for v in values if v is not None]
    if 2 * len(reached) <= len(values):
        return None
    return float(np.median(reached + [np.inf] * (len(values) - len(reached))))


def fleet_table(summaries: dict[int, list[dict]], level: float) -> list[str]:
    """One row per robot count: the medians over its runs (the curve and the rate: the mean),
    the speed-up of the median time against the smallest fleet's, each run's seconds."""
    marks = sorted({m for runs in summaries.values() for s in runs for m in s["curve"]})
    base = _median([s["seconds_to_level"] for s in summaries[min(summaries)]])
    head = ["robots", "slices/s, all robots"]
    head += [f"advance at {m} slices [mm/slice]" for m in marks]
    head += ["rules' age [slices], median / 95 %", "slices held / lost, each run",
             f"slices to {level * 1000:.0f} mm/slice",
             "seconds to it", "speed-up", "seconds, each run"]  # fmt: skip
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for n, runs in summaries.items():
        row = [str(n), f"{np.mean([s['slices_per_s'] for s in runs]):.0f}"]
        for m in marks:
            at = [s["curve"][m] for s in runs if m in s["curve"]]
            row.append(f"{np.mean(at) * 1000:.2f}" if at else "")
        row.append(f"{np.median([s['rule_age_median'] for s in runs]):.0f} / "
                   f"{np.median([s['rule_age_p95'] for s in runs]):.0f}")  # fmt: skip
        row.append(", ".join(f"{s['slices_held']} / {s['slices_lost']}" for s in runs))
        slices = _median([s["slices_to_level"] for s in runs])
        secs = _median([s["seconds_to_level"] for s in runs])
        each = ", ".join(f"{s['seconds_to_level']:.0f}" if s["seconds_to_level"] else "never"
                         for s in runs)  # fmt: skip
        row += [f"{slices:.0f}" if slices else "never", f"{secs:.0f}" if secs else "",
                f"{base / secs:.2f}" if secs and base else "", each]  # fmt: skip
        lines.append("| " + " | ".join(row) + " |")
    return lines


def table(runs: list[dict[str, dict]]) -> list[str]:
    """One row per graph: the medians over the runs of its rate, of its ratio to the same run's
    ping-pong (and each run's), of each process's CPU per slice and of the rules' bytes."""
    lines = [
        "| graph | slices (round trips) per second | x ping-pong (each run) | CPU per slice [us] "
        "| rule traffic [bytes/slice] |",
        "| --- | --- | --- | --- | --- |",
    ]
    for name in runs[0]:
        rs = [run[name] for run in runs]
        ratios = [r["per_s"] / run["ping-pong"]["per_s"] for r, run in zip(rs, runs, strict=True)]
        each = ", ".join(f"{x:.3f}" for x in ratios)
        cpu = ", ".join(f"{process} {np.median([r['cpu_us_per_slice'][process] for r in rs]):.0f}"
                        for process in rs[0]["cpu_us_per_slice"])  # fmt: skip
        traffic = [r["rule_bytes_per_slice"] for r in rs if "rule_bytes_per_slice" in r]
        lines.append(f"| {name} | {np.median([r['per_s'] for r in rs]):.0f} | "
                     f"{np.median(ratios):.3f} ({each}) | {cpu} | "
                     f"{f'{np.median(traffic):.0f}' if traffic else ''} |")  # fmt: skip
    return lines


def _rss_kb(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


def _node_pids(launcher: subprocess.Popen) -> dict[str, int]:
    """The launcher's children, by executable name."""
    out = subprocess.run(["pgrep", "-P", str(launcher.pid)], capture_output=True, text=True)
    pids = {}
    for pid in map(int, out.stdout.split()):
        try:
            cmd = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        names = [Path(c.decode()).name for c in cmd[:2]]
        name = next((n for n in names if n.endswith("_node")), names[-1])
        pids[name] = pid
    return pids


def soak(domain: int, slices: int, every: int, params: list[Path]) -> dict:
    """The learning graph (``params`` layered on the scenario) for ``slices`` slices: each node's
    resident memory after a warm-up of ``every`` slices and at the end, the rate of each
    ``every`` slices, and the longest time the robot's slice count stood still (a stall would
    show there; at the 1 s of its diagnostics)."""
    launcher = launch("graph_learning.yaml", [CONFIG / "experiment.yaml", *params], domain)
    session = Session(domain)
    try:
        clock = session.add(RobotClock)
        session.spin_for(600.0, until=lambda: clock.ticks and clock.ticks[-1][1] >= every)
        if not clock.ticks or clock.ticks[-1][1] < every:
            raise RuntimeError(f"fewer than {every} slices in 600 s")
        pids = _node_pids(launcher)
        warm = {name: _rss_kb(pid) for name, pid in pids.items()}
        first = len(clock.ticks) - 1
        moved = time.monotonic()  # when the count last moved
        while clock.ticks[-1][1] < slices:
            count = clock.ticks[-1][1]
            session.spin_for(1.0)
            if clock.ticks[-1][1] > count:
                moved = time.monotonic()
            elif time.monotonic() - moved > 60.0:
                raise RuntimeError(f"stalled at slice {count}")
        end = {name: _rss_kb(pid) for name, pid in pids.items()}
    finally:
        session.close()
        _stop(launcher)
    ticks = clock.ticks[first:]
    rates, (t_mark, mark) = [], ticks[0]
    longest, (t_still, still) = 0.0, ticks[0]
    for t, n in ticks[1:]:
        if n - mark >= every:
            rates.append((n, (n - mark) / (t - t_mark)))
            t_mark, mark = t, n
        if n > still:
            t_still, still = t, n
        longest = max(longest, t - t_still)
    return {"slices": slices, "rss_kb_warm": warm, "rss_kb_end": end, "rate": rates,
            "longest_still_s": longest}  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="graph_bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=10.0, help="measured time of each run")
    parser.add_argument("--warmup", type=float, default=3.0, help="seconds before measuring")
    parser.add_argument("--domain", type=int, default=90 + os.getpid() % 100)
    parser.add_argument("--out", type=Path, default=Path("out") / "bench.json")
    parser.add_argument("--soak", type=int, metavar="SLICES", help="soak the learning graph")
    parser.add_argument("--fleet", type=int, nargs="+", metavar="ROBOTS",
                        help="one learner, these robot counts in turn")  # fmt: skip
    parser.add_argument("--learned", type=int, default=20000, help="fleet: slices in all")
    parser.add_argument("--window", type=int, default=2000, help="fleet: moving-mean slices")
    parser.add_argument("--level", type=float, default=30.0, help="fleet: level [mm/slice]")
    parser.add_argument("--runs", type=int, default=1,
                        help="runs of each graph (each robot count): medians")  # fmt: skip
    parser.add_argument("--period", type=float, metavar="SECONDS",
                        help="fleet: robots in realtime mode, a slice every SECONDS")  # fmt: skip
    parser.add_argument("--params", type=Path, action="append", default=[], metavar="FILE",
                        help="a parameter file layered on every graph (repeatable)")  # fmt: skip
    parser.add_argument("--pong", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.pong:  # the baseline's second process, spun as the nodes are
        return run_node(Pong, "bench_pong")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    if args.fleet:
        marks = [args.learned * q // 4 for q in (1, 2, 3, 4)]
        params, mode = list(args.params), "lockstep"
        if args.period:  # the robots as real ones run: a slice every period, whoever is late
            mode = f"realtime, a slice every {args.period} s"
            params.append(args.out.with_name("fleet_realtime.yaml"))
            params[-1].write_text(
                "/**/freegait_sim:\n  ros__parameters:\n    mode: realtime\n"
                f"    slice_period: {args.period}\n"
            )
        summaries = {
            n: [
                fleet_summary(
                    fleet_run(args.domain, n, args.learned, params),
                    args.window,
                    args.level / 1000,
                    marks,
                )
                for _ in range(args.runs)
            ]  # fmt: skip
            for n in args.fleet
        }
        print(
            f"graph_fleet.yaml, robot i on seed i, {mode}, {args.learned} slices learned in "
            f"all, moving mean over {args.window}, {args.runs} runs each (medians)\n"
        )
        print("\n".join(fleet_table(summaries, args.level / 1000)))
        args.out.with_name("fleet.json").write_text(json.dumps(summaries, indent=2))
        return 0
    if args.soak:
        report = soak(args.domain, args.soak, every=10_000, params=args.params)
        growth = {
            n: report["rss_kb_end"][n] / report["rss_kb_warm"][n] - 1 for n in report["rss_kb_end"]
        }
        report["rss_growth"] = growth
        for name, end in report["rss_kb_end"].items():
            warm = report["rss_kb_warm"][name]
            print(f"{name}: {warm / 1024:.1f} MB after warm-up, {end / 1024:.1f} MB at the end "
                  f"({growth[name]:+.1%})")  # fmt: skip
        print("slices/s by 10000 slices:", ", ".join(f"{r:.0f}" for _, r in report["rate"]))
        print(f"longest time with no new slice: {report['longest_still_s']:.0f} s (1 s resolution)")
        args.out.with_name("soak.json").write_text(json.dumps(report, indent=2))
        return 0
    graphs = {
        "hand-coded graph (sim + gait)": ("graph.yaml", (), ""),
        "learning graph, lockstep (sim + gait + learner)": ("graph_learning.yaml", (), ""),
        # the gait acting on the newest rules it has, as in the fleet (graph_fleet.yaml)
        "learning graph, free-running (graph_fleet.yaml, one robot)": (
            "graph_fleet.yaml",
            ("--robots", "1"),
            robot_names(1)[0],
        ),
    }
    runs = []
    for _ in range(args.runs):
        run = {"ping-pong": pingpong(args.domain, args.seconds, args.warmup)}
        for name, (graph, extra, namespace) in graphs.items():
            run[name] = graph_rate(
                graph, args.domain, args.seconds, args.warmup, args.params, extra, namespace
            )
        runs.append(run)
    print(f"{args.runs} runs of {args.seconds:g} s each, medians\n")
    print("\n".join(table(runs)))
    args.out.write_text(json.dumps(runs, indent=2))
    print(f"\ngraph_bench: wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
