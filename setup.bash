# After `make build`: `source setup.bash` sets up this shell for `ros2 run`, the executables in
# install/lib/<pkg>/ and `python -m rover_...`, as `source install/setup.bash` does on a ROS 2
# install. It activates the venv (rclpy and the message packages come from PyPI's wheels),
# sources colcon's install/setup.bash (our packages) and adds the venv to AMENT_PREFIX_PATH
# (the ament index and .msg files of the wheels). No Python version is written here.
_rover_ws=$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")" && pwd)
if [ ! -f "$_rover_ws/install/setup.bash" ] || [ ! -f "$_rover_ws/.venv/bin/activate" ]; then
  echo "setup.bash: run 'make build' in $_rover_ws first" >&2
  return 1 2>/dev/null || exit 1
fi
# shellcheck disable=SC1091
. "$_rover_ws/.venv/bin/activate"
# shellcheck disable=SC1091
. "$_rover_ws/install/setup.bash"
case ":${AMENT_PREFIX_PATH:-}:" in
  *":$_rover_ws/.venv:"*) ;;
  *) export AMENT_PREFIX_PATH="${AMENT_PREFIX_PATH:+$AMENT_PREFIX_PATH:}$_rover_ws/.venv" ;;
esac
unset _rover_ws
