#!/usr/bin/env bash
# Coverage-guided fuzzing of every parser of external bytes: libFuzzer with ASan and UBSan (Debian clang).
#
#   tools/fuzz.sh [SECONDS] [TARGET...]           each target for SECONDS (default 60)
#   tools/fuzz.sh --runs N [TARGET...]            each target for N executions (make fuzz-long)
#
# Targets (tests/fuzz/fuzz_<target>.cpp):
#   cassie_out_decoder    the Agility UDP codec, both directions (cassie_out and cassie_user_in)
#   firmware_input        cassie_out datagrams through codec, validation, supervisor and gate
#   scenario_parser       scenario files (host_sim/scenario/scenario.cpp)
#   sim_server_datagram   cassie_user_in datagrams as the UDP sim server applies them (MuJoCo)
#   command_line          the UDP firmware's, the sim server's and the shared option parsers
#
# Each target is built into build/fuzz/<target>, seeded from tests/fuzz/corpus/<target>/ (the
# corpus `make test` replays: tests/fuzz/test_fuzz_corpora.cpp) and, for the codec, from the golden
# datagrams; it grows build/fuzz/corpus/<target>/ across runs. A crash, a sanitizer report or a
# violated property leaves its input in build/fuzz/artifacts/ and makes this script exit non-zero.
# FUZZ_MERGE=1 merges the grown corpus back into tests/fuzz/corpus/<target>/ (minimised).
set -euo pipefail

usage() { echo "usage: tools/fuzz.sh [SECONDS | --runs N] [TARGET...]" >&2; exit 2; }
seconds=60
runs=0
if [ "${1:-}" = "--runs" ]; then
  [[ "${2:-}" =~ ^[0-9]+$ ]] && [ "$2" -ge 1 ] || usage
  runs=$2
  shift 2
elif [[ "${1:-}" =~ ^[0-9]+$ ]]; then
  seconds=$1
  [ "$seconds" -ge 1 ] || usage
  shift
elif [ -n "${1:-}" ] && [[ "$1" == -* ]]; then
  usage
fi
all_targets=(cassie_out_decoder firmware_input scenario_parser sim_server_datagram command_line)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")

cd "$(dirname "$0")/.."
CLANGXX=${CLANGXX:-clang++}
out=build/fuzz
mkdir -p "$out/seeds" "$out/artifacts"
command -v "$CLANGXX" > /dev/null || { echo "fuzz.sh: $CLANGXX not found (Debian: apt-get install clang)" >&2; exit 2; }
command -v xxd > /dev/null || { echo "fuzz.sh: xxd not found" >&2; exit 2; }

common=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
        -Wall -Wextra -Wpedantic -Wshadow -Werror -I. -isystem /usr/include/eigen3
        -include firmware/config/eigen_config.hpp -DCASSIE_FUZZ_ENTRY)
fw_flags=(-fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-math-errno)
find_cpp() { find "$@" -name '*.cpp' | sort; }

# Sources and flags per target.
sources_of() {
  case "$1" in
    cassie_out_decoder) echo tests/fuzz/fuzz_cassie_out_decoder.cpp hal/cassie_udp/*.cpp ;;
    firmware_input)
      echo tests/fuzz/fuzz_firmware_input.cpp $(find_cpp algorithms) gaits/*.cpp hal/cassie_udp/*.cpp \
           $(find_cpp firmware | grep -v '^firmware/main.cpp$') hal/replay/*.cpp hal/posix/assert_abort.cpp ;;
    scenario_parser) echo tests/fuzz/fuzz_scenario_parser.cpp host_sim/scenario/scenario.cpp ;;
    sim_server_datagram)
      echo tests/fuzz/fuzz_sim_server_datagram.cpp $(find_cpp host_sim/sim host_sim/model) \
           $(find_cpp algorithms/cassie) hal/cassie_udp/*.cpp hal/posix/assert_abort.cpp ;;
    command_line)
      echo tests/fuzz/fuzz_command_line.cpp hal/udp/udp_options.cpp host_sim/udp_server/sim_server_options.cpp ;;
    *) echo "fuzz.sh: unknown target '$1' (${all_targets[*]})" >&2; exit 2 ;;
  esac
}
flags_of() {
  case "$1" in
    cassie_out_decoder | firmware_input) echo "${fw_flags[@]}" ;;
    *) echo "" ;;
  esac
}

echo "== fuzz: $($CLANGXX --version | head -n 1)"
status=0
summary=()
for target in "${targets[@]}"; do
  bin=$out/$target
  read -r -a srcs <<< "$(sources_of "$target")"
  read -r -a extra <<< "$(flags_of "$target")"
  libs=()
  [ "$target" = sim_server_datagram ] && libs=(-lmujoco)
  echo "== fuzz: building $bin (${#srcs[@]} sources)"
  "$CLANGXX" "${common[@]}" "${extra[@]}" "${srcs[@]}" -o "$bin" "${libs[@]}"

  corpus=$out/corpus/$target
  seeds=$out/seeds/$target
  mkdir -p "$corpus" "$seeds"
  rm -f "$seeds"/*
  cp tests/fuzz/corpus/"$target"/* "$seeds"/ 2> /dev/null || true
  if [ "$target" = cassie_out_decoder ]; then
    n=0
    while read -r hex; do
      n=$((n + 1))
      printf '%s' "$hex" | xxd -r -p > "$seeds/golden_$n"
    done < <(grep -oE '"[0-9a-f]{100,}"' tests/hal/cassie_udp/golden_datagrams.hpp | tr -d '"')
    [ "$n" -gt 0 ] || { echo "fuzz.sh: no golden datagrams found" >&2; exit 2; }
  fi
  [ -n "$(ls "$seeds")" ] || { echo "fuzz.sh: no seeds for $target" >&2; exit 2; }

  limit=(-max_total_time="$seconds")
  [ "$runs" -gt 0 ] && limit=(-runs="$runs")
  echo "== fuzz: $target, ${limit[*]}, $(ls "$seeds" | wc -l) seeds"
  log=$out/$target.log
  set +e
  "$bin" "${limit[@]}" -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
         -artifact_prefix="$out/artifacts/$target-" "$corpus" "$seeds" > "$log" 2>&1
  rc=$?
  set -e
  executed=$(grep -E '^stat::number_of_executed_units:' "$log" | awk '{print $2}' | tail -n 1)
  if [ "$rc" -ne 0 ]; then
    tail -n 40 "$log"
    echo "fuzz: $target FAILED (exit $rc) after ${executed:-?} executions; log $log, input in $out/artifacts/"
    status=1
    summary+=("$target FAILED after ${executed:-?} executions")
    continue
  fi
  summary+=("$target OK: ${executed:-?} executions, corpus $(ls "$corpus" | wc -l) inputs")
  if [ "${FUZZ_MERGE:-0}" = 1 ]; then
    "$bin" -merge=1 "tests/fuzz/corpus/$target" "$corpus" > "$out/$target.merge.log" 2>&1
  fi
done
printf 'fuzz: %s\n' "${summary[@]}"
exit $status
