"""The experiment harness, the comparison report and the step diagram."""

import math
import re

import numpy as np
import pytest

from freegait_driver.mujoco_hardware import MujocoHardwareParams
from freegait_lab.compare import marginal_after_changes, paired, table
from freegait_lab.diagram import fig2_offsets
from freegait_lab.diagram import main as diagram_main
from freegait_lab.experiment import SCENARIOS, Trace, learn, run
from freegait_learner import rulefile
from freegait_learner.learned import Greedy
from freegait_learner.partial_rules import ACTIONS, PRESETS, PartialRuleLearner, PartialRuleParams
from freegait_msgs.robot import is_stable
from freegait_sim.hexapod import Hexapod


def test_fig2_posture_basic_steps_3_and_6_first():
    # The paper: from 1>2<4<6>5<3>1 the hand-coded strategy "starts to walk raising legs 3 and 6"
    trace = run("basic", SCENARIOS["straight"], 0, 4, fig2_offsets(SCENARIOS["straight"]))
    assert trace.relations[0] == "><<><>"
    assert [i + 1 for i in np.flatnonzero(trace.up[0])] == [3, 6]
    # ... and reaches the tripod within a few slices
    assert [sorted(i + 1 for i in np.flatnonzero(u)) for u in trace.up[1:]] == [
        [1, 4, 5], [2, 3, 6], [1, 4, 5],
    ]  # fmt: skip


def learn_fig2(seed: int, **switches):
    """Learning from the posture of Fig. 2, a small budget: 1000 episodes of 6 slices (6000
    slices), as step_diagram does; the learning run, and the rules run on the winners' q against
    basic from the posture: (run, learned trace, basic's advance [m])."""
    params, slices = SCENARIOS["straight"], 6
    fig2 = fig2_offsets(params)
    basic = run("basic", params, seed, slices, fig2).advance.sum()
    trained = learn("partial_rules", params, seed, 1000 * slices, fig2, episode=slices, **switches)
    return trained, run(Greedy(trained.learner), params, seed, slices, fig2), basic


@pytest.mark.parametrize("seed", range(5))
def test_learning_from_the_fig2_posture_beats_basic(seed):
    # Learning smoke test on the core, with the paper's algorithm: run on the winners' q, the
    # rules advance more than basic in those 6 slices, and they start, as the paper's learned
    # gait does, by stepping legs 2, 3, 6.
    trained, learned, basic = learn_fig2(seed, **PRESETS["paper"])
    assert learned.advance.sum() > basic + 0.02
    assert [i + 1 for i in np.flatnonzero(learned.up[0])] == [2, 3, 6]
    # every episode restarts from the posture: stepping 2, 3, 6 first always advances the same
    starts = trained.actions[::6] == 0b100110
    assert starts.sum() > 100 and np.ptp(trained.rewards[::6][starts]) == 0


def test_the_defaults_learn_the_fig2_transition_on_most_seeds():
    # The defaults' targets are made for the long runs of the random-heading scenario; on these
    # 6-slice episodes they learn the transition on 18 of seeds 0-19 (docs/learner.md, Fig. 2),
    # here on 4 of seeds 0-4, each of those stepping 2, 3, 6 first.
    good = 0
    for seed in range(5):
        _, learned, basic = learn_fig2(seed)
        if learned.advance.sum() > basic + 0.02:
            good += 1
            assert [i + 1 for i in np.flatnonzero(learned.up[0])] == [2, 3, 6]
    assert good >= 4


def test_trace_is_consistent_with_the_body_motion():
    trace = run("ccn", SCENARIOS["headings"], 4, 300)
    steps = np.diff(trace.position, axis=0)
    along = np.stack([np.cos(trace.heading), np.sin(trace.heading)], axis=1)
    assert steps == pytest.approx(trace.advance[:, None] * along, abs=1e-12)
    assert trace.up.shape == (300, 6) and trace.feet.shape == (300, 6, 2)


