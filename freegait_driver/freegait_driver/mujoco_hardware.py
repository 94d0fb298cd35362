"""The hardware interface on the MuJoCo body (``mujoco_body``): ``JointHardware`` over the body's
joints (``MujocoJoints``), the kinematic robot planning each slice, the physical body executing it
and measured. Pure Python + numpy + ``mujoco``.

SPEC §1, a physical body: the balance mechanism is the *plan* for the supporting legs; the reward
is the body's *measured* advance. Its joints are driven through its position actuators every
``control_period``, and MuJoCo says what happened: where the feet are, which carry load (its
feet's contact forces: the body has foot sensors), how far the body went (its pose: it is
localised). The body stops at every slice: at 0.2 s slices and shorter its deceleration tips it
onto two feet and the driver stops, at 1 s (the default) every foot that should carry load does
(docs/hardware.md, "The hexapod as a physical body"). Where the terrain has holes the body's floor
has them too (``mujoco_body.floor_with_holes``).

Safety is measured, not assumed (``Safety``): over each slice, every ``control_period``, the
static stability margin of the feet on the ground (those that carried load within
``contact_memory``: a foot rocks off its load for a moment, see ``Safety``), the body's tilt and
height, each supporting foot's slip; a fall (the body touching the floor, or a tilt beyond
``fall_tilt``) is counted, and so are the moments on fewer than three loaded feet.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import mujoco
import numpy as np

from freegait_driver.joint_hardware import JointHardware, JointHardwareParams, Joints, make_plan
from freegait_driver.mujoco_body import Body
from freegait_driver.robot import DriverRobot
from freegait_msgs.description import JointStates, Legs, urdf_path
from freegait_msgs.params import param


@dataclass(frozen=True)
class MujocoHardwareParams(JointHardwareParams):
    """The plan's and the legs' parameters (``JointHardwareParams``) and the body's."""

    contact_force: float = param(
        0.05,
        "Normal force above which a foot counts as on the ground [N] (our choice, under 2 % of "
        "the 3 N a foot of the standing body carries: at 0.5 N a foot on the floor under a light "
        "load read as lifted and stopped the driver in 9 of 20 runs of random stable commands; "
        "docs/hardware.md).",
    )
    fall_tilt: float = param(
        0.5, "Tilt of the body beyond which it counts as a fall [rad] (our choice: about 30 deg)."
    )


@dataclass
class Safety:
    """What the body did, measured every ``control_period``: over the last slice (``margin``:
    the smallest static stability margin [m] of the feet on the ground, those that carried load
    within ``contact_memory``, -inf on fewer than three; ``tilt`` the largest [rad]; ``height``
    the lowest [m]; ``slip`` the largest horizontal travel of a foot that stayed on the ground
    [m]) and over the run (``falls``, ``min_margin``, ``max_tilt``, ``max_slip``, and ``rocks``:
    the control steps on fewer than three loaded feet).

    Why the feet of ``contact_memory`` and not those loaded at the instant: at 0.4 s slices,
    0.11 to 0.15 s into a tripod's swing, when the swinging legs have just been lifted fast, the
    body rocks onto two feet of the supporting tripod for one control step, the third 0.03 to 0.3
    mm off the floor and unloaded while the centre of mass stays 16 to 27 mm inside the three feet's
    triangle (measured on random headings, seeds 3 and 5 of 0-7): a moment of a dynamic rock, not
    a loss of support. Counted from the loaded feet alone, that moment made the smallest margin
    -inf in runs with no fall; it is counted in ``rocks`` instead."""

    margin: float = math.inf
    tilt: float = 0.0
    height: float = math.inf
    slip: float = 0.0
    falls: int = 0
    rocks: int = 0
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
            "run_rocks": self.rocks,
        }


