# Source this file (bash) to use freegait from a shell: `source ros2_ws/env.sh`.
# It activates the virtual environment made by setup.sh, points ROS 2's package index at the
# PyPI wheels when no system ROS 2 Jazzy is sourced, and overlays this workspace's install/.
_fg_ws="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
_fg_u="${-//[^u]/}"
set +u
# shellcheck disable=SC1091
source "$_fg_ws/.venv/bin/activate"
if [ "${ROS_DISTRO:-}" != "jazzy" ]; then
  # The wheels install ROS packages into the venv prefix; ament and CMake find them there.
  case ":${AMENT_PREFIX_PATH:-}:" in *":$VIRTUAL_ENV:"*) ;; *)
    export AMENT_PREFIX_PATH="$VIRTUAL_ENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
    export CMAKE_PREFIX_PATH="$VIRTUAL_ENV${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}" ;;
  esac
fi
if [ -f "$_fg_ws/install/local_setup.bash" ]; then
  # shellcheck disable=SC1091
  source "$_fg_ws/install/local_setup.bash"
fi
[ -n "$_fg_u" ] && set -u
unset _fg_ws _fg_u
