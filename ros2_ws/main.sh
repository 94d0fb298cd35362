#!/usr/bin/env bash
# The main job of the README:
#   1. the tripod reference through the sim node over DDS (sim_node and tripod_probe, two
#      processes, lockstep): advance per slice, sum of rewards, odometry;
#   2. the hand-coded strategies on the paper's scenarios, 10 seeds each (compare_gaits), written
#      to out/compare.md (the full-state lookahead reference, about 200 slices a slice, is a line
#      of Fig. 1, step 4);
#   3. the step sequence diagram of Fig. 2 (step_diagram): basic, ccn and the partial rules learned
#      from the same posture, run without learning, written to out/step_diagram.png;
#   4. Fig. 1: the partial rules learning online from scratch at the README's budget (20000
#      slices, 10 seeds) against basic, ccn, the tripod and the lookahead (learning_curve),
#      out/learning_curve.png, with the rules learned on seed 0 saved to out/rules.json;
#   5. the learning graph (sim, gait acting with the learned rules, learner: separate processes,
#      lockstep) on the paper's scenario, starting from those rules and learning on, recorded to a
#      rosbag2 bag, out/bag, and read back (bag_summary; bag_plot draws it to out/bag.png); the
#      rules it learned on kept in out/graph_rules.json;
#   6. the hexapod walking the tripod on the MuJoCo body (body_picture), drawn from its poses:
#      out/body.png (snapshots) and out/body.gif (a few seconds).
# SLICES (default 40) sets the length of run 1, ROS_DOMAIN_ID its DDS domain.
set -euo pipefail
ws="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(dirname "$ws")"
out="$top/out"
bash "$ws/setup.sh"
mkdir -p "$out"
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-42}"

echo "== 1. tripod on a straight flat line, through the sim node over topics"
"$ws/run" freegait_sim sim_node --ros-args --params-file "$top/freegait_sim/config/sim.yaml" &
sim=$!
# A background job of a non-interactive shell ignores SIGINT: stop the sim with SIGTERM, which
# the node treats as Ctrl-C, and wait so that no process outlives this script.
trap 'kill -TERM "$sim" 2>/dev/null || true; wait "$sim" || true' EXIT
"$ws/run" freegait_sim tripod_probe --ros-args -p "slices:=${SLICES:-40}"
kill -TERM "$sim"
wait "$sim"
trap - EXIT

echo "== 2. basic, ccn and the tripod on the paper's scenarios (out/compare.md)"
# docs/strategies.md's table adds the lookahead (full state, not reactive) to the same command:
# at about 200 slices a slice it would be most of this job's time.
"$ws/run" freegait_lab compare_gaits --per-seed --strategies basic ccn tripod \
  | tee "$out/compare.md"

echo "== 3. step sequence diagram from the posture of Fig. 2, hand-coded and learned"
"$ws/run" freegait_lab step_diagram --strategies basic ccn learned --out "$out/step_diagram.png"

echo "== 4. Fig. 1: learning online from scratch, 20000 slices (out/learning_curve.png)"
# the learner's defaults, its best documented switches (docs/learner.md): n-step targets at
# gamma 0.9, consolidating at 5000, greedy among the actions the rules support
"$ws/run" freegait_lab learning_curve --slices 20000 --window 2000 --agents partial_rules \
  --lookahead-slices 300 --out "$out/learning_curve.png" --save-rules "$out/rules.json" \
  | tee "$out/learning.md"

echo "== 5. the learning graph over DDS from the rules of step 4, recorded (out/bag)"
rm -rf "$out/bag"
share="$ws/install/freegait_gait/share/freegait_gait"
# The learner resumes from a copy of the rules learning_curve learned on seed 0 and keeps what it
# learns on in that copy (saved as it learns and at the stop), so out/rules.json stays step 4's.
cp "$out/rules.json" "$out/graph_rules.json"
cat > "$out/from_rules.yaml" <<EOF
# With its defaults, step 4's: consolidated, the gait acts greedily on them and the learner goes on.
/**/freegait_learner:
  ros__parameters:
    rules_file: $out/graph_rules.json
EOF
"$ws/run" freegait_gait launch_graph --graph "$share/config/graph_learning.yaml" \
  --params "$share/config/experiment.yaml" --params "$out/from_rules.yaml" &
graph=$!
trap 'kill -TERM "$graph" 2>/dev/null || true; wait "$graph" || true' EXIT
"$ws/run" freegait_gait record --output "$out/bag" --slices "${BAG_SLICES:-1000}"
kill -TERM "$graph"
wait "$graph"
trap - EXIT
"$ws/run" freegait_gait bag_summary "$out/bag"
"$ws/run" freegait_lab bag_plot "$out/bag" --out "$out/bag.png"

echo "== 6. the hexapod on the MuJoCo body, drawn from its poses (out/body.png, out/body.gif)"
"$ws/run" freegait_lab body_picture --out "$out/body.png" --gif "$out/body.gif"
