"""The learning graph over DDS (sim, gait acting with the learned rules, learner) repeats the
in-process run of the same seed exactly: same steps, same rewards, same rule set."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from conftest import Driver, experience
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.node import Node
from rclpy.parameter import Parameter
from std_srvs.srv import Trigger

from freegait_gait.node import DIAGNOSTIC_NAME as GAIT_DIAGNOSTICS
from freegait_gait.node import WAIT_WARNING, GaitNode
from freegait_lab.experiment import SCENARIOS, learn, run
from freegait_learner import rulefile
from freegait_learner.conversions import RuleMirror
from freegait_learner.learned import Learned
from freegait_learner.node import DIAGNOSTIC_NAME as LEARNER_DIAGNOSTICS
from freegait_learner.node import LearnerNode
from freegait_learner.partial_rules import PRESETS, PartialRuleParams
from freegait_learner.partial_rules import RuleSet as CoreRules
from freegait_msgs.contract import (
    EXPERIENCE,
    EXPERIENCE_QOS,
    LATCHED_QOS,
    LEG_STATES,
    REWARD,
    RULES,
    RULES_QOS,
    RULES_SNAPSHOT,
    STREAM_QOS,
)
from freegait_msgs.msg import Experience, LegStates, Reward, RuleSet
from freegait_msgs.robot import up_mask
from freegait_sim.node import SimNode

SEED, SLICES = 5, 120


def add_sim(graph, seed: int) -> SimNode:
    """The sim node on the paper's random-heading scenario."""
    scenario = SCENARIOS["headings"]
    return graph.add(
        SimNode,
        parameter_overrides=[
            Parameter("seed", value=seed),
            Parameter("initial_posture", value=scenario.initial_posture),
            Parameter("heading_mean_slices", value=scenario.heading_mean_slices),
        ],
    )


@pytest.mark.parametrize(
    ("switches", "slices"),
    [
        (PRESETS["paper"], SLICES),
        ({}, 400),  # the defaults' first rules are created after slice 200 on this seed
        (PRESETS["paper"] | {"features": "margins"}, SLICES),
        (PRESETS["paper"] | {"consolidate": 100, "pessimism": 6, "support": 0.1}, SLICES),
    ],
    ids=["paper", "defaults", "margins", "consolidate"],
)
def test_lockstep_learning_over_dds_equals_the_in_process_run(graph, switches, slices):
    add_sim(graph, SEED)
    graph.add(
        GaitNode,
        parameter_overrides=[Parameter("strategy", value="learned"), Parameter("seed", value=SEED)],
    )
    # snapshots every 3 slices: they come on their own topic, interleaved with the increments
    graph.add(
        LearnerNode,
        parameter_overrides=[
            Parameter("seed", value=SEED),
            Parameter("snapshot_every", value=3),
            *(Parameter(name, value=value) for name, value in switches.items()),
        ],
    )
    watch = graph.add(Driver)
    messages: list[RuleSet] = []
    watch.create_subscription(RuleSet, RULES, messages.append, RULES_QOS)
    watch.create_subscription(RuleSet, RULES_SNAPSHOT, messages.append, LATCHED_QOS)
    graph.spin_until(lambda: any(m.slice >= slices and not m.snapshot for m in messages), 60)

    reference = learn("partial_rules", SCENARIOS["headings"], SEED, slices, **switches)
    commands = {c.slice: up_mask(c.up) for c in watch.commands}
    assert [commands[k] for k in range(slices)] == reference.actions.tolist()
    assert [watch.rewards[k].advance for k in range(slices)] == reference.rewards.tolist()

    mirror = RuleMirror()
    mirror.apply(next(m for m in messages if m.snapshot and m.slice == 0))
    for m in sorted((m for m in messages if not m.snapshot), key=lambda m: m.slice):
        if m.slice <= slices:
            assert mirror.apply(m)
    assert mirror.slice == slices
    ours: CoreRules = reference.learner.rules
    for name in ("ids", "view_mask", "view_values", "command_mask", "command_values", "q", "e",
                 "i", "updates"):  # fmt: skip
        assert np.array_equal(getattr(mirror.rules, name), getattr(ours, name)), name
    assert len(ours) > 37  # rules were created on the way


