#!/usr/bin/env bash
# End-to-end checks of `discoverage plot`: a chart of the requested size and format from a tiny
# CSV, skipped rows reported, and bad input rejected with exit code 2 and file:line.
set -uo pipefail
bin="$1"
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
# Charts draw text (fontconfig, whose suppressed leaks LSan would list on stderr under the asan
# preset): keep stderr for the program's own output.
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}print_suppressions=0"

png_size() {  # png_size FILE: "WIDTH HEIGHT" from the IHDR chunk
  od -An -tu1 -j16 -N8 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'
}

cat >"$tmp/runs.csv" <<'CSV'
strategy,team,"range m",it99,wall_time_s
mindist,1,2,1200,0.4
discoverage,1,2,1000,0.5
discoverage,2,2,600,
mindist,2,2,700,0.6
"disco, tuned",4,2,300,1.5
mindist,4,3,nan,2.5
CSV

check "plot writes a PNG" "$bin" plot "$tmp/runs.csv" --x team --y it99 --series strategy --out "$tmp/a.png" \
  --width 640 --height 360 --title "iterations to 99 %" -q
check "PNG signature" bash -c "head -c 8 '$tmp/a.png' | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"
check "PNG of the requested size" test "$(png_size "$tmp/a.png")" = "640 360"
check "no temporary files" bash -c "! ls -a '$tmp' | grep -q tmp"
check "same input same bytes" bash -c "'$bin' plot '$tmp/runs.csv' --x team --y it99 --series strategy --out '$tmp/b.png' --width 640 --height 360 --title 'iterations to 99 %' -q && cmp -s '$tmp/a.png' '$tmp/b.png'"
"$bin" plot "$tmp/runs.csv" --x team --y it99 --out "$tmp/c.png" >"$tmp/c.out" 2>"$tmp/c.err"
check "skipped rows on stderr" grep -q "^discoverage: skipped 1 row without a value$" "$tmp/c.err"
check "wrote line on stdout" grep -q "^wrote .*c.png (1 series, 5 points)$" "$tmp/c.out"
check "where, log axes, points, svg" bash -c "'$bin' plot '$tmp/runs.csv' --x team --y wall_time_s --where 'range m=2' --series strategy --log-x --log-y --points --out '$tmp/sub/d.svg' -q 2>/dev/null && grep -q '<svg' '$tmp/sub/d.svg'"
check "pdf" bash -c "'$bin' plot '$tmp/runs.csv' --x team --y it99 --lines --out '$tmp/e.pdf' -q && head -c 4 '$tmp/e.pdf' | grep -q '%PDF'"
check "help" expect_exit 0 "--series" plot --help

printf 'x,y\n1,2\n2,oops\n' >"$tmp/bad.csv"
check "non-numeric y names file:line" expect_exit 2 "bad.csv:3: y column 'y': expected a number, got 'oops'" plot "$tmp/bad.csv" --x x --y y --out "$tmp/f.png"
printf 'x,y\n1,2\n0,3\n' >"$tmp/zero.csv"
check "log axis rejects 0 with the line" expect_exit 2 "zero.csv:3: x column 'x'.*log axis" plot "$tmp/zero.csv" --x x --y y --log-x --out "$tmp/f.png"
printf 'x,y\n1,2\n3\n' >"$tmp/short.csv"
check "short row names the line" expect_exit 2 "short.csv:3: expected 2 fields" plot "$tmp/short.csv" --x x --y y --out "$tmp/f.png"
check "unknown column" expect_exit 2 "runs.csv:1: x column 'teams' is not in the header" plot "$tmp/runs.csv" --x teams --y it99 --out "$tmp/f.png"
check "missing file" expect_exit 2 "nope.csv" plot "$tmp/nope.csv" --x x --y y --out "$tmp/f.png"
check "bad extension" expect_exit 2 "\-\-out.*.png, .svg or .pdf" plot "$tmp/runs.csv" --x team --y it99 --out "$tmp/f.gif"
check "bad where" expect_exit 2 "COLUMN=VALUE" plot "$tmp/runs.csv" --x team --y it99 --where strategy --out "$tmp/f.png"
check "nothing left" expect_exit 2 "no rows to plot" plot "$tmp/runs.csv" --x team --y it99 --where strategy=none --out "$tmp/f.png"
check "lines and points exclude each other" expect_exit 2 "" plot "$tmp/runs.csv" --x team --y it99 --lines --points --out "$tmp/f.png"
check "width too small" expect_exit 2 "width" plot "$tmp/runs.csv" --x team --y it99 --width 10 --out "$tmp/f.png"
check "nothing written on error" test ! -e "$tmp/f.png"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