class MujocoJoints(Joints):
    """The body's 18 joints behind its position actuators, with its foot sensors (the feet's
    contact forces above ``contact_force``), its pose, and its safety measured every control
    step."""

    def __init__(self, body: Body, params: MujocoHardwareParams) -> None:
        self.body, self.params = body, params
        model = body.model
        self._per_control = max(1, round(params.control_period / model.opt.timestep))
        self.period = self._per_control * model.opt.timestep
        self.safety = Safety()
        self.watch: Callable[[Body, np.ndarray], None] | None = None
        """Told ``watch(body, contact)`` at every control step, after the safety figures (a
        picture's frames)."""
        self._contact = np.zeros(6, dtype=bool)  # the foot sensors, read at every step
        self._loaded_at = np.full(6, -math.inf)  # when each foot last carried load [s]
        self.begin_slice()

    def read(self) -> JointStates:
        d = self.body.data
        return JointStates(
            time=d.time,
            position=d.qpos[self.body.qpos].copy(),
            velocity=d.qvel[self.body.dof].copy(),
            effort=d.actuator_force.copy(),
        )

    def command(self, position: np.ndarray) -> None:
        self.body.data.ctrl[:] = position

    def step(self) -> float:
        data = self.body.data
        mujoco.mj_step(self.body.model, data, self._per_control)
        contact = self._contact = self.body.contact_forces() > self.params.contact_force
        self._loaded_at[contact] = data.time
        self._grounded &= contact
        moved = np.hypot(*(data.site_xpos[self.body.sites][:, :2] - self._planted).T)
        slip = float(moved[self._grounded].max()) if self._grounded.any() else 0.0
        self._measure(contact, slip)
        if self.watch is not None:
            self.watch(self.body, contact)
        return data.time

    def contacts(self) -> np.ndarray:
        return self._contact

    def pose(self) -> tuple[np.ndarray, float]:
        d = self.body.data
        xmat = d.xmat[self.body.base].reshape(3, 3)
        return d.xpos[self.body.base][:2].copy(), math.atan2(xmat[1, 0], xmat[0, 0])

    def begin_slice(self) -> None:
        """The slice's safety figures start afresh; a foot's slip is measured from where the feet
        that carry load stand now, while each stays on the ground."""
        self.safety.new_slice()
        self._grounded = self.body.contact_forces() > self.params.contact_force
        self._planted = self.body.data.site_xpos[self.body.sites][:, :2].copy()

    def _measure(self, contact: np.ndarray, slip: float) -> None:
        s, body = self.safety, self.body
        ground = body.data.time - self._loaded_at <= self.params.contact_memory
        margin, tilt, height = body.stability_margin(ground), body.tilt(), body.height()
        s.rocks += int(contact.sum() < 3)
        s.margin, s.tilt, s.height = min(s.margin, margin), max(s.tilt, tilt), min(s.height, height)
        s.slip = max(s.slip, slip)
        s.min_margin, s.max_tilt = min(s.min_margin, margin), max(s.max_tilt, tilt)
        s.max_slip = max(s.max_slip, slip)
        down = body.body_on_floor() or tilt > self.params.fall_tilt
        s.falls += int(down and not s.fallen)
        s.fallen = down

    def status(self) -> dict[str, float | int]:
        return self.safety.values()

    def hold(self) -> None:
        self.body.data.ctrl[:] = self.body.data.qpos[self.body.qpos]


class MujocoHardware(JointHardware):
    """The MuJoCo body as the driver's hardware (``JointHardware`` over ``MujocoJoints``), its
    slices planned by a ``Hexapod``, its legs' kinematics the freegait hexapod's URDF's (the
    body's model is generated from it), set down in the plan's first posture."""

    Params = MujocoHardwareParams

    @classmethod
    def connect(cls, params, node, description: str | None) -> MujocoHardware:
        if description is not None:
            raise ValueError(
                "hardware mujoco is the freegait hexapod's body: leave robot_description empty"
            )
        return cls(params)

    def __init__(self, params: MujocoHardwareParams, body: Body | None = None) -> None:
        plan = make_plan(params)
        urdf = urdf_path().read_text()
        self.body = body or Body(terrain=plan.terrain)
        super().__init__(params, plan, MujocoJoints(self.body, params), Legs(urdf), urdf)
        self.joints.safety = Safety()  # the figures of the commanded slices, not of the settling

    def _take_posture(self) -> None:
        """A simulated body is set down in the plan's first posture."""
        self.body.stand(self.legs.inverse(self.targets))

    @property
    def safety(self) -> Safety:
        return self.joints.safety

    @property
    def watch(self) -> Callable[[Body, np.ndarray], None] | None:
        return self.joints.watch

    @watch.setter
    def watch(self, watch: Callable[[Body, np.ndarray], None] | None) -> None:
        self.joints.watch = watch


class MujocoRobot:
    """The driver's robot on the MuJoCo body, with the kinematic ``Hexapod``'s ``reset``, for the
    in-process harness (``freegait_lab.experiment``: ``--robot mujoco``): each ``reset``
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
