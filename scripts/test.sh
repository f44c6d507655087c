#!/usr/bin/env bash
# Installs what is missing, checks formatting, builds with warnings as errors and runs every
# test (unit, CLI, GUI under Xvfb) through ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
bash scripts/check-format.sh
bash scripts/build.sh -DAGRIMAP_WERROR=ON -DAGRIMAP_BUILD_TESTS=ON
cd build
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" --timeout 900
