"""baselines: what a practitioner would pick today, on the same task, harness and seeds as
learning_curve: Stable-Baselines3 DQN and sb3-contrib MaskablePPO, each on the paper's 12
features, on the ``margins`` set's 24 (the partial-rule learner's ``features`` parameter) and on
the full observation (feet, rear margins, legs lifted).

    baselines [--agents dqn maskable_ppo] [--observations features margins full] [--seeds 10]
              [--slices 20000]

Needs the optional extra (torch is large): ``ros2_ws/.venv/bin/pip install -r
ros2_ws/requirements-baselines.txt``. Each agent learns online from scratch for ``--slices``
slices of the random-heading scenario (seed s), and is then deployed, acting deterministically on
what it learned, on the unseen robot of seed s + 1000 for a quarter of that; the table says the
same as learning_curve's. The environment (``GaitEnv``) is the simulated hexapod as a Gymnasium
environment: a continuing task, reward the advance in centimetres (the metric, scaled for the
networks), discount 0.9 (Q-learning's).
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from itertools import product

import gymnasium as gym
import numpy as np

from freegait_lab.experiment import SCENARIOS, run
from freegait_learner.partial_rules import ACTIONS, situation, up_list
from freegait_msgs.checks import FEATURE_BITS
from freegait_msgs.robot import STABLE_UP_MASKS
from freegait_sim.hexapod import Hexapod, HexapodParams

OBSERVATIONS = ("features", "margins", "full")
SETS = {"features": "paper", "margins": "margins"}
"""The observations that are a feature set of the learner's, and which."""


def observation(kind: str, state, nominal: np.ndarray, reach: float) -> np.ndarray:
    """The agent's view of a slice's leg states: the bits of a feature set (``features``: the
    paper's 12, ``margins``: 24) as 0/1, or the full observation: feet offsets from their nominal
    points and rear margins in units of ``reach`` (the largest semi-axis), and the legs lifted
    (24 numbers)."""
    if kind in SETS:
        s = situation(SETS[kind], state.lifted, state.rear_margin)
        return np.array([s >> b & 1 for b in range(FEATURE_BITS[SETS[kind]])], dtype=np.float32)
    offsets = ((state.feet - nominal) / reach).ravel()
    margins = np.asarray(state.rear_margin) / (2 * reach)
    return np.concatenate([offsets, margins, state.lifted]).astype(np.float32)


class GaitEnv(gym.Env):
    """The simulated hexapod on the random-heading scenario as a Gymnasium environment.

    Actions: ``masked`` false: Discrete(18), the stable up sets (``ACTIONS``); true: Discrete(64),
    every up set, of which ``action_masks`` allows the 18 stable ones (MaskablePPO). Observations:
    ``observation``'s. Reward: the slice's advance [cm]. Never terminates or truncates: a
    continuing task, as the paper's."""

    metadata: dict = {"render_modes": []}

    def __init__(self, kind: str, seed: int, masked: bool = False,
                 params: HexapodParams = SCENARIOS["headings"]) -> None:  # fmt: skip
        self.kind, self.masked, self.seed_ = kind, masked, seed
        self.hexapod = Hexapod(params)
        self.reach = max(params.semi_axes())
        size = FEATURE_BITS[SETS[kind]] if kind in SETS else 24
        self.observation_space = gym.spaces.Box(-2.0, 2.0, (size,), np.float32)
        self.action_space = gym.spaces.Discrete(64 if masked else len(ACTIONS))
        self.rewards: list[float] = []
        self.state = None

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.state, _ = self.hexapod.reset(seed=self.seed_ if seed is None else seed)
        return observation(self.kind, self.state, self.hexapod.nominal, self.reach), {}

    def up_mask(self, action: int) -> int:
        return int(action) if self.masked else int(ACTIONS[action])

    def step(self, action):
        self.state, advance, _, _, info = self.hexapod.step(up_list(self.up_mask(action)))
        self.rewards.append(advance)
        obs = observation(self.kind, self.state, self.hexapod.nominal, self.reach)
        return obs, advance * 100.0, False, False, info

    def action_masks(self) -> np.ndarray:
        """MaskablePPO: the stable up sets."""
        return np.isin(np.arange(64), STABLE_UP_MASKS) if self.masked else np.ones(18, bool)


def _train(job):
    agent, kind, seed, slices = job
    import torch
    from sb3_contrib import MaskablePPO
    from stable_baselines3 import DQN

    torch.set_num_threads(1)
    masked = agent == "maskable_ppo"
    env = GaitEnv(kind, seed, masked)
    if masked:
        model = MaskablePPO("MlpPolicy", env, gamma=0.9, seed=seed, verbose=0)
    else:
        model = DQN("MlpPolicy", env, gamma=0.9, seed=seed, learning_starts=500, verbose=0)
    model.learn(total_timesteps=slices)
    online = np.array(env.rewards[:slices])
    test = GaitEnv(kind, seed + 1000, masked)
    test.reset()
    for _ in range(slices // 4):
        kwargs = {"action_masks": test.action_masks()} if masked else {}
        obs = observation(kind, test.state, test.hexapod.nominal, test.reach)
        action, _ = model.predict(obs, deterministic=True, **kwargs)
        test.step(action)
    return online, float(np.mean(test.rewards))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="baselines", description=__doc__.split("\n\n")[0])
    parser.add_argument("--agents", nargs="+", default=["dqn", "maskable_ppo"],
                        choices=["dqn", "maskable_ppo"])  # fmt: skip
    parser.add_argument("--observations", nargs="+", default=list(OBSERVATIONS),
                        choices=OBSERVATIONS)  # fmt: skip
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--slices", type=int, default=20000)
    parser.add_argument("--window", type=int, default=2000)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args(argv)
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    jobs = [(a, o, s, args.slices) for a, o, s in product(args.agents, args.observations, seeds)]
    with ProcessPoolExecutor(args.jobs) as pool:
        results = list(pool.map(_train, jobs))
    params = SCENARIOS["headings"]
    basic_level = np.mean([run("basic", params, s, args.slices).advance.mean() for s in seeds])
    print(f"headings scenario, seeds {seeds.start}-{seeds.stop - 1} x {args.slices} slices\n")
    print("| agent, observation | advance, last quarter [mm/slice] | deployed on unseen robots "
          "[mm/slice] | first slice at basic's level |")  # fmt: skip
    print("| --- | --- | --- | --- |")
    n = len(seeds)
    for i, (agent, kind) in enumerate(product(args.agents, args.observations)):
        rows = results[i * n : (i + 1) * n]
        curve = np.mean([r[0] for r in rows], axis=0)
        moving = np.convolve(curve, np.ones(args.window) / args.window, mode="valid")
        hits = np.flatnonzero(moving >= basic_level)
        reach = str(int(hits[0]) + args.window) if hits.size else "never"
        last = np.array([r[0][-args.slices // 4 :].mean() for r in rows]) * 1000
        deployed = np.array([r[1] for r in rows]) * 1000
        print(f"| {agent}, {kind} | {last.mean():.2f} ± {last.std():.2f} | "
              f"{deployed.mean():.2f} ± {deployed.std():.2f} | {reach} |")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
