#!/usr/bin/env bash
# examples/dynamics_sweep.sh on a small generated map: one sweep per dynamics and radius, every
# strategy; exit 0 when every run completes, 1 with the runs listed when one does not, 2 for a
# missing map; a second call resumes instead of running again.
set -uo pipefail
bin="$1"
examples="$2"
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
"$bin" generate pinholes --seed 2 --width 40 --height 30 --resolution 0.1 --out "$tmp/pin.yaml" --quiet
strategies=$("$bin" strategies | grep -c '^[^ ]')
sweep() { DISCOVERAGE="$bin" RADII="0.0 0.1" TEAM_SIZES="1, 2" STARTS=1 RANGE=1.0 "$examples/dynamics_sweep.sh" "$@"; }

out="$(sweep "$tmp/ok" "$tmp/pin.yaml" 2>&1)"; rc=$?
check "every run completes: exit 0" test "$rc" -eq 0
for d in integrator-r0.0 integrator-r0.1 unicycle-r0.0 unicycle-r0.1; do
  check "$d: one line per run" test "$(($(wc -l < "$tmp/ok/$d/runs.csv") - 1))" -eq $((strategies * 2))
  check "$d: the sweep's robots" grep -q "robots: {radius: ${d#*-r}, dynamics: ${d%-r*}}" "$tmp/ok/sweep-$d.yaml"
done
check "the summary per sweep" grep -qF "unicycle, radius 0.1: all $((strategies * 2)) runs complete" <<<"$out"
before="$(stat -c %Y "$tmp/ok/unicycle-r0.1/runs.csv")"
sleep 1
check "a second call resumes" sweep "$tmp/ok" "$tmp/pin.yaml" >/dev/null
check "nothing run again" test "$(stat -c %Y "$tmp/ok/unicycle-r0.1/runs.csv")" = "$before"

out="$(MAX_ITERATIONS=3 sweep "$tmp/cut" "$tmp/pin.yaml" 2>&1)"; rc=$?
check "a run that does not complete: exit 1" test "$rc" -eq 1
check "and it is listed" grep -q 'runs that did not complete' <<<"$out"
check "with its status" grep -q ',max_iterations,' <<<"$out"

# A path that YAML would misread unquoted: ': ' starts a mapping, ' #' a comment, and a quote.
odd="$tmp/it's: odd #1"
mkdir -p "$odd"
"$bin" generate pinholes --seed 2 --width 40 --height 30 --resolution 0.1 --out "$odd/pin.yaml" --quiet
out="$(RADII=0.0 sweep "$tmp/odd" "$odd/pin.yaml" 2>&1)"; rc=$?
check "a map path with ': ', ' #' and a quote: exit 0" test "$rc" -eq 0
check "and its runs" test "$(($(wc -l < "$tmp/odd/unicycle-r0.0/runs.csv") - 1))" -eq $((strategies * 2))

out="$(sweep "$tmp/bad" "$tmp/none.yaml" 2>&1)"; rc=$?
check "a missing map: exit 2" test "$rc" -eq 2
check "named" grep -qF "map file not found: $tmp/none.yaml" <<<"$out"
out="$(sweep 2>&1)"; rc=$?
check "no arguments: exit 2" test "$rc" -eq 2
check "with the usage" grep -q usage <<<"$out"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