def test_table_and_paired_difference_by_hand():
    results = {
        ("headings", "basic"): {
            "advance": np.array([0.040, 0.020]),
            "marginal": np.array([0.1, 0.3]),
            "blocked": np.array([0.0, 0.1]),
            "hit": np.array([1, 2]),
            "changes": np.array([5, 3]),
        },
        ("headings", "ccn"): {
            "advance": np.array([0.041, 0.040]),
            "marginal": np.array([0.0, 0.0]),
            "blocked": np.array([0.0, 0.0]),
            "hit": np.array([0, 0]),
            "changes": np.array([0, 0]),
        },
    }
    rows = table(results)
    # basic: mean 30 mm, sd 10 mm; marginal (0.1 + 0.3) / 2 = 20%; blocked 5%; 3 of 8 changes
    assert rows[2] == (
        "| headings | basic | 30.00 ± 10.00 | 20.00 – 40.00 | 20.0% | 5.0% | 37.5% of 8 |"
    )
    assert rows[3] == "| headings | ccn | 40.50 ± 0.50 | 40.00 – 41.00 | 0.0% | 0.0% | none |"
    # differences 1 and 20 mm: mean 10.5, sd 9.5
    assert paired(results, "headings", "ccn", "basic") == (
        "headings: ccn - basic = +10.50 ± 9.50 mm/slice (min +1.00); ccn >= basic on 2/2 seeds"
    )


def test_marginal_after_heading_changes_by_hand():
    # Headings change at slices 3, 6 and 12. Before 3 the CCN is 3 and it is 2 at slice 5: a hit.
    # Before 6 the CCN is 2: not counted. Before 12 it is 3 and stays 3 up to slice 16: no hit.
    heading = np.array([0.0] * 3 + [1.0] * 3 + [2.0] * 6 + [3.0] * 8)
    ccn_ = np.array([3, 3, 3, 3, 3, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 2, 3, 3])
    trace = Trace(*[None] * 2, ccn_, *[None] * 3, heading, *[None] * 3)
    assert marginal_after_changes(trace) == (1, 2)
    # the CCN 2 at slice 17 is 6 slices after the change at 12: outside 5, inside 6
    assert marginal_after_changes(trace, within=6) == (2, 2)


def test_lookahead_sees_the_state_and_beats_ccn_without_moving_the_robot():
    params = SCENARIOS["headings"]
    ccn_run = run("ccn", params, 2, 150)
    looked = run("lookahead", params, 2, 150)
    assert looked.advance.sum() > ccn_run.advance.sum() + 0.1
    assert all(is_stable(u) for u in looked.up)
    # the headings are the scenario's own: the copies it tried its actions on did not draw them
    assert np.array_equal(looked.heading, ccn_run.heading)


def test_step_diagram_writes_a_png(tmp_path):
    out = tmp_path / "fig2.png"
    assert (
        diagram_main(["--strategies", "basic", "tripod", "--slices", "3", "--out", str(out)]) == 0
    )
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000


