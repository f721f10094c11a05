#!/usr/bin/env bash
# `make gaits`: regenerates the baked gait tables with the optimizer (host-only, IPOPT), then
# rebuilds and runs the independent checker against the new tables. The tables change together
# or not at all: if a solve does not reach IPOPT's optimal status (gait-opt / gait-library exit
# non-zero) or the checker rejects a new table, all of them are put back as they were (and the
# checker rebuilt against them), the rejected ones kept in build/gaits-rejected/ to inspect.
# Review `git diff gaits/` before committing.
set -euo pipefail
bin=build/host
tables=(gaits/gait_table_stepping_full.cpp gaits/gait_table_stepping_simple.cpp gaits/gait_library_table.cpp)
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
# The full model seeded by the simple model's solution on the full model's grid. The NLP has two
# local optima (cost 24.87 or 29.63, T_ds 0.03 or 0.08 s; the second's table fails the checker);
# cold from the standing guess the initial T_ds picks the basin (a quarter into its range: 24.87),
# and seeded it found 24.87 with every ordering and rounding probe tried (docs/gaits.md).
"$bin/gait-opt" --model full --seed-simple --quiet --max-iter 3000 --table gaits/gait_table_stepping_full.cpp --symbol kGaitSteppingFull
# The simple stepping gait is the (simple-model) library's vx = 0 entry: one solve writes both. The
# grid v_x 0 … 0.2, v_y ±0.1 m/s is where every entry passes the checker with the soft touchdowns
# (issue 19: at v_x 0.4 and 0.6 the stance sole's torsion fails at touchdown, docs/gaits.md).
"$bin/gait-library" --vx-max 0.2 --out gaits/gait_library_table.cpp \
  --stepping-table gaits/gait_table_stepping_simple.cpp kGaitSteppingSimple
make --no-print-directory -s "$bin/gait-check"
"$bin/gait-check"
rm -r "$backup"
