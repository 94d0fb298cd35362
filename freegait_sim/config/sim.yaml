# Parameters of the freegait_sim node (ros2 run freegait_sim sim_node --ros-args --params-file ...).
# Every key is a parameter with the same default as the code; units in the comments.
/**/freegait_sim:
  ros__parameters:
    mode: lockstep            # lockstep | realtime
    slice_period: 0.1         # [s] realtime slice rate; time base of the odom twist
    seed: 0                   # seed of posture, random terrain and random headings
    cmd_vel_stamped: false    # true: cmd_vel is geometry_msgs/TwistStamped
    odom_frame: odom
    base_frame: base_link
    robot_description: ""      # URDF file of the robot (robot_description, joint states); "": the freegait hexapod's
    workspace_shape: ellipse  # ellipse (one per leg, shaped by its mounting) | disc (the same for all)
    workspace_tangential: 0.036  # [m] ellipse semi-axis along the leg's swing (perpendicular to the hip line)
    workspace_radial: 0.025   # [m] ellipse semi-axis along the line from the body centre to the nominal point
    workspace_radius: 0.03    # [m] radius of every disc workspace (workspace_shape: disc)
    landing_fraction: 0.9     # [1] landing point = boundary in the leg's support direction x this
    body_length: 0.2          # [m] front-to-rear nominal foot distance
    body_width: 0.16          # [m] left-to-right nominal foot distance
    heading: 0.0              # [rad] initial heading in the body frame
    initial_posture: nominal  # nominal | random (uniform in each workspace, seeded)
    heading_mean_slices: 0.0  # [slices] mean segment of random headings; 0 = off
    terrain: flat             # flat | random | path of a map_server YAML
    hole_fraction: 0.3        # [1] share of holes of a random terrain
    terrain_size: 10.0        # [m] side of a random terrain
    terrain_resolution: 0.01  # [m] cell of a random terrain
    max_speed: 10.0           # [m/s] faster linear cmd_vel is refused as absurd
    max_yaw_rate: 10.0        # [rad/s] faster angular cmd_vel is refused as absurd
