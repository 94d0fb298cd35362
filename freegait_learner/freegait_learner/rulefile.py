"""Rule sets as data: save and load as readable YAML (``.yaml``/``.yml``) or JSON (``.json``).

Every rule is stored with its fields and, in YAML, for people, its text ("if leg 2 up and leg 4
nearer than 6 -> leg 2 down: q ± e (n updates)"); JSON, the fast format, keeps the fields alone
(``top_rules`` prints a file's rules with their texts). Saving is atomic (a temporary file in the
same folder, then a rename), so a crash never leaves half a file; loading checks every field and
says what is wrong with a file instead of failing later. A file names the feature set its rules
were learned on (``features``; a file without it is of the paper's); a learner on another set
refuses the rules (``PartialRuleLearner``). It records the configuration they were learned with
(``learner``: every ``PartialRuleParams`` field), which a tool acting on the rules evaluates them
with; a file saved before the key has the defaults.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import tempfile
import threading
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np
import yaml

from freegait_learner.partial_rules import PartialRuleParams, RuleSet, describe
from freegait_msgs.checks import FEATURE_BITS

FORMAT = "freegait-rules/1"
_INT_FIELDS = ("id", "view_mask", "view_values", "command_mask", "command_values", "i", "updates")
_LIMITS = {"command_mask": 64, "command_values": 64}


class RuleFileError(ValueError):
    """A rule file that cannot be read or does not hold a valid rule set."""


@dataclass(frozen=True)
class RuleFile:
    """What a rule file holds: the rules, and the learner's parameters they were learned with."""

    rules: RuleSet
    params: PartialRuleParams


def to_dict(rules: RuleSet, params: PartialRuleParams, text: bool = True) -> dict:
    """The rule set, learned with ``params``, as plain data; ``text``: each rule with its text
    for people too (the YAML files'; JSON, the fast format, keeps the fields alone)."""
    names = ("id", "view_mask", "view_values", "command_mask", "command_values", "q", "e", "i",
             "updates")  # fmt: skip
    columns = [rules.ids, rules.view_mask, rules.view_values, rules.command_mask,
               rules.command_values, rules.q, rules.e, rules.i, rules.updates]  # fmt: skip
    values = zip(*(c.tolist() for c in columns), strict=True)
    rows = [dict(zip(names, row, strict=True)) for row in values]
    if text:
        rows = [{"id": row["id"], "text": describe(rules, k)} | row for k, row in enumerate(rows)]
    return {
        "format": FORMAT,
        "features": rules.features,
        "learner": asdict(params),
        "n_initial": rules.n_initial,
        "next_id": rules.next_id,
        "rules": rows,
    }


def _params(data: dict, features: str, source: str) -> PartialRuleParams:
    """The learner's parameters of a rule file's data, checked (a file without them: the
    defaults on its features)."""
    given = data.get("learner", {"features": features})
    if not isinstance(given, dict):
        raise RuleFileError(f"{source}: learner must be a mapping of parameters")
    types = {f.name: type(f.default) for f in fields(PartialRuleParams)}
    for name, value in given.items():
        kind = types.get(name)
        number = kind is float and type(value) in (int, float) and math.isfinite(value)
        if not (number or (kind is not float and type(value) is kind)):
            raise RuleFileError(f"{source}: learner parameter {name}: {value!r} is not valid")
    try:
        params = PartialRuleParams(**given)
    except ValueError as exc:
        raise RuleFileError(f"{source}: learner parameters: {exc}") from exc
    if params.features != features:
        raise RuleFileError(f"{source}: learner features {params.features!r}, rules {features!r}")
    return params


def from_dict(data, source: str = "rule set") -> RuleFile:
    """Plain data -> rule set and parameters, checked. Raises ``RuleFileError`` naming the first
    problem."""
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise RuleFileError(f"{source}: not a {FORMAT} rule set")
    features = data.get("features", "paper")  # files saved before the key are the paper's
    if features not in FEATURE_BITS:
        raise RuleFileError(f"{source}: unknown features {features!r}")
    limits = _LIMITS | dict.fromkeys(("view_mask", "view_values"), 1 << FEATURE_BITS[features])
    try:
        rows = data["rules"]
        n_initial, next_id = int(data["n_initial"]), int(data["next_id"])
        cols = {name: [] for name in (*_INT_FIELDS, "q", "e")}
        for k, row in enumerate(rows):
            for name in _INT_FIELDS:
                value = row[name]
                if not isinstance(value, int) or isinstance(value, bool) or value < 0:
                    raise RuleFileError(f"{source}: rule {k}: {name} must be an integer >= 0")
                if value >= limits.get(name, math.inf):
                    raise RuleFileError(f"{source}: rule {k}: {name} {value} out of range")
                cols[name].append(value)
            for name in ("q", "e"):
                value = float(row[name])
                if not math.isfinite(value) or (name == "e" and value < 0):
                    raise RuleFileError(f"{source}: rule {k}: {name} {value} is not valid")
                cols[name].append(value)
            if (
                row["view_values"] & ~row["view_mask"]
                or row["command_values"] & ~row["command_mask"]
            ):
                raise RuleFileError(f"{source}: rule {k}: values outside their mask")
    except (KeyError, TypeError, ValueError) as exc:
        if isinstance(exc, RuleFileError):
            raise
        raise RuleFileError(f"{source}: missing or bad field ({exc!r})") from exc
    if not rows or cols["view_mask"][0] != 0 or cols["command_mask"][0] != 0:
        raise RuleFileError(f"{source}: the first rule must be the empty rule")
    if not 1 <= n_initial <= len(rows):
        raise RuleFileError(f"{source}: n_initial {n_initial} for {len(rows)} rules")
    if any(b <= a for a, b in itertools.pairwise(cols["id"])):
        # the learner's order of its rules (ties in evaluation go to the first): a message's too
        raise RuleFileError(f"{source}: rule ids not ascending (or duplicated)")
    if next_id <= max(cols["id"]):
        raise RuleFileError(f"{source}: next_id {next_id} not above every id")
    params = _params(data, features, source)
    ints = {name: np.array(cols[name], dtype=np.int64) for name in _INT_FIELDS}
    rules = RuleSet(
        view_mask=ints["view_mask"], view_values=ints["view_values"],
        command_mask=ints["command_mask"], command_values=ints["command_values"],
        q=np.array(cols["q"]), e=np.array(cols["e"]), i=ints["i"], updates=ints["updates"],
        ids=ints["id"], n_initial=n_initial, next_id=next_id, features=features,
    )  # fmt: skip
    return RuleFile(rules, params)


