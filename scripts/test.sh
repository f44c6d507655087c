#!/usr/bin/env bash
# Installs what is missing, checks formatting, builds with warnings as errors and runs every
# test (unit, CLI, GUI under Xvfb) through ctest, failing when a test labelled `data` skipped
# for want of ../shared/data; then fuzzes the hand-written parsers briefly.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
bash scripts/check-format.sh
bash scripts/build.sh -DAGRIMAP_WERROR=ON -DAGRIMAP_BUILD_TESTS=ON
cd build
# Tests labelled `data` read ../shared/data: CI must have it, so none of them may skip.
status=0
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" --timeout 900 \
  --output-junit "$root/build/ctest-junit.xml" || status=$?
bash "$root/scripts/check-data-skips.sh" "$root/build" "$root/build/ctest-junit.xml"
if ((status != 0)); then exit "$status"; fi
# The libFuzzer harnesses of the hand-written parsers, a short bounded run each.
cd "$root"
bash scripts/fuzz.sh "${AGRIMAP_FUZZ_SECONDS:-10}"
