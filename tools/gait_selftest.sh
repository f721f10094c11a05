#!/usr/bin/env bash
# The gait optimizer's self-tests, in the test runner's protocol (last line "TEST-COUNTS p f"):
#  1. IPOPT's derivative checker (first order: our AD Jacobian against IPOPT's finite differences)
#     on a small instance of each model (DS 2, SS 3 intervals), at the initial point;
#  2. determinism: each model's stepping gait solved twice from a cold start (≈ 1 s and ≈ 6 s
#     with the Gauss-Newton Hessian, 2026-12-17), fingerprints of the solution vectors (FNV-1a of the doubles'
#     bytes) must be identical and the status optimal;
#  3. LICQ at the simple model's optimum: `--rank` on the first of those solves finds no dependent
#     active constraint (the full model's QR, 4.7k × 4.6k dense, would take minutes).
set -uo pipefail
opt=$(realpath "${1:-build/host/gait-opt}")
passed=0
failed=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"  # IPOPT reads ./ipopt.opt if present: run where there is none

check() {  # name, condition (0 = pass)
  if [ "$2" -eq 0 ]; then passed=$((passed + 1)); echo "PASS $1"; else failed=$((failed + 1)); echo "FAIL $1"; fi
}

# Independent runs, two at a time (2-core CI machine): the checks, then the two solves.
for model in simple full; do "$opt" --model "$model" --check --ds 2 --ss 3 > "check_$model.log" 2>&1 & done
wait
for run in 1 2; do "$opt" --model full --quiet --max-iter 3000 > "full_$run.log" 2>&1 & done
wait
for model in simple full; do
  grep -q "No errors detected by derivative checker" "check_$model.log"
  ok=$?
  [ $ok -eq 0 ] || grep -E "^\*|error" "check_$model.log" | head -n 20
  check "derivative checker, $model model (DS 2, SS 3)" $ok
done

for run in 1 2; do "$opt" --model simple --quiet $([ $run = 1 ] && echo --rank) > "solve_$run.log" 2>&1 & done
wait
for run in 1 2; do tail -n 1 "solve_$run.log"; done
grep -E "^active constraints" solve_1.log
grep -qE "^active constraints: [0-9]+ \(variables [0-9]+\), numerical rank [0-9]+: 0 dependent$" solve_1.log
check "simple model's active constraints at the optimum are independent (LICQ)" $?
f1=$(sed -nE 's/.*Solve_Succeeded.*solution ([0-9a-f]+)$/\1/p' solve_1.log)
f2=$(sed -nE 's/.*Solve_Succeeded.*solution ([0-9a-f]+)$/\1/p' solve_2.log)
[ -n "$f1" ] && [ "$f1" = "$f2" ]
check "simple model solves to optimal, bit-identical twice ($f1 / $f2)" $?
for run in 1 2; do tail -n 1 "full_$run.log"; done
g1=$(sed -nE 's/.*Solve_Succeeded.*solution ([0-9a-f]+)$/\1/p' full_1.log)
g2=$(sed -nE 's/.*Solve_Succeeded.*solution ([0-9a-f]+)$/\1/p' full_2.log)
[ -n "$g1" ] && [ "$g1" = "$g2" ]
check "full model solves to optimal, bit-identical twice ($g1 / $g2)" $?
echo "TEST-COUNTS $passed $failed"
[ "$failed" -eq 0 ]
