#!/usr/bin/env bash
# Installs what is missing, checks formatting, builds with warnings as errors and runs every
# test (unit, CLI, GUI under Xvfb) through ctest, then fuzzes the hand-written parsers briefly.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
bash scripts/check-format.sh
bash scripts/build.sh -DAGRIMAP_WERROR=ON -DAGRIMAP_BUILD_TESTS=ON
cd build
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" --timeout 900
# The libFuzzer harnesses of the hand-written parsers, a short bounded run each.
cd "$root"
bash scripts/fuzz.sh "${AGRIMAP_FUZZ_SECONDS:-10}"
