"""The simulated hexapod of freegait (SPEC §1) and its node, the robot the graph walks by default:

* ``hexapod``: the robot (legs, workspaces, the balance mechanism, heading changes; numpy, no ROS);
* ``terrain``: where a foot may land (flat, scarce footholds with holes, an image);
* ``conversions``: the core's state and commands as the contract's messages;
* ``node``: the sim node (``sim_node``), lockstep or realtime;
* ``probe`` (``tripod_probe``) and ``conformance``: a robot node (the sim or a driver) driven and
  checked against the topic contract.
"""