def test_learning_curve_table_comes_from_the_runs(tmp_path, capsys):
    from freegait_lab.learning_curve import main as curve_main

    args = ["--agents", "partial_rules", "--seeds", "2", "--slices", "400", "--window", "100"]
    args += ["--lookahead-slices", "0"]
    out, saved = tmp_path / "curve.png", tmp_path / "rules.json"
    # the paper preset, with --set's on top of it (its gamma 0.5 set to 0.9)
    assert curve_main([*args, "--preset", "paper", "--set", "mu=60", "--set", "gamma=0.9",
                       "--out", str(out), "--save-rules", str(saved)]) == 0  # fmt: skip
    printed = capsys.readouterr().out.splitlines()
    assert "except: preset paper, mu=60, gamma=0.9" in printed[0]
    row = next(line for line in printed if "| partial_rules" in line)
    last, blocked, greedy = [], [], []
    switches = PRESETS["paper"] | {"mu": 60, "gamma": 0.9}
    for s in range(2):
        trained = learn("partial_rules", SCENARIOS["headings"], s, 400, **switches)
        last.append(trained.rewards[-100:].mean() * 1000)
        blocked.append(trained.blocked[-100:].mean() * 100)
        test = run(Greedy(trained.learner), SCENARIOS["headings"], s + 1000, 100)
        greedy.append(test.advance.mean() * 1000)
        if s == 0:  # the first seed's final rules, as saved
            rules = rulefile.load(saved)
            assert len(rules.rules) == len(trained.learner.rules)
            assert np.array_equal(rules.rules.q, trained.learner.rules.q)
            assert rules.params == trained.learner.params
    numbers = [float(x) for x in re.findall(r"\d+\.\d+", row)]
    expected = [np.mean(last), np.std(last), np.mean(blocked), np.mean(greedy), np.std(greedy)]
    assert numbers == pytest.approx(expected, abs=0.006) and "never" in row
    # paired with the tripod on the same unseen robots, seed by seed
    tripod = [
        run("tripod", SCENARIOS["headings"], s + 1000, 100).advance.mean() * 1000 for s in (0, 1)
    ]
    diff = np.array(greedy) - tripod
    line = next(x for x in printed if x.startswith("partial_rules deployed - tripod"))
    assert [float(x) for x in re.findall(r"[-+]?\d+\.\d+", line)][:2] == pytest.approx(
        [diff.mean(), diff.std()], abs=0.006
    )
    assert out.read_bytes()[:4] == b"\x89PNG"
    for bad in (["--set", "mu=0.5"], ["--set", "nonsense=1"], ["--set", "gamma"],
                ["--preset", "fast"]):  # fmt: skip
        with pytest.raises(SystemExit):
            curve_main([*args, *bad, "--out", str(out)])


def test_a_preset_is_the_partial_rules_and_the_sets_go_on_top_for_every_agent_that_has_them():
    from freegait_lab.experiment import agent_params

    sets = {"gamma": 0.8, "mu": 100}
    assert agent_params("partial_rules", sets, "paper") == PRESETS["paper"] | sets
    assert agent_params("q_learning", sets, "paper") == {"gamma": 0.8}  # no preset, no mu
    assert agent_params("partial_rules", {}) == {}  # the defaults


def test_the_time_per_slice_is_that_of_the_slices_after_the_warmup_in_the_least_disturbed_run(
    monkeypatch,
):
    from freegait_lab import benchmark

    # A clock the walks advance: 2 ms a slice; the first run is disturbed by 0.5 s in its timed
    # slices, the second by 3 s in its warm-up and by 1 s after its last slice (neither counts).
    clock, runs = [0.0], []
    monkeypatch.setattr(benchmark.time, "perf_counter", lambda: clock[0])

    def walk(n, lap):
        runs.append(n)
        for k in range(n):
            lap()
            clock[0] += 0.002 + {(1, 500): 0.5, (2, 50): 3.0}.get((len(runs), k), 0.0)
        clock[0] += 1.0 * (len(runs) == 2)
        return len(runs)

    seconds, result = benchmark.per_slice(walk, 1000, 100, repeats=2)
    assert seconds == pytest.approx(0.002) and result == 2 and runs == [1000, 1000]
    seconds, _ = benchmark.per_slice(walk, 1000, 100, repeats=1)  # a third run: not disturbed
    assert seconds == pytest.approx(0.002)
    runs.clear()
    seconds, _ = benchmark.per_slice(walk, 1000, 100, repeats=1)  # the first: disturbed
    assert seconds == pytest.approx(0.002 + 0.5 / 899)


