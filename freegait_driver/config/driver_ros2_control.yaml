# Parameters of the freegait_driver node on a ros2_control robot (hardware ros2_control), with the
# code's defaults: the robot node's, the hardware's name, and the parameters of that hardware (the
# plan's, the legs', ros2_control's). docs/hardware.md, "Your robot with ros2_control".
/**/freegait_driver:
  ros__parameters:
    # lockstep: a slice runs when its StepCommand arrives (deterministic); realtime: slices at a fixed rate, a missing command is a missed slice and the robot holds.
    mode: lockstep
    # Duration of a slice [s]: the realtime rate, and the time base of odom twist.
    slice_period: 0.1
    # Subscribe to cmd_vel as geometry_msgs/TwistStamped instead of Twist.
    cmd_vel_stamped: false
    # World frame of odometry, tf and the terrain.
    odom_frame: odom
    # Body frame (REP 103) of feet and markers.
    base_frame: base_link
    # URDF file of the robot, published on robot_description, whose legs' kinematics give the joint states; empty: the freegait hexapod's (freegait_msgs' urdf/hexapod.urdf; under hardware ros2_control: the robot's robot_description topic).
    robot_description: ""
    # Hardware implementation, by its name in freegait_driver.hardware.
    hardware: ros2_control
    # ellipse: each foot's workspace is an ellipse shaped by how its leg is mounted (workspace_tangential x workspace_radial); disc: one disc of workspace_radius for every leg (the first model, for comparison) (SPEC §1 [choice]).
    workspace_shape: ellipse
    # Ellipse semi-axis along t, the direction the leg swings in (perpendicular to the line from the body centre to the nominal point) [m].
    workspace_tangential: 0.036
    # Ellipse semi-axis along the line from the body centre to the nominal point [m].
    workspace_radial: 0.025
    # Radius of the disc workspaces when workspace_shape is disc [m].
    workspace_radius: 0.03
    # Intended landing point: the workspace boundary in the leg's support direction times this [1].
    landing_fraction: 0.9
    # Distance between the front and rear legs' nominal points along x [m] (Genghis-like).
    body_length: 0.2
    # Distance between the left and right legs' nominal points along y [m].
    body_width: 0.16
    # Initial heading in the body frame [rad], 0 = forward.
    heading: 0.0
    # nominal: every foot at its nominal point; random: uniform in its workspace (seeded).
    initial_posture: nominal
    # Random heading changes (SPEC §5): mean segment length [slices] of piecewise-constant headings drawn uniformly in [-pi, pi), translation only; 0 disables them (cmd_vel only).
    heading_mean_slices: 0.0
    # flat, random (seeded hole map) or the path of a map_server YAML file.
    terrain: flat
    # Share of hole cells in a ``random`` terrain [1].
    hole_fraction: 0.3
    # Side of a ``random`` terrain, centred on the start [m]; outside it there is ground.
    terrain_size: 10.0
    # Cell side of a ``random`` terrain [m].
    terrain_resolution: 0.01
    # Commanded linear speeds above this are refused as absurd [m/s]; otherwise only the direction of the command is used (it sets the heading), and zero means stand.
    max_speed: 10.0
    # Commanded yaw rates above this are refused as absurd [rad/s]; otherwise only its ratio to the linear speed is used (the radius of the turn).
    max_yaw_rate: 10.0
    # Seed of the simulated robot (initial posture, random terrain, headings).
    seed: 0
    # Duration of a slice's motion on the body [s] (measured: the shortest of 1, 0.7, 0.5, 0.4, 0.3, 0.25 and 0.2 s at which the MuJoCo body, stopping at every slice, neither fell nor had its driver stop in 10 seeds x 300 slices of every gait on random headings; docs/hardware.md).
    slice_duration: 0.4
    # Time a landing foot takes to come down from step_height [s].
    landing_duration: 0.1
    # Height a stepping foot is lifted to [m].
    step_height: 0.015
    # A foot reads as on the ground for this long after it last carried load [s] (our choice: a foot resting on the floor unloads for moments while other feet land; read as lifted, it was not lifted when commanded and the body stalled where footholds are scarce; docs/hardware.md).
    contact_memory: 0.05
    # contact effort: a landing foot has found the ground once the vertical force its joints' measured efforts imply exceeds this [N, for efforts in N m; in a servo's own unit, that unit per m: calibrate_contact] (a foot of the standing freegait hexapod carries about 3 N; docs/hardware.md, "Contact without foot sensors").
    contact_load: 0.5
    # How a foot is found on the ground: sensors (the robot's foot sensors); effort (the vertical force its joints' efforts imply, above contact_load); position (its joints' positions alone: at rest, the foot stands above where its targets put it by more than contact_deflection, its servos giving way under load); auto: sensors where the robot has them, else effort where its efforts carry information (finite, not constant), else position (docs/hardware.md).
    contact: auto
    # contact position: a landing foot at rest standing this far above where its joints' targets put it carries load [m] (the MuJoCo body's loaded feet stand 0.10 to 0.43 mm above their targets, a lifted one 0.05 mm below; calibrate_contact measures a robot's).
    contact_deflection: 0.00005
    # Carry each standing foot's centre by how far its sphere rolls over the floor, so that the body goes where the plan takes it (our choice; off: the plan's points are the centres, and the MuJoCo body walks 5 % further than planned; docs/hardware.md).
    rolling: true
    # Period of the legs' control (new joint targets from the inverse kinematics) and of the measurements [s] (a servo bus's 100 Hz; a ros2_control robot: joint_state_broadcaster's period, 1 / its update_rate).
    control_period: 0.01
    # The controller manager's node (relative: in the driver's namespace), whose list_controllers and activity tell the controller's type and state.
    controller_manager: controller_manager
    # The position controller in the controller manager, a forward_command_controller or a joint_trajectory_controller (its type, from the manager, says which): its node (its joints parameter) and its topics.
    controller_name: position_controller
    # joint_trajectory_controller: step, one trajectory of one point per control step; motion, one trajectory of every control step's point per motion (docs/hardware.md measures which keeps the slice's timing).
    trajectory: step
    # Where joint_state_broadcaster publishes the joints (sensor_msgs/JointState).
    joint_states_topic: joint_states
    # Per-foot contact sensors (std_msgs/Bool, true: the foot carries load), the topic's name with {leg} for the leg, e.g. leg{leg}/contact; empty: none (contact from the joints: contact).
    contact_topics: ""
    # No fresh joint state (finite, newer by its stamp) for this long while driving stops the robot for good [s]; a shorter gap holds it (no new target) until fresh ones come.
    state_timeout: 1.0
    # How long the driver waits at start for the robot description, finite joint states and the controller, active [s].
    start_timeout: 10.0
    # After a motion, a joint further than this from its last target means the controller does not follow its commands: the robot is stopped [rad] (a landing foot pressing on the floor lags its target by up to 0.22 rad on the MuJoCo body).
    tracking_tolerance: 0.5
