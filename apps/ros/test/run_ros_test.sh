#!/usr/bin/env bash
# Integration test of discoverage_explore_node (registered in ctest with a TIMEOUT):
#   run_ros_test.sh cmd_vel|move_base NODE REFERENCE
# Starts a rosmaster on a free port, the node and the fake world (fake_world.py) for two robots,
# and returns the fake world's verdict. Every process is started here and ended by its pid on exit;
# logs go to a temporary ROS_HOME that is removed afterwards.
set -euo pipefail
mode=$1 node=$2 reference=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/rosmaster_harness.sh"

frequency=10 speed=0.5 turn=3.0
# Goals mode: a running goal is kept until it ends (as explore_lite does), so that the goal the
# stand-in holds can only end by the progress timeout.
keep=0.5
if [ "$mode" = move_base ]; then keep=100.0; fi
"$node" __name:=discoverage_explore _robots:=robot_0,robot_1 _output:="$mode" \
  _planner_frequency:=$frequency _max_linear_speed:=$speed _max_angular_speed:=$turn \
  _sensor_range:=1.0 _transform_tolerance:=0.5 _progress_timeout:=5.0 _blacklist_radius:=0.3 \
  _goal_update_distance:=$keep \
  _visualize:=true >"$work/node.log" 2>&1 &
pids+=($!)

status=0
"$py" "$here/fake_world.py" --mode "$mode" --reference "$reference" --timeout 120 \
  --frequency $frequency --speed $speed --turn $turn ${DISCOVERAGE_ROS_DUMP:+--dump "$DISCOVERAGE_ROS_DUMP"} || status=$?
if [ "$status" -ne 0 ]; then
  echo "---- node log"; tail -n 40 "$work/node.log"
fi
exit "$status"
