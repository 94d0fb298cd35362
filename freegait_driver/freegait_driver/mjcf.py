"""mjcf: the MuJoCo body (``models/hexapod.xml``) generated from the robot's URDF (the freegait
hexapod's, ``freegait_msgs``' ``urdf/hexapod.urdf``), so that the robot is described once.

    mjcf [--urdf FILE] [--out FILE]     # default: the package's URDF, to standard output

From the URDF come the body's box and mass, each leg's mount (the hip and its yaw), links
(lengths, radii, masses), joints (axes, limits, damping, the servo's effort as the actuators'
torque limit) and foot spheres; what URDF does not describe is MuJoCo's and stays here: the
servos' stiffness and rotor inertia, the contacts, the floor and the time step.
``freegait_driver/test/test_description.py`` checks that the installed model is this command's
output and that the two models agree.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from urdf_parser_py.urdf import Box, Cylinder, Sphere

from freegait_msgs.description import (
    PARTS,
    STAND_HEIGHT,
    DescriptionError,
    Legs,
    _parse,
    urdf_path,
)
from freegait_msgs.robot import LEGS

HEADER = """<!--
  The freegait hexapod as a physical body, for MuJoCo: generated from the robot's URDF
  (freegait_msgs/urdf/hexapod.urdf, whose comment gives its geometry, masses and servos) by
  `ros2_ws/run freegait_driver mjcf --out freegait_driver/freegait_driver/models/hexapod.xml`;
  edit the URDF, or mjcf.py for what follows, and run it again. Body frame REP 103: x forward,
  y left, z up; SI units, angles in degrees (compiler).

  The servos by their data sheet (ROBOTIS AX-12A e-Manual, at 12 V: stall torque 1.5 N m,
  no-load speed 59 rpm = 6.18 rad/s; no gear backlash given, none modelled): each joint is
  driven by a position actuator, the servo's position loop, its torque limited to the URDF's
  effort, the stall torque, and the joint carries the URDF's damping, the stall torque over the
  no-load speed (0.242718 N m s / rad, the motor's back EMF), so that the torque the servo gives
  falls on the data sheet's speed-torque line, from 1.5 N m at rest to none at 6.18 rad/s
  (freegait_driver/test/test_mujoco_hardware.py measures both on the model). MuJoCo's own
  (freegait_driver/freegait_driver/mjcf.py): the servo's reflected rotor inertia (armature
  0.005 kg m^2) and its position loop's gains (our choice): stiffness 20 N m / rad, and a
  derivative 0.39 N m s / rad inside the torque limit, so that with the back EMF the loop is
  critically damped, 2 sqrt(20 * 0.005) = 0.63 (on the back EMF alone the legs ring and, at
  moments, fewer than three feet carry the body; docs/hardware.md). The feet's
  contacts are stiffer than MuJoCo's default (solref time constant 0.004 s, twice the timestep,
  against 0.02 s: a foot of 5 g under a tripod's load sank 2-3 mm into the floor), with a
  sliding friction of 1.0 (rubber foot pads on a floor). Only the feet and the body touch the
  floor (a body touching it is a fall); the legs' links collide with nothing.
-->
<mujoco model="freegait_hexapod">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast"/>

  <default>
    <joint type="hinge" armature="0.005"/>
    <position kp="20" kv="0.39" inheritrange="1"/>
    <default class="link">
      <geom type="capsule" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1"/>
    </default>
    <default class="foot">
      <geom type="sphere" contype="1" conaffinity="0" solref="0.004 1"
            friction="1.0 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
    </default>
  </default>

  <worldbody>
    <!-- a flat floor; on a terrain with holes mujoco_body.floor_with_holes makes it a height field
         of the terrain's cells -->
    <geom name="floor" type="plane" size="5 5 0.1" contype="1" conaffinity="1"/>