def test_save_reset_services_and_snapshot_for_late_joiners(graph, tmp_path):
    path = tmp_path / "rules.yaml"
    graph.add(SimNode)
    graph.add(GaitNode, parameter_overrides=[Parameter("strategy", value="learned")])
    graph.add(
        LearnerNode,
        parameter_overrides=[
            Parameter("rules_file", value=str(path)),
            Parameter("snapshot_every", value=10),
        ],
    )
    watch = graph.add(Driver)
    graph.spin_until(lambda: len(watch.rewards) >= 30, 30)
    late: list[RuleSet] = []  # joins now: gets the latest snapshot from the latched topic
    watch.create_subscription(RuleSet, RULES_SNAPSHOT, late.append, LATCHED_QOS)
    graph.spin_until(lambda: late)
    assert late[0].snapshot and late[0].slice >= 30 - 10 and late[0].slice % 10 == 0

    def call(name):
        client = watch.create_client(Trigger, f"/freegait_learner/{name}")
        graph.spin_until(lambda: client.service_is_ready())
        future = client.call_async(Trigger.Request())
        graph.spin_until(future.done)
        return future.result()

    saved = call("save")
    assert saved.success and path.exists()
    in_file = rulefile.load(path)
    assert len(in_file.rules) == int(saved.message.split()[1])
    assert in_file.params == PartialRuleParams()  # the configuration they were learned with
    reset = call("reset")
    assert reset.success
    graph.spin_until(lambda: any(len(m.ids) == 37 for m in late))  # the initial controller


def test_a_learner_refuses_rules_learned_otherwise_and_says_how(graph, tmp_path):
    path = tmp_path / "rules.json"
    paper = PartialRuleParams(**PRESETS["paper"])
    rulefile.save(CoreRules.initial(paper.initial_error), path, paper)
    with pytest.raises(ValueError) as refused:
        graph.add(LearnerNode, parameter_overrides=[Parameter("rules_file", value=str(path))])
    why = str(refused.value)
    assert (
        f"{path} was learned with other parameters: gamma 0.5 (here 0.9), n_step 1 (here 3)" in why
    )
    assert "support 0.0 (here 0.1)" in why and "start_over" in why


def test_frozen_rules_run_the_learned_gait_without_learning(graph, tmp_path):
    trained = learn("partial_rules", SCENARIOS["headings"], SEED, 600).learner
    path = tmp_path / "rules.json"
    rulefile.save(trained.rules, path, trained.params)
    with pytest.raises(ValueError, match="learn is false: no rule file .* to act on"):
        graph.add(LearnerNode, parameter_overrides=[Parameter("learn", value=False)])

    seed, slices = SEED + 1, 60
    add_sim(graph, seed)
    graph.add(GaitNode, parameter_overrides=[Parameter("strategy", value="learned")])
    graph.add(
        LearnerNode,
        parameter_overrides=[
            Parameter("learn", value=False),
            Parameter("rules_file", value=str(path)),
            Parameter("save_every", value=10),
        ],
    )
    watch = graph.add(Driver)
    messages: list[RuleSet] = []
    watch.create_subscription(RuleSet, RULES, messages.append, RULES_QOS)
    graph.spin_until(lambda: len(watch.rewards) >= slices, 60)

    # the gait acts on the file's rules, sampling as always: the in-process run on fixed rules
    reference = run(
        Learned.fixed(trained.rules, trained.params), SCENARIOS["headings"], seed, slices
    )
    commands = {c.slice: up_mask(c.up) for c in watch.commands}
    assert [commands[k] for k in range(slices)] == [up_mask(u) for u in reference.up]
    assert [watch.rewards[k].advance for k in range(slices)] == reference.advance.tolist()
    # nothing learned, nothing saved over the file
    assert messages and all(not m.ids and not m.removed_ids for m in messages)
    loaded = rulefile.load(path).rules
    assert np.array_equal(loaded.q, trained.rules.q) and len(loaded) == len(trained.rules)


