"""The paper's experiment harness (SPEC §5) on the cores, in-process and seeded: a gait strategy
walks the simulated hexapod through a scenario; the trace records what happened, slice by slice.

Pure Python + numpy (no ROS): the same loop the nodes run over topics, without the transport, so
10 seeds x several strategies take seconds.
"""

from __future__ import annotations

import argparse
import copy
from dataclasses import asdict, dataclass, fields, replace

import numpy as np

from freegait_driver.mujoco_hardware import MujocoHardwareParams, MujocoRobot
from freegait_gait.rules import ccn, relations
from freegait_gait.strategies import STRATEGIES, Decision
from freegait_learner.partial_rules import (
    ACTIONS,
    FEATURES,
    PRESETS,
    PartialRuleLearner,
    PartialRuleParams,
    up_list,
)
from freegait_learner.qlearning import QLearner, QLearningParams
from freegait_sim.hexapod import Hexapod, HexapodParams

SCENARIOS: dict[str, HexapodParams] = {
    # SPEC §5: frequent random heading changes (Fig. 1), flat ground, random initial posture
    "headings": HexapodParams(initial_posture="random", heading_mean_slices=20.0),
    # the same with scarce footholds: a seeded random hole map (hole_fraction default 0.3)
    "scarce": HexapodParams(initial_posture="random", heading_mean_slices=20.0, terrain="random"),
    # the tripod's reference: a straight line on flat ground
    "straight": HexapodParams(initial_posture="random"),
}


def scenario_params(
    scenario: str, shape: str | None = None, hole_fraction: float | None = None
) -> HexapodParams:
    """The parameters of ``scenario``, with another workspace shape or hole fraction if given."""
    params = SCENARIOS[scenario]
    if shape is not None:
        params = replace(params, workspace_shape=shape)
    if hole_fraction is not None:
        params = replace(params, hole_fraction=hole_fraction)
    return params


@dataclass(frozen=True)
class Trace:
    """One run, slice by slice (index = slice).

    Attributes:
        advance: shape (T,), reward of each slice [m].
        blocked: shape (T,), a rear border cut the advance.
        ccn: shape (T,), CCN of the real gait state the strategy saw.
        up: shape (T, 6), legs commanded up.
        lifted: shape (T, 6), legs in the air at the start of the slice.
        feet: shape (T, 6, 2), foot positions at the start of the slice, body frame [m].
        heading: shape (T,), heading of the slice [rad].
        position: shape (T + 1, 2), body position before each slice and after the last [m].
        relations: the real gait state of each slice.
        status: the robot's own figures of each slice, by name: on the MuJoCo body its safety
            (``freegait_driver.mujoco_hardware.Safety.values``: stability margin, tilt, height,
            slip, falls); empty on the kinematic model.
    """

    advance: np.ndarray
    blocked: np.ndarray
    ccn: np.ndarray
    up: np.ndarray
    lifted: np.ndarray
    feet: np.ndarray
    heading: np.ndarray
    position: np.ndarray
    relations: list[str]
    status: list[dict]


class Lookahead:
    """The upper reference of the comparison, **not a reactive controller**: it sees the whole
    state of the simulated robot (feet, workspaces, terrain) and, each slice, tries every one of
    the 18 stable actions on a copy of the sim, followed by ``horizon`` slices of ``rollout``,
    and executes the action whose tried slices advanced most. The copy walks the present twist:
    it does not know the heading changes to come.

    Args:
        hexapod: the robot it controls (read, never stepped by it).
        horizon: slices of the rollout after the tried action (10: on 4 seeds x 1000 slices of
            the random-heading scenario, 5 gave 42.68 mm/slice, 10 42.97, 20 43.05, at 2 and 4
            times 5's cost).
        rollout: name of the hand-coded strategy that walks the rollout.
    """

    name = "lookahead"

    def __init__(self, hexapod: Hexapod, horizon: int = 10, rollout: str = "ccn") -> None:
        self.hexapod = hexapod
        self.horizon = horizon
        self.rollout = STRATEGIES[rollout]()

    def decide(self, slice_: int, lifted, rear_margin) -> Decision:
        totals = [
            sum(fork_advance(self.hexapod, up_list(m), copy.deepcopy(self.rollout), self.horizon))
            for m in ACTIONS
        ]
        up = up_list(ACTIONS[int(np.argmax(totals))])
        # the rollout strategy follows the real robot, so that what it remembers is its own
        self.rollout.decide(slice_, lifted, rear_margin)
        return Decision(up=up, relations=relations(rear_margin), virtual="", allowed=up)


ROBOTS = ("kinematic", "mujoco")
"""What the harness can walk: the kinematic model (SPEC §1), or the MuJoCo body behind the
driver's robot (freegait_driver.mujoco_hardware), planned by the kinematic model."""