def test_benchmark_rows_at_the_rule_cap():
    from freegait_lab import benchmark

    agents = {"partial_rules": {"mu": 400}}
    rows = benchmark.measure(
        slices=1100, warmup=1000, repeats=1, seed=0, body=(6, 3), agents=agents
    )
    names = [f"{agent}, {kind} features" for agent in ("partial_rules", "q_learning")
             for kind in ("paper", "margins")]  # fmt: skip
    acting = "learned strategy, acting on the paper features' partial rules"
    assert [r["name"] for r in rows] == [
        "ccn (hand-coded)",
        *names,
        acting,
        "ccn on the MuJoCo body",
    ]
    by = dict(zip(names, rows[1:-2], strict=True))
    body = MujocoHardwareParams()
    # a slice and its landing
    assert rows[-2]["rules"] == 400 and rows[-1]["simulated"] > body.slice_duration + 0.1
    # times are figures to print, not to test (a machine's speed varies): timed inside a run,
    # each is a positive time
    assert all(0 < r["seconds"] < math.inf for r in rows)
    for kind in ("paper", "margins"):
        partial, q = by[f"partial_rules, {kind} features"], by[f"q_learning, {kind} features"]
        assert partial["rules"] == 400  # mu, reached within the warm-up
        assert partial["bytes"] == 400 * 9 * 8  # nine 8-byte columns a rule
        assert q["rules"] is None and q["bytes"] % (18 * 8) == 0  # a row of 18 for each met
    met = {
        kind: by[f"q_learning, {kind} features"]["bytes"] // 144 for kind in ("paper", "margins")
    }
    assert 0 < met["paper"] < met["margins"] <= 1100  # finer situations: more of them met
    line = benchmark.table(rows, 0.1)[3]
    assert line.startswith("| partial_rules, paper features |") and line.endswith("| 400 | 28.1 |")


def test_diagnosis_breaks_down_what_the_run_did():
    from freegait_lab.diagnose import Watch, table

    params, slices = SCENARIOS["headings"], 400
    watch = Watch(slices)
    # JAIR's actions (descend off): some slices hold a lifted leg up
    trained = learn("partial_rules", params, 0, slices, watch=watch, mu=60, descend=False)
    cols = watch.columns
    assert np.array_equal(cols["advance"], trained.rewards)
    assert np.array_equal(cols["blocked"].astype(bool), trained.blocked)
    # held up: the executed up set and the legs lifted at the start of the slice overlap
    hexapod = Hexapod(params)
    state, _ = hexapod.reset(seed=0)
    held = []
    for mask in trained.actions:
        held.append(bool(mask & sum(1 << i for i in range(6) if state.lifted[i])))
        state, *_ = hexapod.step([bool(mask >> i & 1) for i in range(6)])
    assert np.array_equal(cols["held_up"].astype(bool), held) and 0 < np.mean(held) < 1
    descending = Watch(slices)  # every lifted leg descends: none
    learn("partial_rules", params, 0, slices, watch=descending, mu=60)
    assert not descending.columns["held_up"].any()
    assert 0 < cols["exploring"].mean() < 1  # the intervals do explore
    assert watch.created > 0 and watch.ages and min(watch.ages) >= 0
    assert set(np.unique(cols["empty_command"])) <= {0.0, 1.0}
    # epsilon-greedy with epsilon 0 never acts off its greedy values, with 1 mostly does
    for epsilon, low, high in ((0.0, 0.0, 0.0), (1.0, 0.2, 1.0)):
        watch = Watch(slices)
        learn("q_learning", params, 0, slices, watch=watch, epsilon=epsilon, initial_q=0.0)
        assert low <= watch.columns["exploring"].mean() <= high
        assert "order" not in watch.columns  # winners are the partial rules' alone
    rows = table({"q_learning": [{"advance": 0.02, "exploring": 0.5}, {"advance": 0.03}]})
    assert rows[2] == "| advance online [mm/slice] | 25.00 ± 5.00 |"
    assert rows[4] == "| slices exploring (action not greedy) | 50.0% ± 0.0 |"
    assert "| median age of eliminated rules [slices] |  |" in rows


