#!/usr/bin/env bash
# `make gaits`: regenerates the baked gait tables with the optimizer (host-only, IPOPT), then
# rebuilds and runs the independent checker against the new tables. A solve that does not reach
# IPOPT's optimal status writes nothing (gait-opt / gait-library exit non-zero), so the checked-in
# tables are only ever replaced by optimal ones. Review `git diff gaits/` before committing.
set -euo pipefail
bin=build/host
# The full model seeded by the simple model's solution on the full model's grid. The NLP has two
# local optima (cost 24.87 or 29.63, T_ds 0.03 or 0.08 s; the second's table fails the checker);
# cold from the standing guess the initial T_ds picks the basin (a quarter into its range: 24.87),
# and seeded it found 24.87 with every ordering and rounding probe tried (docs/gaits.md).
"$bin/gait-opt" --model full --seed-simple --quiet --max-iter 3000 --table gaits/gait_table_stepping_full.cpp --symbol kGaitSteppingFull
# The simple stepping gait is the (simple-model) library's vx = 0 entry: one solve writes both. The
# default grid (v_x 0 … 0.6, v_y ±0.1 m/s) is where every entry passes the checker (docs/gaits.md).
"$bin/gait-library" --out gaits/gait_library_table.cpp \
  --stepping-table gaits/gait_table_stepping_simple.cpp kGaitSteppingSimple
make --no-print-directory -s "$bin/gait-check"
"$bin/gait-check"
