"""Graph tests across processes: the installed executables, started as `ros2 run` would start
them, on a DDS domain of their own; a test node talks to them; they stop cleanly."""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest
from conftest import CONFIG, TOP, Driver, processes_with, start, start_graph
from rclpy.parameter import Parameter

from freegait_gait.record import summarize
from freegait_lab.experiment import SCENARIOS, run
from freegait_msgs.contract import RULES, RULES_QOS
from freegait_msgs.msg import RuleSet as RuleSetMsg
from freegait_sim.probe import TripodProbe

PARAMS = str(TOP / "freegait_sim" / "config" / "sim.yaml")


def stop(proc: subprocess.Popen, sig=signal.SIGINT) -> tuple[int, str]:
    proc.send_signal(sig)
    out, _ = proc.communicate(timeout=15)
    return proc.returncode, out


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_installed_sim_node_walks_for_a_test_node_and_stops_cleanly(graph, sig):
    sim = start(
        "freegait_sim", "sim_node", "--ros-args", "--params-file", PARAMS, domain=graph.domain
    )
    try:
        probe = graph.add(TripodProbe, parameter_overrides=[Parameter("slices", value=8)])
        graph.spin_until(lambda: probe.done, timeout=30)
    finally:
        code, out = stop(sim, sig)
    assert [r.advance for r in probe.rewards] == pytest.approx(
        [0.0275920] + [0.0531747] * 7, abs=1e-7
    )  # docs/model.md: the tripod by hand
    assert code == 0, out
    assert "up: lockstep mode" in out


def test_readme_measurement_sim_and_probe_as_two_processes(domain_id):
    """docs/model.md's measurement of the tripod advance: two processes, over topics."""
    sim = start("freegait_sim", "sim_node", "--ros-args", "--params-file", PARAMS, domain=domain_id)
    try:
        probe = start(
            "freegait_sim", "tripod_probe", "--ros-args", "-p", "slices:=40", domain=domain_id
        )
        out, _ = probe.communicate(timeout=60)
    finally:
        stop(sim)
    assert probe.returncode == 0, out
    mean = float(re.search(r"mean advance, slices 1\.\.\s+([0-9.]+)", out).group(1))
    assert mean == pytest.approx(0.053175, abs=1e-6)
    total = float(re.search(r"sum of rewards\s+([0-9.]+)", out).group(1))
    odom = float(re.search(r"odometry distance\s+([0-9.]+)", out).group(1))
    assert total == pytest.approx(0.027592 + 39 * 0.0531747, abs=1e-6)
    assert odom == pytest.approx(total)


def test_unreadable_terrain_stops_the_node_at_start(domain_id, tmp_path):
    missing = tmp_path / "no_such_map.yaml"
    sim = start(
        "freegait_sim", "sim_node", "--ros-args", "-p", f"terrain:={missing}", domain=domain_id
    )
    out, _ = sim.communicate(timeout=30)
    assert sim.returncode == 1
    assert "cannot start" in out and "cannot read terrain map" in out and str(missing) in out


def test_bad_parameter_stops_the_node_at_start(domain_id):
    sim = start("freegait_sim", "sim_node", "--ros-args", "-p", "mode:=sometimes", domain=domain_id)
    out, _ = sim.communicate(timeout=30)
    assert sim.returncode == 1 and "mode must be lockstep or realtime" in out


def _nodes_of(launcher: subprocess.Popen, params: str) -> list[int]:
    """Node processes started with parameter file ``params`` (the launcher's command line holds it
    too: left out)."""
    return processes_with(f"--params-file {params}", exclude=launcher.pid)


@pytest.fixture
def teleop_params(tmp_path):
    """The installed teleop layer, copied to a path unique to this test (to find its processes)."""
    path = tmp_path / "teleop.yaml"
    shutil.copy(CONFIG / "teleop.yaml", path)
    return str(path)


def test_launched_graph_walks_from_a_teleop_command_and_stops_without_orphans(graph, teleop_params):
    launcher = start(
        "freegait_gait", "launch_graph", "--params", teleop_params, "--grace", "5",
        domain=graph.domain,
    )  # fmt: skip
    try:
        watch = graph.add(Driver)
        graph.spin_until(lambda: len(watch.rewards) >= 3, timeout=30)
        assert len(_nodes_of(launcher, teleop_params)) == 2  # sim and gait, separate processes
        heading = start("freegait_gait", "heading", "--deg", "90", domain=graph.domain)
        out, _ = heading.communicate(timeout=30)
        assert heading.returncode == 0, out
        graph.spin_until(
            lambda: any(s.heading == pytest.approx(math.pi / 2) for s in watch.states.values()),
            timeout=10,
        )
        first = min(k for k, s in watch.states.items() if s.heading == pytest.approx(math.pi / 2))
        graph.spin_until(lambda: watch.executed(first + 5), timeout=10)  # realtime: 0.1 s/slice
        start_y = watch.odom_at(watch.rewards[first - 1]).pose.pose.position.y
        end_y = watch.odom_at(watch.rewards[first + 5]).pose.pose.position.y
        assert end_y - start_y == pytest.approx(
            sum(watch.rewards[k].advance for k in range(first, first + 6))
        )
        assert end_y > start_y
    finally:
        code, out = stop(launcher)
    assert code == 0, out
    assert _nodes_of(launcher, teleop_params) == []  # stopped with it, not orphaned