def make_robot(kind: str, params: HexapodParams, **body) -> Hexapod | MujocoRobot:
    """A robot of ``kind`` (``ROBOTS``) on the scenario ``params``; ``body``: parameters of the
    MuJoCo body (``MujocoHardwareParams``) other than its defaults."""
    if kind == "kinematic":
        return Hexapod(params)
    if kind == "mujoco":
        return MujocoRobot(MujocoHardwareParams(**asdict(params), **body))
    raise ValueError(f"robot must be one of {ROBOTS}, not {kind!r}")


def fork_advance(hexapod: Hexapod, up: list[bool], strategy, slices: int) -> list[float]:
    """The advance [m] of each slice of a copy of ``hexapod`` (``Hexapod.copy``: no heading
    changes) that executes ``up``, then ``strategy`` for ``slices`` more slices; the robot itself
    does not move."""
    model = hexapod.copy()
    state, reward, *_ = model.step(up)
    advance = [reward]
    for _ in range(slices):
        state, reward, *_ = model.step(
            strategy.decide(state.slice, state.lifted, state.rear_margin).up
        )
        advance.append(reward)
    return advance


FULL_STATE = {"lookahead": Lookahead}
"""Controllers that need the simulated robot itself, not only its leg states, by name."""


def run(
    strategy,
    params: HexapodParams,
    seed: int,
    slices: int,
    feet_offsets: np.ndarray | None = None,
    hexapod: Hexapod | None = None,
) -> Trace:
    """Walk ``slices`` slices with ``strategy`` (a name of ``STRATEGIES``, or a strategy object)
    from ``reset(seed)``, on ``hexapod`` if given (a strategy that forks the robot holds it too),
    else on a new robot of ``params``."""
    hexapod = hexapod or Hexapod(params)
    options = None if feet_offsets is None else {"feet_offsets": feet_offsets}
    state, _ = hexapod.reset(seed=seed, options=options)
    decider = strategy
    if strategy in FULL_STATE:
        decider = FULL_STATE[strategy](hexapod)
    elif isinstance(strategy, str):
        decider = STRATEGIES[strategy]()
    rows = []
    positions = [hexapod.position]
    for _ in range(slices):
        decision = decider.decide(state.slice, state.lifted, state.rear_margin)
        next_state, reward, _, _, info = hexapod.step(decision.up)
        rows.append((reward, info["blocked"], decision, state, info.get("status", {})))
        positions.append(hexapod.position)
        state = next_state
    return Trace(
        advance=np.array([r[0] for r in rows]),
        blocked=np.array([r[1] for r in rows]),
        ccn=np.array([ccn(r[2].relations) for r in rows]),
        up=np.array([r[2].up for r in rows]),
        lifted=np.array([r[3].lifted for r in rows]),
        feet=np.array([r[3].feet for r in rows]),
        heading=np.array([r[3].heading for r in rows]),
        position=np.array(positions),
        relations=[r[2].relations for r in rows],
        status=[r[4] for r in rows],
    )


LEARNERS: dict[str, tuple[type, type]] = {
    "partial_rules": (PartialRuleLearner, PartialRuleParams),
    "q_learning": (QLearner, QLearningParams),
}
"""The learning agents by name: (learner class, its parameter dataclass)."""


def agent_override(text: str) -> tuple[str, int | float | bool]:
    """ "mu=2000" -> ("mu", 2000), "fading=false" -> ("fading", False): a parameter that some
    agent has, as its field's type."""
    types = {f.name: type(f.default) for _, params in LEARNERS.values() for f in fields(params)}
    name, sep, value = text.partition("=")
    if not sep or name not in types:
        raise ValueError(f"--set {text!r}: expected NAME=VALUE with NAME one of {sorted(types)}")
    if types[name] is bool:
        if value.lower() not in ("true", "false", "1", "0"):
            raise ValueError(f"--set {text!r}: {name} takes true or false")
        return name, value.lower() in ("true", "1")
    try:
        return name, types[name](value)
    except ValueError:
        raise ValueError(f"--set {text!r}: {name} takes a {types[name].__name__}") from None


def agent_params(
    agent: str, overrides: dict[str, int | float], preset: str | None = None
) -> dict[str, int | float]:
    """The overrides that ``agent`` has, on top of the partial-rule learner's ``preset``
    (``PRESETS``; the other agents have none)."""
    names = {f.name for f in fields(LEARNERS[agent][1])}
    base = PRESETS[preset] if preset is not None and agent == "partial_rules" else {}
    return base | {k: v for k, v in overrides.items() if k in names}


