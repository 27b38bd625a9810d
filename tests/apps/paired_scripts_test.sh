#!/usr/bin/env bash
# scripts/paired_table.py and scripts/paired_forest.py on a hand-made runs.csv whose paired
# differences are known: means, Student-t intervals, W / T / L, groups pooled from two batch
# directories, and the forest plot written as a PNG.
set -uo pipefail
scripts="$1"
bin=true
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
mkdir -p "$tmp/a" "$tmp/b"
# Map m, 1 robot: B - A = 10, 20, 30 over three starts (mean 20, sd 10, t(0.975, 2) = 4.303:
# half width 24.8); map m, 2 robots: B is 5 later at both starts where A reached 99 %.
cat >"$tmp/a/runs.csv" <<'CSV'
map,team_size,start_index,strategy,status,it99,path_length_m
m,1,0,A,complete,100,10
m,1,1,A,complete,100,10
m,1,2,A,complete,100,10
m,2,0,A,complete,50,10
m,2,1,A,complete,60,10
m,2,2,A,stalled,,10
CSV
cat >"$tmp/b/runs.csv" <<'CSV'
map,team_size,start_index,strategy,status,it99,path_length_m
m,1,0,B,complete,110,12
m,1,1,B,complete,120,12
m,1,2,B,complete,130,12
m,2,0,B,complete,55,12
m,2,1,B,complete,65,12
m,2,2,B,complete,70,12
CSV
out="$(/usr/bin/python3 "$scripts/paired_table.py" "$tmp/a" "$tmp/b" --candidate B --baseline A)"
check "the mean and interval of a group" grep -qF "| m | 1 | 100 ± 0 | 120 ± 10 | 20.0 [-4.8, 44.8] | 0 / 0 / 3 |" <<<"$out"
check "a start without the baseline's value is not paired" grep -qF "| m | 2 | 55 ± 7 | 63 ± 8 | 5.0 [5.0, 5.0] | 0 / 0 / 2 |" <<<"$out"
check "the count of intervals" grep -qF "above zero in 1, containing zero in 1" <<<"$out"
path="$(/usr/bin/python3 "$scripts/paired_table.py" "$tmp/a" "$tmp/b" --metric path_length_m --candidate B --baseline A)"
check "path lengths only of complete runs" grep -qF "| m | 2 | 10.0 ± 0.0 | 12.0 ± 0.0 | 2.0 [2.0, 2.0] | 0 / 0 / 2 |" <<<"$path"
tail="$(/usr/bin/python3 "$scripts/paired_table.py" "$tmp/a" "$tmp/b" --metric path_length_m-it99 --candidate B --baseline A)"
check "a difference of two columns" grep -qF "| m | 1 | -90 ± 0 | -108 ± 10 | -18.0 [-42.8, 6.8] | 3 / 0 / 0 |" <<<"$tail"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  check "the forest plot is a PNG" bash -c "/usr/bin/python3 '$scripts/paired_forest.py' '$tmp/a' '$tmp/b' --candidate B \
    --panel it99:A --panel path_length_m:A --out '$tmp/f.png' && head -c 8 '$tmp/f.png' | od -An -tx1 | grep -q '89 50 4e 47'"
  check "one team size" /usr/bin/python3 "$scripts/paired_forest.py" "$tmp/a" "$tmp/b" --candidate B --panel it99:A \
    --team 2 --name "variant B" --out "$tmp/t.png"
  check "a team size without groups is refused" bash -c "! /usr/bin/python3 '$scripts/paired_forest.py' '$tmp/a' --candidate B \
    --panel it99:A --team 7 --out '$tmp/u.png' 2>/dev/null"
  check "no temporary picture left" bash -c "! ls '$tmp' | grep -q tmp"
  check "a bad panel is refused by name" bash -c "! /usr/bin/python3 '$scripts/paired_forest.py' '$tmp/a' --candidate B \
    --panel it99 --out '$tmp/g.png' 2>'$tmp/err' && grep -q 'expected METRIC:BASELINE' '$tmp/err'"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
