"""The hardware interface backed by the simulator core: the driver node runs end to end on it.
Pure Python + numpy."""

from __future__ import annotations

from dataclasses import dataclass, fields

from freegait_driver.hardware import Hardware, Motion, Reading
from freegait_msgs.description import JointStates, Legs, urdf_path
from freegait_msgs.params import param
from freegait_sim.hexapod import Hexapod, HexapodParams


@dataclass(frozen=True)
class SimHardwareParams(HexapodParams):
    """The simulated robot's parameters (``HexapodParams``, the sim node's) and its seed."""

    seed: int = param(0, "Seed of the simulated robot (initial posture, random terrain, headings).")

    def hexapod(self) -> HexapodParams:
        return HexapodParams(**{f.name: getattr(self, f.name) for f in fields(HexapodParams)})


class SimHardware(Hardware):
    """A ``Hexapod`` as the driver's hardware: ``land`` and ``lift`` are the two halves of its
    slice (``Hexapod.land``, ``Hexapod.lift``), ``advance`` reports the body's motion of the
    slice they made; its joints are the inverse kinematics of its feet in the robot's
    description (``description``: a URDF's text; None: the freegait hexapod's)."""

    Params = SimHardwareParams

    @classmethod
    def connect(cls, params, node, description: str | None) -> SimHardware:
        return cls(params, description)

    def __init__(self, params: SimHardwareParams, description: str | None = None) -> None:
        self._description = description or urdf_path().read_text()
        self.legs = Legs(self._description)
        self.sim = Hexapod(params.hexapod())
        self.sim.reset(seed=params.seed)
        self.nominal = self.sim.nominal
        self.workspaces = self.sim.workspaces
        self._motion: Motion | None = None

    def description(self) -> str:
        return self._description

    def joint_states(self) -> JointStates | None:
        state = self.sim.observe()
        return self.legs.kinematic(state.feet, state.lifted)

    def read(self) -> Reading:
        state = self.sim.observe()
        return Reading(feet=state.feet, contact=~state.lifted, twist=self.sim.twist)

    def land(self, legs: list[int]) -> None:
        self.sim.land(legs)

    def lift(self, legs: list[int]) -> None:
        _, advance, _, _, info = self.sim.lift(legs)
        self._motion = Motion(advance, info["unblocked_advance"], info["twist"])

    def advance(self) -> Motion:
        motion, self._motion = self._motion, None
        return motion

    def set_twist(self, vx: float, vy: float, wz: float) -> None:
        self.sim.set_velocity(vx, vy, wz)

    def emergency_stop(self) -> None:
        """Nothing moves in the sim between slices: nothing to stop."""
