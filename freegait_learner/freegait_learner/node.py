"""The learner node: learns partial rules from the graph's slices and publishes them (SPEC §3, §4).

For each slice k of a robot it joins, by slice index, the leg states of k, the reward of k (with
the command the robot executed in k) and the leg states of k + 1 (the next situation), updates the
rules, and publishes the increment on ``freegait/rules`` (plus a full snapshot, latched, on
``freegait/rules/snapshot`` at start, after a reset, at the start of a new run and every
``snapshot_every`` slices). A slice index that goes back to 0 (the robot driver restarted) starts
a new run with the rules learned so far. Unusable messages are dropped and counted
(``freegait_msgs.checks``).

One robot (``robots`` empty): the robot's topics in the node's namespace, and the increments
labelled with the robot's slice, so that a gait node acts on slice k with the rules learned from
every slice before (lockstep: the graph repeats the in-process run). Several robots (``robots``:
their namespaces): one stream of slices per robot, never mixed, all learned into one rule set,
whose increments are labelled by their count (the gait nodes act with the latest rules).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from std_srvs.srv import Trigger

from freegait_learner import rulefile
from freegait_learner.conversions import rule_set_msg
from freegait_learner.partial_rules import (
    ACTIONS,
    PartialRuleLearner,
    PartialRuleParams,
    situation,
)
from freegait_msgs import checks
from freegait_msgs.contract import (
    DIAGNOSTICS,
    HISTORY_QOS,
    LATCHED_QOS,
    LEG_STATES,
    REWARD,
    RULES,
    RULES_QOS,
    RULES_SNAPSHOT,
    STREAM_QOS,
    TAKE_ALL_QOS,
)
from freegait_msgs.msg import LegStates, Reward, RuleSet
from freegait_msgs.node_main import QUIET, InputGuard, declare_parameters, diagnostics, run_node
from freegait_msgs.params import param
from freegait_msgs.robot import up_mask


@dataclass(frozen=True)
class LearnerNodeConfig:
    """Node parameters besides the algorithm's (``PartialRuleParams``)."""

    seed: int = param(0, "Seed of rule creation (the gait node's seed drives the acting).")
    rules_file: str = param("", "Rule file (.yaml/.json) to resume from if it exists, and to save.")
    save_every: int = param(0, "Save the rules to rules_file every this many slices; 0: never.")
    snapshot_every: int = param(
        100,
        "Publish a full snapshot every this many slices [1]; at most 100 (the increments kept for "
        "late joiners) for a gait node that rejoins to catch up; 0: only at start, after a reset "
        "and at a new run.",
    )
    learn: bool = param(
        True,
        "false: run the learned gait without learning: the rules of rules_file (which must "
        "exist) are published and never change; the gait still samples their intervals.",
    )
    robots: str = param(
        "",
        "Namespaces of the robots to learn from, comma-separated (e.g. robot1,robot2); empty: "
        "the one robot in the node's namespace.",
    )


DIAGNOSTIC_NAME = "freegait_learner: learner"


