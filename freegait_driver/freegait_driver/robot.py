"""The driver's robot: the contract's robot over any ``Hardware``, with the stability interlock.
Pure Python + numpy (no ROS).

It has ``Hexapod``'s API (``observe``, ``step``, ``hold``, ``set_velocity``, ``position``, ``yaw``,
``counters``, ``nominal``, ``workspaces``), so the robot node of the sim (``RobotNode``) carries
it over the topics unchanged. What it adds to the hardware is everything a controller must not
be able to get wrong: the slice count, the leg states and their rear margins, the interlock, the
odometry.
"""

from __future__ import annotations

import math

import numpy as np

from freegait_driver.hardware import Hardware, HardwareError, Reading
from freegait_msgs.robot import LEGS, NEIGHBOURS, is_stable, unstable_pairs
from freegait_msgs.workspace import rear_margins, support_twist
from freegait_sim.hexapod import LegStates, held_info


class UnstableReadingError(HardwareError):
    """The hardware reports two neighbouring legs in the air: it was stopped."""


class DriverRobot:
    """Slices of a real (or simulated) hexapod through its ``Hardware``.

    The interlock: a command that puts two neighbours in the air is refused and the robot holds
    (counted ``rejected_unstable``); a lift next to a leg still in the air (one that found no
    foothold) is cancelled (``cancelled_lifts``); the hardware is only asked for configurations
    that obey the stability rule given its latest reading, and a reading that breaks it stops the
    robot (``emergency_stop``, ``UnstableReadingError``), as does any ``HardwareError`` the
    hardware raises in a slice.
    """

    def __init__(self, hardware: Hardware) -> None:
        self.hardware = hardware
        self.nominal = hardware.nominal
        self.workspaces = hardware.workspaces
        self._slice = 0
        self._heading = 0.0  # the direction of the last twist with a linear part [rad]
        self._position = np.zeros(2)
        self._yaw = 0.0
        self._counters = dict.fromkeys(
            ("rejected_unstable", "held", "blocked", "cancelled_lifts"), 0
        )
        self._track_heading(hardware.read().twist)

    # -- Hexapod's API ------------------------------------------------------------------------

    def observe(self) -> LegStates:
        reading = self._read()
        feet = reading.feet
        v, w = support_twist(reading.twist, self._heading, feet)
        return LegStates(
            slice=self._slice,
            heading=self._heading,
            turn=w,
            standing=not any(reading.twist),
            lifted=~reading.contact,
            feet=feet.copy(),
            rear_margin=rear_margins(self.workspaces, feet - self.nominal, feet, v, w),
        )

    def step(self, up) -> tuple[LegStates, float, bool, bool, dict]:
        try:
            return self._step(up)
        except UnstableReadingError:
            raise  # stopped already
        except HardwareError:
            self.stop()
            raise

    def _step(self, up) -> tuple[LegStates, float, bool, bool, dict]:
        up = np.asarray(up, dtype=bool).reshape(-1)
        if up.shape != (6,):
            raise ValueError(f"step: expected 6 leg values, got {up.shape[0]}")
        if not is_stable(up):
            self._counters["rejected_unstable"] += 1
            pairs = ", ".join(f"{a}-{b}" for a, b in unstable_pairs(up))
            return self.hold(f"unstable command: neighbours {pairs} both up", count=False)
        lifted = ~self._read().contact
        down = [LEGS[i] for i in np.flatnonzero(lifted & ~up)]
        if down:
            self.hardware.land(down)
            lifted = ~self._read().contact
        stuck = [leg for leg in down if lifted[leg - 1]]
        lifts = [LEGS[i] for i in np.flatnonzero(up & ~lifted)]
        cancelled = [leg for leg in lifts if any(lifted[n - 1] for n in NEIGHBOURS[leg])]
        self._counters["cancelled_lifts"] += len(cancelled)
        lifts = [leg for leg in lifts if leg not in cancelled]
        after = lifted.copy()
        after[[leg - 1 for leg in lifts]] = True
        if not is_stable(after):  # cannot happen given the checks above: the last line of defence
            self.stop()
            raise UnstableReadingError(f"refusing to lift {lifts}: would leave {after} in the air")
        self.hardware.lift(lifts)
        motion = self.hardware.advance()
        self._counters["blocked"] += int(motion.blocked)
        self._end_slice(motion.twist)
        info = {
            "advance": motion.advance,
            "unblocked_advance": motion.unblocked_advance,
            "blocked": motion.blocked,
            "held": False,
            "rejected": None,
            "stuck": stuck,
            "cancelled": cancelled,
            "twist": motion.twist,
            "executed": up.tolist(),
            "status": self.hardware.status(),
        }
        return self.observe(), motion.advance, False, False, info

    def hold(self, reason: str, count: bool = True) -> tuple[LegStates, float, bool, bool, dict]:
        """Let a slice pass with no leg moved (refused, or no command in time): nothing lands,
        nothing lifts, the body stays."""
        self._counters["held"] += 1
        self.hardware.lift([])
        self.hardware.advance()
        self._end_slice((0.0, 0.0, 0.0))
        return self.observe(), 0.0, False, False, held_info(reason)

    def set_velocity(self, vx: float, vy: float, wz: float = 0.0) -> None:
        """The walking command from the next slice on. Raises ValueError for a twist that is not
        finite, or that the hardware refuses (too fast for it); nothing changes then."""
        if not all(math.isfinite(x) for x in (vx, vy, wz)):
            raise ValueError(f"velocity ({vx}, {vy}, {wz}) is not finite")
        self.hardware.set_twist(float(vx), float(vy), float(wz))

    def stop(self) -> None:
        """Emergency stop: every motion of the hardware stops now."""
        self.hardware.emergency_stop()

    @property
    def position(self) -> np.ndarray:
        """Body position in the odometry frame, shape (2,) [m]."""
        return self._position.copy()

    @property
    def yaw(self) -> float:
        """Body yaw in the odometry frame [rad], unwrapped."""
        return self._yaw

    @property
    def counters(self) -> dict[str, int | float]:
        """The interlock's counters and the hardware's own figures (``Hardware.status``)."""
        return dict(self._counters) | self.hardware.status()

    # -- internals ----------------------------------------------------------------------------

    def _read(self) -> Reading:
        reading = self.hardware.read()
        if not is_stable(~reading.contact):
            self.stop()
            pairs = unstable_pairs(~reading.contact)
            raise UnstableReadingError(
                f"the hardware reports neighbours {pairs} in the air: stopped"
            )
        return reading

    def _track_heading(self, twist: tuple[float, float, float]) -> None:
        if twist[0] or twist[1]:
            self._heading = math.atan2(twist[1], twist[0])

    def _end_slice(self, twist: tuple[float, float, float]) -> None:
        """Count the slice and integrate its measured motion (x, y, yaw in the body frame at its
        start) into the pose: the exact arc of a constant twist."""
        x, y, theta = twist
        if abs(theta) > 1e-12:
            a, b = math.sin(theta) / theta, (1.0 - math.cos(theta)) / theta
            # (x, y) is the first-order displacement v s; the arc bends it
            x, y = a * x - b * y, b * x + a * y
        c, n = math.cos(self._yaw), math.sin(self._yaw)
        self._position = self._position + np.array([c * x - n * y, n * x + c * y])
        self._yaw += theta
        self._slice += 1
        self._track_heading(self.hardware.read().twist)
