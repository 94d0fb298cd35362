# Parameters of the freegait_gait node.
freegait_gait:
  ros__parameters:
    strategy: ccn   # basic | ccn | tripod; can be changed while running (ros2 param set)