def is_json(path: Path) -> bool:
    """A rule file's format by its name's suffix: JSON, or YAML; RuleFileError for another."""
    if path.suffix == ".json":
        return True
    if path.suffix in (".yaml", ".yml"):
        return False
    raise RuleFileError(f"{path}: use a .yaml, .yml or .json file name")


def save(rules: RuleSet, path: str | os.PathLike, params: PartialRuleParams) -> None:
    """Write ``rules``, learned with ``params``, to ``path`` atomically (YAML or JSON by the
    suffix)."""
    path = Path(path)
    as_json = is_json(path)
    data = to_dict(rules, params, text=not as_json)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            if as_json:
                f.write(json.dumps(data))  # one shot, no indent: the C encoder (dump has not)
            else:
                yaml.safe_dump(data, f, sort_keys=False, allow_unicode=True, width=120)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def aside(path: str | os.PathLike, stamp: str) -> Path:
    """Move the rule file ``path`` aside (renamed ``<name>.<stamp><suffix>`` in its folder, never
    deleted: a learner starting over keeps what was learned); its new path."""
    path = Path(path)
    moved = path.with_name(f"{path.stem}.{stamp}{path.suffix}")
    for n in itertools.count(2):  # a second move aside within the same stamp: numbered
        try:
            os.link(path, moved)  # never onto a file already there
            break
        except FileExistsError:
            moved = path.with_name(f"{path.stem}.{stamp}-{n}{path.suffix}")
    os.unlink(path)
    return moved


class Keeper:
    """A rule file kept up to date beside the learning: ``keep`` hands a copy of the rules to a
    thread of its own, which saves it (``save``: atomic, the folder made if missing), the newest
    waiting at most (a save asked for while one is written replaces the one waiting); ``flush``
    waits until the last one asked for is written. A save that fails (a folder it cannot write,
    a full disk) leaves the file as it was and is recorded in ``failure``, the learning goes on.

    Attributes:
        saved: the label of the rules last written (None: none yet).
        failure: why the last save failed (None: it did not).
    """

    def __init__(self, path: str | os.PathLike) -> None:
        self.path = Path(path)
        self.saved: int | None = None
        self.failure: str | None = None
        self._waiting: tuple | None = None
        self._busy = False
        self._changed = threading.Condition()
        self._closed = False
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def keep(self, rules: RuleSet, params: PartialRuleParams, label: int) -> None:
        """Save these rules (a copy: learning goes on with the originals), labelled ``label``."""
        copy = RuleSet(**{a: getattr(rules, a).copy() for a in RuleSet.ARRAYS},
                       n_initial=rules.n_initial, next_id=rules.next_id,
                       features=rules.features)  # fmt: skip
        with self._changed:
            self._waiting = (copy, params, label)
            self._changed.notify_all()

    def flush(self) -> None:
        with self._changed:
            self._changed.wait_for(lambda: self._waiting is None and not self._busy)

    def close(self) -> None:
        """Write what waits, then stop the thread."""
        self.flush()
        with self._changed:
            self._closed = True
            self._changed.notify_all()
        self._thread.join()

    def _run(self) -> None:
        while True:
            with self._changed:
                self._changed.wait_for(lambda: self._waiting is not None or self._closed)
                if self._waiting is None:
                    return
                (rules, params, label), self._waiting, self._busy = self._waiting, None, True
            try:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                save(rules, self.path, params)
                failure = None
            except Exception as exc:  # recorded, whatever it is: the thread goes on saving
                failure = f"cannot save the rules to {self.path}: {exc}"
            with self._changed:
                self.failure, self._busy = failure, False
                if failure is None:
                    self.saved = label
                self._changed.notify_all()


def load(path: str | os.PathLike) -> RuleFile:
    """Read a rule set and its parameters saved by ``save``. Raises ``RuleFileError`` with the
    reason."""
    path = Path(path)
    as_json = is_json(path)
    try:
        text = path.read_text()
        data = json.loads(text) if as_json else yaml.safe_load(text)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, yaml.YAMLError) as exc:
        raise RuleFileError(f"cannot read rule file {path}: {exc}") from exc
    return from_dict(data, str(path))