def test_killed_launcher_leaves_no_orphans(domain_id, teleop_params):
    launcher = start("freegait_gait", "launch_graph", "--params", teleop_params, domain=domain_id)
    try:
        deadline = time.monotonic() + 30
        while len(_nodes_of(launcher, teleop_params)) < 2 and time.monotonic() < deadline:
            time.sleep(0.1)
        assert len(_nodes_of(launcher, teleop_params)) == 2
        launcher.kill()  # SIGKILL: the launcher cannot forward anything
        launcher.wait(timeout=10)
        deadline = time.monotonic() + 15
        while _nodes_of(launcher, teleop_params) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert _nodes_of(launcher, teleop_params) == []
    finally:  # whatever failed, leave nothing running for the next tests
        launcher.kill()
        for pid in _nodes_of(launcher, teleop_params):
            os.kill(pid, signal.SIGKILL)


def test_learning_graph_as_processes_keeps_stepping_with_frequent_snapshots(graph, tmp_path):
    # Across processes a snapshot (its own topic) can arrive after the increments that followed
    # it; the gait must not go back to it, or in lockstep it would wait for ever.
    layer = tmp_path / "snapshots.yaml"
    layer.write_text("freegait_learner:\n  ros__parameters:\n    snapshot_every: 1\n")
    launcher = start_graph(CONFIG / "graph_learning.yaml", layer, domain=graph.domain)
    try:
        watch = graph.add(Driver)
        graph.spin_until(lambda: len(watch.rewards) >= 400, timeout=60)
        seen = sorted(watch.rewards)  # from whenever this node joined: no slice missing since
        assert seen == list(range(seen[0], seen[0] + len(seen)))
    finally:
        code, out = stop(launcher)
    assert code == 0, out
    assert "does not continue" not in out


def test_the_learning_graph_as_launched_walks_above_ccn_once_it_consolidates(graph, tmp_path):
    # The learning graph as a user launches it: graph_learning.yaml with the paper's scenario
    # (experiment.yaml), the learner on learner.yaml's defaults, the README's headline
    # configuration, in lockstep, at a short budget: consolidating after 1500 slices, not the
    # README's 5000 of 20000. Over slices 2000-2999 it walks at least as far as ccn on the same
    # robot (seed 0, the graph's, in-process; the headings do not depend on the gait). The paper
    # preset walks 32.1 mm/slice there, ccn 37.6, the defaults 40.8.
    layer = tmp_path / "short.yaml"
    layer.write_text("freegait_learner:\n  ros__parameters:\n    consolidate: 1500\n")
    launcher = start_graph(
        CONFIG / "graph_learning.yaml", CONFIG / "experiment.yaml", layer, domain=graph.domain
    )
    try:
        watch = graph.add(Driver)
        rules: list[RuleSetMsg] = []
        watch.create_subscription(RuleSetMsg, RULES, rules.append, RULES_QOS)
        graph.spin_until(lambda: 2999 in watch.rewards, 60, progress=lambda: len(watch.rewards))
    finally:
        code, out = stop(launcher)
    assert code == 0, out
    assert rules and all(m.support == 0.1 and m.consolidate == 1500 for m in rules[-10:])
    learned = np.mean([watch.rewards[k].advance for k in range(2000, 3000)])
    ccn = run("ccn", SCENARIOS["headings"], 0, 3000).advance[2000:].mean()
    assert learned >= ccn, (learned, ccn)


def test_recorder_process_keeps_every_slice_of_the_learning_graph(domain_id, tmp_path):
    # main.sh's recording: the graph and the recorder as processes. The recorder falls behind
    # now and then; it must still keep every slice: its reward (a history of 100, so a late
    # recorder gets rewards of slices before its first leg states) and its experience (1000),
    # which holds its leg states. The leg states topic keeps only the latest: a recorder behind
    # on a loaded machine may miss some there (MAY_MISS), never a slice.
    launcher = start_graph(
        CONFIG / "graph_learning.yaml", CONFIG / "experiment.yaml", domain=domain_id
    )
    bag = tmp_path / "bag"
    try:
        record = start(
            "freegait_gait", "record", "--output", str(bag), "--slices", "500", domain=domain_id
        )
        try:
            out, _ = record.communicate(timeout=60)
        finally:
            record.kill()  # no-op once it has exited; never left running
    finally:
        code, graph_out = stop(launcher)
    assert record.returncode == 0, out
    assert code == 0, graph_out
    s = summarize(bag)
    first, last = s["slices"][0], s["slices"][-1]
    assert s["slices"] == list(range(first, first + 500))
    # every slice's experience: the last one's comes after the reward that ended the recording
    assert set(range(first, last)) <= set(s["experience"])
    assert s["states"] and s["states"][0] - first <= 100  # at most the reward history's 100


