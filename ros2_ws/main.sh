#!/usr/bin/env bash
# The main job of the README, at this stage of the project: the simulated hexapod node and the
# tripod probe as two processes over DDS, in lockstep; prints the advance per slice, the sum of
# rewards and the odometry. SLICES (default 40) sets the run length, ROS_DOMAIN_ID the domain.
set -euo pipefail
ws="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(dirname "$ws")"
bash "$ws/setup.sh"
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-42}"
"$ws/run" freegait_sim sim_node --ros-args --params-file "$top/freegait_sim/config/sim.yaml" &
sim=$!
# A background job of a non-interactive shell ignores SIGINT: stop the sim with SIGTERM, which
# the node treats as Ctrl-C, and wait so that no process outlives this script.
trap 'kill -TERM "$sim" 2>/dev/null || true; wait "$sim" || true' EXIT
"$ws/run" freegait_sim tripod_probe --ros-args -p "slices:=${SLICES:-40}"
