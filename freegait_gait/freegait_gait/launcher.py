"""launch_graph: start the freegait graph as separate processes, for machines without ros2 launch.

It reads the same ``config/graph.yaml`` as ``launch/freegait.launch.py``, starts every node's
installed executable with its parameter file (plus any ``--params`` files layered on top) on one
``ROS_DOMAIN_ID``, and supervises them as ros2 launch does with the graph file's per-node
``respawn`` / ``respawn_delay`` (a node that exits is started again after that many seconds) and
``required`` (its exit stops the graph, as launch's ``on_exit: Shutdown``). Any other node that
exits is left stopped and the others go on; when none is left, the launcher ends. On Ctrl-C or
SIGTERM it stops them one at a time, the last started first: the signal is forwarded as SIGINT, a
node still running after ``--grace`` seconds gets SIGTERM, then SIGKILL. Children also get
SIGTERM from the kernel if the launcher itself dies (PR_SET_PDEATHSIG), so no process is left
behind. Its exit code is that of a required node that exited, else the first non-zero exit code
of a node that failed while it stopped (0 when all stopped cleanly).
"""

from __future__ import annotations

import argparse
import ctypes
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import yaml
from ament_index_python.packages import get_package_prefix, get_package_share_directory

_PR_SET_PDEATHSIG = 1


@dataclass
class GraphNode:
    """One node of the graph file: its command line, as ``ros2 run`` would start it, and how it
    is supervised."""

    cmd: list[str]
    respawn: bool = False
    respawn_delay: float = 0.0
    required: bool = False


def robot_names(count: int) -> list[str]:
    """The namespaces of a fleet of ``count`` robots."""
    return [f"robot{i}" for i in range(1, count + 1)]


@dataclass(frozen=True)
class NodeSpec:
    """One node of a graph file as both launchers start it: ``nodes`` (launch_graph) as a
    command line, ``launch/freegait.launch.py`` as a ``launch_ros`` ``Node``."""

    package: str
    executable: str
    namespace: str
    parameters: list
    """Parameter files (paths), then parameters by name (dicts), in the order they apply."""
    remappings: list[tuple[str, str]]
    respawn: bool
    respawn_delay: float
    required: bool

    def command(self) -> list[str]:
        """The command line, as ``ros2 run`` would start the node."""
        prefix = Path(get_package_prefix(self.package))
        cmd = [str(prefix / "lib" / self.package / self.executable), "--ros-args"]
        for p in self.parameters:
            if isinstance(p, str):
                cmd += ["--params-file", p]
        for source, target in self.remappings:
            cmd += ["-r", f"{source}:={target}"]
        if self.namespace:
            cmd += ["-r", f"__ns:={self.namespace}"]
        for p in self.parameters:
            if isinstance(p, dict):
                for k, v in p.items():
                    cmd += ["-p", f"{k}:={v}"]
        return cmd


def specs(graph_file: Path, extra_params: list[str], robots: int | None = None) -> list[NodeSpec]:
    """The nodes of the graph file, each with its parameter file and ``extra_params``. A fleet
    graph (nodes marked ``per_robot``) starts those once per robot, in namespaces robot1 ..
    robotN (N: ``robots``, or the file's ``robots``) with ``seed`` i and the entry's ``remap``s,
    and tells a node marked ``fleet`` their namespaces (its ``robots`` parameter)."""
    graph = yaml.safe_load(graph_file.read_text())
    names = robot_names(graph.get("robots", 1) if robots is None else robots)
    out = []
    for entry in graph["nodes"]:
        pkg = entry["package"]
        params: list = [str(Path(get_package_share_directory(pkg)) / entry["parameters"])]
        params += extra_params
        if entry.get("fleet"):
            params.append({"robots": ",".join(names)})
        each = [("", params)]
        if entry.get("per_robot"):
            each = [(f"/{name}", [*params, {"seed": i}]) for i, name in enumerate(names, start=1)]
        out += [
            NodeSpec(
                package=pkg,
                executable=entry["executable"],
                namespace=namespace,
                parameters=node_params,
                remappings=list(entry.get("remap", {}).items()),
                respawn=bool(entry.get("respawn", False)),
                respawn_delay=float(entry.get("respawn_delay", 0.0)),
                required=bool(entry.get("required", False)),
            )
            for namespace, node_params in each
        ]
    return out