def test_the_learning_graph_goes_on_with_its_rules_when_the_sim_restarts(graph):
    sim = add_sim(graph, SEED)
    graph.add(GaitNode, parameter_overrides=[Parameter("strategy", value="learned")])
    learner = graph.add(LearnerNode)
    watch = graph.add(Driver)
    rewards: list[int] = []  # slices rewarded, in arrival order (both runs)
    watch.create_subscription(Reward, REWARD, lambda m: rewards.append(m.slice), STREAM_QOS)
    graph.spin_until(lambda: len(rewards) >= 40, 30)
    graph.remove(sim)  # the robot driver stops; a new one starts a new run at slice 0
    # the learner takes what the first run had sent: it learned up to the last reward
    graph.spin_until(lambda: learner.next == max(rewards) + 1)
    updates = int(learner.learner.rules.updates[0])  # the empty rule: one update per slice
    before = len(rewards)
    add_sim(graph, SEED + 1)
    graph.spin_until(lambda: len(rewards) >= before + 30 and learner.next >= 30, 30)
    assert rewards[before : before + 30] == list(range(30))
    # the rules went on learning from where the first run left them (a run's first n_step - 1
    # slices are learned once their n-step targets are known; the old run's last ones never)
    wait = learner.params.n_step - 1
    assert int(learner.learner.rules.updates[0]) == updates + learner.next - wait


def a_robot(graph, learner):
    """A robot of the test's: its leg states and experience publishers, once the learner
    matched both."""
    robot = graph.add(Node, node_name="robot")
    states = robot.create_publisher(LegStates, LEG_STATES, LATCHED_QOS)
    slices = robot.create_publisher(Experience, EXPERIENCE, EXPERIENCE_QOS)
    graph.spin_until(lambda: states.get_subscription_count() and slices.get_subscription_count())
    return robot, states, slices


def test_the_learner_passes_held_slices_with_empty_increments(graph):
    # A held slice executed no command (realtime: nobody answered in time): nothing to learn,
    # but the gait waits for the rules of the next slice, so they must come.
    learner = graph.add(LearnerNode)
    robot, states, slices = a_robot(graph, learner)
    increments: list[RuleSet] = []
    robot.create_subscription(RuleSet, RULES, increments.append, RULES_QOS)
    graph.spin_until(lambda: robot.count_publishers(RULES) > 0)
    states.publish(LegStates(slice=0))  # the run starts
    graph.spin_until(lambda: learner.next == 0)
    for k in range(5):
        slices.publish(experience(k, held=True))
        graph.spin_until(lambda k=k: learner.next == k + 1)
    graph.spin_until(lambda: len(increments) == 5)
    assert [m.slice for m in increments] == [1, 2, 3, 4, 5]
    assert all(not m.ids and not m.removed_ids for m in increments)
    assert int(learner.learner.rules.updates[0]) == 0  # nothing learned


def test_the_learner_goes_on_when_a_waiting_robots_slice_0_comes_again_after_its_experience(
    graph,
):
    # A lockstep robot that waited for its first command repeated slice 0's leg states; leg states
    # and experience are two topics, so the repeat can come after slice 0 was learned. It is this
    # run's slice 0 (the same start, its stamp), not a restart: the learner goes on (once it took
    # it for a restart waiting for the old robot to go, and stopped learning for good).
    learner = graph.add(LearnerNode)
    _, states, slices = a_robot(graph, learner)
    start = LegStates(slice=0, rear_margin=[0.01] * 6)
    start.header.stamp.sec, start.header.stamp.nanosec = 5, 7
    states.publish(start)
    graph.spin_until(lambda: learner.next == 0)
    first = experience(0)
    first.state.header.stamp = start.header.stamp
    slices.publish(first)
    graph.spin_until(lambda: learner.next == 1)
    states.publish(start)  # the repeat, then slice 1's states on the same topic, after it
    states.publish(LegStates(slice=1, rear_margin=[0.01] * 6))
    graph.spin_until(lambda: learner.streams[0].latest == 1)
    slices.publish(experience(1))
    graph.spin_until(lambda: learner.next == 2)
    assert learner.streams[0].restart is None and learner.learned == 2


def test_the_learner_knows_the_robots_slice_from_the_experience_when_its_states_come_late(graph):
    # A learner that keeps up takes a slice's experience before the next slice's leg states
    # (another topic) and passes those over; the experience carries them, so the robot's newest
    # slice still moves (once it stood at the run's first and the robot looked stalled).
    learner = graph.add(LearnerNode)
    _, states, slices = a_robot(graph, learner)
    states.publish(LegStates(slice=0, rear_margin=[0.01] * 6))
    graph.spin_until(lambda: learner.next == 0)
    for k in range(3):
        slices.publish(experience(k))
    graph.spin_until(lambda: learner.next == 3)
    assert (learner.streams[0].latest, learner.streams[0].lag) == (3, 0)


