"""The contract's table of endpoints (``freegait_msgs.contract.ENDPOINTS``, from which
docs/reference.md is generated) is what the nodes create: each node's publishers, subscriptions
and services, with their types and QoS, read from the node itself."""

import pytest
import yaml
from conftest import CONFIG
from rclpy.parameter import Parameter

from freegait_driver.node import DriverNode
from freegait_gait.node import GaitNode
from freegait_learner.node import LearnerNode
from freegait_msgs import contract
from freegait_msgs.contract import type_name
from freegait_sim.node import SimNode

BUILT_IN = {"/rosout", "/parameter_events"}
"""Topics every rclpy node has."""


def endpoints(node, entities) -> dict[str, tuple[str, object]]:
    """Relative topic name -> (type, QoS) of a node's publishers or subscriptions."""
    out = {}
    for e in entities:
        if e.topic_name not in BUILT_IN:
            out[e.topic_name.removeprefix("/")] = (type_name(e.msg_type), e.qos_profile)
    return out


def services(node) -> set[str]:
    """The node's own services (not rclpy's parameter and type-description services), as
    '~/name'."""
    own = {s.srv_name for s in node.services if type_name(s.srv_type).split("/")[0] == "std_srvs"}
    return {name.replace(node.get_fully_qualified_name(), "~") for name in own}


@pytest.mark.parametrize(
    ("node_class", "kind", "overrides"),
    [
        (SimNode, "sim", []),
        (DriverNode, "driver", []),
        (GaitNode, "gait", []),
        (LearnerNode, "learner", []),
        (SimNode, "sim", [Parameter("terrain", value="random")]),
    ],
    ids=["sim", "driver", "gait", "learner", "sim-random-terrain"],
)
def test_each_node_has_the_contracts_endpoints(graph, node_class, kind, overrides):
    node = graph.add(node_class, parameter_overrides=overrides)
    ends = contract.ENDPOINTS[kind]
    expected = {t: (contract.TYPES[t], q) for t, q in ends["publishes"].items()}
    assert endpoints(node, node.publishers) == expected
    expected = {t: (contract.TYPES[t], q) for t, q in ends["subscribes"].items()}
    assert endpoints(node, node.subscriptions) == expected
    assert services(node) == set(ends["services"])


def test_a_missing_endpoint_is_seen(graph):
    node = graph.add(GaitNode)
    assert "freegait/rules" in endpoints(node, node.subscriptions)
    node.destroy_subscription(
        next(s for s in node.subscriptions if s.topic_name == "/freegait/rules")
    )
    assert "freegait/rules" not in endpoints(node, node.subscriptions)


def test_every_executable_of_the_graph_files_has_a_kind():
    for name in sorted(p.name for p in CONFIG.glob("graph*.yaml")):
        for node in yaml.safe_load((CONFIG / name).read_text())["nodes"]:
            assert node["executable"] in contract.EXECUTABLES, (name, node["executable"])
