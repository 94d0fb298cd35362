"""Partial-rule reinforcement learner node (SPEC §3)."""
