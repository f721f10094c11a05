#!/usr/bin/env bash
# Installs the Debian packages this project needs that are not installed yet. Idempotent: when
# everything is present it only asks dpkg and exits. Needs root (or passwordless sudo) on Debian.
set -euo pipefail

packages=(
  g++ make python3 pkg-config                               # host toolchain and build tools
  libeigen3-dev cpputest libcpputest-dev                    # firmware math and unit tests
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib  # Cortex-M7 image
  qemu-system-arm                                           # target-run
  libmujoco-dev                                             # host simulator (host-only)
  coinor-libipopt-dev libopenblas0-serial                   # gait optimizer (host-only)
  valgrind                                                  # benchmarks (callgrind)
  clang xxd                                                 # make fuzz (libFuzzer)
  gnuplot-nox                                               # figures
  libosmesa6 ffmpeg                                         # headless rendering, make video
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
