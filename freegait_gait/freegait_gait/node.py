"""The gait node: answers each slice's leg states with a step command (SPEC §2, §4)."""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass

from diagnostic_msgs.msg import DiagnosticArray
from rcl_interfaces.msg import SetParametersResult
from rclpy.duration import Duration
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.time import Time
from std_msgs.msg import Header

from freegait_gait.rules import ccn, state_string
from freegait_gait.strategies import Decision, available_strategies
from freegait_msgs import checks
from freegait_msgs.contract import (
    DIAGNOSTICS,
    GAIT_STATE,
    HISTORY_QOS,
    LEG_STATES,
    RULES,
    RULES_QOS,
    RULES_SNAPSHOT,
    STEP_COMMAND,
    STREAM_QOS,
    TAKE_ALL_QOS,
)
from freegait_msgs.msg import GaitState, LegStates, RuleSet, StepCommand
from freegait_msgs.node_main import (
    QUIET,
    QUIET_SUBSCRIPTION,
    InputGuard,
    declare_parameters,
    diagnostics,
    run_node,
)
from freegait_msgs.params import param


def gait_state_msg(msg: LegStates, decision: Decision, strategy: str) -> GaitState:
    """A decision -> ``freegait_msgs/GaitState`` for the slice of ``msg``."""
    virtual = decision.virtual
    return GaitState(
        header=Header(stamp=msg.header.stamp, frame_id=msg.header.frame_id),
        slice=msg.slice,
        relations=decision.relations,
        state=state_string(decision.relations),
        ccn=ccn(decision.relations),
        allowed=decision.allowed,
        virtual_relations=virtual,
        virtual_ccn=ccn(virtual or decision.relations),
        strategy=strategy,
    )


DIAGNOSTIC_NAME = "freegait_gait: gait"
FUTURE_STAMP = 10.0
"""Seconds a rule message may be stamped ahead of this node's clock (clocks of two machines)."""
WAIT_WARNING = 3.0
"""Seconds a strategy may wait for what it needs to act (the learner's rules) before a warning."""


@dataclass(frozen=True)
class GaitNodeConfig:
    """The gait node's parameters."""

    strategy: str = param(
        "ccn",
        "Gait strategy: basic, ccn, tripod, or learned (from freegait_learner, when installed); "
        "can be changed while running (ros2 param set), an unknown name is refused.",
        live=True,
    )
    seed: int = param(0, "Seed of strategies that draw (learned).")
    rules_in_step: bool = param(
        True,
        "A strategy that acts with learned rules (learned) waits for the rules learned from the "
        "slice before (lockstep: the run over the graph is the in-process one); false: it acts "
        "with the latest rules it has (several robots feed one learner). A robot that goes on "
        "to its next slice while one waits (realtime) is answered with the rules held from then "
        "on.",
    )
    max_lead: int = param(
        50,
        "rules_in_step false: the most slices this robot may run ahead of the learner (its next "
        "slice to learn from this robot, in the rules' robots_next) before the gait waits for it, "
        "so that a learner slower than the fleet slows the robots instead of losing their slices "
        "(the experience history holds 1000) or acting on rules thousands of slices old; 0: "
        "never wait. Only a robot that waits for its gait (lockstep) is held so: see "
        "max_lead_realtime.",
    )
    max_lead_realtime: int = param(
        0,
        "max_lead for a robot that goes on to its next slice without waiting for its gait "
        "(realtime) [slices]: 0, never held: a realtime robot that loses its learner (a link "
        "cut, a learner restarting) walks on with the rules it holds, and the learner counts "
        "what it can no longer take as lost; above 0, held when that far ahead of the learner "
        "(its slices then held: no advance), a choice for a fleet whose learner cannot keep up "
        "(docs/fleet.md).",
    )


