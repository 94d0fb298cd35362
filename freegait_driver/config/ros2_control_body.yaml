# Parameters of ros2_control_body, the MuJoCo body behind ros2_control's topics (a stand-in for a
# robot: docs/hardware.md, "Your robot with ros2_control"), with the code's defaults.
/**/ros2_control_body:
  ros__parameters:
    # Period of its control loop, the controller manager's update [s] (100 Hz).
    control_period: 0.01
    # Simulated time per wall-clock time [1] (1: realtime, as a robot runs; 4: four times as fast, for tests; topic_based: 1 only, the controller manager on top keeps the wall clock).
    realtime_factor: 1.0
    # ros2_control: a controller manager of its own with joint_state_broadcaster and the position controllers; topic_based: robot_joint_states and robot_joint_commands, joint_state_topic_hardware_interface's convention, for real ros2_control on top.
    interface: ros2_control
    # The position controllers' joints parameter, comma-separated: the order of a forward_command_controller's array (a robot's joints, any of them once; the others hold); empty: the description's convention (leg1_coxa, leg1_femur, leg1_tibia, leg2_coxa, ...).
    joints: ""
    # The controllers active at the start, comma-separated (the others loaded and inactive, as spawned with --inactive; switch_controller changes them).
    active_controllers: joint_state_broadcaster,position_controller
    # joint_state_broadcaster's update_rate [Hz]: the joint states' rate (0: the controller manager's, 1 / control_period).
    broadcaster_rate: 0.0
    # What the effort state interfaces give: measured (the actuators' torques, times effort_scale); absent (NaN: the hardware exports no effort state); constant (0.0, as mock_components/GenericSystem's effort state that nothing updates).
    efforts: measured
    # measured efforts: the unit a servo reports per N m (1: N m; e.g. 1000 / 1.5 for mA of a servo of 1.5 N m at 1 A) [1/(N m)].
    effort_scale: 1.0
    # The hardware's first read comes this long after the start [s]: until then every state interface reads NaN (ros2_control's initial value, where the URDF gives no initial_value).
    first_read: 0.0
    # Normal force above which a foot counts as carrying load, for its safety [N].
    contact_force: 0.05
    # Tilt beyond which the body counts as fallen [rad].
    fall_tilt: 0.5
