"""ros2 launch freegait_gait freegait.launch.py [graph:=graph.yaml] [extra_params:=FILE] [robots:=N]

Starts the nodes listed in config/<graph> (graph.yaml: sim + gait; graph_learning.yaml: with the
learner), each with its parameter file and, when given, an extra parameter file layered on top
(e.g. config/teleop.yaml), supervised as the graph file says (respawn, respawn_delay; required:
its exit shuts the launch down), a fleet graph (graph_fleet.yaml) with one robot per namespace
robot1 .. robotN. The nodes come from freegait_gait.launcher.specs, which launch_graph starts
as command lines where ros2 launch is not installed: one expansion of the graph file, tested
there.
"""

from pathlib import Path

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction, Shutdown
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

from freegait_gait.launcher import specs


def _nodes(context):
    share = Path(get_package_share_directory("freegait_gait"))
    graph_file = share / "config" / LaunchConfiguration("graph").perform(context)
    extra = LaunchConfiguration("extra_params").perform(context)
    count = LaunchConfiguration("robots").perform(context)
    return [
        Node(
            package=spec.package,
            executable=spec.executable,
            namespace=spec.namespace,
            parameters=spec.parameters,
            remappings=spec.remappings,
            output="screen",
            respawn=spec.respawn,
            respawn_delay=spec.respawn_delay,
            on_exit=Shutdown() if spec.required else None,
        )
        for spec in specs(graph_file, [extra] if extra else [], int(count) if count else None)
    ]


def generate_launch_description():
    return LaunchDescription(
        [
            DeclareLaunchArgument(
                "graph", default_value="graph.yaml", description="graph file in config/"
            ),
            DeclareLaunchArgument(
                "extra_params", default_value="", description="parameter file layered on top"
            ),
            DeclareLaunchArgument(
                "robots", default_value="", description="robots of a fleet graph (default: its own)"
            ),
            OpaqueFunction(function=_nodes),
        ]
    )
