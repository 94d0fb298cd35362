# Parameters of ros2_control_body, the MuJoCo body behind ros2_control's topics (a stand-in for a
# robot: docs/hardware.md, "Your robot with ros2_control"), with the code's defaults.
/**/ros2_control_body:
  ros__parameters:
    # Period of its control loop, and of the joint states it publishes [s] (100 Hz).
    control_period: 0.01
    # Simulated time per wall-clock time [1] (1: realtime, as a robot runs; 4: four times as fast, for tests).
    realtime_factor: 1.0
    # ros2_control: serve joint_states and the position controllers' commands; topic_based: robot_joint_states and robot_joint_commands, joint_state_topic_hardware_interface's convention, for real ros2_control on top.
    interface: ros2_control
    # The position controller whose command topics it takes.
    controller_name: position_controller
    # The forward_command_controller's joint order, comma-separated; empty: the description's convention (leg1_coxa, leg1_femur, leg1_tibia, leg2_coxa, ...).
    joints: ""
    # Normal force above which a foot counts as carrying load, for its safety [N].
    contact_force: 0.05
    # Tilt beyond which the body counts as fallen [rad].
    fall_tilt: 0.5