"""


def _number(x: float) -> str:
    """A length, mass or torque as the URDF gives it (at most six decimals)."""
    return f"{x:.6f}".rstrip("0").rstrip(".") if x else "0"


def _degrees(radians: float) -> str:
    return f"{math.degrees(radians):.4f}"


def _only(elements, kind, where: str):
    """The one geometry of ``kind`` among a link's visuals or collisions."""
    found = [e.geometry for e in elements if isinstance(e.geometry, kind)]
    if len(found) != 1:
        raise DescriptionError(f"{where}: needs one {kind.__name__.lower()}, has {len(found)}")
    return found[0]


def generate(text: str) -> str:
    """The MJCF of the URDF ``text``."""
    robot, legs = _parse(text), Legs(text)
    links = {link.name: link for link in robot.links}
    joints = {joint.name: joint for joint in robot.joints}
    base = links[legs.base]
    box = _only(base.visuals, Box, legs.base)
    out = [HEADER]
    out.append(
        f'    <body name="{legs.base}" pos="0 0 {_number(STAND_HEIGHT)}">\n'
        '      <freejoint name="root"/>\n'
        f'      <geom name="body" type="box" size="{" ".join(_number(v / 2) for v in box.size)}" '
        f'mass="{_number(base.inertial.mass)}"\n'
        '            contype="1" conaffinity="0" rgba="0.7 0.5 0.2 1"/>\n'
    )
    for leg, chain in zip(LEGS, legs.joints, strict=True):
        out.append(f"      <!-- leg {leg}, its hip turned {_degrees(chain[0].yaw)} deg -->\n")
        indent = "      "
        for part, joint in zip(PARTS, chain, strict=True):
            x, y, z = joint.xyz
            frame = f'pos="{_number(x)} {_number(y)} {_number(z)}"'
            if part == "coxa":
                frame += f' euler="0 0 {_degrees(joint.yaw)}"'
            link = links[f"leg{leg}_{part}_link"]
            cylinder = _only(link.visuals, Cylinder, link.name)
            axis = [0, 0, 0]
            axis[2 if part == "coxa" else 1] = int(joint.sign)
            damping = joints[joint.name].dynamics.damping if joints[joint.name].dynamics else 0.0
            out.append(
                f'{indent}<body name="{link.name}" {frame}>\n'
                f'{indent}  <joint name="{joint.name}" axis="{" ".join(map(str, axis))}" '
                f'range="{_degrees(joint.lower)} {_degrees(joint.upper)}" '
                f'damping="{_number(damping)}"/>\n'
                f'{indent}  <geom class="link" fromto="0 0 0 {_number(cylinder.length)} 0 0" '
                f'size="{_number(cylinder.radius)}" mass="{_number(link.inertial.mass)}"/>\n'
            )
            indent += "  "
        foot = links[f"leg{leg}_foot"]
        sphere = _only(foot.collisions, Sphere, foot.name)
        (at,) = [j.origin.xyz for j in robot.joints if j.child == foot.name]
        at = f"{_number(at[0])} 0 {_number(at[2])}"
        out.append(
            f'{indent}<geom name="{foot.name}" class="foot" pos="{at}" '
            f'size="{_number(sphere.radius)}" mass="{_number(foot.inertial.mass)}"/>\n'
            f'{indent}<site name="{foot.name}" pos="{at}"/>\n'
        )
        for _ in PARTS:
            indent = indent[:-2]
            out.append(f"{indent}</body>\n")
    out.append("    </body>\n  </worldbody>\n\n  <actuator>\n")
    for chain in legs.joints:
        for joint in chain:
            limit = _number(joint.effort)
            out.append(
                f'    <position name="{joint.name}" joint="{joint.name}" '
                f'forcerange="-{limit} {limit}"/>\n'
            )
    out.append("  </actuator>\n</mujoco>\n")
    return "".join(out)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="mjcf", description=__doc__.split("\n\n")[0])
    parser.add_argument("--urdf", type=Path, help="the URDF (default: the freegait hexapod's)")
    parser.add_argument("--out", type=Path, help="the MJCF file to write (default: print it)")
    args = parser.parse_args(argv)
    try:
        text = generate((args.urdf or urdf_path()).read_text())
    except (OSError, DescriptionError) as exc:
        print(f"mjcf: {exc}", file=sys.stderr)
        return 1
    if args.out is None:
        sys.stdout.write(text)
    else:
        args.out.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
