"""The graph as a robot system, over DDS: adversarial input crashes no node and never makes the
robot unstable, a killed learner comes back and resumes, stop signals always end a node quietly,
and a foreign unstable command never reaches the rules."""

from __future__ import annotations

import math
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from ament_index_python.packages import get_package_share_directory
from conftest import (
    CONFIG,
    Driver,
    empty_rule_updates,
    ended,
    origin_of,
    processes_with,
    same_rules,
    stamp_of,
    start,
    start_graph,
)
from geometry_msgs.msg import Twist, Vector3
from rclpy.node import Node
from rclpy.parameter import Parameter

from freegait_gait.node import DIAGNOSTIC_NAME as GAIT_DIAGNOSTICS
from freegait_gait.node import GaitNode
from freegait_learner import rulefile
from freegait_learner.node import DIAGNOSTIC_NAME as LEARNER_DIAGNOSTICS
from freegait_learner.node import LearnerNode
from freegait_msgs.contract import (
    CMD_VEL,
    COMMAND_QOS,
    EXPERIENCE,
    EXPERIENCE_QOS,
    HISTORY_QOS,
    LATCHED_QOS,
    LEG_STATES,
    REWARD,
    RULES,
    RULES_QOS,
    RULES_SNAPSHOT,
    STEP_COMMAND,
)
from freegait_msgs.msg import Experience, LegStates, Reward, RuleSet, StepCommand
from freegait_msgs.robot import is_stable
from freegait_sim.node import SimNode

FUZZ = "fuzz"
"""frame_id of every fuzzed message with a header, so that the test can tell the robot's own."""


def stop(proc: subprocess.Popen, sig=signal.SIGINT) -> tuple[int, str]:
    proc.send_signal(sig)
    out, _ = proc.communicate(timeout=30)
    return proc.returncode, out


class Fuzzer(Node):
    """Publishes random and adversarial messages on every topic a node of the graph subscribes
    to: malformed values (NaN, inf, huge, negative), unstable up sets, masks beyond their field,
    slices far ahead, behind and on the live one, duplicates, oversized arrays."""

    def __init__(self, seed: int, **kwargs) -> None:
        super().__init__("fuzzer", **kwargs)
        self.rng = np.random.default_rng(seed)
        self.live = 0  # the robot's newest slice, as seen on leg_states
        self.pubs = {
            CMD_VEL: self.create_publisher(Twist, CMD_VEL, COMMAND_QOS),
            STEP_COMMAND: self.create_publisher(StepCommand, STEP_COMMAND, HISTORY_QOS),
            LEG_STATES: self.create_publisher(LegStates, LEG_STATES, LATCHED_QOS),
            REWARD: self.create_publisher(Reward, REWARD, HISTORY_QOS),
            EXPERIENCE: self.create_publisher(Experience, EXPERIENCE, EXPERIENCE_QOS),
            RULES: self.create_publisher(RuleSet, RULES, RULES_QOS),
            RULES_SNAPSHOT: self.create_publisher(RuleSet, RULES_SNAPSHOT, LATCHED_QOS),
        }
        self.create_subscription(LegStates, LEG_STATES, self.on_states, LATCHED_QOS)
        self.sent = 0

    def on_states(self, msg: LegStates) -> None:
        if msg.header.frame_id != FUZZ:
            self.live = max(self.live, msg.slice)

    def number(self) -> float:
        return float(self.rng.choice([math.nan, math.inf, -math.inf, -1.0, 1e9, 0.0, 0.02, 1e-3]))

    def slice_(self) -> int:
        choices = [self.live, self.live, self.live + 1, max(self.live - 1, 0), 0, 2**63, 10**6]
        return int(self.rng.choice(choices))

    def up(self) -> list[bool]:
        return [bool(b) for b in self.rng.random(6) < 0.5]

    def send(self) -> None:
        """One message on a topic drawn at random."""
        topic = self.rng.choice(list(self.pubs))
        msg = getattr(self, "_" + topic.replace("/", "_"))()
        if hasattr(msg, "header"):
            msg.header.frame_id = FUZZ
            msg.header.stamp = self.get_clock().now().to_msg()
            if self.rng.random() < 0.1:  # stamped far ahead
                msg.header.stamp.sec += 10**6
        self.pubs[topic].publish(msg)
        self.sent += 1

    def _cmd_vel(self) -> Twist:
        return Twist(
            linear=Vector3(x=self.number(), y=self.number()), angular=Vector3(z=self.number())
        )

    def _freegait_step_command(self) -> StepCommand:
        name = "x" * int(self.rng.choice([3, 10_000]))
        return StepCommand(slice=self.slice_(), up=self.up(), strategy=name)

    def _freegait_leg_states(self) -> LegStates:
        margins = [self.number() if self.rng.random() < 0.3 else 0.02 for _ in range(6)]
        return LegStates(
            slice=self.slice_(), heading=self.number(), turn=self.number(), lifted=self.up(),
            foot_x=[self.number() for _ in range(6)], foot_y=[0.08] * 6, rear_margin=margins,
        )  # fmt: skip

    def _freegait_reward(self) -> Reward:
        return Reward(
            slice=self.slice_(), advance=self.number(), unblocked_advance=self.number(),
            blocked=bool(self.rng.random() < 0.5), held=bool(self.rng.random() < 0.5),
            executed=self.up(),
        )  # fmt: skip

    def _freegait_experience(self) -> Experience:
        k = self.slice_() if self.rng.random() < 0.5 else self.live  # the live slice, or fuzz
        state, reward = self._freegait_leg_states(), self._freegait_reward()
        after = self._freegait_leg_states()
        if self.rng.random() < 0.5:  # one slice throughout: only the values are fuzzed
            state.slice, reward.slice, after.slice = k, k, k + 1
        return Experience(slice=k, state=state, reward=reward, next_state=after)

    def _rule_set(self, snapshot: bool) -> RuleSet:
        n = int(self.rng.choice([0, 1, 40]))
        ints = {"ids": 50, "view_mask": 2**16, "view_values": 2**16, "command_mask": 2**8,
                "command_values": 2**8, "updates": 9}  # fmt: skip
        rules = {field: [int(v) for v in self.rng.integers(0, high, n)]
                 for field, high in ints.items()}  # fmt: skip
        rules["confidence_index"] = [int(v) for v in self.rng.integers(-5, 50, n)]
        # now and then one array longer than the others
        long = int(self.rng.random() < 0.1)
        rules["q"], rules["e"] = [self.number() for _ in range(n + long)], [0.01] * n
        return RuleSet(
            slice=self.slice_(), snapshot=snapshot, **rules,
            # now and then more removed ids than any rule set holds: an oversized array
            removed_ids=self.rng.integers(0, 50, 200_000 if self.rng.random() < 0.05 else 3),
            empty_rule_error=self.number(), beta=float(self.rng.choice([0.8, 1.5, math.nan])),
            eta=7.0,
        )  # fmt: skip

    def _freegait_rules(self) -> RuleSet:
        return self._rule_set(snapshot=False)

    def _freegait_rules_snapshot(self) -> RuleSet:
        return self._rule_set(snapshot=True)