class Stream:
    """One robot's slices, joined for learning: its leg states and rewards by slice, the next
    slice to learn from, and what tells its restarts (a new run) from foreign messages."""

    def __init__(self, node: LearnerNode, namespace: str) -> None:
        self.node = node
        prefix = f"/{namespace.strip('/')}/" if namespace else ""
        self.name = namespace or "robot"
        self.states_topic, self.reward_topic = prefix + LEG_STATES, prefix + REWARD
        self.states: dict[int, LegStates] = {}
        self.rewards: dict[int, Reward] = {}
        self.next: int | None = None  # the next slice to learn from
        self.latest = -1  # the slice of the leg states received last
        self.first = 0  # the first slice of the run
        self.robot: set[bytes] = set()  # publishers of the leg states when the run started
        self.restart: LegStates | None = None  # slice 0 while the run's robot still publishes
        self.next_last_second: int | None = None  # self.next a second ago
        self.lost = 0  # slices skipped: their leg states or the next ones never came
        node.create_subscription(LegStates, self.states_topic, self.on_states, TAKE_ALL_QOS)
        node.create_subscription(Reward, self.reward_topic, self.on_reward, HISTORY_QOS)

    def on_states(self, msg: LegStates) -> None:
        if self.states.get(msg.slice) == msg:
            return  # the same state again (a lockstep robot repeats one that waits)
        reason = checks.leg_states(msg) or self.state_order(msg)
        if not self.node.inputs.accept(self.states_topic, reason):
            return
        if self.next is not None and msg.slice < self.next:  # back to 0: a new run?
            if not self.restarted():
                self.restart = msg  # kept until this run's robot is gone (checked every second)
                return
            self.new_run()
        self.take_states(msg)

    def state_order(self, msg: LegStates) -> str | None:
        """Why these leg states cannot be learned from (None: they can). A run starts at slice 0:
        going back to 0 may be a new run; a slice seen already, behind the one to learn next, or
        far ahead of it is not the robot's."""
        if self.next is None:
            return None
        if msg.slice in self.states:
            return f"slice {msg.slice} again"
        if msg.slice == 0:
            return None
        if msg.slice < self.next:
            return f"slice {msg.slice}, already learned up to {self.next}"
        if msg.slice > self.next + checks.SLICE_WINDOW:
            return f"slice {msg.slice} far ahead of {self.next}"
        return None

    def restarted(self) -> bool:
        """Whether none of the publishers of this run's leg states is left: a state for slice 0
        while the robot of the run still publishes is not its restart. (rclpy gives no message
        its publisher, so the graph tells.)"""
        return not (self.robot & self.publishers())

    def publishers(self) -> set[bytes]:
        infos = self.node.get_publishers_info_by_topic(self.states_topic)
        return {bytes(i.endpoint_gid) for i in infos}

    def new_run(self) -> None:
        """The robot restarted: a new run, with the rules learned so far; what was left of the old
        run is not learned from."""
        self.node.get_logger().info(f"{self.name}: slice went back to 0: new run, rules kept")
        for table in (self.states, self.rewards):
            table.clear()
        self.next, self.restart = None, None

    def take_states(self, msg: LegStates) -> None:
        if self.next is None:  # the first slice of a run: learning starts here
            self.next, self.robot, self.first = msg.slice, self.publishers(), msg.slice
            for table in (self.states, self.rewards):  # the topics' history from before it
                for k in [k for k in table if k < self.next]:
                    del table[k]
            self.node.new_run(self)
        self.states[msg.slice] = msg
        self.latest = msg.slice
        self.node.learn_ready_slices(self)

    def on_reward(self, msg: Reward) -> None:
        """The robot's report of what it executed in a slice, and what came of it: the learner
        joins on it (never on the step commands on the topic, which a robot may refuse, or receive
        late or from someone else)."""
        if self.next is not None and msg.slice < self.first:
            return  # the topic's history from before this run (rewards are kept for late joiners)
        reason = checks.reward(msg)
        if reason is None and self.next is not None:
            if msg.slice < self.next or msg.slice in self.rewards:
                reason = f"reward of slice {msg.slice} again"
            elif msg.slice > self.next + checks.SLICE_WINDOW:
                reason = f"reward of slice {msg.slice}, far ahead of {self.next}"
        if self.node.inputs.accept(self.reward_topic, reason):
            self.rewards[msg.slice] = msg
            self.node.learn_ready_slices(self)

    def ready(self):
        """The slices learnable from now, in order: (slice, what to do with it) with "learn",
        "held" (nothing executed), "lost" (its leg states or the next ones never came); stops at
        the first slice still waiting for a message."""
        while self.next is not None:
            k = self.next
            reward = self.rewards.get(k)
            if any(j not in self.states and self.latest > j for j in (k, k + 1)):
                yield k, "lost"
            elif reward is not None and reward.held:
                yield k, "held"
            elif reward is not None and k + 1 in self.states:
                yield k, "learn"
            else:
                return
            for table in (self.states, self.rewards):
                table.pop(k, None)
            self.next = k + 1

    def every_second(self) -> bool:
        """Take a restart that waited for the old robot to go; return whether no slice passed in
        the last second."""
        if self.restart is not None and self.restarted():
            restart = self.restart
            self.new_run()
            self.take_states(restart)
        idle = self.next is not None and self.next == self.next_last_second
        self.next_last_second = self.next
        return idle