def test_the_tripod_is_a_policy_of_the_12_features_and_departures_from_it_are_counted():
    from freegait_lab.diagnose import AgainstTripod, TablePolicy, feature_tripod

    # legs 1 and 6 in the air (a step out of phase): lift 2, 3, 6, but 6 is up: it comes down
    lifted_1_and_6 = 1 << 0 | 1 << 10
    assert ACTIONS[feature_tripod(lifted_1_and_6)] == 0b000110
    assert ACTIONS[feature_tripod(0)] == 0b011001  # every leg down: 1, 4, 5

    params = SCENARIOS["headings"]
    for seed in (0, 1):  # on flat ground it is the slice-parity tripod, slice for slice
        feature, parity = run(TablePolicy(), params, seed, 300), run("tripod", params, seed, 300)
        assert np.array_equal(feature.up, parity.up)
        assert np.array_equal(feature.advance, parity.advance)

    class LiftsFourAndFive:  # a "learner" whose greedy action is always legs 4 and 5 up
        action = int(np.flatnonzero(ACTIONS == 0b011000)[0])
        params = PartialRuleParams()  # its features: the paper's

        def greedy(self, situation):
            return self.action

        def values(self, situation):
            return np.where(np.arange(len(ACTIONS)) == self.action, 0.03, 0.01)

    robot = Hexapod(params)
    against = AgainstTripod(LiftsFourAndFive(), robot)
    walked = run(against, params, 0, 50, hexapod=robot)
    # slice 0, every leg down: the tripod lifts 1, 4, 5, of which 4, 5 are a part; from then
    # on 4 and 5 are in the air, the tripod lifts 2, 3, 6, and 4, 5 are no part of it
    assert against.partial == [True] + [False] * 49
    assert against.preferred_by == pytest.approx([0.02] * 50)
    # each departure was tried on forks of the robot, which left the robot as it was
    assert np.array_equal(walked.advance, run(Greedy(LiftsFourAndFive()), params, 0, 50).advance)
    assert len(against.cost) == 50 and np.mean(against.cost) > 0


def test_the_departures_most_common_situation_is_counted_in_the_learning_run():
    from freegait_lab.diagnose import (
        AgainstTripod,
        Watch,
        feature_tripod,
        most_common_departure,
    )

    tripod = feature_tripod(0)  # every leg down: legs 1, 4, 5 up
    other = int(np.flatnonzero(ACTIONS == 0b010001)[0])  # legs 1 and 5 up: 4 stays down
    watch = Watch(5)  # the learning run: situation 0 four times, the tripod's action thrice
    for k, (s, a) in enumerate([(0, tripod), (0, other), (0, tripod), (7, other), (0, tripod)]):
        watch._set("situation", k, s)
        watch._set("action", k, a)
    greedy = AgainstTripod(None, Hexapod(SCENARIOS["headings"]))
    greedy.departed = [(0, other), (5, other), (0, other)]
    # the first rules: the empty rule, then one rule per leg for its command "up" or "down":
    # of the departure's 12 (the empty rule, its six rules, the empty rule five times more)
    # all are the tripod action's but "leg 4 down"
    learner = PartialRuleLearner()
    out = most_common_departure(greedy, watch, learner)
    assert out == pytest.approx(
        {"top_share": 2 / 3, "top_met": 0.8, "top_tried": 1, "top_tripod": 3, "top_shared": 11 / 12}
    )
    greedy.departed = []
    assert most_common_departure(greedy, watch, learner) == {}


def test_the_baselines_environment_is_the_sim_and_its_reward():
    from gymnasium.utils.env_checker import check_env

    from freegait_lab.baselines import GaitEnv
    from freegait_msgs.robot import STABLE_UP_MASKS

    for kind, masked in (("features", False), ("full", True)):
        env = GaitEnv(kind, seed=3, masked=masked)
        check_env(env, skip_render_check=True)
        obs, _ = env.reset()
        assert obs.shape == ((12,) if kind == "features" else (24,))
    # the same slices as the sim, the advance in centimetres; the mask allows the 18 stable sets
    env = GaitEnv("features", seed=3)
    env.reset()
    sim = Hexapod(SCENARIOS["headings"])
    sim.reset(seed=3)
    for k in range(50):
        _, reward, terminated, truncated, _ = env.step(k % 18)
        _, advance, *_ = sim.step([bool(ACTIONS[k % 18] >> i & 1) for i in range(6)])
        assert reward == pytest.approx(advance * 100) and not (terminated or truncated)
    masks = GaitEnv("full", seed=0, masked=True).action_masks()
    assert masks.sum() == 18 and set(np.flatnonzero(masks)) == set(STABLE_UP_MASKS)


