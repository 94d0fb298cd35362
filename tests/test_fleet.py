"""Many robots, one learner: each robot's slices are joined apart, all are learned into one rule
set, and a fleet graph walks (over DDS)."""

from __future__ import annotations

import signal

from conftest import CONFIG, WATCH_QOS, start_graph
from rclpy.node import Node
from rclpy.parameter import Parameter

from freegait_learner.node import LearnerNode
from freegait_msgs.contract import HISTORY_QOS, LATCHED_QOS, LEG_STATES, REWARD, RULES, RULES_QOS
from freegait_msgs.msg import LegStates, Reward, RuleSet


def test_the_learner_keeps_each_robots_slices_apart(graph):
    # Two robots with the same slice numbers: robot1 holds every slice (nothing executed), robot2
    # executes each. Learned apart, only robot2's slices reach the rules, each once; mixed, a held
    # reward would cancel robot2's slice or robot1's states would be learned from.
    learner = graph.add(
        LearnerNode, parameter_overrides=[Parameter("robots", value="robot1,robot2")]
    )
    robots = {
        name: graph.add(Node, node_name="fake", namespace=f"/{name}")
        for name in ("robot1", "robot2")
    }
    pubs = {
        name: (node.create_publisher(LegStates, LEG_STATES, LATCHED_QOS),
               node.create_publisher(Reward, REWARD, HISTORY_QOS))
        for name, node in robots.items()
    }  # fmt: skip
    increments: list[RuleSet] = []
    robots["robot1"].create_subscription(RuleSet, "/" + RULES, increments.append, RULES_QOS)
    graph.spin_until(lambda: all(s.get_subscription_count() and r.get_subscription_count()
                                 for s, r in pubs.values()))  # fmt: skip
    margins = {
        "robot1": [0.01, 0.02, 0.03, 0.04, 0.05, 0.06],
        "robot2": [0.06, 0.05, 0.04, 0.03, 0.02, 0.01],
    }
    for k in range(6):
        for name, (states, rewards) in pubs.items():
            states.publish(LegStates(slice=k, rear_margin=margins[name]))
            if k < 5:
                held = name == "robot1"
                executed = [False] * 6 if held else [True, False, False, True, True, False]
                rewards.publish(Reward(slice=k, advance=0.0 if held else 0.02, held=held,
                                       executed=executed))  # fmt: skip
        graph.spin_until(lambda k=k: all(s.latest == k for s in learner.streams))
    graph.spin_until(lambda: all(s.next == 5 for s in learner.streams))
    assert learner.learned == 5  # robot2's five slices, robot1's none
    assert int(learner.learner.rules.updates[0]) == 5
    graph.spin_until(lambda: len(increments) >= 10)
    assert [m.slice for m in increments[-10:]] == list(range(1, 11))  # one label sequence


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
