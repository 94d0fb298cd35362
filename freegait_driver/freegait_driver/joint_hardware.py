"""The hardware interface over a robot's joints: what a robot run by position-controlled joints
needs, whatever drives them (the MuJoCo body, a ros2_control robot). Pure Python + numpy.

``Joints`` is the small interface a joint-level robot implements: read the joints (positions,
velocities, efforts, as ros2_control's state interfaces give them), command positions (its
position command interface), and let one control period pass. ``JointHardware`` is the driver's
``Hardware`` on top of it:

* the legs' kinematics read from the robot's description (``freegait_msgs.description.Legs``:
  any hexapod with a coxa-femur-tibia chain per leg, from its URDF);
* a kinematic robot (``freegait_sim.hexapod.Hexapod``, with its terrain, footholds, heading changes
  and cuts) plans each slice; its feet become joint targets through the inverse kinematics,
  every control period;
* a slice, stop and go: ``land`` brings the landing feet down (minimum-jerk, in
  ``landing_duration``) and waits until each carries load; ``lift`` then moves, over
  ``slice_duration``, the supporting feet back by the planned advance and the stepping feet
  through the air to their landing points, on minimum-jerk profiles (zero speed and acceleration
  at both ends, so the body starts and stops without a jolt), the stepping feet held
  ``step_height`` up at the end;
* contact (``contact``): a robot's foot sensors where it has them (``Joints.contacts``), a foot
  reading as on the ground until ``contact_memory`` after it last carried load (so that one that
  unloads for a moment is not read as lifted); else a foot is on the ground from the landing
  that found it carrying load until it is lifted, the load sensed from its joints' efforts (the
  vertical force they imply, ``Legs.foot_forces``, above ``contact_load``) where they carry
  information, or else from its joints' positions alone (its servos give way under load: the
  foot, at rest, stands more than ``contact_deflection`` above where its targets put it), what a
  servo hexapod without effort readings knows;
* the body's motion: the robot's localisation where it has one (``Joints.pose``), else leg
  odometry, the rigid motion that keeps the supporting feet where they stood;
* at the start of each slice the plan is put where the body stands, with the feet that found no
  ground lifted (``Hexapod.relocate``), so that it plans its footholds on the floor its feet are
  on; at the start the legs are carried, a tripod at a time, to the plan's first posture.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np

from freegait_driver.hardware import Hardware, HardwareError, Motion, Reading
from freegait_driver.sim_hardware import SimHardwareParams
from freegait_msgs.description import STAND_HEIGHT, STEP_HEIGHT, JointStates, Legs
from freegait_msgs.params import param
from freegait_msgs.robot import TRIPODS
from freegait_sim.hexapod import Hexapod

SETTLE = 0.3
"""Time the body is left to settle on its six feet at the start [s]."""
LAND_TIMEOUT = 0.15
"""Longest wait, after a landing's descent, for the landing feet to carry load [s]."""
POSTURE_TOLERANCE = 0.001
"""How far a foot may stand from the plan's first posture before the start carries it there [m]."""
CONTACT_MODES = ("auto", "sensors", "effort", "position")


