#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (fuzz preset: Clang, ASan + UBSan) and runs each for
# SECONDS seconds (default 20) on its committed seed corpus tests/fuzz/corpus/<target>/, growing a
# working corpus in build/fuzz/corpus/<target>/. Exits non-zero at the first finding; the crashing
# input is left in build/fuzz/findings/. A long run: scripts/fuzz.sh 600
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
shift || true
scripts/install-deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)" >/dev/null
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_ros_map_yaml fuzz_image fuzz_text_map fuzz_scenario fuzz_sweep fuzz_csv fuzz_run_outputs
           fuzz_scenario_key)
fi
mkdir -p build/fuzz/findings
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
for t in "${targets[@]}"; do
  work="build/fuzz/corpus/$t"
  mkdir -p "$work"
  log="build/fuzz/$t.log"
  if ! "build/fuzz/tests/fuzz/$t" -max_total_time="$seconds" -max_len=8192 -rss_limit_mb=3072 -timeout=20 \
      -artifact_prefix="build/fuzz/findings/$t-" -print_final_stats=1 \
      "$work" "tests/fuzz/corpus/$t" >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "fuzz: $t found a problem; the input is in build/fuzz/findings/" >&2
    exit 1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
  echo "fuzz: $t ${runs:-?} executions in ${seconds} s, ${cov:-cov: ?}, no finding"
done