def test_a_teacher_acts_while_the_learner_learns_then_the_learner_acts_greedily():
    from freegait_lab.diagnose import Acting

    params, acting = SCENARIOS["headings"], Acting(greedy_from=200, tripod_until=200)
    taught = learn("partial_rules", params, 0, 300, behaviour=acting, mu=60)
    # the first 200 slices are the tripod's, slice for slice (on flat ground the parity tripod)
    assert np.array_equal(taught.rewards[:200], run("tripod", params, 0, 200).advance)
    wait = taught.learner.params.n_step - 1  # the last slices wait for their n-step targets
    assert taught.learner.rules.updates[0] == 300 - wait  # it learned from every slice
    assert acting(250, taught.learner, 0, None) == taught.learner.greedy(0)  # no rng drawn


def test_the_harness_walks_and_learns_on_the_mujoco_body(capsys):
    from freegait_lab.experiment import make_robot
    from freegait_lab.physics import main as physics_main

    params = SCENARIOS["headings"]
    body = run("tripod", params, 2, 12, hexapod=make_robot("mujoco", params))
    plan = run("tripod", params, 2, 12)
    # the same commands on both; the body's advance is measured, near the kinematic model's
    assert np.array_equal(body.up, plan.up)
    assert not np.array_equal(body.advance, plan.advance)
    assert abs(body.advance.mean() / plan.advance.mean() - 1) < 0.15
    # the body's safety figures, slice by slice, in the trace; none on the kinematic model
    margins = [s["slice_min_margin_m"] for s in body.status]
    assert len(margins) == 12 and 0 < min(margins) < 0.1 and body.status[-1]["falls"] == 0
    assert all(s["slice_max_tilt_rad"] < 0.2 for s in body.status) and plan.status == [{}] * 12
    trained = learn("partial_rules", params, 2, 30, robot="mujoco", mu=100)
    assert len(trained.rewards) == 30 and np.all(trained.rewards >= 0)
    wait = trained.learner.params.n_step - 1  # the last slices wait for their n-step targets
    assert trained.learner.rules.updates[0] == 30 - wait  # it learned every slice on the body
    with pytest.raises(ValueError, match="robot must be one of"):
        make_robot("wooden", params)
    duration, advance = MujocoHardwareParams.slice_duration, {}
    for rolling in ([], ["--no-rolling"]):
        assert physics_main(["--seeds", "1", "--slices", "6", "--strategies", "tripod",
                             "--scenarios", "headings", "--jobs", "1", *rolling]) == 0  # fmt: skip
        out = capsys.readouterr().out
        row = f"| {duration:g} | headings | tripod"
        cells = next(line for line in out.splitlines() if line.startswith(row))
        cells = [c.strip() for c in cells.strip("|").split("|")]
        per_slice, per_second = float(cells[3].split()[0]), float(cells[4])
        assert per_slice > 20 and cells[8] == "0" and cells[9] == "0 of 1"
        # a slice is its motion, its landing (0.1 s) and the wait for load (at most 0.15 s)
        assert per_slice / (duration + 0.25) < per_second < per_slice / duration
        assert "the kinematic model" in out.splitlines()[-1]
        assert ("rolling off" in out.splitlines()[0]) == bool(rolling)
        advance[bool(rolling)] = per_slice
    assert advance[True] > advance[False]  # the feet's roll carries the body further