@dataclass(frozen=True)
class JointHardwareParams(SimHardwareParams):
    """The plan's parameters (the kinematic sim's, ``SimHardwareParams``) and the legs'."""

    slice_duration: float = param(
        0.4,
        "Duration of a slice's motion on the body [s] (measured: the shortest of 1, 0.7, 0.5, "
        "0.4, 0.3, 0.25 and 0.2 s at which the MuJoCo body, stopping at every slice, neither fell "
        "nor had its driver stop in 10 seeds x 300 slices of every gait on random headings; "
        "docs/hardware.md).",
    )
    landing_duration: float = param(
        0.1, "Time a landing foot takes to come down from step_height [s]."
    )
    step_height: float = param(STEP_HEIGHT, "Height a stepping foot is lifted to [m].")
    contact_memory: float = param(
        0.05,
        "A foot reads as on the ground for this long after it last carried load [s] (our "
        "choice: a foot resting on the floor unloads for moments while other feet land; read as "
        "lifted, it was not lifted when commanded and the body stalled where footholds are "
        "scarce; docs/hardware.md).",
    )
    contact_load: float = param(
        0.5,
        "contact effort: a landing foot has found the ground once the vertical force its joints' "
        "measured efforts imply exceeds this [N, for efforts in N m; in a servo's own unit, that "
        "unit per m: calibrate_contact] (a foot of the standing freegait hexapod carries about "
        '3 N; docs/hardware.md, "Contact without foot sensors").',
    )
    contact: str = param(
        "auto",
        "How a foot is found on the ground: sensors (the robot's foot sensors); effort (the "
        "vertical force its joints' efforts imply, above contact_load); position (its joints' "
        "positions alone: at rest, the foot stands above where its targets put it by more than "
        "contact_deflection, its servos giving way under load); auto: sensors where the robot "
        "has them, else effort where its efforts carry information (finite, not constant), "
        "else position (docs/hardware.md).",
    )
    contact_deflection: float = param(
        0.00005,
        "contact position: a landing foot at rest standing this far above where its joints' "
        "targets put it carries load [m] (the MuJoCo body's loaded feet stand 0.10 to 0.43 mm "
        "above their targets, a lifted one 0.05 mm below; calibrate_contact measures a robot's).",
    )
    rolling: bool = param(
        True,
        "Carry each standing foot's centre by how far its sphere rolls over the floor, so that "
        "the body goes where the plan takes it (our choice; off: the plan's points are the "
        "centres, and the MuJoCo body walks 5 % further than planned; docs/hardware.md).",
    )
    control_period: float = param(
        0.01,
        "Period of the legs' control (new joint targets from the inverse kinematics) and of the "
        "measurements [s] (a servo bus's 100 Hz; a ros2_control robot: joint_state_broadcaster's "
        "period, 1 / its update_rate).",
    )

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.contact not in CONTACT_MODES:
            raise ValueError(f"contact must be one of {CONTACT_MODES}, not {self.contact!r}")


class Joints(ABC):
    """A robot's 18 joints, in the order of ``freegait_msgs.description.JOINT_NAMES``, driven by
    position targets at its control rate.

    Attributes:
        period: its control period [s]: ``step`` lets this much of the robot's time pass.
    """

    period: float

    @abstractmethod
    def read(self) -> JointStates:
        """The joints as last measured."""

    @abstractmethod
    def command(self, position: np.ndarray) -> None:
        """Position targets, shape (18,) [rad], held until the next command."""

    @abstractmethod
    def step(self) -> float:
        """Let one control period pass with the targets commanded (wait for it); the robot's
        time after it [s]."""

    def motion(self, targets: np.ndarray) -> None:  # noqa: B027 (an optional hook)
        """A motion begins whose targets, one per control step, are ``targets``, shape (n, 18)
        (a controller that takes whole trajectories gets them at once)."""

    def contacts(self) -> np.ndarray | None:
        """shape (6,), bool: the feet its foot sensors find carrying load now; None (the
        default): no foot sensors (contact is then sensed from the joints' efforts or positions)."""
        return None

    def effort_flaw(self) -> str | None:
        """Why the joints' efforts carry no information about the load (a robot whose hardware
        exports no effort state, or one that never updates it), as a sentence; None: they do.
        By default from the last reading: none, or not finite."""
        effort = self.read().effort
        if effort is None:
            return "the joint states carry no efforts"
        if not np.all(np.isfinite(effort)):
            return "the joint states' efforts are not finite"
        return None

    def pose(self) -> tuple[np.ndarray, float] | None:
        """The body's position on the floor [m] and yaw [rad] in the world, where the robot is
        localised; None (the default): leg odometry measures its motion."""
        return None

    def begin_slice(self) -> None:  # noqa: B027 (an optional hook)
        """A slice's motion begins (the robot's own per-slice measurements restart)."""

    def status(self) -> dict[str, float | int]:
        """The robot's own figures for the driver's diagnostics (none by default)."""
        return {}

    def hold(self) -> None:
        """Hold every joint where it is now (an emergency stop)."""
        self.command(self.read().position)

    def close(self) -> None:  # noqa: B027 (an optional hook)
        """Let go of the robot (nothing by default)."""


