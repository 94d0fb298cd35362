"""The learner and the robot model repeat their stored runs bit for bit (issue 32: faster code
computes the same numbers).

The learner: the paper preset and the defaults on the random-heading scenario, seed 3, 6000
slices (the cap of 3000 rules reached; the defaults consolidating from 5000), as learned before the
learner was made faster (data/stored_runs.json: digests of the actions, the rewards, the final
rules' arrays and the greedy action of each of the 4096 situations).

The robot model: the hand-coded strategies on the three scenarios, a robot commanded through
``set_velocity`` (turns, turns in place, standing, unstable commands, holes, both workspace shapes)
and the lookahead's forks, as walked before the model was written in plain floats
(data/stored_model_runs.json: a digest of each run's arrays)."""

import hashlib
import json
from itertools import product
from pathlib import Path

import numpy as np
import pytest

from freegait_gait.strategies import STRATEGIES
from freegait_lab.experiment import SCENARIOS, learn, run
from freegait_learner.partial_rules import PRESETS, RuleSet
from freegait_sim.hexapod import Hexapod, HexapodParams

DATA = Path(__file__).parent / "data"
STORED = json.loads((DATA / "stored_runs.json").read_text())
STORED_MODEL = json.loads((DATA / "stored_model_runs.json").read_text())


def digest(*arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


@pytest.mark.parametrize("name", ["paper", "defaults"])
def test_the_learner_repeats_its_stored_runs_bit_for_bit(name):
    stored = STORED[name]
    preset = PRESETS.get(name, {})
    run = learn("partial_rules", SCENARIOS["headings"], stored["seed"], stored["slices"], **preset)
    rules = run.learner.rules
    assert len(rules) == stored["n_rules"]
    assert digest(run.actions) == stored["actions"]
    assert digest(run.rewards) == stored["rewards"]
    assert digest(*(getattr(rules, a) for a in RuleSet.ARRAYS)) == stored["rules"]
    greedy = np.array([run.learner.greedy(s) for s in range(4096)])
    assert digest(greedy) == stored["greedy"]


def commanded(shape: str) -> list[np.ndarray]:
    """3000 slices of ccn on holes (seed 1) while a command changes every 40 slices (a straight
    line, a turn, a turn in place, standing, a sideways line) and every 97th slice is a random
    up set, stable or not: what each slice gave and left."""
    hexapod = Hexapod(HexapodParams(initial_posture="random", terrain="random",
                                    workspace_shape=shape))  # fmt: skip
    rng = np.random.default_rng(1)
    state, _ = hexapod.reset(seed=1)
    ccn = STRATEGIES["ccn"]()
    rows = []
    for k in range(3000):
        if k % 40 == 0:
            kind = rng.integers(5)
            vx, vy = rng.uniform(-1, 1, 2)
            wz = rng.uniform(-3, 3)
            hexapod.set_velocity(*[(vx, vy, 0.0), (vx, vy, wz), (0.0, 0.0, wz), (0.0, 0.0, 0.0),
                                   (vx, 0.0, 0.0)][kind])  # fmt: skip
        if k % 97 == 0:
            up = rng.integers(0, 2, 6).astype(bool)
        else:
            up = ccn.decide(state.slice, state.lifted, state.rear_margin).up
        state, reward, _, _, info = hexapod.step(up)
        rows.append((reward, info["unblocked_advance"], info["blocked"], state.feet,
                     state.rear_margin, state.lifted, hexapod.position,
                     (hexapod.yaw, state.heading, state.turn, *info["twist"])))  # fmt: skip
    return [np.array([r[i] for r in rows]) for i in range(8)]


def model_run(name: str) -> list[np.ndarray]:
    """The arrays of the stored model run ``name``."""
    if name.startswith("commands/"):
        return commanded(name.split("/")[1])
    if name == "lookahead":
        trace = run("lookahead", SCENARIOS["headings"], 3, 40)
        return [trace.advance, trace.up]
    scenario, strategy = name.split("/")
    trace = run(strategy, SCENARIOS[scenario], 0, 2000)
    return [getattr(trace, f) for f in ("advance", "blocked", "up", "lifted", "feet", "heading",
                                        "position")]  # fmt: skip


MODEL_RUNS = [f"{scenario}/{strategy}" for scenario, strategy in
              product(("headings", "scarce", "straight"), ("basic", "ccn", "tripod"))] + [
    "commands/ellipse", "commands/disc", "lookahead"]  # fmt: skip


@pytest.mark.parametrize("name", MODEL_RUNS)
def test_the_robot_model_repeats_its_stored_runs_bit_for_bit(name):
    assert digest(*model_run(name)) == STORED_MODEL[name]
