"""The learner node: learns partial rules from the graph's slices and publishes them (SPEC §3, §4).

For each slice k of a robot it takes the robot's experience of k (the leg states of k, the reward
of k with the command the robot executed in k, and the leg states of k + 1, the next situation:
``freegait/experience``, one message a slice, kept in a history of 1000), updates the rules, and
publishes the increment on ``freegait/rules`` (plus a full snapshot, latched, on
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

import os
import sys
import time
from collections import deque
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import yaml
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
    EXPERIENCE,
    EXPERIENCE_QOS,
    LATCHED_QOS,
    LEG_STATES,
    RULES,
    RULES_QOS,
    RULES_SNAPSHOT,
    STREAM_QOS,
    TAKE_ALL_QOS,
)
from freegait_msgs.msg import Experience, LegStates, RuleSet
from freegait_msgs.node_main import (
    QUIET,
    QUIET_SUBSCRIPTION,
    InputGuard,
    declare_parameters,
    diagnostics,
    run_node,
)
from freegait_msgs.params import param
from freegait_msgs.robot import up_mask


@dataclass(frozen=True)
class LearnerNodeConfig:
    """Node parameters besides the algorithm's (``PartialRuleParams``)."""

    seed: int = param(0, "Seed of rule creation (the gait node's seed drives the acting).")
    rules_file: str = param(
        "",
        "The rule file (.yaml/.json) the learner resumes from at its start (and at a respawn) "
        "and keeps its rules in; empty: rules.json in freegait/<the node's namespace>/ under "
        "the ROS home directory ($ROS_HOME, else ~/.ros).",
    )
    save_every: int = param(
        50,
        "Save the rules to rules_file every this many slices learned [1] (beside the learning: "
        "a crash loses at most these and those learned while the last save was written), and "
        "when the learner stops; 0: only when it stops.",
    )
    start_over: bool = param(
        False,
        "Start from the initial controller: the rule file there is moved aside (renamed "
        "<name>.<UTC time>.<suffix>, never deleted) and the new rules kept in its place.",
    )
    snapshot_every: int = param(
        100,
        "Publish a full snapshot every this many slices [1]; at most 100 (the increments kept for "
        "late joiners) for a gait node that rejoins to catch up; 0: only at start, after a reset "
        "and at a new run.",
    )
    learn: bool = param(
        True,
        "false: run the learned gait without learning: the rules of rules_file (which must "
        "exist; empty: the default one) are published and never change; the gait still samples "
        "their intervals.",
    )
    robots: str = param(
        "",
        "Namespaces of the robots to learn from, comma-separated (e.g. robot1,robot2); empty: "
        "the one robot in the node's namespace.",
    )


DIAGNOSTIC_NAME = "freegait_learner: learner"


def default_rules_file(namespace: str) -> Path:
    """Where a learner in ``namespace`` keeps its rules by default: rules.json in
    freegait/<namespace>/ under the ROS home directory ($ROS_HOME, else ~/.ros), as ROS tools
    keep their files."""
    home = Path(os.environ.get("ROS_HOME") or Path.home() / ".ros")
    return home / "freegait" / namespace.strip("/") / "rules.json"


def _stamp(states: LegStates) -> tuple[int, int]:
    """When the slice of ``states`` started (its header stamp): a lockstep robot that repeats the
    leg states of a slice it waits on repeats their stamp, a restarted one starts slice 0 anew."""
    return states.header.stamp.sec, states.header.stamp.nanosec


