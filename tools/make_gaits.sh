#!/usr/bin/env bash
# `make gaits`: regenerates the baked gait tables with the optimizer (host-only, IPOPT), then
# rebuilds and runs the independent checker against the new tables, once per library (the checker
# checks the stepping tables and the library the build selects: GAIT_LIBRARY). The tables change
# together or not at all: if a solve does not reach IPOPT's optimal status (gait-library exits
# non-zero) or the checker rejects a new table, all of them are put back as they were (and the
# checker rebuilt against them), the rejected ones kept in build/gaits-rejected/ to inspect.
# Review `git diff gaits/` before committing.
set -euo pipefail
bin=build/host
tables=(gaits/gait_table_stepping_full.cpp gaits/gait_table_stepping_simple.cpp
        gaits/gait_library_full_table.cpp gaits/gait_library_simple_table.cpp)
backup=$(mktemp -d)
cp "${tables[@]}" "$backup/"
restore_tables() {
  local status=$?
  trap - ERR
  mkdir -p build/gaits-rejected
  cp "${tables[@]}" build/gaits-rejected/
  for t in "${tables[@]}"; do cp "$backup/$(basename "$t")" "$t"; done
  make --no-print-directory -s "$bin/gait-check" || true
  rm -r "$backup"
  echo "make gaits: failed (exit $status): the previous tables are restored; the rejected ones are in build/gaits-rejected/" >&2
  exit "$status"
}
trap restore_tables ERR
# Each stepping gait is its library's v_x = v_y = 0 entry: one solve writes both (--stepping-table).
# Full model: the (0, 0) entry only, seeded by the simple model's solution on the full model's grid
# (the NLP has two optima there, 29.03 and 28.49; the seeded one passes the checker, the cold one
# lands 0.064 m/s fast in x). The wider grid (v_x -0.3 … 1.0 × v_y ±0.3) solves, but its entries
# fail the checker (docs/gaits.md, "The full-model library"), so it is not baked.
"$bin/gait-library" --model full --vx-grid 0 --vy-max 0 --seed-simple --out gaits/gait_library_full_table.cpp \
  --stepping-table gaits/gait_table_stepping_full.cpp kGaitSteppingFull
# Simple model: v_x 0 … 0.2 × v_y ±0.3 m/s (2 × 5), where every entry passes the checker; the
# continuation from the solved neighbours, primal and dual (--predict --warm-duals MU PUSH).
"$bin/gait-library" --vx-max 0.2 --vy-grid 0.15,0.3 --predict --warm-duals 1e-2 1e-2 \
  --out gaits/gait_library_simple_table.cpp --stepping-table gaits/gait_table_stepping_simple.cpp kGaitSteppingSimple
make --no-print-directory -s GAIT_LIBRARY=full "$bin/gait-check"
"$bin/gait-check"
make --no-print-directory -s GAIT_LIBRARY=simple "$bin/gait-check"
"$bin/gait-check"
make --no-print-directory -s "$bin/gait-check"
rm -r "$backup"