class LearnerNode(Node):
    """Partial-rule learner. See docs/learner.md, and docs/reference.md for its topics, services
    and parameters."""

    def __init__(self, **kwargs) -> None:
        super().__init__("freegait_learner", **kwargs)
        self.config = declare_parameters(self, LearnerNodeConfig)
        self.params = declare_parameters(self, PartialRuleParams)
        self.learner = self._new_learner()
        self.rng = np.random.default_rng([self.config.seed, 2])
        self.pub_rules = self.create_publisher(RuleSet, RULES, RULES_QOS, event_callbacks=QUIET)
        self.pub_snapshot = self.create_publisher(
            RuleSet, RULES_SNAPSHOT, LATCHED_QOS, event_callbacks=QUIET
        )
        self.pub_diag = self.create_publisher(
            DiagnosticArray, DIAGNOSTICS, STREAM_QOS, event_callbacks=QUIET
        )
        self.inputs = InputGuard(self)
        self.learned = 0  # slices learned from since the node started
        self.count = 0  # increments published (the label of the rules with several robots)
        self.saved: int | None = None  # the label of the rules last saved
        names = [n.strip() for n in self.config.robots.split(",") if n.strip()]
        self.streams = [Stream(self, name) for name in names] or [Stream(self, "")]
        self.fleet = bool(names)
        self.create_timer(1.0, self.every_second)
        self.create_service(Trigger, "~/save", self.on_save)
        self.create_service(Trigger, "~/reset", self.on_reset)
        robots = f"{len(names)} robots" if self.fleet else "one robot"
        self.get_logger().info(f"up: {len(self.learner.rules)} rules, {robots}")

    def _new_learner(self) -> PartialRuleLearner:
        path = self.config.rules_file
        exists = bool(path) and Path(path).exists()
        if not self.config.learn and not exists:
            raise ValueError(f"learn is false: rules_file must name an existing file, got {path!r}")
        if exists:
            self.get_logger().info(f"resuming from {path}")
            return PartialRuleLearner(self.params, rulefile.load(path))
        return PartialRuleLearner(self.params)

    @property
    def next(self) -> int | None:
        """The next slice to learn from (of the one robot)."""
        return self.streams[0].next

    def label(self, stream: Stream) -> int:
        """What the rules published now are for: one robot, its next slice; several, the count
        of increments."""
        return self.count if self.fleet else (stream.next or 0)

    # -- services ---------------------------------------------------------------------------

    def on_save(self, request, response):
        if not self.config.rules_file:
            response.success, response.message = False, "no rules_file parameter set"
            return response
        self.save()
        response.success, response.message = True, f"saved {len(self.learner.rules)} rules"
        return response

    def on_reset(self, request, response):
        self.learner = PartialRuleLearner(self.params)
        self.publish_snapshot(self.streams[0])
        response.success, response.message = True, "rules reset to the initial controller"
        return response

    # -- work -------------------------------------------------------------------------------

    def new_run(self, stream: Stream) -> None:
        """A robot's run starts: the gait nodes get the rules for it; the slices of its old run
        still waiting for an n-step target are dropped."""
        self.learner.cut(stream.name)
        if not self.fleet or not self.count:
            self.publish_snapshot(stream)

    def learn_ready_slices(self, stream: Stream) -> None:
        """Learn from each of the robot's slices whose three messages have arrived (its leg
        states, its reward with the command executed, the next leg states) and publish the
        increment (empty when not learning: the gait waits for it). A slice with nothing to learn
        from is passed with an empty increment: the robot held (no command executed: refused as
        unstable, or missed in realtime mode), or its leg states or those of the next slice never
        came (realtime mode can overwrite them)."""
        for k, kind in stream.ready():
            changed, removed = [], []
            if kind != "learn":  # the robot's slices break here (n_step: the waiting ones go)
                self.learner.cut(stream.name)
            if kind == "lost":
                stream.lost += 1
                self.get_logger().warn(
                    f"{stream.name}: leg states of slice {k} or {k + 1} lost: slice {k} skipped",
                    throttle_duration_sec=1.0,
                )
            elif kind == "learn" and self.config.learn:
                changed, removed = self.learn_slice(stream, k)
                self.learned += 1
            self.count += 1
            label = self.count if self.fleet else k + 1  # the rules to act on slice k + 1
            if (
                self.config.learn
                and self.config.save_every
                and self.config.rules_file
                and label % self.config.save_every == 0
            ):
                self.save()  # before the rules go out: whatever acted on them is in the file
            stamp = self.get_clock().now().to_msg()
            self.pub_rules.publish(
                rule_set_msg(self.learner.rules, self.params, label, stamp, changed, removed)
            )
            if self.config.snapshot_every and label % self.config.snapshot_every == 0:
                self.publish_snapshot(stream, label)

    def learn_slice(self, stream: Stream, k: int) -> tuple[list[int], list[int]]:
        """Update the rules from the robot's slice ``k``; return the ids changed (updated or
        created) and removed."""
        lr, state, following = self.learner, stream.states[k], stream.states[k + 1]
        reward = stream.rewards[k]
        executed = up_mask(reward.executed)  # one of the 18: checks.reward
        kind = self.params.features
        lr.observe(
            situation(kind, state.lifted, state.rear_margin),
            int(np.flatnonzero(ACTIONS == executed)[0]),
        )
        lr.learn(
            reward.advance,
            situation(kind, following.lifted, following.rear_margin),
            self.rng,
            stream.name,
        )
        return lr.updated_ids + lr.created_ids, lr.removed_ids

    def save(self) -> None:
        rulefile.save(self.learner.rules, self.config.rules_file)
        self.saved = self.count

    def every_second(self) -> None:
        """1 Hz: restarts that waited for their old robot to go; a snapshot when no slice passed
        for a second (a gait node that lost track of the rules, by a lost or a foreign message,
        gets back in step: in lockstep nothing else would reach it); diagnostics."""
        idle = [stream.every_second() for stream in self.streams]
        if all(idle) and self.streams[0].next is not None:
            self.publish_snapshot(self.streams[0])
        self.publish_diagnostics()

    def publish_diagnostics(self) -> None:
        """Rules held, slices learned, how far behind each robot's newest slice the learner is
        and how many of its slices it lost (WARN: it did not learn what the robot did), when it
        last saved, the inputs it dropped."""
        values = {
            "rules": len(self.learner.rules),
            "slices learned": self.learned,
            "last saved at increment": self.saved,
            "learning": self.config.learn,
        }
        for stream in self.streams:
            values[f"{stream.name}: next slice"] = stream.next
            values[f"{stream.name}: lag [slices]"] = max(stream.latest - (stream.next or 0), 0)
            values[f"{stream.name}: slices lost"] = stream.lost
        values |= self.inputs.counts
        dropped = sum(self.inputs.counts.values())
        problems = [f"{dropped} inputs dropped"] if dropped else []
        lost = sum(stream.lost for stream in self.streams)
        if lost:
            problems.append(f"{lost} slices lost (their leg states never came), not learned")
        self.pub_diag.publish(diagnostics(self, DIAGNOSTIC_NAME, values, problems))

    def publish_snapshot(self, stream: Stream, label: int | None = None) -> None:
        stamp = self.get_clock().now().to_msg()
        label = self.label(stream) if label is None else label
        self.pub_snapshot.publish(rule_set_msg(self.learner.rules, self.params, label, stamp))


def main(args: list[str] | None = None) -> int:
    return run_node(
        LearnerNode, "freegait_learner", args, (ValueError, ParameterException, OSError)
    )


if __name__ == "__main__":
    sys.exit(main())