class GaitNode(Node):
    """Hand-coded gait. See docs/nodes.md, and docs/reference.md for topics and parameters."""

    def __init__(self, **kwargs) -> None:
        super().__init__("freegait_gait", **kwargs)
        self.strategies = available_strategies()
        config = declare_parameters(self, GaitNodeConfig)
        self.seed, self.rules_in_step = config.seed, config.rules_in_step
        self.max_lead, self.max_lead_realtime = config.max_lead, config.max_lead_realtime
        self.robot = self.get_namespace().strip("/")  # as the learner names this robot
        self.learner_at: tuple[int, int] | None = None  # newest (stamp [ns], robot's next slice)
        self.strategy = self._build(config.strategy)
        self.add_on_set_parameters_callback(self.on_set_parameters)
        self.last_slice: int | None = None
        self.answered: tuple[LegStates, StepCommand] | None = None  # the last state, its answer
        self.repeats = 0  # states delivered again and answered again
        self.waiting: LegStates | None = None  # a state the strategy is not ready to answer yet
        self.waiting_since: float | None = None  # when it started to wait [s, monotonic]
        self.moves_on = False  # the robot went on to a new slice while one waited (realtime)
        self.pub_command = self.create_publisher(
            StepCommand, STEP_COMMAND, HISTORY_QOS, event_callbacks=QUIET
        )
        self.pub_state = self.create_publisher(
            GaitState, GAIT_STATE, STREAM_QOS, event_callbacks=QUIET
        )
        for msg_type, topic, callback, qos in (
            (LegStates, LEG_STATES, self.on_leg_states, TAKE_ALL_QOS),
            (RuleSet, RULES, self.on_rules, RULES_QOS),
            (RuleSet, RULES_SNAPSHOT, self.on_rules, TAKE_ALL_QOS),
        ):
            self.create_subscription(
                msg_type, topic, callback, qos, event_callbacks=QUIET_SUBSCRIPTION
            )
        self.pub_diag = self.create_publisher(
            DiagnosticArray, DIAGNOSTICS, STREAM_QOS, event_callbacks=QUIET
        )
        self.inputs = InputGuard(self)
        self.create_timer(1.0, self.watchdog)
        self.get_logger().info(f"up: strategy {self.strategy.name}")

    def _build(self, name: str):
        if name not in self.strategies:
            raise ValueError(
                f"unknown strategy {name!r}; known: {', '.join(sorted(self.strategies))}"
            )
        return self.strategies[name](seed=self.seed)

    def on_set_parameters(self, params: list[Parameter]) -> SetParametersResult:
        for p in params:
            if p.name == "strategy":
                try:
                    self.strategy = self._build(p.value)
                except ValueError as exc:
                    return SetParametersResult(successful=False, reason=str(exc))
                self.get_logger().info(f"strategy changed to {p.value}")
                self.retry_waiting()  # the new strategy may not wait for what the old one did
        return SetParametersResult(successful=True)

    def on_rules(self, msg: RuleSet) -> None:
        """Rule sets go to the strategies that use them (learned); a waiting state may now be
        answered."""
        on_rules = getattr(self.strategy, "on_rules", None)
        if on_rules is None:
            return
        reason = checks.rule_set(msg) or self.from_the_future(msg.header.stamp)
        if not self.inputs.accept(RULES_SNAPSHOT if msg.snapshot else RULES, reason):
            return
        self.take_progress(msg)
        if not on_rules(msg) and not msg.snapshot:
            self.get_logger().warn(
                f"rule increment for slice {msg.slice} does not continue the rules held: kept "
                "until the missing ones or a snapshot arrive",
                throttle_duration_sec=1.0,
            )
        self.retry_waiting()

    def take_progress(self, msg: RuleSet) -> None:
        """This robot's next slice for the learner, from the newest rule message that has it."""
        if self.robot not in msg.robots:
            return
        stamp = Time.from_msg(msg.header.stamp).nanoseconds
        if self.learner_at is None or stamp >= self.learner_at[0]:
            self.learner_at = (stamp, int(msg.robots_next[msg.robots.index(self.robot)]))

    def ahead_of_learner(self, slice_: int) -> bool:
        """A fleet's gait (rules_in_step false) must wait: its robot is more than max_lead slices
        ahead of what the learner has taken from it: ``max_lead``, or for a robot that goes on
        by itself (realtime) ``max_lead_realtime``."""
        lead = self.max_lead_realtime if self.moves_on else self.max_lead
        if self.rules_in_step or not lead or self.learner_at is None:
            return False
        return slice_ - self.learner_at[1] > lead

    def from_the_future(self, stamp) -> str | None:
        """Rule messages are ordered by their stamps (the learner's clock): one stamped far ahead
        of this node's clock would make every later message of the learner look stale."""
        ahead = Time.from_msg(stamp) - self.get_clock().now()
        if ahead > Duration(seconds=FUTURE_STAMP):
            return f"stamped {ahead.nanoseconds / 1e9:.0f} s ahead of this node's clock"
        return None

    def retry_waiting(self) -> None:
        """Answer the state the strategy was not ready for, if it is ready now."""
        if self.waiting is not None:
            waiting, self.waiting = self.waiting, None
            self.on_leg_states(waiting)

    def watchdog(self) -> None:
        """1 Hz: the node's diagnostics; a robot that stands because its strategy waits says
        why; publishers whose messages cannot arrive."""
        self.inputs.check_publishers()
        waited = 0.0 if self.waiting_since is None else time.monotonic() - self.waiting_since
        problems = []
        if waited > WAIT_WARNING:
            problems.append(f"waiting {waited:.0f} s for the rules of slice {self.waiting.slice}")
            self.get_logger().warn(
                f"slice {self.waiting.slice}: strategy {self.strategy.name} has waited "
                f"{waited:.0f} s for the rules to act on it ({RULES}): is the learner node "
                "running?",
                throttle_duration_sec=10.0,
            )
        if self.inputs.counts:
            problems.append(f"{sum(self.inputs.counts.values())} inputs dropped")
        values = {
            "strategy": self.strategy.name,
            "last slice": self.last_slice,
            "waiting for slice": None if self.waiting is None else self.waiting.slice,
            "waited [s]": round(waited, 1),
            "states answered again": self.repeats,
            "learner's next slice of this robot": None
            if self.learner_at is None
            else self.learner_at[1],
        } | self.inputs.counts
        self.pub_diag.publish(diagnostics(self, DIAGNOSTIC_NAME, values, problems))

    def on_leg_states(self, msg: LegStates) -> None:
        """Answer every well-formed state, whatever its slice: the robot executes only the command
        for its own current slice, so an answer to a state that is not the robot's costs nothing,
        while a real state left unanswered would stop a lockstep robot for good. The very state
        answered last, delivered again (a lockstep robot publishes it again when no command came
        for a second), gets the same command again, not a new decision."""
        if not self.inputs.accept(LEG_STATES, checks.leg_states(msg)):
            return
        if self.answered is not None and msg == self.answered[0]:
            self.repeats += 1
            self.pub_command.publish(self.answered[1])
            return
        if self.waiting is not None and msg.slice > self.waiting.slice and not self.moves_on:
            self.moves_on = True
            self.get_logger().info(
                f"slice {msg.slice} came while slice {self.waiting.slice} waited: the robot does "
                "not wait for its gait (realtime): acting with the rules held from now on"
            )
        ready = getattr(self.strategy, "ready", None)
        in_step = self.rules_in_step and not self.moves_on
        if ready is not None and (
            not ready(msg.slice if in_step else None) or self.ahead_of_learner(msg.slice)
        ):
            # lockstep determinism: act on slice k with the rules of k - 1; a fleet: not too far
            # ahead of the learner; a robot that goes on by itself: only until rules are here
            self.waiting = msg
            self.waiting_since = self.waiting_since or time.monotonic()
            return
        self.waiting_since = None  # nothing waits any more
        if self.last_slice is not None and msg.slice < self.last_slice:
            self.get_logger().info(f"slice went back to {msg.slice}: new run")
            new_run = getattr(self.strategy, "new_run", None)
            self.strategy = new_run() if new_run else type(self.strategy)(seed=self.seed)
        self.last_slice = msg.slice
        decision = self.strategy.decide(msg.slice, msg.lifted, msg.rear_margin)
        command = StepCommand(slice=msg.slice, up=decision.up, strategy=self.strategy.name)
        command.header.stamp = self.get_clock().now().to_msg()
        self.answered = (msg, command)
        self.pub_command.publish(command)
        if self.pub_state.get_subscription_count():  # built only for someone (a slice's cost)
            self.pub_state.publish(gait_state_msg(msg, decision, self.strategy.name))


def main(args: list[str] | None = None) -> int:
    return run_node(GaitNode, "freegait_gait", args, (ValueError, ParameterException))


if __name__ == "__main__":
    sys.exit(main())
