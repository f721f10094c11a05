#!/usr/bin/env bash
# Runs each test binary given, shows CppUTest's own output, and ends with the total as the last
# line, exactly "N passed, N failed" (test executions summed over binaries and build variants).
# Exits non-zero if any test failed or any binary crashed.
#
#   tools/run_tests.sh BIN... [--alone BIN...]
# The binaries are independent, so those before `--alone` run TEST_JOBS at a time (default: the
# number of cores; the CI machine has 2): `make test` on a built tree ran them in 77 s one after
# the other, in 51 s two at a time. Those after it run one at a time once the others are done:
# the UDP loopback suites (sim_tests) spawn a simulator and a firmware that keep real-time
# deadlines, and must not share the cores with another suite. Each binary's output is buffered
# and shown whole, in the order given.
set -uo pipefail
jobs_max=${TEST_JOBS:-$(nproc)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() {  # index, binary: output and exit status into $work
  "$2" > "$work/$1.log" 2>&1
  echo $? > "$work/$1.rc"
}
bins=()
i=0
alone=0
for arg in "$@"; do
  if [ "$arg" = "--alone" ]; then
    wait
    alone=1
    continue
  fi
  bins+=("$arg")
  if [ $alone -eq 1 ]; then
    run $i "$arg"
  else
    while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n; done
    run $i "$arg" &
  fi
  i=$((i + 1))
done
wait

total_passed=0
total_failed=0
status=0
i=0
for bin in "${bins[@]}"; do
  name=${bin#build/}
  echo "=== $name"
  cat "$work/$i.log"
  rc=$(cat "$work/$i.rc" 2> /dev/null || echo 255)
  counts=$(grep -E '^TEST-COUNTS ' "$work/$i.log" | tail -n 1)
  i=$((i + 1))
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
