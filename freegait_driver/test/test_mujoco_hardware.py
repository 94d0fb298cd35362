"""The hardware interface on the MuJoCo body: the driver's robot walks it, the measured advance
follows the plan, safety is measured (a fall is counted, a body tipped onto two feet stops the
driver), and its parameters are in driver_mujoco.yaml."""

import dataclasses
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from freegait_driver.joint_hardware import smooth
from freegait_driver.mujoco_body import Body
from freegait_driver.mujoco_hardware import MujocoHardware, MujocoHardwareParams
from freegait_driver.node import DriverConfig, implementations
from freegait_driver.robot import DriverRobot, UnstableReadingError
from freegait_msgs.robot import TRIPODS, is_stable
from freegait_sim.hexapod import Hexapod, HexapodParams

PKG = Path(__file__).resolve().parent.parent
HEADINGS = {"initial_posture": "random", "heading_mean_slices": 20.0}
"""The paper's random-heading scenario (freegait_lab.experiment.SCENARIOS["headings"])."""


def tripod_walk(robot: DriverRobot, slices: int) -> tuple[list[float], list[float]]:
    """The tripod of the lifted legs (the one whose legs are down lifts), for ``slices``
    slices: the measured and the unblocked advance of each."""
    measured, unblocked = [], []
    for _ in range(slices):
        lifted = robot.observe().lifted
        up = TRIPODS[1] if lifted[[leg - 1 for leg in TRIPODS[0]]].any() else TRIPODS[0]
        mask = np.zeros(6, dtype=bool)
        mask[[leg - 1 for leg in up]] = True
        _, advance, _, _, info = robot.step(mask)
        measured.append(advance)
        unblocked.append(info["unblocked_advance"])
    return measured, unblocked


def test_minimum_jerk_starts_and_stops_at_rest():
    assert smooth(0.0) == 0.0 and smooth(1.0) == 1.0 and smooth(0.5) == pytest.approx(0.5)
    h = 1e-6
    for tau in (0.0, 1.0):  # zero speed at both ends
        assert (smooth(tau + h) - smooth(tau - h)) / (2 * h) == pytest.approx(0.0, abs=1e-5)
    assert smooth(-1.0) == 0.0 and smooth(2.0) == 1.0


def test_the_tripod_walks_the_body_on_random_headings_and_follows_the_plan():
    hardware = MujocoHardware(MujocoHardwareParams(seed=1, **HEADINGS))
    robot = DriverRobot(hardware)
    measured, unblocked = tripod_walk(robot, 60)
    plan = hardware.plan.observe()
    assert plan.slice == 60
    motion = hardware.advance()  # plain numbers: a ROS message takes them
    assert type(motion.advance) is float and type(motion.blocked) is bool
    assert all(type(v) is float for v in motion.twist)
    # measured on the body, within 10 % of what the plan's unblocked steps asked for
    assert 0.035 < np.mean(measured) and abs(np.mean(measured) / np.mean(unblocked) - 1) < 0.1
    s = hardware.safety
    assert s.falls == 0 and s.max_tilt < math.radians(2) and s.max_slip < 0.01
    assert robot.counters["falls"] == 0 and "run_min_margin_m" in robot.counters
    assert 0.05 < robot.counters["slice_min_height_m"] < 0.062  # it stands at 0.06 m
    # the feet read from the body are where the plan put them, within 4 mm (a standing foot is
    # carried by how far it rolled: its centre stands a few mm beside the plan's point)
    assert np.abs(hardware.read().feet - plan.feet).max() < 0.004
    assert is_stable(~hardware.read().contact)


def test_at_half_a_second_a_slice_three_feet_carry_the_body_at_every_control_step():
    # docs/hardware.md, "The shortest safe slice": at the default 0.4 s the body, stopping at
    # every slice, rocks for moments onto fewer than three loaded feet (no fall, no stop; the
    # margin of the feet on the ground stays positive); at 0.5 s it does not
    rocks = {}
    for duration in (0.5, MujocoHardwareParams.slice_duration):
        hardware = MujocoHardware(MujocoHardwareParams(seed=1, slice_duration=duration, **HEADINGS))
        tripod_walk(DriverRobot(hardware), 60)
        assert hardware.safety.falls == 0 and hardware.safety.min_margin > 0.005
        rocks[duration] = hardware.safety.rocks
    assert rocks[0.5] == 0 and rocks[MujocoHardwareParams.slice_duration] > 0