def smooth(tau: np.ndarray) -> np.ndarray:
    """The minimum-jerk profile from 0 at ``tau`` = 0 to 1 at 1 (zero speed and acceleration at
    both ends), elementwise."""
    tau = np.clip(tau, 0.0, 1.0)
    # float_power is C's pow, as a float's ** is: numpy's ** 3 rounds differently in the last
    # bit, which would change the body's runs from those docs/hardware.md's tables measured
    return np.float_power(tau, 3) * (10.0 - 15.0 * tau + 6.0 * tau * tau)


def make_plan(params: SimHardwareParams) -> Hexapod:
    """The kinematic robot that plans a body's slices, reset to the seed's posture; a foot of it
    over a hole (the plan stands anywhere) is put on the nearest foothold, or kept up if there is
    none, since a body is set down on footholds."""
    plan = Hexapod(params.hexapod())
    plan.reset(seed=params.seed)
    over = plan.terrain.is_hole(plan.observe().feet)  # the plan starts at the origin
    if over.any():
        plan.relocate(plan.position, plan.yaw, over)
        plan.land([i + 1 for i in np.flatnonzero(over)])
    return plan


def leg_odometry(before: np.ndarray, after: np.ndarray) -> tuple[float, float, float]:
    """The body's planar motion (x [m], y [m], yaw [rad], in its frame at the start) that keeps
    the feet at ``before`` (shape (n, 2), body frame, at the start) where they stood, found at
    ``after`` (shape (n, 2), at the end): the rigid motion fitting the n >= 2 feet best (least
    squares)."""
    c0, c1 = before.mean(axis=0), after.mean(axis=0)
    h = (after - c1).T @ (before - c0)
    yaw = math.atan2(h[0, 1] - h[1, 0], h[0, 0] + h[1, 1])
    c, s = math.cos(yaw), math.sin(yaw)
    x, y = c0 - np.array([[c, -s], [s, c]]) @ c1
    return float(x), float(y), yaw


