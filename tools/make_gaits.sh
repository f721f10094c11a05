#!/usr/bin/env bash
# `make gaits`: regenerates the baked gait tables with the optimizer (host-only, IPOPT), then
# rebuilds and runs the independent checker against the new tables. A solve that does not reach
# IPOPT's optimal status writes nothing (gait-opt / gait-library exit non-zero), so the checked-in
# tables are only ever replaced by optimal ones. Review `git diff gaits/` before committing.
set -euo pipefail
bin=build/host
"$bin/gait-opt" --model full --quiet --max-iter 3000 --table gaits/gait_table_stepping_full.cpp --symbol kGaitSteppingFull
# The simple stepping gait is the (simple-model) library's vx = 0 entry: one solve writes both.
"$bin/gait-library" --out gaits/gait_library_table.cpp \
  --stepping-table gaits/gait_table_stepping_simple.cpp kGaitSteppingSimple
make --no-print-directory -s "$bin/gait-check"
"$bin/gait-check"
