#!/usr/bin/env bash
# End-to-end checks of `discoverage demo`: every promised file, PNG sizes, the table's columns,
# identical figures on a rerun, atomic writes. Uses --quick (short office runs) to stay fast
# under the sanitizers; the e-puck run is complete either way.
set -uo pipefail
bin="$1"
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
png_size() {  # png_size FILE -> "WIDTHxHEIGHT" from the signature and IHDR chunk
  local sig
  sig="$(head -c 16 "$1" | od -An -tx1 | tr -d ' \n')"
  [ "$sig" = "89504e470d0a1a0a0000000d49484452" ] || { echo "not a PNG"; return; }
  local w h
  w="$(od -An -tu4 --endian=big -j16 -N4 "$1" | tr -d ' ')"
  h="$(od -An -tu4 --endian=big -j20 -N4 "$1" | tr -d ' ')"
  echo "${w}x${h}"
}
expect_png() {  # expect_png FILE WIDTHxHEIGHT
  local got
  got="$(png_size "$1")"
  [ "$got" = "$2" ] || { echo "$1: $got, expected $2"; return 1; }
}

check "demo runs" bash -c "'$bin' demo --quick --out '$tmp/a' > '$tmp/a.log'"
# 200 x 100 office cells at 8 px + margins and the title and scale bar strips, 1.6 times their
# size at 1000 px (1600 px of map); 40 x 40 e-puck cells at 24 px; plots 800 x 500.
for f in fig4a fig4b; do check "$f.png size" expect_png "$tmp/a/$f.png" 1638x931; done
check "fig4c.png size" expect_png "$tmp/a/fig4c.png" 800x500
for f in fig5a fig5b fig5c fig5d fig5e fig5j; do check "$f.png size" expect_png "$tmp/a/$f.png" 984x1042; done
for f in fig4a.png fig4b.png fig4c.png fig4_table.csv fig4_table.md fig5a.png fig5b.png fig5c.png fig5d.png fig5e.png fig5j.png; do
  check "prints where $f went" grep -q "wrote $tmp/a/$f " "$tmp/a.log"
done
check "comm_office.png size" expect_png "$tmp/a/comm_office.png" 1638x963
check "prints where comm_office.png went" grep -q "wrote $tmp/a/comm_office.png .*limited communication" "$tmp/a.log"
check "unemployment stages" bash -c "grep 'fig5b' '$tmp/a.log' | grep -q 'unemployed' && grep 'fig5c' '$tmp/a.log' | grep -q 'exploring again'"
check "csv header" grep -qx "strategy,status,iterations,iterations_to_90,iterations_to_99,iterations_to_100,path_length_m,wall_time_s" "$tmp/a/fig4_table.csv"
check "csv rows" bash -c "[ \$(wc -l < '$tmp/a/fig4_table.csv') -eq 3 ] && grep -q '^discoverage,' '$tmp/a/fig4_table.csv' && grep -q '^mindist,' '$tmp/a/fig4_table.csv' && ! awk -F, 'NF != 8' '$tmp/a/fig4_table.csv' | grep -q ."
check "markdown header" grep -q "^| strategy | status | iterations | to 90 % | to 99 % | to 100 % | path length \[m\] | wall time \[s\] |$" "$tmp/a/fig4_table.md"
check "no temporary files left" bash -c "! ls -a '$tmp/a' | grep -q tmp"
check "rerun with -q prints nothing" bash -c "[ -z \"\$('$bin' demo --quick --out '$tmp/b' -q)\" ]"
for f in fig4a fig4b fig4c fig5a fig5b fig5c fig5d fig5e fig5j comm_office; do
  check "$f.png identical on a rerun" cmp -s "$tmp/a/$f.png" "$tmp/b/$f.png"
done
check "table identical apart from wall times" bash -c "diff <(cut -d, -f1-7 '$tmp/a/fig4_table.csv') <(cut -d, -f1-7 '$tmp/b/fig4_table.csv')"
check "svg format" bash -c "'$bin' demo --quick --format svg --out '$tmp/s' -q && grep -q '<svg' '$tmp/s/fig4a.svg' && grep -q '<svg' '$tmp/s/fig5j.svg' && grep -q '<svg' '$tmp/s/fig4c.svg'"
check "bad format" bash -c "! '$bin' demo --format bmp --out '$tmp/e' 2>/dev/null; [ ! -e '$tmp/e' ]"
check "help" bash -c "'$bin' demo --help | grep -q -- --quick"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
