"""The hardware interface on the MuJoCo body (``mujoco_body``): the kinematic robot plans each
slice, the physical body executes it and is measured. Pure Python + numpy + ``mujoco``.

SPEC §1, a physical body: the balance mechanism is the *plan* for the supporting legs; the reward
is the body's *measured* advance. A ``Hexapod`` (the kinematic sim, with its terrain, footholds,
heading changes and cuts) plans each slice; the legs' inverse kinematics drive the body's feet to
the planned ones through its position actuators, and MuJoCo says what happened: where the feet
are (forward kinematics), which carry load (contact forces), how far the body went.

A slice on the body, stop and go: ``land`` brings the landing feet down (minimum-jerk, in
``landing_duration``) and waits until each carries load; ``lift`` then moves, over
``slice_duration``, the supporting feet back by the planned advance and the stepping feet through
the air to their landing points, on minimum-jerk profiles (zero speed and acceleration at both
ends, so the body starts and stops without a jolt), the stepping feet held ``step_height`` up at
the end. The body stops at every slice: at 0.2 s slices and shorter its deceleration tips it
onto two feet and the driver stops, at 1 s (the default) every foot that should carry load does
(docs/hardware.md, "The hexapod as a physical body"). A continuous body motion through the
slices would allow faster slices; it is not built.

Where the terrain has holes the body's floor has them too (``mujoco_body.floor_with_holes``), and
at the start of each slice the plan is put where the body stands, with the feet that found no
ground lifted (``Hexapod.relocate``): the robot's localisation, so that it plans its footholds
on the floor its feet are on. A foot reads as on the ground until ``contact_memory`` after it
last carried load, so that one that unloads for a moment is not read as lifted.

Safety is measured, not assumed (``Safety``): over each slice, every ``control_period``, the
static stability margin of the feet that carry load, the body's tilt and height, each supporting
foot's slip; a fall (the body touching the floor, or a tilt beyond ``fall_tilt``) is counted.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import mujoco
import numpy as np

from freegait_driver.hardware import Hardware, Motion, Reading
from freegait_driver.mujoco_body import STAND_HEIGHT, Body
from freegait_driver.robot import DriverRobot
from freegait_driver.sim_hardware import SimHardwareParams
from freegait_msgs.params import param
from freegait_sim.hexapod import Hexapod

SETTLE = 0.3
"""Time the body is left to settle on its six feet at the start [s]."""
LAND_TIMEOUT = 0.15
"""Longest wait, after a landing's descent, for the landing feet to carry load [s]."""


@dataclass(frozen=True)
class MujocoHardwareParams(SimHardwareParams):
    """The plan's parameters (the kinematic sim's, ``SimHardwareParams``) and the body's."""

    slice_duration: float = param(
        1.0,
        "Duration of a slice's motion on the body [s] (our choice, measured: at 0.5 s the body, "
        "stopping at every slice, tips onto two feet on random headings; docs/hardware.md).",
    )
    landing_duration: float = param(
        0.1, "Time a landing foot takes to come down from step_height [s]."
    )
    step_height: float = param(0.015, "Height a stepping foot is lifted to [m].")
    contact_force: float = param(
        0.05,
        "Normal force above which a foot counts as on the ground [N] (our choice, under 2 % of "
        "the 3 N a foot of the standing body carries: at 0.5 N a foot on the floor under a light "
        "load read as lifted and stopped the driver in 9 of 20 runs of random stable commands; "
        "docs/hardware.md).",
    )
    contact_memory: float = param(
        0.05,
        "A foot reads as on the ground for this long after it last carried more than "
        "contact_force [s] (our choice: a foot resting on the floor unloads for moments while "
        "other feet land; read as lifted, it was not lifted when commanded and the body stalled "
        "where footholds are scarce; docs/hardware.md).",
    )
    control_period: float = param(
        0.01,
        "Period of the legs' control (new joint targets from the inverse kinematics) and of the "
        "safety measurements [s] (a servo bus's 100 Hz).",
    )
    fall_tilt: float = param(
        0.5, "Tilt of the body beyond which it counts as a fall [rad] (our choice: about 30 deg)."
    )


@dataclass
class Safety:
    """What the body did, measured every ``control_period``: over the last slice (``margin``:
    the smallest static stability margin [m], -inf when fewer than three feet carried load;
    ``tilt`` the largest [rad]; ``height`` the lowest [m]; ``slip`` the largest horizontal travel
    of a foot that stayed on the ground [m]) and over the run (``falls``, ``min_margin``,
    ``max_tilt``, ``max_slip``)."""

    margin: float = math.inf
    tilt: float = 0.0
    height: float = math.inf
    slip: float = 0.0
    falls: int = 0
    min_margin: float = math.inf
    max_tilt: float = 0.0
    max_slip: float = 0.0
    fallen: bool = field(default=False, repr=False)  # the body is down now

    def new_slice(self) -> None:
        self.margin, self.tilt, self.height, self.slip = math.inf, 0.0, math.inf, 0.0

    def values(self) -> dict[str, float | int]:
        """For the driver's diagnostics."""
        return {
            "falls": self.falls,
            "slice_min_margin_m": self.margin,
            "slice_max_tilt_rad": self.tilt,
            "slice_min_height_m": self.height,
            "slice_max_slip_m": self.slip,
            "run_min_margin_m": self.min_margin,
            "run_max_tilt_rad": self.max_tilt,
            "run_max_slip_m": self.max_slip,
        }


