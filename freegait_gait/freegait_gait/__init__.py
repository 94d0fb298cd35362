"""Gait node: gait state, stepping rule, CCN recovery, tripod reference (SPEC §2)."""
