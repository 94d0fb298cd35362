"""The simulated hexapod (SPEC §1). Pure Python + numpy: no ROS, no clock, no global RNG.

Units are SI (m, rad); the body frame follows REP 103 (x forward, y left). The commanded twist
(``set_velocity``) sets the walking direction in the body frame (its linear part) and turns the
body (its angular part); the body's pose in the world (``odom``) integrates both.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field, replace

import numpy as np

from freegait_msgs.params import param
from freegait_msgs.robot import LEGS, NEIGHBOURS, is_stable, unstable_pairs
from freegait_msgs.workspace import (
    Workspaces,
    fallback,
    rear_margins,
    support_directions,
    support_margins,
    support_twist,
    unit,
)
from freegait_sim.terrain import Terrain


def held_info(reason: str) -> dict:
    """The ``info`` of a slice that passed with nothing moved (refused, or no command in time)."""
    return {
        "advance": 0.0,
        "unblocked_advance": 0.0,
        "blocked": False,
        "held": True,
        "rejected": reason,
        "stuck": [],
        "cancelled": [],
        "twist": (0.0, 0.0, 0.0),
        "executed": [False] * 6,
    }


@dataclass(frozen=True)
class HexapodParams:
    """Parameters of the simulated robot and its scenario (each field's ``doc`` gives its unit)."""

    workspace_shape: str = param(
        "ellipse",
        "ellipse: each foot's workspace is an ellipse shaped by how its leg is mounted "
        "(workspace_tangential x workspace_radial); disc: one disc of workspace_radius for every "
        "leg (the first model, for comparison) (SPEC §1 [choice]).",
    )
    workspace_tangential: float = param(
        0.036,
        "Ellipse semi-axis along t, the direction the leg swings in (perpendicular to the line "
        "from the body centre to the nominal point) [m].",
    )
    workspace_radial: float = param(
        0.025,
        "Ellipse semi-axis along the line from the body centre to the nominal point [m].",
    )
    workspace_radius: float = param(
        0.030,
        "Radius of the disc workspaces when workspace_shape is disc [m].",
    )
    landing_fraction: float = param(
        0.9,
        "Intended landing point: the workspace boundary in the leg's support direction times "
        "this [1].",
    )
    body_length: float = param(
        0.20,
        "Distance between the front and rear legs' nominal points along x [m] (Genghis-like).",
    )
    body_width: float = param(
        0.16,
        "Distance between the left and right legs' nominal points along y [m].",
    )
    heading: float = param(
        0.0,
        "Initial heading in the body frame [rad], 0 = forward.",
    )
    initial_posture: str = param(
        "nominal",
        "nominal: every foot at its nominal point; random: uniform in its workspace (seeded).",
    )
    heading_mean_slices: float = param(
        0.0,
        "Random heading changes (SPEC §5): mean segment length [slices] of piecewise-constant "
        "headings drawn uniformly in [-pi, pi), translation only; 0 disables them (cmd_vel "
        "only).",
    )
    terrain: str = param(
        "flat",
        "flat, random (seeded hole map) or the path of a map_server YAML file.",
    )
    hole_fraction: float = param(
        0.3,
        "Share of hole cells in a ``random`` terrain [1].",
    )
    terrain_size: float = param(
        10.0,
        "Side of a ``random`` terrain, centred on the start [m]; outside it there is ground.",
    )
    terrain_resolution: float = param(
        0.01,
        "Cell side of a ``random`` terrain [m].",
    )
    max_speed: float = param(
        10.0,
        "Commanded linear speeds above this are refused as absurd [m/s]; otherwise only the "
        "direction of the command is used (it sets the heading), and zero means stand.",
    )
    max_yaw_rate: float = param(
        10.0,
        "Commanded yaw rates above this are refused as absurd [rad/s]; otherwise only its ratio "
        "to the linear speed is used (the radius of the turn).",
    )

    def __post_init__(self) -> None:
        semi = self.semi_axes()
        checks = {
            "workspace_shape": self.workspace_shape in ("ellipse", "disc"),
            "workspace_tangential": self.workspace_tangential > 0,
            "workspace_radial": self.workspace_radial > 0,
            "workspace_radius": self.workspace_radius > 0,
            "landing_fraction": 0 < self.landing_fraction <= 1,
            "body_length": self.body_length > 2 * max(semi),
            "body_width": self.body_width > 2 * max(semi),
            "heading": math.isfinite(self.heading),
            "initial_posture": self.initial_posture in ("nominal", "random"),
            "heading_mean_slices": self.heading_mean_slices == 0 or self.heading_mean_slices >= 1,
            "hole_fraction": 0 <= self.hole_fraction < 1,
            "terrain_size": self.terrain_size > 0,
            "terrain_resolution": 0 < self.terrain_resolution < min(semi),
            "max_speed": self.max_speed > 0,
            "max_yaw_rate": self.max_yaw_rate > 0,
        }
        bad = [name for name, ok in checks.items() if not ok]
        if bad:
            raise ValueError(f"invalid hexapod parameters: {', '.join(bad)}")

    def semi_axes(self) -> tuple[float, float]:
        """The workspaces' semi-axes (tangential, radial) [m] for the shape in use."""
        if self.workspace_shape == "disc":
            return self.workspace_radius, self.workspace_radius
        return self.workspace_tangential, self.workspace_radial

    def nominal_points(self) -> np.ndarray:
        """Nominal foot points in the body frame, shape (6, 2) [m], indexed by leg - 1."""
        x = {1: 0.5, 2: 0.5, 3: 0.0, 4: 0.0, 5: -0.5, 6: -0.5}
        y = {1: 0.5, 3: 0.5, 5: 0.5, 2: -0.5, 4: -0.5, 6: -0.5}
        return np.array([[x[g] * self.body_length, y[g] * self.body_width] for g in LEGS])

    def workspaces(self) -> Workspaces:
        """The six workspaces of these parameters."""
        return Workspaces(self.nominal_points(), *self.semi_axes())


@dataclass(frozen=True)
class LegStates:
    """What the robot senses at the start of a slice (``freegait_msgs/LegStates``).

    Attributes:
        slice: index of the slice this state opens.
        heading: walking direction in the body frame [rad] (the last one during a turn in place).
        turn: the commanded turn, yaw of the body per metre of advance [rad/m] (0: straight).
        standing: the commanded velocity is zero.
        lifted: shape (6,), bool, leg in the air.
        feet: shape (6, 2), foot positions in the body frame [m].
        rear_margin: shape (6,), distance to the rear border along -d_i [m].
    """

    slice: int
    heading: float
    turn: float
    standing: bool
    lifted: np.ndarray
    feet: np.ndarray
    rear_margin: np.ndarray


@dataclass
class _State:
    slice: int
    twist: tuple[float, float, float]  # commanded (vx, vy, wz); only ratios and signs matter
    heading: float  # direction of the last non-zero linear command [rad]
    lifted: np.ndarray  # (6,) bool
    offsets: np.ndarray  # (6, 2) foot offset from the nominal point, body frame [m]
    position: np.ndarray  # (2,) body position in the world [m]
    yaw: float  # body yaw in the world [rad]
    pending_twist: tuple[float, float, float] | None = None
    motion: tuple[np.ndarray, float] | None = None  # the support twist of a slice under way
    counters: dict[str, int] = field(default_factory=dict)


MIN_RATE = 0.1
"""A stepping foot that moves slower than this when it supports (|d_i| near the centre of a tight
turn) counts as moving this fast [1], so that its step cannot claim an unbounded advance."""


class Hexapod:
    """A Genghis-like hexapod walking on a terrain, one time slice per ``step``.

    Description:
        Six legs, each foot in a workspace of its own around its nominal point (an ellipse shaped
        by how the leg is mounted, or a disc; ``freegait_msgs.workspace``). The commanded twist
        gives each foot its support direction d_i = v̂ + ω̂ × r_i (SPEC §1). Each slice the
        controller says, per leg, up or down. A leg that goes up is transferred within the slice
        to its landing point (its workspace's boundary in the direction d_i of its nominal point,
        times ``landing_fraction``); a lifted leg commanded down lands at the start of the slice,
        at the point it was carried to or, on a hole, at the nearest valid foothold in its
        workspace; if there is none it stays up. The balance mechanism then moves the body by
        s = S/n along the twist (S: displacement of the legs that stepped this slice, each along
        its own unit direction and divided by |d_i|, so in units of advance; n: legs on the
        ground), cut so that every supporting foot, moved by -s d_i, stays in its workspace.
    Action space:
        ``up``: 6 booleans (MultiBinary(6)), index = leg - 1. Only the 18 sets with no two
        neighbouring legs up are executed (stability interlock); any other is rejected and the
        robot holds for the slice. A lift whose neighbour cannot land is cancelled (that leg stays
        on the ground), so the robot is never unstable.
    Observation space:
        ``LegStates``: lifted (6 bool), feet (6x2 [m], body frame), rear margins (6 [m]),
        heading [rad], turn [rad/m], standing, slice index.
    Reward:
        The advance s of the slice [m]: the body centre's path length, or for a turn in place the
        travel of the foot farthest from the centre.
    Starting state:
        All legs down, feet at their nominal points or uniform in their workspaces (seeded), body
        at the world origin with yaw 0, heading ``params.heading``.
    Episode end:
        Never terminates nor truncates: callers choose the number of slices.
    Arguments:
        params: ``HexapodParams``.
    """

    def __init__(self, params: HexapodParams | None = None) -> None:
        self.params = params or HexapodParams()
        self.nominal = self.params.nominal_points()
        self._nominal = self.nominal.tolist()
        self.workspaces = self.params.workspaces()
        self.terrain = Terrain.flat()
        self._rng = np.random.default_rng()
        self._state: _State | None = None
        self._landing_cache: tuple = (None, None)
        if self.params.terrain not in ("flat", "random"):
            self.terrain = Terrain.load(self.params.terrain)  # fail at construction, not later

    # -- Gymnasium-style API ------------------------------------------------------------------

    def reset(self, seed: int | None = None, options: dict | None = None) -> tuple[LegStates, dict]:
        """Start a new run. ``options["feet_offsets"]`` (shape (6, 2) [m]) overrides the posture.

        Returns:
            The first leg states and an info dict (empty).
        """
        p = self.params
        self._rng = np.random.default_rng(seed)
        if p.terrain == "random":
            self.terrain = Terrain.random(
                self._rng, p.terrain_size, p.terrain_resolution, p.hole_fraction
            )
        offsets = np.zeros((6, 2))
        if p.initial_posture == "random":
            offsets = self.workspaces.sample(self._rng)
        if options and "feet_offsets" in options:
            offsets = np.array(options["feet_offsets"], dtype=np.float64).reshape(6, 2)
            if not self.workspaces.contains(offsets).all():
                raise ValueError("feet_offsets: every foot must lie in its workspace")
        self._state = _State(
            slice=0,
            twist=(math.cos(p.heading), math.sin(p.heading), 0.0),
            heading=p.heading,
            lifted=np.zeros(6, dtype=bool),
            offsets=offsets,
            position=np.zeros(2),
            yaw=0.0,
            counters={"rejected_unstable": 0, "held": 0, "blocked": 0, "cancelled_lifts": 0},
        )
        return self.observe(), {}

    def step(self, up) -> tuple[LegStates, float, bool, bool, dict]:
        """Execute one slice with legs ``up`` (6 booleans, index = leg - 1): ``land`` the lifted
        legs that are not up, then ``lift`` the grounded ones that are.

        Returns:
            observation, reward [m], terminated (False), truncated (False), info with
            ``advance``, ``unblocked_advance`` [m], ``blocked``, ``held``, ``rejected`` (reason or
            None), ``stuck`` (legs that could not land), ``cancelled`` (lifts cancelled),
            ``executed`` (the up set executed, as accepted: all False when held) and ``twist``,
            the body's motion in the slice in the body frame at its start (x [m], y [m], yaw
            [rad], to first order: the pose integrates the arc exactly).
        """
        s = self._require_state()
        up = np.asarray(up, dtype=bool).reshape(-1)
        if up.shape != (6,):
            raise ValueError(f"step: expected 6 leg values, got {up.shape[0]}")
        if not is_stable(up):
            s.counters["rejected_unstable"] += 1
            pairs = ", ".join(f"{a}-{b}" for a, b in unstable_pairs(up))
            return self._hold(f"unstable command: neighbours {pairs} both up")
        up, lifted = up.tolist(), s.lifted.tolist()
        stuck = self.land([leg for leg, u, a in zip(LEGS, up, lifted, strict=True) if a and not u])
        state, advance, terminated, truncated, info = self.lift(
            [leg for leg, u, a in zip(LEGS, up, lifted, strict=True) if u and not a]
        )
        info |= {"stuck": stuck, "executed": up}
        return state, advance, terminated, truncated, info

    def land(self, legs: list[int]) -> list[int]:
        """The start of a slice: the lifted ``legs`` (leg numbers) descend, each at the point it
        was carried to or, on a hole, at the nearest valid foothold in its workspace; return those
        that found none and stay up. (The first half of ``step``; a hardware driver calls it
        through ``freegait_driver``'s sim-backed hardware.)"""
        s = self._require_state()
        if s.motion is None:  # the slice's support twist, from the feet at its start
            s.motion = support_twist(s.twist, s.heading, self.nominal + s.offsets)
        stuck = []
        for leg in legs:
            i = leg - 1
            if not s.lifted[i]:
                continue
            foot = self._foothold(i, s.offsets[i])
            if foot is None:
                stuck.append(leg)
            else:
                s.offsets[i], s.lifted[i] = foot, False
        return stuck

    def lift(self, legs: list[int]) -> tuple[LegStates, float, bool, bool, dict]:
        """The rest of a slice: the grounded ``legs`` (leg numbers) step to their landing points,
        but those next to a leg still in the air (cancelled); the balance mechanism moves the body;
        the slice ends. Returns what ``step`` does (but ``stuck`` and ``executed``)."""
        s = self._require_state()
        if s.motion is None:
            s.motion = support_twist(s.twist, s.heading, self.nominal + s.offsets)
        (v, w), s.motion = s.motion, None
        # Leg by leg in plain floats: on six legs numpy's calls cost more than the arithmetic (the
        # same IEEE operations in the same order, so the same bits).
        lifted, offsets = s.lifted.tolist(), s.offsets.tolist()
        triggers = [False] * 6
        for leg in legs:
            triggers[leg - 1] = not lifted[leg - 1]
        # no step next to a leg that stays up (for want of a foothold)
        cancelled = [
            leg for leg in LEGS if triggers[leg - 1] and any(lifted[n - 1] for n in NEIGHBOURS[leg])
        ]
        for leg in cancelled:
            triggers[leg - 1] = False
        s.counters["cancelled_lifts"] += len(cancelled)
        stepped = 0.0
        if not self.standing:
            reach, rate, landing = self._landing(v, w)
            for i in [i for i, trigger in enumerate(triggers) if trigger]:
                # the stepper's displacement along its unit direction, in units of advance (a
                # foot that supports moves |d_i| per unit): our choice, see docs/model.md
                (r0, r1), (l0, l1), (o0, o1) = reach[i], landing[i], offsets[i]
                stepped += ((l0 - o0) * r0 + (l1 - o1) * r1) / max(rate[i], MIN_RATE)
                offsets[i] = landing[i]
        lifted = [a or b for a, b in zip(lifted, triggers, strict=True)]
        assert is_stable(lifted), "interlock: an unstable configuration was about to execute"

        # Balance mechanism (SPEC §1): s = S/n, cut to keep every supporter in its workspace.
        support = [not a for a in lifted]
        wanted = max(stepped / support.count(True), 0.0)
        points = [
            (n0 + o0, n1 + o1) for (n0, n1), (o0, o1) in zip(self._nominal, offsets, strict=True)
        ]
        d, speed, margin = support_margins(self.workspaces, offsets, points, v, w)
        limit = min(
            (m / n for m, n, on in zip(margin, speed, support, strict=True) if on and n > 1e-12),
            default=math.inf,
        )
        advance = min(wanted, limit)
        offsets = [
            (o0 - advance * d0, o1 - advance * d1) if on else (o0, o1)
            for (o0, o1), (d0, d1), on in zip(offsets, d, support, strict=True)
        ]
        blocked = advance < wanted - 1e-12  # a limit equal to S/n up to rounding is no cut
        s.counters["blocked"] += int(blocked)
        s.lifted, s.offsets = np.array(lifted), np.array(offsets)
        self._move_body(v, w, advance)
        info = {
            "advance": advance,
            "unblocked_advance": wanted,
            "blocked": blocked,
            "held": False,
            "rejected": None,
            "cancelled": cancelled,
            "twist": (advance * v[0], advance * v[1], advance * w),
        }
        return self._end_slice(), advance, False, False, info

    def hold(self, reason: str) -> tuple[LegStates, float, bool, bool, dict]:
        """Let a slice pass without executing any command (e.g. none arrived in time)."""
        self._require_state()
        return self._hold(reason)

    # -- commands and queries -----------------------------------------------------------------

    def set_velocity(self, vx: float, vy: float, wz: float = 0.0) -> None:
        """Command a twist in the body frame (vx, vy [m/s], wz [rad/s]) from the next slice on:
        the direction of (vx, vy) becomes the heading, wz / |(vx, vy)| the turn (a turn in place
        when the linear part is zero); all zero means stand.

        Raises:
            ValueError: a NaN, infinite or absurd (> ``max_speed``, > ``max_yaw_rate``) command;
                nothing changes.
        """
        s = self._require_state()
        if not all(math.isfinite(x) for x in (vx, vy, wz)):
            raise ValueError(f"velocity ({vx}, {vy}, {wz}) is not finite")
        speed = math.hypot(vx, vy)
        if speed > self.params.max_speed:
            raise ValueError(f"speed {speed:g} m/s exceeds max_speed {self.params.max_speed:g}")
        if abs(wz) > self.params.max_yaw_rate:
            raise ValueError(
                f"yaw rate {wz:g} rad/s exceeds max_yaw_rate {self.params.max_yaw_rate:g}"
            )
        s.pending_twist = (float(vx), float(vy), float(wz))

    def copy(self) -> Hexapod:
        """A copy of the robot in its present state, to try commands on (a lookahead controller's
        model). It shares the terrain (which never changes) and has no random heading changes:
        it walks the commanded twist, so trying commands on it tells the present, not the
        future."""
        other = copy.copy(self)
        other.params = replace(self.params, heading_mean_slices=0.0)
        other._state = copy.deepcopy(self._require_state())
        return other

    def observe(self) -> LegStates:
        """The leg states at the start of the current slice."""
        s = self._require_state()
        feet = self.nominal + s.offsets
        v, w = support_twist(s.twist, s.heading, feet)
        return LegStates(
            slice=s.slice,
            heading=s.heading,
            turn=w,
            standing=self.standing,
            lifted=s.lifted.copy(),
            feet=feet,
            rear_margin=rear_margins(self.workspaces, s.offsets, feet, v, w),
        )

    @property
    def twist(self) -> tuple[float, float, float]:
        """The commanded twist the robot walks with (vx, vy, wz), the random headings' included."""
        return self._require_state().twist

    @property
    def standing(self) -> bool:
        """The commanded twist is zero: no step is transferred, nothing advances."""
        return not any(self._require_state().twist)

    @property
    def position(self) -> np.ndarray:
        """Body position in the world (odom) frame, shape (2,) [m]."""
        return self._require_state().position.copy()

    @property
    def yaw(self) -> float:
        """Body yaw in the world (odom) frame [rad], unwrapped (it counts whole turns)."""
        return self._require_state().yaw

    def relocate(self, position: np.ndarray, yaw: float, lifted: np.ndarray) -> None:
        """Put the plan in a physical body's measured state: its pose in the world (odom) frame,
        ``yaw`` taken to the turn nearest the present one (the robot's localisation: the
        footholds planned from then on are where the body stands), and the legs measured in the
        air, shape (6,): a leg the plan has down whose foot found no ground is lifted where it
        is, to land on a foothold at its next landing. Nothing else moves."""
        s = self._require_state()
        s.position = np.array(position, dtype=np.float64).reshape(2)
        s.yaw += (yaw - s.yaw + math.pi) % (2.0 * math.pi) - math.pi
        s.lifted = s.lifted | np.asarray(lifted, dtype=bool)

    @property
    def counters(self) -> dict[str, int]:
        """Interlock and balance counters: rejected_unstable, held, blocked, cancelled_lifts."""
        return dict(self._require_state().counters)

    # -- internals ----------------------------------------------------------------------------

    def _require_state(self) -> _State:
        if self._state is None:
            raise RuntimeError("call reset() first")
        return self._state

    def _to_world(self, points: np.ndarray) -> np.ndarray:
        s = self._state
        c, n = math.cos(s.yaw), math.sin(s.yaw)
        return s.position + points @ np.array([[c, n], [-n, c]])

    def _to_body(self, points: np.ndarray) -> np.ndarray:
        s = self._state
        c, n = math.cos(s.yaw), math.sin(s.yaw)
        return (points - s.position) @ np.array([[c, -n], [n, c]])

    def _foothold(self, i: int, offset: np.ndarray) -> np.ndarray | None:
        """Where leg ``i + 1``, carried to ``offset``, lands: there if it is ground, else at the
        nearest ground cell centre inside its workspace (None: there is none)."""
        if not self.terrain.has_holes or not self.terrain.is_hole(
            self._to_world(self.nominal[i] + offset)
        ):
            return offset
        centre = self._to_world(self.nominal[i])
        cells = self.terrain.ground_cells(centre, self.workspaces.extent)
        candidates = self._to_body(cells) - self.nominal[i]
        k = self.workspaces.nearest(i, offset, candidates)
        return None if k is None else candidates[k]

    def _landing(self, v: np.ndarray, w: float) -> tuple[list, list, list]:
        """Each leg's unit support direction at its nominal point, its length |d_i| and its
        landing point (offset), as lists of six (x, y), six floats and six (x, y), for the twist
        (v̂, ω̂). The last answer is kept: the twist changes far less often than the slices."""
        key = (v.tobytes(), w)
        if self._landing_cache[0] != key:
            reach, rate = unit(support_directions(self.nominal, v, w), fallback(v))
            landing = self.params.landing_fraction * self.workspaces.boundary(reach)
            self._landing_cache = (key, (reach.tolist(), rate.tolist(), landing.tolist()))
        return self._landing_cache[1]

    def _move_body(self, v: np.ndarray, w: float, advance: float) -> None:
        """Integrate the body pose over the slice: the twist (v̂, ω̂) for a length ``advance``
        (the exact arc: SE(2) exponential)."""
        s = self._state
        theta = w * advance
        if abs(theta) > 1e-12:
            a, b = math.sin(theta) / theta, (1.0 - math.cos(theta)) / theta
        else:
            a, b = 1.0, 0.0
        v0, v1 = float(v[0]), float(v[1])
        x, y = advance * (a * v0 - b * v1), advance * (b * v0 + a * v1)  # in the body frame
        c, n = math.cos(s.yaw), math.sin(s.yaw)
        px, py = s.position.tolist()
        s.position = np.array([px + (c * x - n * y), py + (n * x + c * y)])
        s.yaw += theta

    def _hold(self, reason: str) -> tuple[LegStates, float, bool, bool, dict]:
        self._state.counters["held"] += 1
        self._state.motion = None
        return self._end_slice(), 0.0, False, False, held_info(reason)

    def _end_slice(self) -> LegStates:
        """Close the slice: count it, apply heading changes for the next one."""
        s = self._state
        s.slice += 1
        mean = self.params.heading_mean_slices
        if mean > 0 and self._rng.random() < 1.0 / mean:
            s.heading = float(self._rng.uniform(-math.pi, math.pi))
            if not self.standing:  # a new direction, translation only (SPEC §5)
                s.twist = (math.cos(s.heading), math.sin(s.heading), 0.0)
        if s.pending_twist is not None:
            s.twist, s.pending_twist = s.pending_twist, None
            if s.twist[0] or s.twist[1]:
                s.heading = math.atan2(s.twist[1], s.twist[0])
        return self.observe()
