"""The learner repeats its stored runs bit for bit (issue 32: a faster learner learns the same
rules, values and actions): the paper preset and the defaults on the random-heading scenario,
seed 3, 6000 slices (the cap of 3000 rules reached; the defaults consolidating from 5000), as
learned before the learner was made faster (freegait_learner/test/data/stored_runs.json: digests
of the actions, the rewards, the final rules' arrays and the greedy action of each of the 4096
situations)."""

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

from freegait_lab.experiment import SCENARIOS, learn
from freegait_learner.partial_rules import PRESETS, RuleSet

STORED = json.loads((Path(__file__).parent / "data" / "stored_runs.json").read_text())


def digest(*arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


@pytest.mark.parametrize("name", ["paper", "defaults"])
def test_the_learner_repeats_its_stored_runs_bit_for_bit(name):
    stored = STORED[name]
    preset = PRESETS.get(name, {})
    run = learn("partial_rules", SCENARIOS["headings"], stored["seed"], stored["slices"], **preset)
    rules = run.learner.rules
    assert len(rules) == stored["n_rules"]
    assert digest(run.actions) == stored["actions"]
    assert digest(run.rewards) == stored["rewards"]
    assert digest(*(getattr(rules, a) for a in RuleSet.ARRAYS)) == stored["rules"]
    greedy = np.array([run.learner.greedy(s) for s in range(4096)])
    assert digest(greedy) == stored["greedy"]