class JointHardware(Hardware):
    """The driver's hardware on a joint-level robot (``Joints``), its slices planned by a
    ``Hexapod`` (``plan``), its legs' kinematics those of ``legs`` (its description, whose URDF
    text is ``urdf``)."""

    Params = JointHardwareParams

    def __init__(
        self, params: JointHardwareParams, plan: Hexapod, joints: Joints, legs: Legs, urdf: str
    ) -> None:
        self.params, self.plan, self.joints, self.legs, self._urdf = (
            params,
            plan,
            joints,
            legs,
            urdf,
        )
        self.nominal = self.plan.nominal
        self.workspaces = self.plan.workspaces
        self.floor = -STAND_HEIGHT + legs.foot_radius  # foot centres on the floor, body frame
        self._loaded_at = np.full(6, -math.inf)  # when each foot last carried load [s, its time]
        self.sensing = "sensors" if joints.contacts() is not None else None  # known at the end
        self._down = ~plan.observe().lifted  # without sensors: the feet on the ground
        self._height = self._deflection = self._rise = np.zeros(6)  # contact position (_track)
        self._pose_estimate = (self.plan.position.copy(), self.plan.yaw)  # where odometry has it
        self.targets = self._planned()
        self._roll = np.zeros((6, 2))  # each foot's centre beside the plan's point (_rolled)
        self._commanded = legs.inverse(self.targets)  # the joint targets last commanded
        self._step_target = self._commanded.ravel()  # those of the last control step
        self._take_posture()
        self.joints.begin_slice()
        self._move(SETTLE, self.targets)
        self.sensing, self.sensing_why = self._sensing()
        self._start = self._pose()
        self._start_joints = self.joints.read().position
        self._start_feet = self.legs.forward(self._start_joints)
        self._supporting = ~self.plan.observe().lifted
        self._heading = 0.0
        self._cut = 0.0  # the plan's unblocked advance minus its advance [m]
        self.planned = 0.0  # the plan's advance of the last slice [m]
        self._in_slice = False  # land or lift began the slice under way

    # -- the joints ---------------------------------------------------------------------------

    def _feet(self) -> np.ndarray:
        """shape (6, 3): the feet measured now (the forward kinematics of the joints)."""
        return self.legs.forward(self.joints.read().position)

    def _sensing(self) -> tuple[str, str]:
        """How contact is sensed (``contact``: auto decides from what the robot gives, after the
        start's joint states), and why; HardwareError where the robot cannot give what
        ``contact`` asks for."""
        mode, flaw = self.params.contact, self.joints.effort_flaw()
        if self.sensing == "sensors" and mode in ("auto", "sensors"):
            return "sensors", "the robot's foot sensors"
        if mode == "sensors":
            raise HardwareError("contact sensors: the robot has no foot sensors (contact_topics)")
        if mode == "effort" and flaw:
            raise HardwareError(f"contact effort: {flaw}; set contact to position or auto")
        if mode == "effort" or (mode == "auto" and not flaw):
            return "effort", "the joints' efforts (they vary: measured)"
        self._track(self.targets[:, 2])
        return "position", f"the joints' positions ({flaw})" if flaw else "the joints' positions"

    def _track(self, planned_z: np.ndarray) -> None:
        """contact position, at every control step: each foot's height now, its rise over the
        step and how far it stands above ``planned_z`` (shape (6,), its target's height) [m]."""
        z = self.legs.forward(self.joints.read().position)[:, 2]
        self._rise, self._height, self._deflection = z - self._height, z, z - planned_z

    def contact_signals(self) -> dict[str, np.ndarray]:
        """shape (6,) each: what contact is sensed from now, per foot: ``load``, the vertical
        force the joints' efforts imply [their unit times m^-1: N for N m] (where the robot
        gives finite efforts), and ``deflection``, how far the foot stands above where its joints'
        targets put it [m]."""
        state = self.joints.read()
        target = self.legs.forward(self._step_target)[:, 2]
        out = {"deflection": self.legs.forward(state.position)[:, 2] - target}
        if state.effort is not None and np.all(np.isfinite(state.effort)):
            out["load"] = self.legs.foot_forces(state.position, state.effort)[:, 2]
        return out

    def _sense(self) -> np.ndarray:
        """shape (6,): the feet carrying load now: the foot sensors'; the vertical force the
        joints' efforts imply above ``contact_load``; or, at rest (risen less than
        ``contact_deflection`` in the last control step), standing more than that above their
        targets."""
        if self.sensing == "sensors":
            return self.joints.contacts()
        if self.sensing == "effort":
            state = self.joints.read()
            loads = self.legs.foot_forces(state.position, state.effort)[:, 2]
            return loads > self.params.contact_load
        bar = self.params.contact_deflection
        return (self._deflection > bar) & (np.abs(self._rise) < bar)

    def _contact(self, now: float) -> np.ndarray:
        """shape (6,): the feet that read as on the ground: with sensors, those that carried load
        within ``contact_memory``; without, those landed on the ground and not lifted since."""
        if self.sensing != "sensors":
            return self._down.copy()
        return now - self._loaded_at <= self.params.contact_memory

    def _pose(self) -> tuple[np.ndarray, float]:
        """The body's position on the floor [m] and yaw [rad] in the world: localised, or as leg
        odometry has it."""
        return self.joints.pose() or self._pose_estimate

    def _planned(self) -> np.ndarray:
        """shape (6, 3): the plan's feet in the body frame, lifted ones ``step_height`` up."""
        state = self.plan.observe()
        z = np.where(state.lifted, self.floor + self.params.step_height, self.floor)
        return np.column_stack([state.feet, z])

    def _move(self, seconds: float, end: np.ndarray, swing: np.ndarray | None = None) -> None:
        """Let ``seconds`` pass, the feet's targets going from ``targets`` to ``end`` on the
        minimum-jerk profile, the ``swing`` feet (shape (6,), bool) lifted ``step_height`` in the
        first quarter and held there; new joint targets every control period, contact sensed at
        the same rate. The motion's inverse kinematics is solved for all its control steps in one
        numpy call, before the body moves: a target out of reach refuses the motion (ValueError)
        before it starts."""
        controls = max(1, round(seconds / self.joints.period))
        tau = (np.arange(1, controls + 1) / controls)[:, None]
        start = self.targets
        path = start + smooth(tau[:, :, None]) * (end - start)
        if swing is not None:
            path[:, swing, 2] = self.floor + self.params.step_height * smooth(4.0 * tau)
        feet = path + self._rolled(path, start, end, swing, tau)
        angles = self.legs.inverse(feet).reshape(controls, -1)
        self.targets, self._commanded = end, angles[-1]
        self.joints.motion(angles)
        for target, planned in zip(angles, feet, strict=True):
            self.joints.command(target)
            self._step_target = target
            now = self.joints.step()
            if self.sensing == "sensors":
                self._loaded_at[self._sense()] = now
            elif self.sensing == "position":
                self._track(planned[:, 2])
            if self.on_joints is not None:
                self.on_joints()

    def _rolled(self, path, start, end, swing, tau) -> np.ndarray:
        """shape (controls, 6, 3): where each foot's centre is carried beside the plan's point
        along ``path`` (``rolling``): a foot on the floor from ``start`` to ``end`` rolls, and is
        carried by how far its sphere has rolled since it came down, so that it stands where the
        plan has it and the body goes where the plan takes it; a foot that leaves the floor or
        comes down sheds what it had rolled on the way."""
        offset = np.zeros_like(path)
        offset[..., :2] = self._roll
        if not self.params.rolling:
            return offset
        standing = (np.abs(start[:, 2] - self.floor) < 1e-9) & (
            np.abs(end[:, 2] - self.floor) < 1e-9
        )
        if swing is not None:
            standing &= ~swing
        offset[:, ~standing, :2] *= 1.0 - smooth(tau)[:, :, None]
        if standing.any():  # how far each stance foot rolls, from the plan's angles
            angles = self.legs.inverse(path + offset)
            before = np.concatenate([self._commanded.reshape(1, 6, 3), angles[:-1]])
            rolled = np.cumsum(self.legs.rolling(before, angles), axis=0)
            offset[:, standing, :2] += rolled[:, standing]
        self._roll = offset[-1, :, :2]
        return offset

    def _take_posture(self) -> None:
        """Carry the feet to the plan's first posture, where they stand away from it: a tripod at
        a time, lifted, carried through the air and landed (nothing moves where they stand
        there already, as a body set down in the plan's posture does)."""
        off = np.hypot(*(self._feet() - self.targets)[:, :2].T) > POSTURE_TOLERANCE
        if not off.any():
            return
        self.targets, self._commanded = self._feet(), self.joints.read().position  # from there
        for tripod in TRIPODS:
            legs = np.zeros(6, dtype=bool)
            legs[[leg - 1 for leg in tripod]] = True
            end = self.targets.copy()
            end[legs, :2] = self._planned()[legs, :2]
            end[legs, 2] = self.floor + self.params.step_height
            self._move(self.params.slice_duration, end, legs)
            end[legs, 2] = self._planned()[legs, 2]  # down, but where the plan has a leg up
            self._move(self.params.landing_duration, end)

    def calibrate(self, hold: float = 0.5) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Measure what contact is sensed from (``contact_signals``) on the robot standing and
        lifting: standing on six feet for ``hold`` [s], then each tripod lifted ``step_height``
        where it stands for ``hold`` and set down again. Per signal, shape (6,) each: every
        foot's smallest value while on the ground (loaded: standing, or while the other tripod
        was up) and its largest while lifted, over the control steps of the holds."""
        steps = max(1, round(hold / self.joints.period))
        low, high = {}, {}

        def measure(lifted: np.ndarray) -> None:
            for _ in range(steps):
                self._move(self.joints.period, self.targets)
                for name, value in self.contact_signals().items():
                    low.setdefault(name, np.full(6, np.inf))
                    high.setdefault(name, np.full(6, -np.inf))
                    low[name][~lifted] = np.minimum(low[name], value)[~lifted]
                    high[name][lifted] = np.maximum(high[name], value)[lifted]

        standing = self.targets.copy()
        measure(np.zeros(6, dtype=bool))
        for tripod in TRIPODS:
            legs = np.zeros(6, dtype=bool)
            legs[[leg - 1 for leg in tripod]] = True
            up = standing.copy()
            up[legs, 2] += self.params.step_height
            self._move(self.params.landing_duration, up)
            self._move(SETTLE, up)
            measure(legs)
            self._move(self.params.landing_duration, standing)
            self._move(SETTLE, standing)
        return {name: (low[name], high[name]) for name in low}

    # -- the hardware interface ---------------------------------------------------------------

    def description(self) -> str:
        return self._urdf

    def joint_states(self) -> JointStates:
        return self.joints.read()

    def _begin(self) -> None:
        """A slice's first land or lift: the plan is put where the body stands and told which
        feet found no ground (its footholds on the body's floor); the robot's own slice figures
        start afresh."""
        if not self._in_slice:
            self.plan.relocate(*self._pose(), ~self._contact(self.joints.read().time))
            self.joints.begin_slice()
            self._in_slice = True

    def read(self) -> Reading:
        feet = self._feet()[:, :2]
        return Reading(feet=feet, contact=self._contact(self.joints.read().time),
                       twist=self.plan.twist)  # fmt: skip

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
        while waited < LAND_TIMEOUT and not self._sense()[landing].all():
            self._move(self.params.control_period, end)
            waited += self.params.control_period
        self._down |= landing & self._sense()

    def lift(self, legs: list[int]) -> None:
        """The slice's motion: supporters back by the planned advance, steppers through the air to
        their landing points, over ``slice_duration``."""
        self._begin()
        self._start, self._heading = self._pose(), self.plan.observe().heading
        self._start_joints = self.joints.read().position
        self._start_feet = self.legs.forward(self._start_joints)
        _, advance, _, _, info = self.plan.lift(legs)
        self._cut = float(info["unblocked_advance"] - advance)
        self.planned = float(advance)  # the kinematic model's advance for the same command
        swing = np.zeros(6, dtype=bool)
        swing[[leg - 1 for leg in legs]] = True
        self._supporting = ~swing & self._contact(self.joints.read().time)
        self._down &= ~swing
        self._move(self.params.slice_duration, self._planned(), swing)

    def advance(self) -> Motion:
        """The body's measured motion since ``lift``, its advance along the heading; the plan's
        cut added to it as the unblocked advance (so the slice counts as blocked when the plan's
        was). Localised, from the poses; else from the supporting feet (leg odometry)."""
        self._in_slice = False
        localised = self.joints.pose()
        if localised is not None:
            (p0, yaw0), (p1, yaw1) = self._start, localised
            (wx, wy), c, s = p1 - p0, math.cos(yaw0), math.sin(yaw0)
            dx, dy = float(c * wx + s * wy), float(-s * wx + c * wy)  # numbers, not numpy's
            dyaw = (yaw1 - yaw0 + math.pi) % (2.0 * math.pi) - math.pi
        else:
            stood = self._supporting & self._contact(self.joints.read().time)
            now = self.joints.read().position
            rolled = self.legs.rolling(self._start_joints, now)[stood]  # the feet rolled too
            before, after = self._start_feet[stood, :2] + rolled, self._feet()[stood, :2]
            dx, dy, dyaw = leg_odometry(before, after)
            (px, py), yaw = self._start
            c, s = math.cos(yaw), math.sin(yaw)
            self._pose_estimate = (np.array([px + c * dx - s * dy, py + s * dx + c * dy]),
                                   yaw + dyaw)  # fmt: skip
        along = max(dx * math.cos(self._heading) + dy * math.sin(self._heading), 0.0)
        return Motion(along, along + self._cut, (dx, dy, dyaw))

    def set_twist(self, vx: float, vy: float, wz: float) -> None:
        self.plan.set_velocity(vx, vy, wz)

    def status(self) -> dict[str, float | int]:
        return self.joints.status()

    def emergency_stop(self) -> None:
        """Hold every joint where it is."""
        self.joints.hold()

    def close(self) -> None:
        self.joints.close()
