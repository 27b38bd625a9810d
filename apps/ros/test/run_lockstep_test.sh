#!/usr/bin/env bash
# End to end (registered in ctest with a TIMEOUT):
#   run_lockstep_test.sh SIM_NODE EXPLORE_NODE DISCOVERAGE SCENARIO
# The bundled office scenario with 3 robots under direct control (unicycle, no noise), once by
# `discoverage run` and once through ROS: a rosmaster on a free port, discoverage_sim_node and
# discoverage_explore_node in lock-step (docs/ros.md). Passes when every robot's pose at every
# iteration and the iteration at 99 % of the reachable area equal the reference's
# (compare_lockstep.py). Every process is started here and ended by its pid on exit.
set -euo pipefail
sim=$1 node=$2 cli=$3 scenario=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/rosmaster_harness.sh"

# Direct control as the node does it: bang-bang unicycle, v = 0.1 m and 0.5 rad per iteration.
# 8 Hz, a power of two: per-iteration commands survive the node's conversion to per-second
# velocities and the world's back to per-step motions exactly (x * 8 * 0.125 == x).
robots=robot_0,robot_1,robot_2
"$cli" run "$scenario" --quiet --out "$work/ref" \
  --set 'robots.starts=[[1.0, 5.0, 0.0], [1.5, 5.5, 0.0], [1.5, 4.5, 0.0]]' \
  --set robots.dynamics=unicycle --set robots.speed=0.1 --set robots.range=2.0 \
  --set robots.unicycle.turn_rate=0.5 --set robots.unicycle.heading_tolerance=0.2 \
  --set robots.unicycle.gain=0.5 --set robots.unicycle.heading_noise=0 \
  --set robots.unicycle.position_noise=0
iterations=$("$py" -c 'import json, sys; print(json.load(open(sys.argv[1]))["iterations"])' \
  "$work/ref/summary.json")

"$sim" __name:=discoverage_sim _map_file:="$(dirname "$scenario")/../maps/office.txt" \
  _robots:=$robots _starts:="1,5,0; 1.5,5.5,0; 1.5,4.5,0" _sensor_range:=2.0 _rate:=8.0 \
  _lock_step:=true _max_iterations:="$iterations" >"$work/sim.log" 2>&1 &
pids+=($!)
"$py" "$here/compare_lockstep.py" --ref "$work/ref" --iterations "$iterations" \
  --ready "$work/ready" --timeout 150 &
watcher=$!
pids+=($watcher)
for _ in $(seq 300); do [ -e "$work/ready" ] && break; sleep 0.1; done
"$node" __name:=discoverage_explore _robots:=$robots _output:=cmd_vel _lock_step:=true \
  _sensor_range:=2.0 _planner_frequency:=8.0 _max_linear_speed:=0.8 _max_angular_speed:=4.0 \
  _heading_tolerance:=0.2 _gain:=0.5 _visualize:=false >"$work/node.log" 2>&1 &
pids+=($!)

status=0
wait "$watcher" || status=$?
if [ "$status" -ne 0 ]; then
  echo "---- sim log"; tail -n 20 "$work/sim.log"
  echo "---- explore log"; tail -n 20 "$work/node.log"
fi
exit "$status"
