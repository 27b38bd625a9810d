#!/usr/bin/env bash
# End to end (registered in ctest with a TIMEOUT):
#   run_office_test.sh SIM_NODE EXPLORE_NODE MAP [team|per_robot|goals|return]
# A rosmaster on a free port, discoverage_sim_node on the office with 3 robots and
# discoverage_explore_node driving them by cmd_vel — one node for the team, or (per_robot) one
# node per robot that commands only its robot — or (goals) sending goals to the sim node's
# move_base stand-ins, which abort robot_0's first goal; passes when 99 % of the reachable area is
# explored and the (first) explore node's ~status says complete within the watcher's timeout (and,
# with goals, the aborted goal was blacklisted; with return, return_to_init under direct control
# brought every robot back within 0.15 m of its start). Every process is started here and ended
# by its pid on exit.
set -euo pipefail
sim=$1 node=$2 map=$3 layout=${4:-team}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/rosmaster_harness.sh"

robots=robot_0,robot_1,robot_2
"$sim" __name:=discoverage_sim _map_file:="$map" _robots:=$robots \
  _starts:="1,5,0; 1.5,5.5,0; 1.5,4.5,0" _sensor_range:=2.0 _rate:=20.0 \
  _goal_speed:=1.0 _abort_first_goal:=robot_0 >"$work/sim.log" 2>&1 &
pids+=($!)
# The paper's office setting: r = 2 m, v = 0.1 m per decision (1 m/s at 10 Hz).
explore() {  # NAME CONTROLLED_ROBOTS (empty: all) [OUTPUT [RETURN_TO_INIT]]
  "$node" __name:="$1" _robots:=$robots _controlled_robots:="$2" _output:="${3:-cmd_vel}" \
    _return_to_init:="${4:-false}" \
    _sensor_range:=2.0 _planner_frequency:=10.0 _max_linear_speed:=1.0 _max_angular_speed:=5.0 \
    _transform_tolerance:=0.5 >>"$work/node.log" 2>&1 &
  pids+=($!)
}
home=()
if [ "$layout" = per_robot ]; then
  # robot_0's node keeps the name the watcher listens to.
  explore discoverage_explore robot_0
  explore discoverage_explore_1 robot_1
  explore discoverage_explore_2 robot_2
elif [ "$layout" = goals ]; then
  explore discoverage_explore "" move_base
elif [ "$layout" = return ]; then
  explore discoverage_explore "" cmd_vel true
  home=(--home "1,5; 1.5,5.5; 1.5,4.5")
else
  explore discoverage_explore ""
fi

status=0
"$py" "$here/watch_run.py" --target 0.99 --timeout 150 "${home[@]}" || status=$?
if [ "$layout" = goals ] && ! grep -q "robot_0: goal .* aborted, blacklisted" "$work/node.log"; then
  echo "the goal the sim node aborted was not blacklisted"
  status=1
fi
if [ "$status" -ne 0 ]; then
  echo "---- sim log"; tail -n 20 "$work/sim.log"
  echo "---- explore log"; tail -n 20 "$work/node.log"
fi
exit "$status"