def test_the_body_is_drawn_from_its_poses(tmp_path):
    from PIL import Image

    from freegait_lab.body_picture import main as picture_main
    from freegait_lab.body_picture import record

    frames = record("tripod", "headings", 0, 1)
    # one frame per 10 ms control step of the slice: the landing (none: the first slice's legs
    # stand) and the motion (0.4 s), with the wait for load (at most 0.15 s)
    body = MujocoHardwareParams()
    steps = round(body.slice_duration / body.control_period)
    assert steps <= len(frames) <= steps + 30
    assert all(f.legs.shape == (6, 3, 2) and f.outline.shape == (5, 2) for f in frames)
    # mid-slice, the tripod {1, 4, 5} is in the air: the body stands on 2, 3, 6, its centre of
    # mass inside their triangle
    middle = frames[len(frames) // 2]
    assert middle.contact.tolist() == [False, True, True, False, False, True]
    assert middle.margin > 0.01
    # the frames follow the body: its centre of mass moved in the slice
    assert np.linalg.norm(frames[-1].com - frames[0].com) > 0.002
    png, gif = tmp_path / "body.png", tmp_path / "body.gif"
    assert picture_main(["--slices", "1", "--out", str(png), "--gif", str(gif)]) == 0
    assert Image.open(png).size[0] > 500
    assert Image.open(gif).n_frames == -(-len(frames) // 5)  # every fifth control step


def test_a_fleet_takes_its_robots_slices_in_turn_each_robot_its_own_walk():
    # With the tripod of the features acting, each robot walks as it would alone: slice 2i of a
    # fleet of two is slice i of robot 0 (seed 4), slice 2i + 1 slice i of robot 1 (seed 5).
    from freegait_lab.diagnose import feature_tripod

    def tripod(k, learner, situation, rng):
        return feature_tripod(situation)

    headings = SCENARIOS["headings"]
    fleet = learn("partial_rules", headings, 4, 200, behaviour=tripod, robots=2, n_step=3)
    alone = [learn("partial_rules", headings, s, 100, behaviour=tripod).rewards for s in (4, 5)]
    assert np.array_equal(fleet.rewards[0::2], alone[0])
    assert np.array_equal(fleet.rewards[1::2], alone[1])
    assert alone[0].mean() > 0.03 and not np.array_equal(alone[0], alone[1])
    # each robot's slices are a stream of their own: with 3-step targets every slice but each
    # robot's last two is learned once (the empty rule is updated by every slice learned)
    assert fleet.learner.rules.updates[0] == 200 - 2 * 2


def test_gaits_acting_on_held_rules_act_on_the_rules_of_the_last_multiple():
    from freegait_lab.fleet_learning import HeldRules, table

    held = HeldRules(every=5)
    seen = []

    def watching(k, learner, situation, rng):
        action = held(k, learner, situation, rng)
        seen.append(int(held.rules.updates[0]))  # slices its rules had learned
        return action

    learner = learn("partial_rules", SCENARIOS["headings"], 0, 12, behaviour=watching).learner
    wait = learner.params.n_step - 1  # slice k's rules have learned the slices before k - wait
    assert seen == [0] * 5 + [5 - wait] * 5 + [10 - wait] * 2
    lines = table({(4, 8): [(1200, 0.031), (None, 0.029), (900, 0.030)]}, 0.025)
    assert lines[2] == "| 4 | 8 | 1200 | 1200, never, 900 | 30.00 |"


def test_the_policy_search_walks_the_tripod_changed_in_one_situation_and_keeps_clear_gains():
    from freegait_lab.diagnose import TablePolicy, feature_tripod
    from freegait_lab.policy_search import best_change, words
    from freegait_learner.partial_rules import situation

    params = SCENARIOS["headings"]
    unchanged = TablePolicy()
    walked, tripod = run(unchanged, params, 0, 300), run("tripod", params, 0, 300)
    assert np.array_equal(walked.up, tripod.up)
    assert np.array_equal(walked.advance, tripod.advance)
    assert sum(unchanged.visits.values()) == 300
    # legs 1, 4, 5 up, each nearer its rear border than its clockwise neighbour (2, 6, 3)
    legs_145 = 0b001111000011
    assert words(legs_145) == "up 1,4,5; nearer: 1<2 4<6 5<3"
    stand = int(np.flatnonzero(ACTIONS == 0)[0])
    policy = TablePolicy({legs_145: stand})
    rng = np.random.default_rng(0)
    for _ in range(3000):
        lifted, margin = rng.random(6) < 0.5, rng.uniform(0.0, 0.05, 6)
        s = situation("paper", lifted, margin)
        up = policy.decide(0, lifted, margin).up
        assert up == [bool(ACTIONS[stand if s == legs_145 else feature_tripod(s)] >> leg & 1)
                      for leg in range(6)]  # fmt: skip
    assert policy.visits[legs_145] > 0
    # a change is kept when its mean gain exceeds twice its standard error
    clear, noisy = [0.3, 0.4, 0.5, 0.4], [1.0, -0.8, 0.9, -0.7]
    assert best_change(np.array([noisy, clear])) == 1
    assert best_change(np.array([noisy, [-0.1, 0.0, 0.1, -0.2]])) is None


def test_the_policy_search_forks_the_robot_where_a_change_acts_and_follows_it():
    from freegait_lab.diagnose import feature_tripod
    from freegait_lab.policy_search import FORK_SLICES, Forks
    from freegait_sim.hexapod import Hexapod

    params, legs_145 = SCENARIOS["headings"], 0b001111000011
    stand = int(np.flatnonzero(ACTIONS == 0)[0])
    for action in (feature_tripod(legs_145), stand):
        robot = Hexapod(params)
        forks = Forks({}, legs_145, action, robot)
        walked = run(forks, params, 100, 1500, hexapod=robot)
        # the forks leave the robot's own walk as the tripod's
        assert np.array_equal(walked.advance, run("tripod", params, 100, 1500).advance)
        differences = np.array(forks.differences)
        assert differences.shape == (forks.visits[legs_145], FORK_SLICES)
        if action == stand:  # standing a slice instead of stepping 2, 3, 6 changes what follows
            assert np.abs(differences).sum(axis=1).min() > 0.0
        else:  # the same action in both forks: the same walk
            assert np.all(differences == 0.0)
    assert len(differences) > 10


def test_the_geometric_criterion_is_the_papers_rule_at_the_nominal_posture_and_not_beside_it():
    from freegait_lab.stability_rules import PAPER, compare, margins_of
    from freegait_msgs.workspace import support_margin

    nominal = SCENARIOS["headings"].nominal_points()  # x 0.1, 0, -0.1; y +-0.08
    # a tripod's triangle, by hand: 0.1 * 0.08 / |(0.1, 0.16)| from the body centre
    assert support_margin(nominal[[1, 2, 5]]) == pytest.approx(0.008 / math.hypot(0.1, 0.16))
    assert support_margin(nominal[[0, 1]]) == -math.inf  # two feet: no polygon
    assert support_margin(nominal[[0, 1, 2]], com=(0.2, 0.0)) < 0  # outside
    # at the nominal posture a margin of 1 cm allows exactly the paper's 18 sets: two neighbours
    # up leave the body centre on an edge of the others' polygon
    assert np.array_equal(margins_of(nominal) >= 0.01, PAPER)
    # every foot 3 cm ahead: the front pair may lift (3 cm inside the middle and rear feet), the
    # rear pair may not, nor the tripods at 5 cm
    ahead = margins_of(nominal + [0.03, 0.0])
    assert ahead[0b000011] == pytest.approx(0.03) and ahead[0b110000] < 0
    margins = np.array([margins_of(nominal), ahead])
    c = compare(margins, np.array([0b001001, 0b010011]), margin=0.01)  # {1,4}; {1,2,5}
    assert c["geometric only"] == pytest.approx(9 / 2) and c["paper only"] == 0.0
    assert compare(margins[:1], np.array([0b001001]), margin=0.01)["geometric"] == 18
    frequent = dict(c["most frequent"])
    assert set(frequent) <= {"{1,2}", "{1,3}", "{2,4}", "{1,3,4}", "{2,3,4}", "{1,2,5}", "{2,4,5}",
                             "{1,2,6}", "{1,3,6}"} and set(frequent.values()) == {0.5}  # fmt: skip
    assert ahead[0b010011] == pytest.approx(0.017, abs=1e-3)
    assert c["commanded short"] == 0.0  # {1,4} at nominal, {1,2,5} 1.7 cm inside
    # a tripod at the nominal posture keeps 42.4 mm: short of 5 cm, not of 4 cm
    tripod = compare(margins[:1], np.array([0b011001]), margin=0.05)  # {1,4,5}
    assert tripod["commanded short"] == 1.0 and tripod["paper only"] > 0
    assert compare(margins[:1], np.array([0b011001]), margin=0.04)["commanded short"] == 0.0