class Stream:
    """One robot's slices for learning: its experience, one whole slice a message (no join), the
    next slice to learn from, the robot's newest slice (its leg states: the learner's lag), and
    what tells its restarts (a new run) from foreign messages."""

    def __init__(self, node: LearnerNode, namespace: str) -> None:
        self.node = node
        self.name = namespace.strip("/") or "robot"
        prefix = f"/{self.name}/" if namespace else ""
        self.topic, self.states_topic = prefix + EXPERIENCE, prefix + LEG_STATES
        self.next: int | None = None  # the next slice to learn from
        self.latest = -1  # the robot's newest slice: its leg states, or the experience before
        self.first = 0  # the first slice of the run
        self.robot: set[bytes] = set()  # publishers of the leg states when the run started
        self.restart: LegStates | None = None  # slice 0 while the run's robot still publishes
        self.zero: tuple[int, int] | None = None  # the stamp of the run's slice 0 (its start)
        self.early: deque[Experience] = deque(maxlen=EXPERIENCE_QOS.depth)
        """The new run's slices while its restart waits."""
        self.next_last_second: int | None = None  # self.next a second ago
        self.lost = 0  # slices never received (dropped beyond the experience's history)
        self.held = 0  # slices the robot held (nothing executed: nothing to learn)
        node.create_subscription(
            Experience, self.topic, self.on_experience, EXPERIENCE_QOS,
            event_callbacks=QUIET_SUBSCRIPTION,
        )  # fmt: skip
        node.create_subscription(
            LegStates, self.states_topic, self.on_states, TAKE_ALL_QOS,
            event_callbacks=QUIET_SUBSCRIPTION,
        )  # fmt: skip

    @property
    def taken(self) -> int:
        """The next slice to learn from once the learner has taken a slice of the run, else 0: a
        run that started at the robot's leg states (a learner that came late) may still get its
        earlier slices from the experience's history, so it has taken nothing before ``next``."""
        return self.next if self.next is not None and self.next > self.first else 0

    @property
    def lag(self) -> int:
        """Slices the robot is ahead of the learner: its newest slice less the next slice to
        learn from (0 for one robot in lockstep, whose gait waits for the rules)."""
        return max(self.latest - (self.next or 0), 0) if self.next is not None else 0

    def on_states(self, msg: LegStates) -> None:
        """The robot's newest slice (leg states are latched with depth 1: the newest is always
        there, which gives the lag) and its runs: a run starts at the first leg states (the
        gait acts on them with the snapshot published then), and going back to slice 0 is the
        robot's restart once the publishers of its run are gone, unless it is the run's own
        slice 0 again (its stamp: a lockstep robot that waited for its first command repeated it,
        and it can come after that slice's experience, on another topic); a slice far ahead is
        not the robot's."""
        reason = checks.leg_states(msg)
        far = self.next is not None and msg.slice > self.known() + checks.SLICE_WINDOW
        if reason is None and far:
            reason = f"slice {msg.slice} far ahead of {self.known()}"
        if not self.node.inputs.accept(self.states_topic, reason):
            return
        if self.next is not None and msg.slice < self.next:  # back to 0: a new run?
            if msg.slice != 0 or _stamp(msg) == self.zero:
                return  # a state of this run's again (a lockstep robot repeats one that waits)
            if not self.restarted():
                self.restart = msg  # kept until this run's robot is gone (checked every second)
                return
            self.new_run()
        self.latest = max(self.latest, msg.slice)
        if msg.slice == 0:
            self.zero = _stamp(msg)
        if self.next is None:
            self.start(msg.slice)

    def known(self) -> int:
        """The furthest slice of this robot the learner has seen."""
        return max(self.latest, self.next or 0)

    def on_experience(self, msg: Experience) -> None:
        reason = checks.experience(msg)
        if reason is None and self.restart is not None:
            self.early.append(msg)  # the new run's, taken once its restart is
            return
        if reason is None and self.next is None:
            self.start(msg.slice)  # the robot's history came before its leg states
        elif reason is None and msg.slice < self.next == self.first:
            self.next = self.first = msg.slice  # the run's slices from before this learner came
        if reason is None:
            if msg.slice < self.next:
                reason = f"slice {msg.slice}, already learned up to {self.next}"
            elif msg.slice > self.known() + checks.SLICE_WINDOW:
                reason = f"slice {msg.slice} far ahead of {self.known()}"
        if self.node.inputs.accept(self.topic, reason):
            self.take(msg)

    def restarted(self) -> bool:
        """Whether none of the publishers of this run's leg states is left: slice 0 while the
        robot of the run still publishes is not its restart. (rclpy gives no message its
        publisher, so the graph tells.)"""
        return not (self.robot & self.publishers())

    def publishers(self) -> set[bytes]:
        infos = self.node.get_publishers_info_by_topic(self.states_topic)
        return {bytes(i.endpoint_gid) for i in infos}

    def new_run(self) -> None:
        """The robot restarted: a new run, with the rules learned so far."""
        self.node.get_logger().info(f"{self.name}: slice went back to 0: new run, rules kept")
        self.next, self.restart, self.latest, self.zero = None, None, -1, None

    def start(self, slice_: int) -> None:
        """A run starts at ``slice_``: learning starts here."""
        self.next, self.robot, self.first = slice_, self.publishers(), slice_
        self.node.new_run(self)

    def take(self, msg: Experience) -> None:
        """Learn the slice; the slices between the last one learned and it never came (dropped
        beyond the history: the learner fell that far behind) and are counted as lost. The
        slice's experience carries the next slice's leg states: the robot has reached it, even
        when its own leg states come after the experience (another topic) and are passed over."""
        if msg.slice > self.next:
            self.node.lose(self, msg.slice - self.next)
        if msg.slice == 0:
            self.zero = _stamp(msg.state)
        self.next = msg.slice + 1
        self.latest = max(self.latest, self.next)
        self.node.learn_from(self, msg)

    def every_second(self) -> bool:
        """Take a restart that waited for the old robot to go; return whether no slice passed in
        the last second."""
        if self.restart is not None and self.restarted():
            restart, early = self.restart, self.early
            self.new_run()
            self.early = deque(maxlen=EXPERIENCE_QOS.depth)
            self.latest, self.zero = restart.slice, _stamp(restart)
            self.start(restart.slice)
            for msg in early:
                if msg.slice >= self.next:
                    self.take(msg)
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
        self.path = Path(self.config.rules_file or default_rules_file(self.get_namespace()))
        self.learner = self._new_learner()
        self.keeper = rulefile.Keeper(self.path) if self.config.learn else None
        self.warned: str | None = None  # the save failure last warned of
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
        names = [n.strip() for n in self.config.robots.split(",") if n.strip()]
        self.streams = [Stream(self, name) for name in names] or [Stream(self, "")]
        self.fleet = bool(names)
        self.create_timer(1.0, self.every_second)
        self.create_service(Trigger, "~/save", self.on_save)
        self.create_service(Trigger, "~/reset", self.on_reset)
        robots = f"{len(names)} robots" if self.fleet else "one robot"
        self.get_logger().info(f"up: {len(self.learner.rules)} rules, {robots}")

    def _new_learner(self) -> PartialRuleLearner:
        """The rules of the rule file (``path``) where it exists, else the initial controller;
        ValueError for a file it cannot use (not a rule file, truncated, learned with other
        parameters or features), which it leaves as it was."""
        path, log = self.path, self.get_logger()
        rulefile.is_json(path)  # a name it could not save to: refused now, not at the first save
        if self.config.start_over and not self.config.learn:
            raise ValueError("start_over with learn false: no rules to act on once they are aside")
        if self.config.start_over and path.exists():
            log.info(f"starting over: the rules of {path} moved aside to {self._aside()}")
        if not path.exists():
            if not self.config.learn:
                raise ValueError(f"learn is false: no rule file {path} to act on")
            self._started({})
            log.info(f"no rule file {path}: learning from the initial controller, kept there")
            return PartialRuleLearner(self.params)
        saved = rulefile.load(path)
        mine, theirs = asdict(self.params), asdict(saved.params)
        differ = [f"{k} {theirs[k]} (here {v})" for k, v in mine.items() if theirs[k] != v]
        if differ:
            raise ValueError(
                f"{path} was learned with other parameters: {', '.join(differ)}: give the "
                "learner those, or start_over (the file is then moved aside)"
            )
        learned = int(saved.rules.updates[0])  # the empty rule's updates: every slice learned
        self._started({"file": str(path), "rules": len(saved.rules), "slices_learned": learned})
        log.info(f"resumed from {self.resumed}")
        return PartialRuleLearner(self.params, saved.rules)

    def _started(self, resumed: dict) -> None:
        """What the rules start from: ``resumed``, the rule file's (file, rules, slices_learned),
        or none: the initial controller; in words for the log and the diagnostics (``resumed``),
        and as the snapshots' origin, with the learner's parameters."""
        self.resumed = ("{file}: {rules} rules, {slices_learned} slices learned".format(**resumed)
                        if resumed else "the initial controller")  # fmt: skip
        self.origin = yaml.safe_dump(resumed | {"learner": asdict(self.params)}, sort_keys=False)

    def _aside(self) -> Path:
        """Move the rule file aside (``rulefile.aside``, stamped with the UTC time now)."""
        return rulefile.aside(self.path, time.strftime("%Y%m%dT%H%M%SZ", time.gmtime()))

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
        if self.keeper is None:
            response.success, response.message = False, "learn is false: nothing to save"
            return response
        self.save()
        self.keeper.flush()
        failure = self.keeper.failure
        response.success = failure is None
        response.message = failure or f"saved {len(self.learner.rules)} rules to {self.path}"
        return response

    def on_reset(self, request, response):
        """Start over: the initial controller, the rule file moved aside (never deleted)."""
        message = "rules reset to the initial controller"
        if self.keeper is not None:
            self.keeper.flush()
            if self.path.exists():
                message += f"; the rules before moved aside to {self._aside()}"
        self.learner = PartialRuleLearner(self.params)
        self._started({})
        self.publish_snapshot(self.streams[0])
        response.success, response.message = True, message
        return response

    # -- work -------------------------------------------------------------------------------

    def new_run(self, stream: Stream) -> None:
        """A robot's run starts: the gait nodes get the rules for it; the slices of its old run
        still waiting for an n-step target are dropped."""
        self.learner.cut(stream.name)
        if not self.fleet or not self.count:
            self.publish_snapshot(stream)

    def lose(self, stream: Stream, count: int) -> None:
        """``count`` slices of the robot before the one taken now never came: counted, warned
        of, and its n-step targets cut there."""
        stream.lost += count
        self.learner.cut(stream.name)
        self.get_logger().warn(
            f"{stream.name}: {count} slices before slice {stream.next - 1} never came (the "
            "learner fell behind beyond the experience's history): not learned",
            throttle_duration_sec=1.0,
        )

    def learn_from(self, stream: Stream, msg: Experience) -> None:
        """Learn from one executed slice of the robot and publish the increment (empty when not
        learning: the gait waits for it). A slice the robot held (nothing executed: refused as
        unstable, or missed in realtime mode) is passed with an empty increment, so the gait is
        never left waiting."""
        changed, removed = [], []
        if msg.reward.held:  # the robot's slices break here (n_step: the waiting ones go)
            stream.held += 1
            self.learner.cut(stream.name)
        elif self.config.learn:
            changed, removed = self.learn_slice(stream, msg)
            self.learned += 1
            if self.config.save_every and self.learned % self.config.save_every == 0:
                self.save()  # before the rules go out: whatever acted on them goes to the file
        self.count += 1
        label = self.count if self.fleet else msg.slice + 1  # the rules to act on the next slice
        stamp = self.get_clock().now().to_msg()
        self.pub_rules.publish(
            rule_set_msg(
                self.learner.rules, self.params, label, stamp, changed, removed, self.progress()
            )
        )
        if self.config.snapshot_every and label % self.config.snapshot_every == 0:
            self.publish_snapshot(stream, label)

    def learn_slice(self, stream: Stream, msg: Experience) -> tuple[np.ndarray, list[int]]:
        """Update the rules from one executed slice of the robot; return the ids changed
        (updated or created) and removed."""
        lr, state, following = self.learner, msg.state, msg.next_state
        executed = up_mask(msg.reward.executed)  # one of the 18: checks.experience
        kind = self.params.features
        lr.observe(
            situation(kind, state.lifted, state.rear_margin),
            int(np.flatnonzero(ACTIONS == executed)[0]),
        )
        lr.learn(
            msg.reward.advance,
            situation(kind, following.lifted, following.rear_margin),
            self.rng,
            stream.name,
        )
        return lr.changed_ids, lr.removed_ids

    def save(self) -> None:
        """Keep the rules in the rule file (written beside the learning: ``rulefile.Keeper``)."""
        self.keeper.keep(self.learner.rules, self.params, self.learned)

    def destroy_node(self) -> None:
        """A learner that stops (a stop signal, the launcher's stop) saves its rules first."""
        if self.keeper is not None:
            if self.keeper.saved != self.learned:  # else the file holds them already
                self.save()
            self.keeper.close()
            if self.keeper.failure:
                self.get_logger().error(self.keeper.failure)
            else:
                self.get_logger().info(f"saved {len(self.learner.rules)} rules to {self.path}")
        super().destroy_node()

    def every_second(self) -> None:
        """1 Hz: restarts that waited for their old robot to go; a snapshot when no slice passed
        for a second (a gait node that lost track of the rules, by a lost or a foreign message,
        gets back in step: in lockstep nothing else would reach it); publishers whose messages
        cannot arrive; diagnostics."""
        idle = [stream.every_second() for stream in self.streams]
        failure = self.keeper.failure if self.keeper else None
        if failure and failure != self.warned:
            self.get_logger().warn(f"{failure}: learning goes on, the rules unsaved")
        self.warned = failure
        self.inputs.check_publishers()
        if all(idle) and self.streams[0].next is not None:
            self.publish_snapshot(self.streams[0])
        self.publish_diagnostics()

    def publish_diagnostics(self) -> None:
        """Rules held, slices learned, how far behind each robot's newest slice the learner is
        and how many of its slices it lost (WARN: it did not learn what the robot did), when it
        last saved, the inputs it dropped."""
        keeper = self.keeper
        values = {
            "rules": len(self.learner.rules),
            "slices learned": self.learned,
            "rule file": str(self.path),
            "resumed from": self.resumed,
            "last saved at slice learned": keeper.saved if keeper else None,
            "learning": self.config.learn,
        }
        for stream in self.streams:
            values[f"{stream.name}: next slice"] = stream.next
            values[f"{stream.name}: lag [slices]"] = stream.lag
            values[f"{stream.name}: slices held"] = stream.held
            values[f"{stream.name}: slices lost"] = stream.lost
        values |= self.inputs.counts
        dropped = sum(self.inputs.counts.values())
        problems = [f"{dropped} inputs dropped"] if dropped else []
        if keeper and keeper.failure:
            problems.append(keeper.failure)
        lost = sum(stream.lost for stream in self.streams)
        if lost:
            problems.append(f"{lost} slices lost (their experience never came), not learned")
        self.pub_diag.publish(diagnostics(self, DIAGNOSTIC_NAME, values, problems))

    def publish_snapshot(self, stream: Stream, label: int | None = None) -> None:
        stamp = self.get_clock().now().to_msg()
        label = self.label(stream) if label is None else label
        msg = rule_set_msg(self.learner.rules, self.params, label, stamp, robots=self.progress(),
                           origin=self.origin)  # fmt: skip
        self.pub_snapshot.publish(msg)

    def progress(self) -> dict[str, int]:
        """Several robots: each one's next slice to learn from, what its gait's ``max_lead``
        counts from (0 until the learner has taken a slice of its run: the gait waits after
        max_lead slices until the learner takes its slices); one robot: nothing (its rules'
        label is its slice)."""
        if not self.fleet:
            return {}
        return {s.name: s.taken for s in self.streams}


def main(args: list[str] | None = None) -> int:
    return run_node(
        LearnerNode, "freegait_learner", args, (ValueError, ParameterException, OSError)
    )


if __name__ == "__main__":
    sys.exit(main())