def dropped(watch: Driver, node: str, topic: str | None = None) -> int:
    """How many inputs the node whose diagnostics are named ``node`` says it dropped, on
    ``topic`` or on any topic."""
    status = watch.diagnostics.get(node)
    counts = {} if status is None else {kv.key: kv.value for kv in status.values}
    keys = [f"dropped {topic}"] if topic else [k for k in counts if k.startswith("dropped ")]
    return sum(int(counts.get(k, 0)) for k in keys)


class Watch(Driver):
    """The test's view of the robot: only what the robot itself published (not the fuzz)."""

    def on_states(self, msg):
        if msg.header.frame_id != FUZZ:
            super().on_states(msg)

    def on_reward(self, msg):
        if msg.header.frame_id != FUZZ:
            super().on_reward(msg)


def test_fuzzing_every_input_of_the_learning_graph_crashes_nothing(graph, tmp_path):
    layer = tmp_path / "fuzz.yaml"
    layer.write_text((CONFIG / "experiment.yaml").read_text())
    launcher = start_graph(CONFIG / "graph_learning.yaml", layer, domain=graph.domain)
    try:
        watch = graph.add(Watch)
        graph.spin_until(lambda: len(watch.rewards) >= 50, timeout=60)
        fuzzer = graph.add(Fuzzer, seed=1)
        graph.spin_until(lambda: all(p.get_subscription_count() for p in fuzzer.pubs.values()))
        deadline = time.monotonic() + 120
        while fuzzer.sent < 3000:  # thousands of messages, as fast as this process sends them
            assert time.monotonic() < deadline
            for _ in range(20):
                fuzzer.send()
            graph.executor.spin_once(timeout_sec=0.01)
        # the robot walks on: a teleop gives a heading again (one that no fuzzed cmd_vel has),
        # and from the slice it takes effect on, it advances
        watch.vel.publish(Twist(linear=Vector3(x=0.3, y=0.1)))

        def after() -> list[int]:
            at = [k for k, s in watch.states.items() if s.heading == math.atan2(0.1, 0.3)]
            return [k for k in watch.rewards if at and k >= min(at)]

        graph.spin_until(lambda: len(after()) >= 300, timeout=60, progress=lambda: len(after()))
        later = [watch.rewards[k] for k in sorted(after())[100:]]
        # it steps and advances (learning from scratch, its first slices are slow)
        assert not any(r.held for r in later) and sum(r.advance for r in later) > 0.2
        nodes = processes_with(f"--params-file {layer}", exclude=launcher.pid)
        assert len(nodes) == 3  # sim, gait and learner, all alive
        # the gait refused malformed rule sets and the learner malformed inputs: each counts them
        # in its diagnostics (its log warns once a second per topic, so the counts are the record)
        graph.spin_until(
            lambda: (
                dropped(watch, GAIT_DIAGNOSTICS, RULES) > 0
                and dropped(watch, LEARNER_DIAGNOSTICS) > 0
            ),
            timeout=30,
        )
    finally:
        code, out = stop(launcher)
    assert code == 0, out
    assert "exited with" not in out and "Traceback" not in out  # no node died, none respawned
    # nothing the robot reported broke the stability rule, and it refused what it was sent
    assert all(is_stable(s.lifted) for s in watch.states.values())
    assert all(is_stable(r.executed) for r in watch.rewards.values())
    assert watch.counters["wrong_slice"] > 0 and watch.counters["bad_cmd_vel"] > 0
    assert watch.counters[f"dropped {STEP_COMMAND}"] > 0  # the oversized strategy names
    assert "dropped a message on" in out


