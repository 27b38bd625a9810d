#!/usr/bin/env bash
# Runs a program and checks its exit code and its output (stdout and stderr together): every REGEX
# (grep -E) must match some line. The output is echoed, so a failing test shows what it got.
# Usage: expect.sh EXIT_CODE [REGEX...] -- PROGRAM [ARG...]
set -uo pipefail
if [ $# -lt 3 ]; then
  sed -n 's/^# Usage: //p' "$0" >&2
  exit 2
fi
want=$1
shift
patterns=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  patterns+=("$1")
  shift
done
if [ $# -lt 2 ]; then
  sed -n 's/^# Usage: //p' "$0" >&2
  exit 2
fi
shift
out=$("$@" 2>&1)
code=$?
printf '%s\n' "$out"
status=0
if [ "$code" -ne "$want" ]; then
  echo "FAIL: exit code $code, expected $want" >&2
  status=1
fi
for p in "${patterns[@]}"; do
  if ! grep -Eq -- "$p" <<<"$out"; then
    echo "FAIL: no output line matches /$p/" >&2
    status=1
  fi
done
exit $status
