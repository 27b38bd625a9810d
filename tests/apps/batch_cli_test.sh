#!/usr/bin/env bash
# End-to-end checks of `discoverage batch`, `merge` and `report`: outputs, refusal to overwrite,
# kill -9 and --resume, sharding and merge.
set -uo pipefail
bin="$1"
data="$2"
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
# The report draws text (fontconfig, whose suppressed leaks LSan would list on stderr under the
# asan preset): keep stderr for the program's own output.
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}print_suppressions=0"
rows() {  # rows DIR: runs.csv without header and the wall_time_s column (found by name), sorted
  # The labels of this sweep hold no comma, so splitting at every comma is safe here.
  awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_time_s") w = i; next }
                    { $w = ""; print }' "$1/runs.csv" | sort
}
same_rows() { diff <(rows "$1") <(rows "$2") >/dev/null; }
row_count() { echo $(($(wc -l <"$1/runs.csv") - 1)); }

cp "$data/maps/two_rooms.txt" "$tmp/two_rooms.txt"
cat >"$tmp/sweep.yaml" <<YAML
maps: [two_rooms.txt]
strategies:
  - mindist
  - {name: discoverage, theta: [0.3, 0.5]}
team_sizes: [1, 2]
ranges: 0.4
starts: 4
seed: 3
YAML

check "batch runs the sweep" bash -c "'$bin' batch '$tmp/sweep.yaml' --out '$tmp/full' -j 2 >'$tmp/out.txt' 2>'$tmp/err.txt'"
check "24 rows" test "$(row_count "$tmp/full")" -eq 24
check "one curve per run" test "$(ls "$tmp/full/curves" | wc -l)" -eq 24
check "sweep copied" cmp -s "$tmp/sweep.yaml" "$tmp/full/sweep.yaml"
check "report written" grep -q "Paired against mindist" "$tmp/full/report.md"
check "report csv written" grep -q "^paired,two-rooms,discoverage(theta=0.3),mindist,1," "$tmp/full/report.csv"
is_png() { cmp -s -n 8 <(printf '\211PNG\r\n\032\n') "$1"; }
links_resolve() {  # every image link of DIR/report.md names a PNG in DIR
  local n=0 f
  for f in $(grep -o '](plots/[^)]*)' "$1/report.md" | sed 's/^](//; s/)$//'); do
    is_png "$1/$f" || { echo "not a PNG: $1/$f"; return 1; }
    n=$((n + 1))
  done
  [ "$n" -eq "$2" ]
}
check "plots heading" grep -q "^## Plots" "$tmp/full/report.md"
check "one coverage and one box plot per map x team size" test "$(ls "$tmp/full/plots" | wc -l)" -eq 4
check "coverage plot linked" grep -q "](plots/coverage_two-rooms_n2_r0.4_v0.1.png)" "$tmp/full/report.md"
check "box plot linked" grep -q "](plots/box99_two-rooms_n1_r0.4_v0.1.png)" "$tmp/full/report.md"
check "linked plots are PNGs" links_resolve "$tmp/full" 4
check "no progress noise when not a terminal" test ! -s "$tmp/err.txt"
check "summary line" grep -q "24 run(s) done" "$tmp/out.txt"
check "variant label" grep -q "two-rooms_n2_s3_discoverage-theta=0.5_r0.4_v0.1,.*,discoverage(theta=0.5),discoverage,2," "$tmp/full/runs.csv"
check "no temporary files left" test -z "$(find "$tmp/full" -name '*.tmp.*')"
check "refuses to overwrite" expect_exit 2 "not empty" batch "$tmp/sweep.yaml" --out "$tmp/full"
cp "$tmp/full/runs.csv" "$tmp/runs_before.csv"
check "finished sweep resumed does nothing" expect_exit 0 " 0 run(s) done" batch "$tmp/sweep.yaml" --out "$tmp/full" --resume
check "runs.csv untouched by the empty resume" cmp -s "$tmp/runs_before.csv" "$tmp/full/runs.csv"
check "deterministic" bash -c "'$bin' batch '$tmp/sweep.yaml' --out '$tmp/again' -j 1 -q"
check "same rows with one thread" same_rows "$tmp/full" "$tmp/again"

