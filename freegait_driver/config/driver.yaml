# Parameters of the freegait_driver node (ros2 run freegait_driver driver_node --ros-args
# --params-file ...), with the code's defaults: the robot node's, the hardware's name, and the
# parameters of that hardware (here the sim-backed one: the simulated robot's, as in sim.yaml).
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
    hardware: sim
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
