"""config/sim.yaml carries every parameter of the node, with the code's defaults (docs/reference.md
is generated from the same dataclasses: tests/test_docs.py)."""

import dataclasses
from pathlib import Path

import yaml

from freegait_sim.hexapod import HexapodParams
from freegait_sim.node import SimNodeConfig

PKG = Path(__file__).resolve().parent.parent
FIELDS = [*dataclasses.fields(SimNodeConfig), *dataclasses.fields(HexapodParams)]


def test_yaml_has_every_parameter_with_its_default():
    params = yaml.safe_load((PKG / "config" / "sim.yaml").read_text())["/**/freegait_sim"]
    params = params["ros__parameters"]
    assert set(params) == {f.name for f in FIELDS}
    for f in FIELDS:
        assert params[f.name] == f.default and type(params[f.name]) is type(f.default), f.name