def test_slices_whose_experience_never_came_are_counted_as_lost(graph):
    # Slices 1 and 2 never reach the learner (dropped beyond the history of a robot that did not
    # wait for it): it learns 0 and 3, counts two lost, and its diagnostics say so (WARN).
    learner = graph.add(LearnerNode)
    _, states, slices = a_robot(graph, learner)
    watch = graph.add(Driver)
    states.publish(LegStates(slice=0, rear_margin=[0.01] * 6))
    graph.spin_until(lambda: learner.next == 0)
    for k in (0, 3):
        slices.publish(experience(k))
    graph.spin_until(lambda: learner.next == 4)
    assert learner.learned == 2 and learner.streams[0].lost == 2

    def reported() -> bool:
        status = watch.diagnostics.get(LEARNER_DIAGNOSTICS)
        values = {} if status is None else {kv.key: kv.value for kv in status.values}
        return values.get("robot: slices lost") == "2"

    graph.spin_until(reported, timeout=5)
    status = watch.diagnostics[LEARNER_DIAGNOSTICS]
    assert status.level == DiagnosticStatus.WARN and "2 slices lost" in status.message


def test_a_restarted_gait_node_picks_up_the_learned_rules_and_goes_on(graph):
    add_sim(graph, SEED)
    gait = graph.add(GaitNode, parameter_overrides=[Parameter("strategy", value="learned")])
    # snapshots every 100 slices (the default): the gait rejoins between two of them
    learner = graph.add(LearnerNode)
    watch = graph.add(Driver)
    graph.spin_until(lambda: len(watch.rewards) >= 40, 30)
    graph.remove(gait)  # the gait process dies; a new one starts
    stopped = learner.next
    graph.add(GaitNode, parameter_overrides=[Parameter("strategy", value="learned")])
    graph.spin_until(lambda: learner.next >= stopped + 30, 30)
    assert all(k in watch.rewards for k in range(stopped, stopped + 29))


def test_a_learned_gait_without_learner_says_why_it_stands_and_walks_on_another_strategy(
    graph, capfd
):
    graph.add(SimNode)
    gait = graph.add(GaitNode, parameter_overrides=[Parameter("strategy", value="learned")])
    watch = graph.add(Driver)
    logged: list[str] = []

    def warned() -> bool:
        logged.append(capfd.readouterr().err)
        return "is the learner node running?" in "".join(logged)

    graph.spin_until(warned, timeout=10)  # the watchdog, after 3 s of waiting
    assert gait.waiting is not None and not watch.rewards  # no rules, no step: it stands
    assert gait.set_parameters([Parameter("strategy", value="ccn")])[0].successful
    graph.spin_until(lambda: watch.executed(5), timeout=10)  # the waiting slice answered


def test_an_invalid_state_is_dropped_and_counted_not_waited_on(graph, capfd):
    # A learned gait that gets a state with a NaN rear margin drops it at once (no command, the
    # robot holds), counts it in its diagnostics, and does not wait for rules to act on it.
    gait = graph.add(GaitNode, parameter_overrides=[Parameter("strategy", value="learned")])
    robot = graph.add(Node, node_name="robot")
    watch = graph.add(Driver)
    states = robot.create_publisher(LegStates, LEG_STATES, LATCHED_QOS)
    graph.spin_until(lambda: states.get_subscription_count() >= 2)
    states.publish(LegStates(slice=0, rear_margin=[math.nan] + [0.01] * 5))

    def counted() -> bool:
        status = watch.diagnostics.get(GAIT_DIAGNOSTICS)
        values = {} if status is None else {kv.key: kv.value for kv in status.values}
        return values.get(f"dropped {LEG_STATES}") == "1"

    graph.spin_until(counted, timeout=5)
    assert gait.waiting is None and not watch.commands
    deadline = time.monotonic() + WAIT_WARNING + 1.5  # the watchdog runs at 1 Hz
    graph.spin_until(lambda: time.monotonic() > deadline, timeout=10)
    err = capfd.readouterr().err
    assert "rear margins" in err and "is the learner node running?" not in err
    assert gait.waiting is None and not watch.commands
    assert watch.diagnostics[GAIT_DIAGNOSTICS].level == DiagnosticStatus.WARN
