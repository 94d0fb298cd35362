"""config/gait.yaml carries every parameter of the gait node with the code's defaults."""

import dataclasses
from pathlib import Path

import yaml

from freegait_gait.node import GaitNodeConfig

PKG = Path(__file__).resolve().parent.parent


def test_yaml_has_every_parameter_with_its_default_and_its_doc():
    text = (PKG / "config" / "gait.yaml").read_text()
    params = yaml.safe_load(text)["/**/freegait_gait"]["ros__parameters"]
    fields = dataclasses.fields(GaitNodeConfig)
    assert set(params) == {f.name for f in fields}
    for f in fields:
        assert params[f.name] == f.default and type(params[f.name]) is type(f.default), f.name
        assert f.metadata["doc"] in text, f.name
    assert [f.name for f in fields if f.metadata["live"]] == ["strategy"]