@pytest.mark.parametrize("graph_file", ["graph_learning.yaml", "graph_fleet.yaml"])
def test_a_killed_learner_is_respawned_and_resumes_from_its_file(graph, tmp_path, ros_home,
                                                                 graph_file):  # fmt: skip
    """kill -9 of the learner in mid-run, its rules in its default file: the launcher respawns
    it, the graph goes on without a restart of the gait or the robot, and the learner resumes
    with the rules of its last save, which has lost at most save_every of the slices learned
    (the robots in realtime, a slice every 20 ms, as robots run: a save is written before the
    next slice)."""
    save_every = 50  # the default
    rules_file = ros_home / "freegait" / "rules.json"
    layer = tmp_path / "realtime.yaml"
    layer.write_text(
        (CONFIG / "experiment.yaml").read_text()
        + "/**/freegait_sim:\n  ros__parameters:\n    mode: realtime\n    slice_period: 0.02\n"
    )
    launcher = start_graph(CONFIG / graph_file, layer, domain=graph.domain)
    robot = "robot1" if graph_file == "graph_fleet.yaml" else ""
    learned: list[int] = []  # slices learned so far, by the empty rule's updates, each increment
    snapshots: list[RuleSet] = []
    try:
        watch = graph.add(Watch, namespace=f"/{robot}" if robot else None)
        listener = graph.add(Node, node_name="rules_listener")

        def on_rules(msg: RuleSet) -> None:
            learned.extend(empty_rule_updates(msg))

        listener.create_subscription(RuleSet, "/" + RULES, on_rules, RULES_QOS)
        listener.create_subscription(RuleSet, "/" + RULES_SNAPSHOT, snapshots.append, LATCHED_QOS)
        graph.spin_until(
            lambda: len(watch.rewards) >= 300 and rules_file.exists() and learned, timeout=60
        )
        learners = processes_with("learner_node", f"--params-file {layer}", exclude=launcher.pid)
        assert len(learners) == 1
        killed = time.time()
        subprocess.run(["kill", "-9", str(learners[0])], check=True)
        at_kill = max(learned)  # the empty rule is updated once a slice learned
        saved = rulefile.load(rules_file)
        in_file = int(saved.rules.updates[0])
        walked = len(watch.rewards)

        def since_kill() -> list[RuleSet]:
            return [m for m in snapshots if stamp_of(m) >= killed]

        # respawned after its delay: its first snapshot is the file's rules (the listener gets
        # the latest once it discovers the new learner: that one, or one learned on from it)
        graph.spin_until(since_kill, timeout=60)
        resumed = since_kill()[0]
        assert int(resumed.updates[0]) >= in_file
        assert int(resumed.updates[0]) > in_file or same_rules(resumed, saved)
        # whichever snapshot came first, it says it started from the file's rules
        assert origin_of(resumed) == {"file": str(rules_file), "rules": len(saved.rules),
                                       "slices_learned": in_file}  # fmt: skip
        graph.spin_until(lambda: len(watch.rewards) >= walked + 200, timeout=60)
        graph.spin_until(lambda: max(learned) >= in_file + 100, timeout=60)  # it learns on
        after = processes_with("learner_node", f"--params-file {layer}", exclude=launcher.pid)
        assert len(after) == 1 and after != learners
    finally:
        code, out = stop(launcher)
    assert "learner_node exited with -9, respawning" in out
    assert f"resumed from {rules_file}: {len(saved.rules)} rules, {in_file} slices learned" in out
    # the file had lost at most save_every of the slices seen learned (it can be ahead of them:
    # a save is handed over before the rules go out, and this listener lags behind)
    assert at_kill - save_every <= in_file
    assert all(is_stable(s.lifted) for s in watch.states.values())
    assert all(is_stable(r.executed) for r in watch.rewards.values())
    assert code == 0, out


