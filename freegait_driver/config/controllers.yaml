# controller_manager for the freegait hexapod on ros2_control (docs/hardware.md, "Your robot with
# ros2_control"): joint_state_broadcaster publishes joint_states, one position controller over the
# 18 joints takes the driver's commands. Load one of the two (the driver's controller and
# controller_name parameters say which): position_controller (forward_command_controller, the
# driver's default) or position_trajectory_controller (joint_trajectory_controller).
controller_manager:
  ros__parameters:
    update_rate: 100  # [Hz]: the driver's control_period is 0.01 s
    joint_state_broadcaster:
      type: joint_state_broadcaster/JointStateBroadcaster
    position_controller:
      type: forward_command_controller/ForwardCommandController
    position_trajectory_controller:
      type: joint_trajectory_controller/JointTrajectoryController

position_controller:
  ros__parameters:
    joints: [leg1_coxa, leg1_femur, leg1_tibia, leg2_coxa, leg2_femur, leg2_tibia, leg3_coxa, leg3_femur, leg3_tibia, leg4_coxa, leg4_femur, leg4_tibia, leg5_coxa, leg5_femur, leg5_tibia, leg6_coxa, leg6_femur, leg6_tibia]
    interface_name: position

position_trajectory_controller:
  ros__parameters:
    joints: [leg1_coxa, leg1_femur, leg1_tibia, leg2_coxa, leg2_femur, leg2_tibia, leg3_coxa, leg3_femur, leg3_tibia, leg4_coxa, leg4_femur, leg4_tibia, leg5_coxa, leg5_femur, leg5_tibia, leg6_coxa, leg6_femur, leg6_tibia]
    command_interfaces: [position]
    state_interfaces: [position, velocity]
    allow_partial_joints_goal: false
