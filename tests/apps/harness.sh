# Shared by the end-to-end scripts in tests/apps/: a temporary directory removed on exit, pass/fail
# counters, and the check helpers. Source it after setting `bin`.
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
check() {  # check NAME COMMAND...
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else echo "FAILED: $name"; failed=$((failed + 1)); fi
}
expect_exit() {  # expect_exit CODE PATTERN ARGS...: run $bin ARGS, expect the exit code and text
  local code="$1" pattern="$2"; shift 2
  local out rc
  out="$("$bin" "$@" 2>&1)"; rc=$?
  if [ "$rc" -ne "$code" ]; then echo "exit $rc, expected $code: $*"; echo "$out"; return 1; fi
  if ! grep -q -- "$pattern" <<<"$out"; then echo "missing '$pattern' in: $out"; return 1; fi
}