def add_agent_arguments(parser: argparse.ArgumentParser) -> None:
    """A study's options for its agents' parameters: ``--preset`` and ``--set``."""
    parser.add_argument(
        "--preset",
        choices=sorted(PRESETS),
        help="the partial-rule learner's parameters of a preset (partial_rules.PRESETS: paper, "
        "the paper's algorithm; jair, JAIR's), the --set's on top; default: the defaults",
    )
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="a parameter of the agents that have it (repeatable), e.g. gamma=0.9 or mu=2000",
    )


def agents_of(
    parser: argparse.ArgumentParser, args: argparse.Namespace, agents: list[str]
) -> dict[str, dict[str, int | float]]:
    """Each agent's parameters from ``add_agent_arguments``'s options (``parser.error`` on a
    bad ``--set``)."""
    try:
        overrides = dict(agent_override(text) for text in args.set)
    except ValueError as err:
        parser.error(str(err))
    return {agent: agent_params(agent, overrides, args.preset) for agent in agents}


def changed(args: argparse.Namespace) -> str:
    """What ``add_agent_arguments``'s options change from the agents' defaults, in words."""
    parts = ([f"preset {args.preset}"] if args.preset else []) + args.set
    return ", ".join(parts) or "none"


@dataclass
class LearningRun:
    """What ``learn`` returns: the reward [m], the action (up mask) and whether a rear border cut
    the advance, for every slice, shape (T,), and the learner as it ends."""

    rewards: np.ndarray
    actions: np.ndarray
    blocked: np.ndarray
    learner: object


def learn(
    agent: str,
    params: HexapodParams,
    seed: int,
    slices: int,
    feet_offsets: np.ndarray | None = None,
    episode: int = 0,
    watch=None,
    behaviour=None,
    robot: str = "kinematic",
    robots: int = 1,
    **agent_params,
) -> LearningRun:
    """Learn online from scratch for ``slices`` slices.

    Acting and learning draw from two generators seeded from ``seed`` ([seed, 1] and [seed, 2],
    as the gait node's ``learned`` strategy and the learner node do), so a lockstep run over the
    graph repeats this one exactly. With ``robots`` n > 1 it is a fleet in lockstep, one learner
    for all: slice k is robot k mod n's (robot j on seed + j, acting from [seed + j, 1]), learned
    in a stream of its own, and the result's arrays are in that order. ``episode`` > 0 puts
    each robot back to its start (``reset``, ``feet_offsets``) every ``episode`` of its slices;
    the learner keeps its rules.
    ``watch`` (the diagnosis) is told each slice: ``watch.acted(k, learner, state, situation,
    action, reward, info)`` once the slice ran, before the learner learns from it, and
    ``watch.learned(k, learner)`` after. ``behaviour(k, learner, situation, rng)``, if given,
    chooses each executed action instead of the learner's ``act`` (the learner observes it and
    learns from it as its own: a teacher, or greedy acting). ``robot``: which robot it learns on
    (``ROBOTS``). ``agent_params`` override the agent's defaults."""
    hexapods = [make_robot(robot, params) for _ in range(robots)]
    options = None if feet_offsets is None else {"feet_offsets": feet_offsets}
    learner_cls, params_cls = LEARNERS[agent]
    learner = learner_cls(params_cls(**agent_params))
    situation_of = FEATURES[learner.params.features]
    act_rngs = [np.random.default_rng([seed + j, 1]) for j in range(robots)]
    learn_rng = np.random.default_rng([seed, 2])
    states, situations = [None] * robots, [0] * robots
    rewards, actions = np.empty(slices), np.empty(slices, dtype=np.int64)
    blocked = np.empty(slices, dtype=bool)
    for k in range(slices):
        j, n = k % robots, k // robots  # robot j's slice n
        if n == 0 or (episode and n % episode == 0):
            learner.cut(j)  # an episode's rewards do not follow from the last one's actions
            states[j], _ = hexapods[j].reset(seed=seed + j, options=options)
            situations[j] = situation_of(states[j].lifted, states[j].rear_margin)
        situation = situations[j]
        if behaviour is None:
            action = learner.act(situation, act_rngs[j])
        else:
            action = behaviour(k, learner, situation, act_rngs[j])
            learner.observe(situation, action)
        actions[k] = ACTIONS[action]
        before = states[j]
        states[j], rewards[k], _, _, info = hexapods[j].step(up_list(ACTIONS[action]))
        blocked[k] = info["blocked"]
        if watch is not None:
            watch.acted(k, learner, before, situation, action, rewards[k], info)
        situations[j] = situation_of(states[j].lifted, states[j].rear_margin)
        learner.learn(rewards[k], situations[j], learn_rng, stream=j)
        if watch is not None:
            watch.learned(k, learner)
    return LearningRun(rewards=rewards, actions=actions, blocked=blocked, learner=learner)
