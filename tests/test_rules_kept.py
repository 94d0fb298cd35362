"""Nothing learned is lost: the learner keeps its rules in a file of its own by default (under the
ROS home directory, per namespace), saves them while it learns and when it stops, resumes from
them at its start, refuses a file it cannot use and leaves it as it was, warns and goes on where
it cannot write, starts over keeping the old file aside, and says in the recording which rules
it resumed from. Over DDS: the graph's processes through launch_graph, or its nodes in-process."""

from __future__ import annotations

import re
import signal
import time
from dataclasses import asdict

import pytest
from conftest import (
    CONFIG,
    Driver,
    empty_rule_updates,
    ended,
    origin_of,
    same_rules,
    stamp_of,
    start,
    start_graph,
)
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosbags.rosbag2 import StoragePlugin, Writer
from std_srvs.srv import Trigger

from freegait_gait.node import GaitNode
from freegait_gait.record import TOPICS, Recorder, summarize
from freegait_lab.experiment import SCENARIOS, learn
from freegait_learner import rulefile
from freegait_learner.node import DIAGNOSTIC_NAME as LEARNER_DIAGNOSTICS
from freegait_learner.node import LearnerNode, default_rules_file
from freegait_learner.partial_rules import PRESETS, PartialRuleParams
from freegait_learner.partial_rules import RuleSet as CoreRules
from freegait_msgs.contract import LATCHED_QOS, RULES, RULES_QOS, RULES_SNAPSHOT
from freegait_msgs.msg import RuleSet
from freegait_sim.node import SimNode


class Rules(Node):
    """The learner's rules as they go out: every increment's empty-rule updates (slices learned)
    and every snapshot."""

    def __init__(self, **kwargs) -> None:
        super().__init__("rules_listener", **kwargs)
        self.learned: list[int] = []
        self.snapshots: list[RuleSet] = []
        self.create_subscription(RuleSet, RULES, lambda m: self.learned.extend(
            empty_rule_updates(m)), RULES_QOS)  # fmt: skip
        self.create_subscription(RuleSet, RULES_SNAPSHOT, self.snapshots.append, LATCHED_QOS)


def test_the_learning_graph_stopped_and_started_again_resumes_with_the_same_rules(graph, ros_home):
    """The README's walk-through: the learning graph with no parameters of the user's, Ctrl-C,
    started again: the learner resumes from its file in the ROS home with the rules it had."""
    path = ros_home / "freegait" / "rules.json"
    assert default_rules_file("/") == path
    rules = graph.add(Rules)
    first = start_graph(CONFIG / "graph_learning.yaml", domain=graph.domain)
    try:
        graph.spin_until(lambda: len(rules.learned) >= 1 and max(rules.learned) >= 120,
                         timeout=60, progress=lambda: len(rules.learned))  # fmt: skip
    finally:
        first.send_signal(signal.SIGINT)  # Ctrl-C
        out = ended(first, 60)
    assert first.returncode == 0, out
    saved = rulefile.load(path)
    learned = int(saved.rules.updates[0])
    assert f"saved {len(saved.rules)} rules to {path}" in out
    assert learned >= max(rules.learned)  # every slice learned is in the file
    # What the first graph sent before its stop may still wait in the listener's queue: the
    # second's snapshots are stamped after its start, its increments count slices past the file's.
    since = time.time()
    again = start_graph(CONFIG / "graph_learning.yaml", domain=graph.domain)

    def since_start() -> list[RuleSet]:
        return [m for m in rules.snapshots if stamp_of(m) >= since]

    try:
        graph.spin_until(since_start, timeout=60)
        resumed = since_start()[0]
        graph.spin_until(lambda: max(rules.learned) >= learned + 20, timeout=60)  # it learns on
    finally:
        again.send_signal(signal.SIGINT)
        out = ended(again, 60)
    assert again.returncode == 0, out
    assert f"resumed from {path}: {len(saved.rules)} rules, {learned} slices learned" in out, out
    # The listener gets the latched snapshot once it has discovered the learner: the start's,
    # or (discovery taking a second or more) a later one, which goes on from the file's.
    assert int(resumed.updates[0]) >= learned
    assert int(resumed.updates[0]) > learned or same_rules(resumed, saved)
    # whichever snapshot came first, it says it started from the file's rules
    assert origin_of(resumed) == {"file": str(path), "rules": len(saved.rules),
                                   "slices_learned": learned}  # fmt: skip
    assert int(rulefile.load(path).rules.updates[0]) > learned  # it learned on, and kept that