def test_where_footholds_are_scarce_the_body_walks_on_the_plans_footholds():
    # the scarce-foothold scenario: the body's floor has the plan's holes (1 cm cells, 30 %)
    hardware = MujocoHardware(MujocoHardwareParams(seed=3, terrain="random", **HEADINGS))
    measured, unblocked = tripod_walk(DriverRobot(hardware), 40)
    assert hardware.safety.falls == 0 and np.mean(measured) > 0.02
    # the plan is kept where the body stands, so the feet land where it chose: on ground
    plan = hardware.plan
    assert np.abs(plan.position - hardware.body.data.xpos[hardware.body.base][:2]).max() < 0.005
    feet = hardware.body.data.site_xpos[hardware.body.sites]
    loaded = hardware.body.contact_forces() > hardware.params.contact_force
    assert not plan.terrain.is_hole(plan._to_world(plan.observe().feet)[loaded]).any()
    assert np.all(feet[loaded, 2] > hardware.body.foot_radius - 0.002)  # none sunk in a hole
    # the plan's first posture stands anywhere; the body is set down on footholds (seed 5 has
    # feet 3 and 5 over holes in the plan's first posture)
    first = Hexapod(HexapodParams(terrain="random", **HEADINGS))
    first.reset(seed=5)
    assert first.terrain.is_hole(first.observe().feet).tolist() == [0, 0, 1, 0, 1, 0]
    hardware = MujocoHardware(MujocoHardwareParams(seed=5, terrain="random", **HEADINGS))
    state = hardware.plan.observe()
    assert not hardware.plan.terrain.is_hole(state.feet[~state.lifted]).any()
    assert hardware.read().contact.sum() >= 5  # one may have found no foothold and stay up


def test_a_slice_too_fast_for_the_body_tips_it_and_the_driver_stops():
    # stopping at every slice, 0.1 s slices decelerate the body by more than g: it rocks onto
    # two feet, the reading has two neighbours in the air, and the driver stops the robot
    hardware = MujocoHardware(MujocoHardwareParams(seed=1, slice_duration=0.1, **HEADINGS))
    robot = DriverRobot(hardware)
    with pytest.raises(UnstableReadingError, match="in the air: stopped"):
        tripod_walk(robot, 60)
    assert hardware.safety.min_margin == -math.inf and hardware.safety.falls == 0
    assert hardware.plan.observe().slice < 60  # it stopped before the end


def test_each_servo_turns_at_its_data_sheets_no_load_speed_and_holds_its_stall_torque():
    # freegait_msgs/urdf/hexapod.urdf: the AX-12A's 1.5 N m stall torque and 59 rpm no-load
    # speed. On the model, in the air without gravity: a coxa told to swing from one end of its
    # range to the other pushes with the stall torque at rest and reaches the no-load speed.
    body = Body()
    m, d = body.model, body.data
    m.opt.gravity[:] = 0.0
    body.stand(np.zeros((6, 3)), height=1.0)  # legs out straight, far above the floor
    coxa = 6  # leg 3's: joint index 2 * 3, its qpos and qvel in the body's order
    d.ctrl[coxa] = math.radians(60)
    d.qpos[body.qpos[coxa]] = d.ctrl[coxa] - math.radians(120)
    mujoco.mj_forward(m, d)
    assert d.actuator_force[coxa] == pytest.approx(1.5)  # the stall torque, at rest
    top = 0.0
    for _ in range(200):  # 0.4 s
        mujoco.mj_step(m, d)
        top = max(top, d.qvel[body.dof[coxa]])
    assert top == pytest.approx(59 * 2 * math.pi / 60, rel=0.01)  # 6.18 rad/s


