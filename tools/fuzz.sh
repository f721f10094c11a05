#!/usr/bin/env bash
# Coverage-guided fuzzing of the Cassie UDP codec: libFuzzer with ASan and UBSan (Debian clang).
#
#   tools/fuzz.sh [seconds]     default 60
#
# Builds build/fuzz/fuzz_cassie_out_decoder from tests/fuzz/fuzz_cassie_out_decoder.cpp and the
# codec sources (hal/cassie_udp/*.cpp, firmware flags), seeds build/fuzz/seeds from the golden
# datagrams of tests/hal/cassie_udp/golden_datagrams.hpp, and fuzzes for the given time, growing
# the corpus in build/fuzz/corpus across runs. A crash, a sanitizer report or a violated property
# of the fuzz target leaves its input in build/fuzz/artifacts/ and makes this script exit non-zero.
set -euo pipefail

seconds=${1:-60}
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: tools/fuzz.sh [seconds]" >&2
  exit 2
fi

cd "$(dirname "$0")/.."
CLANGXX=${CLANGXX:-clang++}
out=build/fuzz
bin=$out/fuzz_cassie_out_decoder
mkdir -p "$out/seeds" "$out/corpus" "$out/artifacts"

command -v "$CLANGXX" > /dev/null || { echo "fuzz.sh: $CLANGXX not found (Debian: apt-get install clang)" >&2; exit 2; }
command -v xxd > /dev/null || { echo "fuzz.sh: xxd not found" >&2; exit 2; }

flags=(-std=c++17 -O1 -g -fno-omit-frame-pointer
       -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
       -Wall -Wextra -Wpedantic -Wshadow -Werror
       -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-math-errno
       -I. -include firmware/config/eigen_config.hpp)
sources=(tests/fuzz/fuzz_cassie_out_decoder.cpp hal/cassie_udp/*.cpp)
echo "== fuzz: building $bin ($($CLANGXX --version | head -n 1))"
"$CLANGXX" "${flags[@]}" "${sources[@]}" -o "$bin"

echo "== fuzz: seeding $out/seeds from the golden datagrams"
rm -f "$out/seeds"/golden_*
n=0
while read -r hex; do
  n=$((n + 1))
  printf '%s' "$hex" | xxd -r -p > "$out/seeds/golden_$n"
done < <(grep -oE '"[0-9a-f]{100,}"' tests/hal/cassie_udp/golden_datagrams.hpp | tr -d '"')
[ "$n" -gt 0 ] || { echo "fuzz.sh: no golden datagrams found" >&2; exit 2; }
echo "   $n seeds"

echo "== fuzz: running for $seconds s"
log=$out/last_run.log
set +e
"$bin" -max_total_time="$seconds" -max_len=1024 -timeout=10 -print_final_stats=1 \
       -artifact_prefix="$out/artifacts/" "$out/corpus" "$out/seeds" > "$log" 2>&1
rc=$?
set -e
tail -n 25 "$log"
runs=$(grep -E '^stat::number_of_executed_units:' "$log" | awk '{print $2}' | tail -n 1)
if [ "$rc" -ne 0 ]; then
  echo "fuzz: FAILED (exit $rc) after ${runs:-?} executions; full log $log, input in $out/artifacts/"
  exit 1
fi
echo "fuzz: OK, ${runs:-?} executions in $seconds s, no crash (corpus: $(ls "$out/corpus" | wc -l) inputs)"
