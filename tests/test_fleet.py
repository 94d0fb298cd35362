"""Many robots, one learner: each robot's slices are kept apart, all are learned into one rule
set, none is lost within the experience's history and those beyond it are counted, and a fleet
graph walks (over DDS)."""

from __future__ import annotations

import signal

import yaml
from conftest import CONFIG, WATCH_QOS, experience, start_graph
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.node import Node
from rclpy.parameter import Parameter

from freegait_gait.node import GaitNode, GaitNodeConfig
from freegait_lab.experiment import SCENARIOS, learn
from freegait_learner import rulefile
from freegait_learner.node import DIAGNOSTIC_NAME as LEARNER_DIAGNOSTICS
from freegait_learner.node import LearnerNode
from freegait_msgs.contract import (
    DIAGNOSTICS,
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
from freegait_sim.node import SimNode


def test_the_learner_keeps_each_robots_slices_apart(graph):
    # Two robots with the same slice numbers: robot1 holds every slice (nothing executed), robot2
    # executes each. Learned apart, only robot2's slices reach the rules, each once; mixed, a held
    # slice would cancel robot2's or robot1's would be learned from.
    learner = graph.add(
        LearnerNode, parameter_overrides=[Parameter("robots", value="robot1,robot2")]
    )
    robots = {
        name: graph.add(Node, node_name="fake", namespace=f"/{name}")
        for name in ("robot1", "robot2")
    }
    pubs = {
        name: node.create_publisher(Experience, EXPERIENCE, EXPERIENCE_QOS)
        for name, node in robots.items()
    }
    states = {name: node.create_publisher(LegStates, LEG_STATES, LATCHED_QOS)
              for name, node in robots.items()}  # fmt: skip
    increments: list[RuleSet] = []
    robots["robot1"].create_subscription(RuleSet, "/" + RULES, increments.append, RULES_QOS)
    graph.spin_until(
        lambda: all(p.get_subscription_count() for p in [*pubs.values(), *states.values()])
    )
    margins = {
        "robot1": [0.01, 0.02, 0.03, 0.04, 0.05, 0.06],
        "robot2": [0.06, 0.05, 0.04, 0.03, 0.02, 0.01],
    }
    for name, pub in states.items():  # a run starts at the robot's leg states
        pub.publish(LegStates(slice=0, rear_margin=margins[name]))
    graph.spin_until(lambda: all(s.next == 0 for s in learner.streams))
    for k in range(5):
        for name, pub in pubs.items():
            pub.publish(experience(k, held=name == "robot1", margins=margins[name]))
    graph.spin_until(lambda: all(s.next == 5 for s in learner.streams))
    assert learner.learned == 5  # robot2's five slices, robot1's none
    assert [(s.held, s.lost) for s in learner.streams] == [(5, 0), (0, 0)]
    wait = learner.params.n_step - 1  # robot2's last slices wait for their n-step targets
    assert int(learner.learner.rules.updates[0]) == 5 - wait
    graph.spin_until(lambda: len(increments) >= 10)
    assert [m.slice for m in increments[-10:]] == list(range(1, 11))  # one label sequence


def test_a_fleet_learner_that_came_late_tells_the_gaits_it_has_taken_nothing_yet(graph):
    # The learner first sees robot1 at slice 60 (it came late): the run's earlier slices may
    # still come from the experience's history, so until it takes one it tells robot1's gait it
    # has taken nothing (0), not 60, and the gait's max_lead counts from there (once a robot ran
    # max_lead slices past 60 and the learner was then that much further behind).
    learner = graph.add(LearnerNode, parameter_overrides=[Parameter("robots", value="robot1")])
    robot = graph.add(Node, node_name="fake", namespace="/robot1")
    pub = robot.create_publisher(Experience, EXPERIENCE, EXPERIENCE_QOS)
    states = robot.create_publisher(LegStates, LEG_STATES, LATCHED_QOS)
    rules: list[RuleSet] = []
    robot.create_subscription(RuleSet, "/" + RULES, rules.append, RULES_QOS)
    robot.create_subscription(RuleSet, "/" + RULES_SNAPSHOT, rules.append, LATCHED_QOS)
    graph.spin_until(lambda: pub.get_subscription_count() and states.get_subscription_count())
    graph.spin_until(lambda: robot.count_publishers("/" + RULES) > 0)
    states.publish(LegStates(slice=60, rear_margin=[0.01] * 6))
    graph.spin_until(lambda: learner.streams[0].next == 60 and rules)
    assert list(rules[-1].robots_next) == [0]
    pub.publish(experience(0))  # the history's first slice
    graph.spin_until(lambda: learner.streams[0].next == 1 and rules[-1].robots_next[0] == 1)


def test_a_learner_that_falls_behind_beyond_the_history_counts_what_it_lost(graph):
    # The learner takes slice 0, then is held back while the robot runs 1200 more slices: the
    # history keeps the newest 1000 (EXPERIENCE_QOS), so it learns slices 201 to 1200 and counts
    # the 200 it never got as lost, in its diagnostics too (never silently).
    learner = graph.add(LearnerNode)
    robot = graph.add(Node, node_name="fake")
    pub = robot.create_publisher(Experience, EXPERIENCE, EXPERIENCE_QOS)
    states = robot.create_publisher(LegStates, LEG_STATES, LATCHED_QOS)
    graph.spin_until(lambda: pub.get_subscription_count() and states.get_subscription_count())
    margins = [0.01, 0.02, 0.03, 0.04, 0.05, 0.06]
    states.publish(LegStates(slice=0, rear_margin=margins))
    graph.spin_until(lambda: learner.next == 0)
    pub.publish(experience(0, margins=margins))
    graph.spin_until(lambda: learner.next == 1)
    graph.executor.remove_node(learner)
    for k in range(1, 1201):
        pub.publish(experience(k, margins=margins))
    graph.executor.add_node(learner)
    graph.spin_until(lambda: learner.next == 1201, timeout=60)
    stream = learner.streams[0]
    assert (stream.lost, learner.learned) == (200, 1 + 1000)
    statuses: list = []
    robot.create_subscription(DiagnosticArray, DIAGNOSTICS, lambda m: statuses.extend(m.status),
                              STREAM_QOS)  # fmt: skip
    graph.spin_until(lambda: any(s.name == LEARNER_DIAGNOSTICS for s in statuses))
    status = next(s for s in statuses if s.name == LEARNER_DIAGNOSTICS)
    values = {kv.key: kv.value for kv in status.values}
    assert values["robot: slices lost"] == "200" and "200 slices lost" in status.message


def test_a_lockstep_fleet_of_four_loses_no_slice(graph, tmp_path):
    # Four lockstep robots and their gaits as processes, the learner in this process: the robots
    # would outrun it on two cores, but each gait waits when its robot is max_lead slices ahead
    # of the learner, which learns every slice they executed.
    robots_only = tmp_path / "robots.yaml"
    fleet = yaml.safe_load((CONFIG / "graph_fleet.yaml").read_text())
    fleet["nodes"] = [n for n in fleet["nodes"] if not n.get("fleet")]
    robots_only.write_text(yaml.safe_dump(fleet))
    names = ",".join(f"robot{i}" for i in range(1, 5))
    learner = graph.add(LearnerNode, parameter_overrides=[Parameter("robots", value=names)])
    launcher = start_graph(robots_only, CONFIG / "experiment.yaml", domain=graph.domain,
                           extra=("--robots", "4"))  # fmt: skip
    try:
        lags = []
        graph.spin_until(
            lambda: (
                lags.append(max(s.lag for s in learner.streams))
                or all(s.latest >= 300 for s in learner.streams)
            ),
            timeout=60,
            # the slowest robot's: a robot that stalls fails the test, and the others walking
            # on do not keep it waiting
            progress=lambda: min(s.latest for s in learner.streams),
        )
    finally:
        launcher.send_signal(signal.SIGINT)
        out, _ = launcher.communicate(timeout=60)
        print(out)  # the robots' logs and the learner's view, shown when the test fails
        for s in learner.streams:
            print(s.name, {k: getattr(s, k) for k in ("first", "next", "latest", "lost", "held")},
                  "restart pending" if s.restart else "", learner.inputs.counts)  # fmt: skip
    assert launcher.returncode == 0, out
    # the robots are gone: the learner drains what they left, up to each one's last slice
    graph.spin_until(lambda: all(s.next == s.latest for s in learner.streams), timeout=60)
    executed = sum(s.latest - s.first for s in learner.streams)
    assert [s.first for s in learner.streams] == [0] * 4 and executed >= 1200
    assert all(s.lost == 0 for s in learner.streams)
    assert learner.learned + sum(s.held for s in learner.streams) == executed
    assert max(lags) <= GaitNodeConfig.max_lead + 1
    print(f"learner lag until the robots reached slice 300: up to {max(lags)} slices")


def test_a_fleet_gait_waits_when_its_robot_runs_too_far_ahead_of_the_learner(graph):
    # A fleet's robot (rules_in_step false) whose learner stops: its gait acts on at most
    # max_lead slices the learner has not taken, then waits; the robot stands there (lockstep)
    # and walks on once the learner catches up, which never falls further behind or loses one.
    fleet = [Parameter("strategy", value="learned"), Parameter("rules_in_step", value=False),
             Parameter("max_lead", value=5)]  # fmt: skip
    graph.add(SimNode, namespace="/robot1")
    gait = graph.add(GaitNode, namespace="/robot1", parameter_overrides=fleet)
    learner = graph.add(
        LearnerNode, namespace="/robot1", parameter_overrides=[Parameter("robots", value="robot1")]
    )
    graph.spin_until(lambda: (gait.last_slice or 0) >= 20, timeout=30)
    graph.executor.remove_node(learner)
    graph.spin_until(
        lambda: gait.waiting is not None and gait.waiting.slice - gait.learner_at[1] > 5
    )
    stopped = gait.waiting.slice
    assert (gait.last_slice, stopped) == (gait.learner_at[1] + 5, gait.learner_at[1] + 6)
    graph.executor.add_node(learner)
    stream, lags = learner.streams[0], []
    graph.spin_until(
        lambda: lags.append(stream.lag) or gait.last_slice >= stopped + 100, timeout=60
    )
    assert max(lags) <= 6 and stream.lost == 0


def test_a_realtime_robot_whose_learner_stops_walks_on_with_the_rules_it_holds(graph, tmp_path):
    # A fleet's robot in realtime (it goes on to its next slice whether or not its gait has
    # answered): when its learner stops, max_lead (5 here) does not hold it: its gait acts with
    # the rules it holds and the robot walks on; the learner, back, takes what the robot's
    # history still holds. The learner resumes rules that walk (2000 slices learned in-process),
    # so that what the robot does without it is walking, whatever it learned before it stopped.
    path = tmp_path / "rules.json"
    trained = learn("partial_rules", SCENARIOS["headings"], 0, 2000).learner
    rulefile.save(trained.rules, path, trained.params)
    fleet = [Parameter("strategy", value="learned"), Parameter("rules_in_step", value=False),
             Parameter("max_lead", value=5)]  # fmt: skip
    sim = graph.add(SimNode, namespace="/robot1", parameter_overrides=[
        Parameter("mode", value="realtime"), Parameter("slice_period", value=0.02)])  # fmt: skip
    gait = graph.add(GaitNode, namespace="/robot1", parameter_overrides=fleet)
    learner = graph.add(
        LearnerNode, namespace="/robot1", parameter_overrides=[
            Parameter("robots", value="robot1"), Parameter("rules_file", value=str(path))],
    )  # fmt: skip
    rewards: dict[int, Reward] = {}
    watch = graph.add(Node, node_name="realtime_watch", namespace="/robot1")
    watch.create_subscription(Reward, REWARD, lambda m: rewards.setdefault(m.slice, m), WATCH_QOS)
    graph.spin_until(lambda: (gait.last_slice or 0) >= 20, timeout=30)
    graph.executor.remove_node(learner)
    away = gait.last_slice
    graph.spin_until(lambda: gait.last_slice >= away + 100, timeout=30)  # far beyond max_lead
    assert gait.moves_on  # it found the robot does not wait for it
    walked = [rewards[k] for k in range(away + 10, away + 100) if k in rewards]
    assert len(walked) >= 80 and sum(r.held for r in walked) <= 1
    assert sum(r.advance for r in walked) > 0.5  # about 3 m: walking, not standing
    graph.executor.add_node(learner)
    stream = learner.streams[0]
    last = sim.states_msg.slice
    graph.spin_until(lambda: (stream.next or 0) >= last, timeout=30)  # from the history
    assert stream.lost == 0 and learner.learned + stream.held >= last - 1


def test_a_fleet_of_two_walks_and_learns_into_one_rule_set(graph):
    launcher = start_graph(
        CONFIG / "graph_fleet.yaml", CONFIG / "experiment.yaml", domain=graph.domain,
        extra=("--robots", "2"),
    )  # fmt: skip
    rewards: dict[str, dict[int, Reward]] = {"robot1": {}, "robot2": {}}
    try:
        watch = graph.add(Node, node_name="fleet_watch")
        for name, got in rewards.items():
            watch.create_subscription(
                Reward,
                f"/{name}/{REWARD}",
                lambda m, got=got: got.setdefault(m.slice, m),
                WATCH_QOS,
            )
        graph.spin_until(lambda: all(len(got) >= 300 for got in rewards.values()), timeout=90)
    finally:
        launcher.send_signal(signal.SIGINT)
        out, _ = launcher.communicate(timeout=60)
    assert launcher.returncode == 0, out
    for got in rewards.values():
        late = [got[k] for k in sorted(got)[-100:]]
        assert not any(r.held for r in late) and sum(r.advance for r in late) > 0.3
    assert "2 robots" in out  # the learner learned from both
