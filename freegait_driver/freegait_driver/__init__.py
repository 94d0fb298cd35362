"""The driver of freegait: the robot's side of the topic contract over a real robot, for the graph
to drive instead of the sim, with the stability interlock between the gait and the hardware:

* ``hardware``: the foot-level interface an integrator implements (land, lift, read, advance);
* ``robot``: the driver's robot over any ``Hardware``, with the interlock;
* ``sim_hardware``: the interface on the sim's core (the driver end to end with no robot);
* ``joint_hardware``: the interface over a robot's 18 position-controlled joints (the legs'
  kinematics from the URDF, foot trajectories, landing until load, contact sensing, odometry);
* ``ros2_control``: a robot through ros2_control's topics; ``ros2_control_body``: the MuJoCo body
  behind them, a stand-in robot;
* ``mujoco_body``, ``mujoco_hardware``, ``mjcf``: the hexapod as a MuJoCo body (generated from
  the URDF) and the joint interface on it;
* ``node``: the driver node (``driver_node``, its ``hardware`` parameter picks one of these).
"""