@pytest.mark.parametrize(
    ("content", "reason"),
    [
        ("other parameters", "was learned with other parameters: gamma 0.5 (here 0.9)"),
        ("other features", "was learned with other parameters: features margins (here paper)"),
        ("truncated", "cannot read rule file"),
        ("not a rule file", "not a freegait-rules/1 rule set"),
    ],
)
def test_a_rule_file_it_cannot_use_is_refused_with_the_reason_and_left_as_it_was(
    graph, tmp_path, content, reason
):
    path = tmp_path / "rules.json"
    params = {"other parameters": PartialRuleParams(**PRESETS["paper"]),
              "other features": PartialRuleParams(features="margins")}.get(content)  # fmt: skip
    if content == "not a rule file":
        path.write_text('{"nodes": [1, 2, 3]}\n')
    else:
        params = params or PartialRuleParams()
        rulefile.save(CoreRules.initial(params.initial_error, params.features), path, params)
        if content == "truncated":
            path.write_bytes(path.read_bytes()[:500])
    before = path.read_bytes()
    proc = start("freegait_learner", "learner_node", "--ros-args", "-p", f"rules_file:={path}",
                 domain=graph.domain)  # fmt: skip
    out = ended(proc, 60)
    assert proc.returncode == 1 and "cannot start:" in out and str(path) in out, out
    assert reason in out, out
    assert path.read_bytes() == before  # left as it was, nothing beside it
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith("rules")] == ["rules.json"]


def learning_graph(graph, *learner: Parameter) -> tuple[LearnerNode, Driver]:
    graph.add(SimNode)
    graph.add(GaitNode, parameter_overrides=[Parameter("strategy", value="learned")])
    node = graph.add(LearnerNode, parameter_overrides=list(learner))
    return node, graph.add(Driver)


def test_a_folder_it_cannot_write_is_warned_of_once_and_learning_goes_on(graph, tmp_path, capfd):
    blocked = tmp_path / "a_file"
    blocked.write_text("not a folder")
    path = blocked / "rules.json"  # its folder cannot be made: a file is in its place
    learner, watch = learning_graph(graph, Parameter("rules_file", value=str(path)),
                                    Parameter("save_every", value=10))  # fmt: skip
    graph.spin_until(lambda: learner.learned >= 60, timeout=60)
    graph.spin_until(lambda: LEARNER_DIAGNOSTICS in watch.diagnostics
                     and watch.diagnostics[LEARNER_DIAGNOSTICS].level == DiagnosticStatus.WARN,
                     timeout=10)  # fmt: skip
    status = watch.diagnostics[LEARNER_DIAGNOSTICS]
    assert f"cannot save the rules to {path}" in status.message
    graph.spin_until(lambda: learner.learned >= 120, timeout=60)  # learning goes on
    err = capfd.readouterr().err
    assert err.count(f"cannot save the rules to {path}") == 1, err  # warned of once
    assert blocked.read_text() == "not a folder"  # in the way of the folder, left as it was
    beside = sorted(p.name for p in tmp_path.iterdir() if p.name != "ros_home")  # the fixture's
    assert beside == ["a_file"]  # nothing written beside it


def test_starting_over_moves_the_old_file_aside(graph, tmp_path):
    path = tmp_path / "rules.json"
    trained = learn("partial_rules", SCENARIOS["headings"], 0, 300).learner
    rulefile.save(trained.rules, path, trained.params)
    kept = path.read_bytes()
    learner = graph.add(LearnerNode, parameter_overrides=[
        Parameter("rules_file", value=str(path)), Parameter("start_over", value=True)])  # fmt: skip
    assert len(learner.learner.rules) == 37  # the initial controller
    aside = [p for p in tmp_path.iterdir() if re.fullmatch(r"rules\.\d{8}T\d{6}Z\.json", p.name)]
    assert len(aside) == 1 and aside[0].read_bytes() == kept  # never deleted


def test_the_reset_service_moves_the_file_aside_too(graph, tmp_path):
    path = tmp_path / "rules.json"
    learner, watch = learning_graph(graph, Parameter("rules_file", value=str(path)),
                                    Parameter("save_every", value=10))  # fmt: skip
    graph.spin_until(lambda: learner.learned >= 30 and path.exists(), timeout=60)
    client = watch.create_client(Trigger, "/freegait_learner/reset")
    graph.spin_until(client.service_is_ready)
    future = client.call_async(Trigger.Request())
    graph.spin_until(future.done)
    assert future.result().success and "moved aside to" in future.result().message
    moved = future.result().message.split("moved aside to ")[1]
    # the learned rules, not the initial controller's: n-step targets lag n_step - 1 slices
    assert rulefile.load(moved).rules.updates[0] >= 30 - (learner.params.n_step - 1)


def test_a_recording_says_which_rules_the_learner_resumed_from(graph, tmp_path):
    path = tmp_path / "rules.json"
    trained = learn("partial_rules", SCENARIOS["headings"], 0, 400).learner
    rulefile.save(trained.rules, path, trained.params)
    bag = tmp_path / "run"
    writer = Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP)
    writer.open()
    try:
        recorder = graph.add(Recorder, writer=writer, topics=list(TOPICS), slices=20)
        learning_graph(graph, Parameter("rules_file", value=str(path)))
        graph.spin_until(lambda: recorder.done, 60)
    finally:
        writer.close()
    origin = summarize(bag)["origin"]
    assert origin["file"] == str(path) and origin["rules"] == len(trained.rules)
    learned = int(trained.rules.updates[0])  # 400 slices, the n-step targets of the last 2 open
    assert origin["slices_learned"] == learned > 390
    assert origin["learner"] == asdict(trained.params)
    out = start("freegait_gait", "bag_summary", str(bag), domain=graph.domain)
    text = ended(out, 60)
    assert (f"the learner started from {path} ({len(trained.rules)} rules, {learned} slices "
            "learned), with gamma 0.9") in text  # fmt: skip
