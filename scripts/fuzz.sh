#!/usr/bin/env bash
# Builds the libFuzzer harnesses of the hand-written parsers (CDR, MCAP, LAS, CARMEN) with
# clang, AddressSanitizer and UBSan into build-fuzz/, and runs each for a bounded time.
# A crash, a leak or undefined behaviour fails the run and leaves the input in build-fuzz/fuzz.
# Usage: scripts/fuzz.sh [seconds per harness, default 15]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
seconds="${1:-15}"
export CCACHE_DIR="${CCACHE_DIR:-${HOME:-/root}/.cache/agrimap-ccache}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DAGRIMAP_FUZZ=ON -DAGRIMAP_FUZZ_SECONDS="$seconds" \
  -DAGRIMAP_BUILD_GUI=OFF -DAGRIMAP_BUILD_TESTS=OFF -DAGRIMAP_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc 2>/dev/null || echo 2)" --target fuzz_cdr fuzz_mcap fuzz_las \
  fuzz_carmen
cmake --build build-fuzz --target fuzz_short
