#!/usr/bin/env bash
# The test command of the README: set up (idempotent), lint, then every test (core, graph over
# DDS, installed executables). Extra arguments go to pytest.
# FREEGAIT_BUSY_CORES=N keeps N cores busy for the whole run, as on a machine several times slower
# than this one: N busy loops at normal priority, each ending when this script ends (killed or not).
set -euo pipefail
ws="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(dirname "$ws")"
for _ in $(seq "${FREEGAIT_BUSY_CORES:-0}"); do
  (while kill -0 $$ 2>/dev/null; do :; done) </dev/null >/dev/null 2>&1 &
done
bash "$ws/setup.sh"
# shellcheck source=env.sh
source "$ws/env.sh"
cd "$top"
ruff check .
ruff format --check .
# lark (used by rosidl's parser) imports deprecated sre_* modules: not ours to fix.
python -m pytest -q -p no:cacheprovider -W "ignore::DeprecationWarning:lark.utils" \
  freegait_sim/test freegait_gait/test freegait_learner/test freegait_driver/test \
  freegait_lab/test tests "$@"
