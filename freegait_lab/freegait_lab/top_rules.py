"""top_rules: print the most relevant rules of a rule file (saved by the learner node)."""

from __future__ import annotations

import argparse
import sys

import numpy as np

from freegait_learner import rulefile
from freegait_learner.partial_rules import describe


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="top_rules", description=__doc__)
    parser.add_argument("rules_file")
    parser.add_argument("-n", type=int, default=20, help="how many rules")
    args = parser.parse_args(argv)
    try:
        saved = rulefile.load(args.rules_file)
    except rulefile.RuleFileError as exc:
        print(f"top_rules: {exc}", file=sys.stderr)
        return 1
    rules = saved.rules
    relevance = 1.0 / (1.0 + rules.blended_error(saved.params))
    order = np.lexsort((-rules.updates, -relevance))[: args.n]
    print(f"{len(rules)} rules; the {len(order)} most relevant:")
    for k in order:
        print(f"  relevance {relevance[k]:.4f}  {describe(rules, k)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
