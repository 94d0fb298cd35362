"""Graph tests across processes: the installed executables, started as `ros2 run` would start
them, on a DDS domain of their own; a test node talks to them; they stop cleanly."""

from __future__ import annotations

import re
import signal
import subprocess

import pytest
from conftest import TOP, start
from rclpy.parameter import Parameter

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
    assert [r.advance for r in probe.rewards] == pytest.approx([0.027] + [0.054] * 7)
    assert code == 0, out
    assert "up: lockstep mode" in out


def test_readme_measurement_sim_and_probe_as_two_processes(domain_id):
    """The README's measurement of the tripod advance: two processes, over topics."""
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
    assert mean == pytest.approx(0.054, abs=1e-6)
    total = float(re.search(r"sum of rewards\s+([0-9.]+)", out).group(1))
    odom = float(re.search(r"odometry distance\s+([0-9.]+)", out).group(1))
    assert total == pytest.approx(0.027 + 39 * 0.054, abs=1e-6) and odom == pytest.approx(total)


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
