#!/usr/bin/env bash
# Installs what is missing, then configures and builds agrimap (Release) into build/.
# Usage: scripts/build.sh [extra cmake -D options]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
export CCACHE_DIR="${CCACHE_DIR:-${HOME:-/root}/.cache/agrimap-ccache}"
# Paths relative to the checkout, so that another clone of the same sources hits the cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
jobs="$(nproc 2>/dev/null || echo 2)"
# Python3_EXECUTABLE: rosbag_storage's CMake config runs Python and needs Debian's.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DPython3_EXECUTABLE=/usr/bin/python3 "$@"
cmake --build build -j "$jobs"
