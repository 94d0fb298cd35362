"""The recorder writes a real rosbag2 bag of the graph over DDS, read back with rosbags."""

from __future__ import annotations

import math

import pytest
from conftest import Driver
from rclpy.parameter import Parameter
from rosbags.rosbag2 import Reader, StoragePlugin, Writer

from freegait_gait.node import GaitNode
from freegait_gait.record import TOPICS, Recorder, summarize
from freegait_lab import bag_plot
from freegait_sim.node import SimNode


def test_recorded_bag_holds_every_slice_and_reads_back(graph, tmp_path):
    bag = tmp_path / "run"
    writer = Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP)
    writer.open()
    try:
        recorder = graph.add(Recorder, writer=writer, topics=list(TOPICS), slices=40)
        watch = graph.add(Driver)
        graph.add(SimNode, parameter_overrides=[Parameter("heading_mean_slices", value=5.0)])
        graph.add(GaitNode)
        graph.spin_until(lambda: recorder.done and watch.executed(39), 30)
    finally:
        writer.close()
    s = summarize(bag)
    assert s["slices"] == list(range(40))
    assert s["advance"] == pytest.approx(sum(watch.rewards[k].advance for k in range(40)))
    assert s["counts"]["/freegait/step_command"] >= 40 and s["counts"]["/freegait/terrain"] == 1
    x, y = s["odom"]
    assert math.hypot(x, y) > 0.5  # the robot walked
    with Reader(bag) as reader:  # a rosbag2 bag: metadata, MCAP storage, the types' definitions
        types = {c.topic: c.msgtype for c in reader.connections}
    assert types["/freegait/leg_states"] == "freegait_msgs/msg/LegStates"
    assert types["/freegait/experience"] == "freegait_msgs/msg/Experience"
    assert s["counts"]["/freegait/experience"] >= 39  # every slice's (the last may follow the stop)
    assert types["/tf"] == "tf2_msgs/msg/TFMessage"
    assert (bag / "metadata.yaml").exists() and list(bag.glob("*.mcap"))
    # what bag_plot draws is what the graph did
    assert s["blocked"] == [k for k in range(40) if watch.rewards[k].blocked]
    assert {k: s["ccn"][k] for k in range(40)} == {k: watch.gait[k].ccn for k in range(40)}
    png = tmp_path / "run.png"
    assert bag_plot.main([str(bag), "--out", str(png), "--window", "10"]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    curves = bag_plot.series(s, 10)
    advance = [watch.rewards[k].advance * 1000 for k in range(40)]
    assert curves["mean"][0] == pytest.approx(sum(advance[:10]) / 10)
    assert curves["mean"].size == 31 and curves["ccn"].size >= 40