@pytest.mark.parametrize("round_", range(4))
def test_two_stop_signals_a_few_milliseconds_apart_end_every_node_quietly(graph, round_):
    """What a terminal's Ctrl-C does under ros2 launch: the process group gets SIGINT, and launch
    forwards another one to each node. Each node must end with 0 and no traceback, wherever the
    signals land."""
    domain_id = graph.domain
    sim_share = Path(get_package_share_directory("freegait_sim")) / "config"
    learner_share = Path(get_package_share_directory("freegait_learner")) / "config"
    procs = [
        start("freegait_sim", "sim_node", "--ros-args", "--params-file",
              str(sim_share / "sim.yaml"), domain=domain_id),
        start("freegait_gait", "gait_node", "--ros-args", "--params-file",
              str(CONFIG / "gait_learned.yaml"), domain=domain_id),
        start("freegait_learner", "learner_node", "--ros-args", "--params-file",
              str(learner_share / "learner.yaml"), domain=domain_id),
    ]  # fmt: skip
    try:
        # the lockstep learning graph runs (every node is up: the learned gait waits for the
        # learner's rules of each slice), for a number of slices that differs by round
        watch = graph.add(Driver)
        graph.spin_until(
            lambda: len(watch.rewards) >= 20 + 40 * round_,
            timeout=60,
            progress=lambda: len(watch.rewards),
        )
        order = np.random.default_rng(round_).permutation(len(procs))
        for k in order:
            procs[k].send_signal(signal.SIGINT)
        time.sleep(0.002 * (round_ + 1))
        for k in order:
            procs[k].send_signal(signal.SIGINT)
        results = [ended(p, 30) for p in procs]
    finally:
        for p in procs:
            p.kill()
    for p, out in zip(procs, results, strict=True):
        assert p.returncode == 0, out
        assert "Traceback" not in out and "Error" not in out, out


def test_a_foreign_unstable_command_is_refused_and_never_learned(graph):
    graph.add(SimNode, parameter_overrides=[Parameter("initial_posture", value="random")])
    gait = graph.add(GaitNode, parameter_overrides=[Parameter("strategy", value="learned")])
    learner = graph.add(LearnerNode)
    watch = graph.add(Watch)
    increments: dict[int, RuleSet] = {}
    watch.create_subscription(
        RuleSet, RULES, lambda m: increments.setdefault(m.slice, m), RULES_QOS
    )
    graph.spin_until(lambda: len(watch.rewards) >= 20, timeout=30)
    # Hold the learner back: the learned gait then waits for its rules, and a foreign command
    # for the live slice is the first one the sim gets.
    graph.executor.remove_node(learner)
    # what it published before is answered: its last increment is for slice learner.next, so
    # the gait waits for the rules of the slice after it, which the robot is at (this node has
    # that slice's leg states and the reward of the slice before)
    last = learner.next
    graph.spin_until(
        lambda: (
            gait.waiting is not None
            and gait.waiting.slice == last + 1
            and last + 1 in watch.states
            and last in watch.rewards
        )
    )
    live = max(watch.states)
    assert live == max(watch.rewards) + 1  # the gait waits for the rules of the live slice
    watch.cmd.publish(StepCommand(slice=live, up=[True, True] + [False] * 4, strategy="foreign"))
    graph.spin_until(lambda: live in watch.rewards and watch.counters.get("rejected_unstable"))
    assert watch.rewards[live].held and not any(watch.rewards[live].executed)
    graph.executor.add_node(learner)
    graph.spin_until(lambda: watch.executed(live + 30), timeout=30)  # the graph goes on
    # the held slice reached no rule: the learner passed it with an empty increment, and the
    # stream broke there, so the next slices (executed by the gait) wait for their n-step
    # targets; then it learns from the first of them
    n = learner.params.n_step
    assert all(not increments[live + 1 + j].ids for j in range(n))
    assert not increments[live + 1].removed_ids
    assert increments[live + 1 + n].ids
    assert all(is_stable(s.lifted) for s in watch.states.values())