def test_learning_graph_as_processes_walks_in_realtime(graph, tmp_path):
    # Realtime: the sim runs slices at its rate, answered or not. A slice nobody answered in time
    # (the gait waits for the rules learned from the slice before) is held; the learner must pass
    # it, or the gait would wait for its rules for ever.
    layer = tmp_path / "realtime.yaml"
    layer.write_text(
        "freegait_sim:\n  ros__parameters:\n    mode: realtime\n    slice_period: 0.05\n"
    )
    launcher = start_graph(CONFIG / "graph_learning.yaml", layer, domain=graph.domain)
    try:
        watch = graph.add(Driver)
        graph.spin_until(lambda: len(watch.rewards) >= 100, timeout=30)
        last = sorted(watch.rewards)[-60:]
        held = sum(watch.rewards[k].held for k in last)
        assert held < 20, f"{held} of the last 60 slices held"
        assert sum(watch.rewards[k].advance for k in last) > 0.1  # it walks: > 1.7 mm/slice
    finally:
        code, out = stop(launcher)
    assert code == 0, out


def test_bridge_walks_the_body_through_ros2_control_as_it_walks_in_process(domain_id):
    # docs/hardware.md, "Through the bridge, measured": the stand-in and the driver as
    # processes over DDS, against the same seed on the body in-process
    bridge = start("freegait_lab", "bridge", "--strategies", "tripod", "--seeds", "1",
                   "--slices", "5", "--realtime-factor", "3", "--domain", str(domain_id),
                   domain=domain_id)  # fmt: skip
    text, _ = bridge.communicate(timeout=240)
    assert bridge.returncode == 0, text
    cells = next(line for line in text.splitlines() if line.startswith("| tripod |"))
    cells = [c.strip() for c in cells.strip("|").split("|")]
    true, inside = float(cells[2].split()[0]), float(cells[3].split()[0])
    assert true > 10 and abs(true / inside - 1) < 0.05, text  # it walked, as in-process
    assert cells[5:7] == ["0, 0", "0 of 1, 0 of 1"], text  # no fall, no stop either way


def test_graph_bench_measures_the_round_trip_and_the_graphs_against_it(tmp_path, domain_id):
    out = tmp_path / "bench.json"
    bench = start("freegait_lab", "graph_bench", "--seconds", "1", "--warmup", "0.5",
                  "--domain", str(domain_id), "--out", str(out), domain=domain_id)  # fmt: skip
    text, _ = bench.communicate(timeout=240)
    assert bench.returncode == 0, text
    (results,) = json.loads(out.read_text())  # one run
    pingpong = results["ping-pong"]["per_s"]
    # every rate measured, each graph's as a ratio to the ping-pong of the same run (which is
    # the faster depends on the machine's load while each one ran: no test assumes a speed)
    for name, r in results.items():
        assert r["per_s"] > 0, results
        ratio = f"{r['per_s'] / pingpong:.3f}"
        assert f"| {name} | {r['per_s']:.0f} | {ratio} ({ratio}) |" in text, text
    # each process's CPU per slice, by process: the two sides of the trip, each node of a graph
    cpu = [sorted(r["cpu_us_per_slice"]) for r in results.values()]
    learning = ["gait_node", "learner_node", "sim_node"]
    assert cpu == [["ping (graph_bench)", "pong"], ["gait_node", "sim_node"], learning,
                   learning], cpu  # fmt: skip
    assert all(us > 0 for r in results.values() for us in r["cpu_us_per_slice"].values())
    # the rules' bytes on DDS: none without a learner, an increment at least every slice with one
    # (its header alone is tens of bytes)
    traffic = [r.get("rule_bytes_per_slice") for r in results.values()]
    assert traffic[1] == 0 and traffic[2] > 20 and traffic[3] > 20, traffic


def test_graph_bench_fleet_counts_each_robots_slices(tmp_path, domain_id):
    out = tmp_path / "bench.json"
    bench = start("freegait_lab", "graph_bench", "--fleet", "2", "--learned", "1500", "--window",
                  "100", "--level", "0", "--period", "0.01", "--domain", str(domain_id),
                  "--out", str(out), domain=domain_id)  # fmt: skip
    text, _ = bench.communicate(timeout=240)
    assert bench.returncode == 0, text
    ((summary,),) = json.loads(out.with_name("fleet.json").read_text()).values()
    per_robot = summary["slices_per_robot"]
    assert sum(per_robot) == 1500 and min(per_robot) > 0, per_robot  # both robots walked
    assert summary["slices_to_level"] == 100  # level 0 holds at the first full window
    assert sorted(map(int, summary["curve"])) == [375, 750, 1125, 1500]
    # the gaits acted on rules that had not learned the newest slices: never fewer than none, and
    # at the 95th percentile no fewer than at the median
    assert 0 <= summary["rule_age_median"] <= summary["rule_age_p95"] < 1500, summary
    assert summary["slices_lost"] == 0  # the learner got every slice of both robots
    # realtime: each robot a slice every 10 ms, so at most 200 slices/s for the two (fewer on a
    # machine too loaded to keep the rate)
    assert 0 < summary["slices_per_s"] < 210, summary["slices_per_s"]