def test_a_tenth_of_a_second_slice_asks_a_middle_coxa_for_more_speed_than_its_servo_has():
    # docs/hardware.md, "The servos by their data sheet": the fastest a joint turns is its
    # stall torque over its damping (the no-load speed), and a middle leg's 40 mm stride
    # (about the tripod's advance a slice) sweeps its coxa through 0.84 rad, at a minimum-jerk
    # peak of 1.875 times the mean speed
    hardware = MujocoHardware(MujocoHardwareParams())
    model = hardware.body.model
    top = float(model.actuator_forcerange[:, 1].min() / model.dof_damping[6:].max())
    assert top == pytest.approx(6.18, rel=1e-5)  # rad/s
    feet = np.column_stack([hardware.nominal, np.full(6, hardware.floor)])
    back, front = feet.copy(), feet.copy()
    back[:, 0] -= 0.02
    front[:, 0] += 0.02
    angles = hardware.legs.inverse(np.stack([back, front]))
    sweep = float(abs(angles[1, 2, 0] - angles[0, 2, 0]))  # leg 3's coxa
    assert sweep == pytest.approx(0.836, abs=0.001)
    peak = {t: 1.875 * sweep / t for t in (1.0, 0.1)}
    assert peak[1.0] < top < peak[0.1] / 2.5  # 1.57 rad/s at 1 s slices, 15.7 at 0.1 s
    assert 1.875 * sweep / top == pytest.approx(0.254, abs=0.002)  # the shortest it keeps up


def test_a_motion_with_a_target_out_of_reach_is_refused_before_the_body_moves():
    hardware = MujocoHardware(MujocoHardwareParams())
    data = hardware.body.data
    time, qpos, targets = data.time, data.qpos.copy(), hardware.targets.copy()
    end = targets.copy()
    end[0, :2] += [0.3, 0.0]  # the front left foot 0.3 m forward: out of reach
    with pytest.raises(ValueError, match=r"out of reach: legs \[1\]"):
        hardware._move(1.0, end)
    assert data.time == time and np.array_equal(data.qpos, qpos)
    assert np.array_equal(hardware.targets, targets)


def test_a_fall_is_counted_and_emergency_stop_holds_the_joints():
    hardware = MujocoHardware(MujocoHardwareParams())
    assert hardware.safety.falls == 0
    # the body knocked over, 60 deg about its x axis, 4 cm up (the legs' control goes on)
    data, roll = hardware.body.data, math.radians(60)
    data.qpos[2] += 0.04
    data.qpos[3:7] = (math.cos(roll / 2), math.sin(roll / 2), 0.0, 0.0)
    hardware._move(0.5, hardware.targets)
    assert hardware.body.tilt() > hardware.params.fall_tilt
    assert hardware.safety.falls == 1 and hardware.status()["falls"] == 1
    hardware._move(0.2, hardware.targets)  # still down: the same fall
    assert hardware.safety.falls == 1
    hardware.emergency_stop()
    before = hardware.body.data.qpos[hardware.body.qpos].copy()
    hardware.body.step(0.2)
    assert np.abs(hardware.body.data.qpos[hardware.body.qpos] - before).max() < 0.05


def test_it_is_installed_as_the_mujoco_hardware_and_its_yaml_has_every_parameter():
    assert implementations()["mujoco"] is MujocoHardware
    text = (PKG / "config" / "driver_mujoco.yaml").read_text()
    params = yaml.safe_load(text)["/**/freegait_driver"]["ros__parameters"]
    fields = [*dataclasses.fields(DriverConfig), *dataclasses.fields(MujocoHardwareParams)]
    assert set(params) == {f.name for f in fields}
    for f in fields:
        expected = "mujoco" if f.name == "hardware" else f.default
        assert params[f.name] == expected and type(params[f.name]) is type(expected), f.name
        assert f.metadata["doc"] in text, f.name
    # the plan is the kinematic sim's
    assert {f.name for f in dataclasses.fields(HexapodParams)} <= set(params)


