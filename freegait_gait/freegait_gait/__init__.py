"""Gait node: gait state, the basic stepping rule, CCN recovery and the tripod reference (SPEC §2). Skeleton until its issue lands."""