def smooth(tau: np.ndarray) -> np.ndarray:
    """The minimum-jerk profile from 0 at ``tau`` = 0 to 1 at 1 (zero speed and acceleration at
    both ends), elementwise."""
    tau = np.clip(tau, 0.0, 1.0)
    # float_power is C's pow, as a float's ** is: numpy's ** 3 rounds differently in the last
    # bit, which would change the body's runs from those docs/hardware.md's tables measured
    return np.float_power(tau, 3) * (10.0 - 15.0 * tau + 6.0 * tau * tau)


class MujocoHardware(Hardware):
    """The MuJoCo body as the driver's hardware, its slices planned by a ``Hexapod``."""

    Params = MujocoHardwareParams

    def __init__(self, params: MujocoHardwareParams, body: Body | None = None) -> None:
        self.params = params
        self.plan = Hexapod(params.hexapod())
        self.plan.reset(seed=params.seed)
        # the body is set down on footholds: a foot of the plan's first posture over a hole (the
        # plan stands anywhere) is put on the nearest foothold, or kept up if there is none
        over = self.plan.terrain.is_hole(self.plan.observe().feet)  # the plan starts at the origin
        if over.any():
            self.plan.relocate(self.plan.position, self.plan.yaw, over)
            self.plan.land([i + 1 for i in np.flatnonzero(over)])
        self.nominal = self.plan.nominal
        self.workspaces = self.plan.workspaces
        self.body = body or Body(terrain=self.plan.terrain)
        self.safety = Safety()
        self.watch: Callable[[Body, np.ndarray], None] | None = None
        """Told ``watch(body, contact)`` at every control step, after the safety figures (a
        picture's frames)."""
        self.floor = -STAND_HEIGHT + self.body.foot_radius  # foot centres on the floor, body frame
        self._loaded_at = np.full(6, -math.inf)  # when each foot last carried load [s, sim time]
        self.targets = self._planned()
        self.body.stand(self.targets)
        self._plant()
        self._move(SETTLE, self.targets)
        self.safety = Safety()  # the figures of the commanded slices, not of the settling
        self._start = self._pose()
        self._heading = 0.0
        self._cut = 0.0  # the plan's unblocked advance minus its advance [m]
        self.planned = 0.0  # the plan's advance of the last slice [m]
        self._in_slice = False  # land or lift began the slice under way

    def _begin(self) -> None:
        """A slice's first land or lift: the plan is put where the body stands and told which
        feet found no ground (its footholds on the body's floor), the slice's safety figures
        start afresh."""
        if not self._in_slice:
            self.plan.relocate(*self._pose(), ~self._contact())
            self.safety.new_slice()
            self._plant()
            self._in_slice = True

    def _plant(self) -> None:
        """Where the feet that carry load are now: a foot's slip is measured from here, while it
        stays on the ground."""
        self._grounded = self.body.contact_forces() > self.params.contact_force
        self._planted = self.body.data.site_xpos[self.body.sites][:, :2].copy()

    def _planned(self) -> np.ndarray:
        """shape (6, 3): the plan's feet in the body frame, lifted ones ``step_height`` up."""
        state = self.plan.observe()
        z = np.where(state.lifted, self.floor + self.params.step_height, self.floor)
        return np.column_stack([state.feet, z])

    def _move(self, seconds: float, end: np.ndarray, swing: np.ndarray | None = None) -> None:
        """Simulate ``seconds``, the feet's targets going from ``targets`` to ``end`` on the
        minimum-jerk profile, the ``swing`` feet (shape (6,), bool) lifted ``step_height`` in the
        first quarter and held there; new joint targets every ``control_period``, the safety
        figures measured at the same rate. The motion's inverse kinematics is solved for all its
        control steps in one numpy call, before the body moves: a target out of reach refuses
        the motion (ValueError) before it starts."""
        model, data = self.body.model, self.body.data
        per_control = max(1, round(self.params.control_period / model.opt.timestep))
        controls = max(1, round(seconds / (per_control * model.opt.timestep)))
        tau = (np.arange(1, controls + 1) / controls)[:, None]
        start = self.targets
        path = start + smooth(tau[:, :, None]) * (end - start)
        if swing is not None:
            path[:, swing, 2] = self.floor + self.params.step_height * smooth(4.0 * tau)
        angles = self.body.inverse_kinematics(path).reshape(controls, -1)
        self.targets = end
        for ctrl in angles:
            data.ctrl[:] = ctrl
            mujoco.mj_step(model, data, per_control)
            contact = self.body.contact_forces() > self.params.contact_force
            self._loaded_at[contact] = data.time
            self._grounded &= contact
            moved = np.hypot(*(data.site_xpos[self.body.sites][:, :2] - self._planted).T)
            slip = float(moved[self._grounded].max()) if self._grounded.any() else 0.0
            self._measure(contact, slip)
            if self.watch is not None:
                self.watch(self.body, contact)

    def _measure(self, contact: np.ndarray, slip: float) -> None:
        s, body = self.safety, self.body
        margin, tilt, height = body.stability_margin(contact), body.tilt(), body.height()
        s.margin, s.tilt, s.height = min(s.margin, margin), max(s.tilt, tilt), min(s.height, height)
        s.slip = max(s.slip, slip)
        s.min_margin, s.max_tilt = min(s.min_margin, margin), max(s.max_tilt, tilt)
        s.max_slip = max(s.max_slip, slip)
        down = body.body_on_floor() or tilt > self.params.fall_tilt
        s.falls += int(down and not s.fallen)
        s.fallen = down

    def _pose(self) -> tuple[np.ndarray, float]:
        """The body's position on the floor [m] and its yaw [rad], in the world."""
        d = self.body.data
        xmat = d.xmat[self.body.base].reshape(3, 3)
        return d.xpos[self.body.base][:2].copy(), math.atan2(xmat[1, 0], xmat[0, 0])

    def _contact(self) -> np.ndarray:
        """shape (6,): the feet that read as on the ground (``contact_memory``)."""
        return self.body.data.time - self._loaded_at <= self.params.contact_memory

    def read(self) -> Reading:
        return Reading(feet=self.body.feet()[:, :2], contact=self._contact(), twist=self.plan.twist)

    def land(self, legs: list[int]) -> None:
        """The landing feet come down onto their planned points (minimum-jerk), then the body
        waits, at most ``LAND_TIMEOUT``, until each carries load; the other feet hold."""
        self._begin()
        stuck = self.plan.land(legs)
        landing = np.zeros(6, dtype=bool)
        landing[[leg - 1 for leg in legs if leg not in stuck]] = True
        end = self.targets.copy()
        end[landing] = self._planned()[landing]
        self._move(self.params.landing_duration, end)
        waited = 0.0
        while waited < LAND_TIMEOUT and np.any(
            self.body.contact_forces()[landing] <= self.params.contact_force
        ):
            self._move(self.params.control_period, end)
            waited += self.params.control_period

    def lift(self, legs: list[int]) -> None:
        """The slice's motion: supporters back by the planned advance, steppers through the air to
        their landing points, over ``slice_duration``."""
        self._begin()
        self._start, self._heading = self._pose(), self.plan.observe().heading
        _, advance, _, _, info = self.plan.lift(legs)
        self._cut = float(info["unblocked_advance"] - advance)
        self.planned = float(advance)  # the kinematic model's advance for the same command
        swing = np.zeros(6, dtype=bool)
        swing[[leg - 1 for leg in legs]] = True
        self._move(self.params.slice_duration, self._planned(), swing)

    def advance(self) -> Motion:
        """The body's measured motion since ``lift``: its advance along the heading; the plan's
        cut added to it as the unblocked advance (so the slice counts as blocked when the plan's
        was)."""
        self._in_slice = False
        (p0, yaw0), (p1, yaw1) = self._start, self._pose()
        (wx, wy), c, s = p1 - p0, math.cos(yaw0), math.sin(yaw0)
        dx, dy = float(c * wx + s * wy), float(-s * wx + c * wy)  # numbers, not numpy's
        along = max(dx * math.cos(self._heading) + dy * math.sin(self._heading), 0.0)
        dyaw = (yaw1 - yaw0 + math.pi) % (2.0 * math.pi) - math.pi
        return Motion(along, along + self._cut, (dx, dy, dyaw))

    def set_twist(self, vx: float, vy: float, wz: float) -> None:
        self.plan.set_velocity(vx, vy, wz)

    def status(self) -> dict[str, float | int]:
        return self.safety.values()

    def emergency_stop(self) -> None:
        """Hold every joint where it is."""
        self.body.data.ctrl[:] = self.body.data.qpos[self.body.qpos]


class MujocoRobot:
    """The driver's robot on the MuJoCo body, with the kinematic ``Hexapod``'s ``reset``, for the
    in-process harness (``freegait_learner.experiment``: ``--robot mujoco``): each ``reset``
    builds the body anew, planned from the seed's posture and scenario."""

    def __init__(self, params: MujocoHardwareParams) -> None:
        self.params = params
        self.hardware: MujocoHardware | None = None
        self.robot: DriverRobot | None = None
        self.watch: Callable[[Body, np.ndarray], None] | None = None
        """Given to each body built (``MujocoHardware.watch``)."""

    def reset(self, seed: int | None = None, options: dict | None = None):
        if options:
            raise ValueError(f"the MuJoCo body starts from its seed's posture, not {options}")
        seed = self.params.seed if seed is None else seed
        self.hardware = MujocoHardware(replace(self.params, seed=seed))
        self.hardware.watch = self.watch
        self.robot = DriverRobot(self.hardware)
        return self.robot.observe(), {}

    def step(self, up):
        return self.robot.step(up)

    @property
    def position(self) -> np.ndarray:
        return self.robot.position
