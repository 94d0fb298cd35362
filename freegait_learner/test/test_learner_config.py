"""config/learner.yaml carries every parameter of the learner node with the code's defaults, and
each preset (learner_<name>.yaml) its own."""

import dataclasses
from pathlib import Path

import yaml

from freegait_learner.node import LearnerNodeConfig
from freegait_learner.partial_rules import PRESETS, PartialRuleParams

PKG = Path(__file__).resolve().parent.parent


def test_yaml_has_every_parameter_with_its_default_and_its_doc():
    text = (PKG / "config" / "learner.yaml").read_text()
    params = yaml.safe_load(text)["/**/freegait_learner"]["ros__parameters"]
    fields = [*dataclasses.fields(LearnerNodeConfig), *dataclasses.fields(PartialRuleParams)]
    assert set(params) == {f.name for f in fields}
    for f in fields:
        assert params[f.name] == f.default and type(params[f.name]) is type(f.default), f.name
        assert f.metadata["doc"] in text, f.name


def test_each_preset_has_its_file_with_its_parameters_and_their_docs():
    docs = {f.name: f.metadata["doc"] for f in dataclasses.fields(PartialRuleParams)}
    files = {p.stem.removeprefix("learner_") for p in (PKG / "config").glob("learner_*.yaml")}
    assert files == set(PRESETS)
    for name, values in PRESETS.items():
        text = (PKG / "config" / f"learner_{name}.yaml").read_text()
        params = yaml.safe_load(text)["/**/freegait_learner"]["ros__parameters"]
        assert params == values, name
        assert all(docs[k] in text for k in values), name
        # every value differs from the default: a preset says only what it changes
        defaults = PartialRuleParams()
        assert all(getattr(defaults, k) != v for k, v in values.items()), name
        PartialRuleParams(**values)  # a valid configuration