# kill -9 mid-sweep (a bigger sweep so that the kills land inside it), then resume.
sed 's/starts: 4/starts: 20/' "$tmp/sweep.yaml" >"$tmp/big.yaml"
"$bin" batch "$tmp/big.yaml" --out "$tmp/big_full" -j 2 -q
for t in 0.2 0.4 0.6; do
  timeout -s KILL "$t" "$bin" batch "$tmp/big.yaml" --out "$tmp/big_killed" -j 2 --resume -q
done
echo "rows after the kills: $(row_count "$tmp/big_killed") of $(row_count "$tmp/big_full")"
# Simulate a torn last row and lost curve files on top of it.
if [ "$(row_count "$tmp/big_killed")" -gt 3 ]; then
  truncate -s -7 "$tmp/big_killed/runs.csv"
  rm -f "$(ls "$tmp"/big_killed/curves/*.csv | head -2)"
fi
check "resume after kill -9" bash -c "'$bin' batch '$tmp/big.yaml' --out '$tmp/big_killed' -j 2 --resume -q"
check "resumed rows equal uninterrupted rows" same_rows "$tmp/big_full" "$tmp/big_killed"
check "resumed curves equal" diff -r "$tmp/big_full/curves" "$tmp/big_killed/curves"

# Shards and merge.
check "shard 1/2" "$bin" batch "$tmp/sweep.yaml" --out "$tmp/s1" --shard 1/2 -q
check "shard 2/2" "$bin" batch "$tmp/sweep.yaml" --out "$tmp/s2" --shard 2/2 -q
check "shard sizes" test "$(row_count "$tmp/s1")" -eq 12 -a "$(row_count "$tmp/s2")" -eq 12
check "merge" "$bin" merge "$tmp/s1" "$tmp/s2" --out "$tmp/merged" -q
check "merged rows equal full sweep" same_rows "$tmp/full" "$tmp/merged"
check "merged report" cmp -s <(tail -n +2 "$tmp/full/report.csv") <(tail -n +2 "$tmp/merged/report.csv")
check "merge names missing runs" expect_exit 2 "12 run(s) missing" merge "$tmp/s1" --out "$tmp/m2"
check "merge names duplicated runs" expect_exit 2 "duplicated: two-rooms_n1_s0_mindist_r0.4_v0.1" merge "$tmp/s1" "$tmp/s2" "$tmp/s1" --out "$tmp/m3"
check "merge refuses other sweeps" expect_exit 2 "different sweeps" merge "$tmp/s1" "$tmp/big_full" --out "$tmp/m4"
check "nothing written by failed merges" test ! -e "$tmp/m2" -a ! -e "$tmp/m3" -a ! -e "$tmp/m4"

check "report command" expect_exit 0 "24 runs" report "$tmp/merged"
check "report plots are deterministic" diff -r "$tmp/full/plots" "$tmp/merged/plots"
check "report --help names the plots" expect_exit 0 "box99_<group>.png" report --help
cp -r "$tmp/merged" "$tmp/bad_curve"
printf 'explored_fraction\n0.1\nabc\n' >"$tmp/bad_curve/curves/two-rooms_n1_s0_mindist_r0.4_v0.1.csv"
check "malformed curve names file and line" expect_exit 2 "two-rooms_n1_s0_mindist_r0.4_v0.1.csv:3:1" report "$tmp/bad_curve"
check "bad shard" expect_exit 2 "K/N" batch "$tmp/sweep.yaml" --out "$tmp/x" --shard 3/2
printf 'maps: [two_rooms.txt]\nstrategies: [mindist]\nteam_sizes: [1]\nrange: 2\n' >"$tmp/bad.yaml"
check "bad sweep names line and key" expect_exit 2 "bad.yaml:4: range: unknown key" batch "$tmp/bad.yaml" --out "$tmp/x"
check "resume with another sweep" expect_exit 2 "different sweep file" batch "$tmp/big.yaml" --out "$tmp/full" --resume
check "nothing written on error" test ! -e "$tmp/x"
check "help" expect_exit 0 "--shard" batch --help
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
