# Sourced by the ROS integration tests: a private rosmaster on a free port, logs in a temporary
# ROS_HOME, and a cleanup on exit that ends every process the test started (by the pids it put in
# `pids`) and removes the temporary directory. Sets: py (the Debian Python that has rospy, not a
# pyenv one first on PATH), work, pids, port.
py=/usr/bin/python3

work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  sleep 0.5
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

port=$("$py" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$work ROS_LOG_DIR=$work/log
export PYTHONUNBUFFERED=1
rosmaster --core -p "$port" >"$work/master.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  if "$py" -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' 2>/dev/null; then
    break
  fi
  sleep 0.1
done
