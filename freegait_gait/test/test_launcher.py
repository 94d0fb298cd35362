"""launch_graph builds the same command lines `ros2 run` would, from config/graph.yaml."""

from pathlib import Path

from ament_index_python.packages import get_package_prefix, get_package_share_directory

from freegait_gait.launcher import commands


def test_commands_of_the_installed_graph(tmp_path):
    share = Path(get_package_share_directory("freegait_gait"))
    extra = str(tmp_path / "extra.yaml")
    cmds = commands(share / "config" / "graph.yaml", [extra])
    sim_prefix, gait_prefix = (
        get_package_prefix("freegait_sim"),
        get_package_prefix("freegait_gait"),
    )
    sim_share = get_package_share_directory("freegait_sim")
    assert cmds == [
        [f"{sim_prefix}/lib/freegait_sim/sim_node", "--ros-args",
         "--params-file", f"{sim_share}/config/sim.yaml", "--params-file", extra],
        [f"{gait_prefix}/lib/freegait_gait/gait_node", "--ros-args",
         "--params-file", f"{share}/config/gait.yaml", "--params-file", extra],
    ]  # fmt: skip
    assert all(Path(c[0]).is_file() and Path(c[3]).is_file() for c in cmds)
