#!/usr/bin/env bash
# Runs each test binary given, shows CppUTest's own output, and ends with the total as the last
# line, exactly "N passed, N failed" (test executions summed over binaries and build variants).
# Exits non-zero if any test failed or any binary crashed.
set -uo pipefail
total_passed=0
total_failed=0
status=0
for bin in "$@"; do
  name=${bin#build/}
  echo "=== $name"
  log=$(mktemp)
  "$bin" 2>&1 | tee "$log"
  rc=${PIPESTATUS[0]}
  counts=$(grep -E '^TEST-COUNTS ' "$log" | tail -n 1)
  rm -f "$log"
  if [ -z "$counts" ]; then
    echo "[$name] crashed or aborted (exit $rc) before reporting its counts"
    total_failed=$((total_failed + 1))
    status=1
    continue
  fi
  read -r _ passed failed <<< "$counts"
  total_passed=$((total_passed + passed))
  total_failed=$((total_failed + failed))
  [ "$rc" -eq 0 ] && [ "$failed" -eq 0 ] || status=1
done
echo "$total_passed passed, $total_failed failed"
exit $status
