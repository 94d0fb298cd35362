"""Partial-rule learner (SPEC §3) and the paper's experiment harness (SPEC §5)."""