def nodes(graph_file: Path, extra_params: list[str], robots: int | None = None) -> list[GraphNode]:
    """The graph file's nodes (``specs``) as command lines, supervised as the file says."""
    return [
        GraphNode(
            cmd=s.command(), respawn=s.respawn, respawn_delay=s.respawn_delay, required=s.required
        )  # fmt: skip
        for s in specs(graph_file, extra_params, robots)
    ]


def child_setup() -> None:
    """A started node's set-up (``preexec_fn``): Ctrl-C's default action, and SIGTERM when the
    process that started it dies. A shell that is not interactive starts background jobs with
    SIGINT ignored; children would inherit that and could not be stopped with Ctrl-C."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)


def stop(procs: list[subprocess.Popen], grace: float) -> None:
    """Stop the children one at a time, the last started first (the robot last): SIGINT, then
    SIGTERM and SIGKILL if it outlives ``grace``. One at a time because Fast DDS (2.14) can
    deadlock deleting a participant while the participant of another node that is being deleted
    at the same moment is announcing its endpoints' removal: stopping every node at once hung
    now and then (a node stuck in DomainParticipant::set_listener, until SIGKILL)."""
    for p in reversed(procs):
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
            if p.poll() is not None:
                break
            p.send_signal(sig)
            deadline = time.monotonic() + grace
            while time.monotonic() < deadline and p.poll() is None:
                time.sleep(0.05)


class Supervised:
    """A node's process and, after it exited, when it is to be started again."""

    def __init__(self, node: GraphNode, env: dict[str, str]) -> None:
        self.node, self.env = node, env
        self.restart_at: float | None = None
        self.proc = self.start()

    def start(self) -> subprocess.Popen:
        return subprocess.Popen(self.node.cmd, env=self.env, preexec_fn=child_setup)

    def check(self, now: float) -> int | None:
        """Start it again when its delay is over; return its exit code when it has just exited
        (None otherwise)."""
        if self.restart_at is not None:
            if now >= self.restart_at:
                self.restart_at, self.proc = None, self.start()
            return None
        code = self.proc.poll()
        if code is None:
            return None
        name = Path(self.node.cmd[0]).name
        if self.node.respawn:
            self.restart_at = now + self.node.respawn_delay
            print(f"launch_graph: {name} exited with {code}, respawning in "
                  f"{self.node.respawn_delay:g} s", file=sys.stderr)  # fmt: skip
        else:
            print(f"launch_graph: {name} exited with {code}", file=sys.stderr)
        return code

    @property
    def over(self) -> bool:
        """It exited and will not be started again."""
        return self.restart_at is None and self.proc.poll() is not None and not self.node.respawn


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="launch_graph", description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--domain", type=int, help="ROS_DOMAIN_ID of the graph (default: inherited)"
    )
    parser.add_argument(
        "--params", action="append", default=[], metavar="FILE", help="extra parameter file"
    )
    parser.add_argument(
        "--graph",
        type=Path,
        default=Path(get_package_share_directory("freegait_gait")) / "config" / "graph.yaml",
        help="graph description (default: the installed config/graph.yaml)",
    )
    parser.add_argument("--grace", type=float, default=5.0, help="seconds between stop signals")
    parser.add_argument(
        "--robots", type=int, help="robots of a fleet graph (default: the graph file's)"
    )
    parser.add_argument(
        "--status", action="store_true", help="also run the live status line (status executable)"
    )
    args = parser.parse_args(argv)

    env = dict(os.environ)
    if args.domain is not None:
        env["ROS_DOMAIN_ID"] = str(args.domain)
    stopping = False

    def request_stop(signum, frame):
        nonlocal stopping
        stopping = True

    signal.signal(signal.SIGINT, request_stop)
    signal.signal(signal.SIGTERM, request_stop)
    graph = nodes(args.graph, args.params, args.robots)
    if args.status:
        prefix = Path(get_package_prefix("freegait_gait"))
        graph.append(GraphNode(cmd=[str(prefix / "lib" / "freegait_gait" / "status")]))
    children = [Supervised(node, env) for node in graph]
    code = None
    try:
        while not stopping and code is None and not all(c.over for c in children):
            now = time.monotonic()
            for child in children:
                exited = child.check(now)
                if exited is not None and child.node.required:
                    code = exited
            time.sleep(0.1)
    finally:
        stop([c.proc for c in children], args.grace)
    if code is None:  # stopped on request, or no node left: did every node stop cleanly?
        code = next((c.proc.returncode for c in children if c.proc.returncode), 0)
    return code


if __name__ == "__main__":
    sys.exit(main())