def test_the_feet_forces_the_joints_efforts_imply_tell_loaded_feet_from_lifted_ones():
    # docs/hardware.md, "Without foot contact sensors": a robot with no foot sensors senses a
    # landing from its joints' efforts (Legs.foot_forces, the leg's own weight neglected)
    hardware = MujocoHardware(MujocoHardwareParams(seed=1, **HEADINGS))
    load = hardware.params.contact_load

    def estimated() -> np.ndarray:
        state = hardware.joints.read()
        return hardware.legs.foot_forces(state.position, state.effort)[:, 2]

    # standing: each foot's estimate is its contact force less about its leg's weight
    below = hardware.body.contact_forces() - estimated()
    assert np.all((below > 0.7) & (below < 1.0)) and np.all(estimated() > 2 * load)
    # the tibia's effort alone does not tell: the tibias stand nearly vertical
    tibia = np.abs(hardware.joints.read().effort.reshape(6, 3)[:, 2])
    assert np.sum(tibia < 0.05) >= 4
    # a tripod lifted 15 mm: its feet read the legs' weight, the others their load
    end = hardware.targets.copy()
    end[[0, 3, 4], 2] += 0.015
    hardware._move(1.5, end)
    force = estimated()
    assert np.all(force[[0, 3, 4]] < 0.0) and np.all(force[[1, 2, 5]] > 2 * load)


def test_the_feet_that_roll_are_carried_so_that_the_body_walks_as_planned():
    # docs/hardware.md, "The 6 %": a standing foot's sphere turns with its tibia and rolls over
    # the floor, carrying the body further than the plan of point feet; carried by their roll,
    # the body advances as the plan does, slice by slice
    ratio = {}
    for rolling in (False, True):
        hardware = MujocoHardware(MujocoHardwareParams(seed=1, rolling=rolling, **HEADINGS))
        robot, measured, planned = DriverRobot(hardware), [], []
        for k in range(40):
            _, advance, *_ = robot.step([leg in TRIPODS[k % 2] for leg in range(1, 7)])
            measured.append(advance)
            planned.append(hardware.planned)
        ratio[rolling] = sum(measured) / sum(planned)
    assert ratio[False] > 1.03  # the body walks further than planned
    assert abs(ratio[True] - 1.0) < 0.02


def test_a_moment_on_two_loaded_feet_is_a_rock_counted_not_a_margin_of_minus_infinity():
    # docs/hardware.md, "The stand-in's smallest stability margin": seed 3 of the random-heading
    # scenario rocks onto two feet for a control step 0.15 s into slice 10's swing (foot 6
    # 0.3 mm off the floor, the centre of mass 27 mm inside the tripod's triangle); the margin is
    # that of the feet that carried load within contact_memory
    hardware = MujocoHardware(MujocoHardwareParams(seed=3, **HEADINGS))
    robot = DriverRobot(hardware)
    for k in range(12):
        robot.step([leg in TRIPODS[k % 2] for leg in range(1, 7)])
    s = hardware.safety
    assert s.rocks >= 1 and s.falls == 0
    assert 0.005 < s.min_margin < 0.05
    assert robot.counters["run_rocks"] == s.rocks  # in the driver's diagnostics


@pytest.mark.parametrize("contact", ["effort", "position"])
def test_without_foot_sensors_the_body_walks_on_its_joints_as_on_its_sensors(contact):
    # the contact a robot without foot sensors senses: from its joints' efforts, or from their
    # positions alone (contact_deflection); on flat ground each walks as the body's own sensors
    # do (3 seeds x 150 slices of ccn, 0.3 % apart measured)
    from freegait_gait.strategies import STRATEGIES

    walked = {}
    for mode in ("sensors", contact):
        hardware = MujocoHardware(MujocoHardwareParams(seed=2, contact=mode, **HEADINGS))
        assert hardware.sensing == mode
        robot, strategy, advance = DriverRobot(hardware), STRATEGIES["ccn"](), 0.0
        state = robot.observe()
        for _ in range(60):
            up = strategy.decide(state.slice, state.lifted, state.rear_margin).up
            state, reward, *_ = robot.step(up)
            advance += reward
        walked[mode] = advance
        assert robot.counters["cancelled_lifts"] == 0
    assert walked["sensors"] > 1.0  # walking, not stepping in place (1.38 m measured)
    assert walked[contact] == pytest.approx(walked["sensors"], rel=0.02)
