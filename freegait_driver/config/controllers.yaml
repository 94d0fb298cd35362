# controller_manager for the freegait hexapod on ros2_control (docs/hardware.md, "Your robot with
# ros2_control"): joint_state_broadcaster publishes joint_states, one position controller over the
# 18 joints takes the driver's commands. Load both and activate one (the driver's controller_name
# says which; the controller manager tells it the type): position_controller
# (forward_command_controller, the driver's default) or position_trajectory_controller
# (joint_trajectory_controller). They claim the same command interfaces: one is active at a time.
controller_manager:
  ros__parameters:
    update_rate: 100  # [Hz]
    joint_state_broadcaster:
      type: joint_state_broadcaster/JointStateBroadcaster
    position_controller:
      type: forward_command_controller/ForwardCommandController
    position_trajectory_controller:
      type: joint_trajectory_controller/JointTrajectoryController

joint_state_broadcaster:
  ros__parameters:
    # [Hz]: the joint states' rate. The driver answers each joint state with one target, so its
    # control_period is 1 / this (0.01 s), not the manager's period where the two differ.
    update_rate: 100

position_controller:
  ros__parameters:
    # data[i] of its commands is the i-th of these: the driver reads them from this controller.
    joints: [leg1_coxa, leg1_femur, leg1_tibia, leg2_coxa, leg2_femur, leg2_tibia, leg3_coxa, leg3_femur, leg3_tibia, leg4_coxa, leg4_femur, leg4_tibia, leg5_coxa, leg5_femur, leg5_tibia, leg6_coxa, leg6_femur, leg6_tibia]
    interface_name: position

position_trajectory_controller:
  ros__parameters:
    joints: [leg1_coxa, leg1_femur, leg1_tibia, leg2_coxa, leg2_femur, leg2_tibia, leg3_coxa, leg3_femur, leg3_tibia, leg4_coxa, leg4_femur, leg4_tibia, leg5_coxa, leg5_femur, leg5_tibia, leg6_coxa, leg6_femur, leg6_tibia]
    command_interfaces: [position]
    # velocity only where the hardware has a velocity state interface (it is optional with a
    # position command interface); without one: [position]
    state_interfaces: [position, velocity]
    allow_partial_joints_goal: false
    constraints:
      # the per-joint trajectory (state) and goal tolerances stay 0, not enforced: a landing
      # foot pressing on the floor lags its target by up to 0.22 rad on the MuJoCo body, and a
      # state tolerance below that makes the controller drop the trajectory and hold
      # ("Holding position due to state tolerance violation"); the driver checks the tracking
      # itself (tracking_tolerance, 0.5 rad)
      goal_time: 0.0
      stopped_velocity_tolerance: 0.01
