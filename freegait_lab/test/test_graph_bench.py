"""graph_bench's figures from given runs: the graphs' table, the fleet's rule age and table (no ROS
graph needed)."""

from freegait_lab.graph_bench import fleet_table, rule_age, table


def test_rule_age_counts_the_slices_the_newest_rules_had_not_learned():
    # two robots; the log missed robot 1's slice 0 (a recorder that matched late)
    log = [(0.0, 0, 0.02, False, 0), (1.0, 1, 0.02, False, 1), (2.0, 0, 0.02, False, 1),
           (3.0, 0, 0.02, False, 2), (4.0, 1, 0.02, False, 2)]  # fmt: skip
    rules = [(1.5, 1), (2.5, 3)]  # increments: 1 slice taken by 1.5 s, 3 by 2.5 s
    # slices executed before each: 0, 1, 3 (robot 1 ran its 0 and 1), 4, 5; taken: 0, 0, 1, 3, 3
    assert rule_age(log, rules).tolist() == [0, 1, 2, 1, 2]


def test_fleet_table_gives_each_robot_counts_medians():
    def run(seconds, slices):
        ages = {"rule_age_median": 2.0, "rule_age_p95": 5.0, "slices_lost": 0, "slices_held": 1}
        return {"slices_per_s": 10.0, "curve": {}, "slices_to_level": slices,
                "seconds_to_level": seconds, **ages}  # fmt: skip

    summaries = {1: [run(30.0, 300), run(40.0, 400), run(None, None)],
                 2: [run(10.0, 200), run(20.0, 400), run(12.0, 240)]}  # fmt: skip
    _, _, one, two = fleet_table(summaries, 0.025)
    # one robot: the run that never reached the level counts as the slowest, the median is 40 s
    assert one.split(" | ")[2:4] == ["2 / 5", "1 / 0, 1 / 0, 1 / 0"]  # age; held / lost
    assert one.split(" | ")[4:] == ["400", "40", "1.00", "30, 40, never |"]
    assert two.split(" | ")[4:] == ["240", "12", "3.33", "10, 20, 12 |"]


def test_graph_bench_table_gives_the_median_of_each_runs_ratio_to_its_own_ping_pong():
    def run(pingpong, graph):
        cpu = {"sim_node": 100, "gait_node": 300}
        return {"ping-pong": {"per_s": pingpong, "cpu_us_per_slice": {"ping": 10}},
                "graph": {"per_s": graph, "cpu_us_per_slice": cpu,
                          "rule_bytes_per_slice": 90}}  # fmt: skip

    # the machine slowed in the third run and halved its ping-pong: the median of the runs'
    # ratios is 0.3, where the ratio of the median rates would be 200 / 1000
    _, _, pingpong, graph = table([run(1000.0, 300.0), run(1000.0, 100.0), run(500.0, 200.0)])
    assert graph.split(" | ")[1:] == ["200", "0.300 (0.300, 0.100, 0.400)",
                                      "sim_node 100, gait_node 300", "90 |"]  # fmt: skip
    assert pingpong.endswith(" |  |")  # no rules on the ping-pong
