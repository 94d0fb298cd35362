"""Partial-rule reinforcement learner node (SPEC §3). Skeleton until its issue lands."""
