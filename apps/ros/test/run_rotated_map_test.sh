#!/usr/bin/env bash
# run_rotated_map_test.sh EXPLORE_NODE (registered in ctest with a TIMEOUT): a rosmaster on a free
# port, the explore node, and rotated_map.py, which feeds it a map with a rotated origin and then
# an unrotated one. Every process is started here and ended by its pid on exit.
set -euo pipefail
node=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/rosmaster_harness.sh"
"$node" __name:=discoverage_explore _robots:=robot_0 >"$work/node.log" 2>&1 &
pids+=($!)
status=0
"$py" "$here/rotated_map.py" || status=$?
if [ "$status" -ne 0 ]; then echo "---- explore log"; tail -n 20 "$work/node.log"; fi
grep -q "map refused: its origin is rotated" "$work/node.log" || { echo "no error logged"; status=1; }
exit "$status"
