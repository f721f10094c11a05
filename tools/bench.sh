#!/usr/bin/env bash
# `make bench`: runs every build/host/bench_* program twice — once for wall time (µs per call),
# once under callgrind for instructions per call (repeatable whatever else the machine does) —
# and writes the figures to build/bench/bench.txt. Compare before/after within one run.
set -euo pipefail
out_dir=build/bench
mkdir -p "$out_dir"
report="$out_dir/bench.txt"
shopt -s nullglob
benches=(build/host/bench_*)
{
  echo "# make bench  $(date -u +%Y-%m-%dT%H:%M:%SZ)  $(uname -m), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
  [ ${#benches[@]} -gt 0 ] || echo "no bench programs built"
  for b in "${benches[@]}"; do
    name=$(basename "$b")
    echo "## $name"
    "$b"
    rm -f "$out_dir/$name".callgrind.*
    valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$out_dir/$name.callgrind.%p" \
      "$b" > "$out_dir/$name.callgrind.log" 2>&1
    for f in "$out_dir/$name".callgrind.*; do
      case "$f" in *.log) continue ;; esac
      case_name=$(sed -nE 's/^desc: Trigger: Client Request: (.*)$/\1/p' "$f")
      [ -n "$case_name" ] || continue
      total=$(sed -nE 's/^(summary|totals): ([0-9]+).*/\2/p' "$f" | head -n 1)
      calls=$(sed -nE "s/^BENCH $case_name callgrind_calls=([0-9]+)$/\1/p" "$out_dir/$name.callgrind.log")
      [ -n "$total" ] && [ -n "$calls" ] && \
        echo "BENCH $case_name instructions_per_call=$((total / calls))"
    done
  done
} 2>&1 | tee "$report"
echo "written: $report"
