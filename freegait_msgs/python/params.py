"""The parameter fields of every freegait dataclass (standard library only, for the pure cores).

A field made by ``param`` carries its documentation (meaning, unit, where the default comes
from) as ``metadata["doc"]``: ``node_main.declare_parameters`` turns it into the node parameter's
description, the packages' YAML files are tested to repeat it, and docs/reference.md is generated
from it. A node parameter is read-only unless the field says ``live=True``.
"""

from __future__ import annotations

from dataclasses import field


def param(default, doc: str, live: bool = False):
    """A dataclass field with ``default`` and its documentation ``doc``; ``live``: as a node
    parameter it can change while the node runs (the node handles the change)."""
    return field(default=default, metadata={"doc": doc, "live": live})
