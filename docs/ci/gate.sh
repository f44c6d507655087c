#!/usr/bin/env bash
# The map gate of docs/ci.md: runs a project headless and checks its metrics against the
# thresholds of an expectations file. Exit 0 when every threshold holds, 1 when one fails
# (one line per failed threshold), 2 for bad input. The CI example calls this script, and
# ctest (test `ci_gate_demo`) calls it on the demo project, so the example is tested.
# Usage: gate.sh PROJECT.agrimap.json EXPECT.json [OUT_DIR]
set -euo pipefail
cli="${AGRIMAP_CLI:-agrimap-cli}"
project="${1:?usage: gate.sh PROJECT.agrimap.json EXPECT.json [OUT_DIR]}"
expect="${2:?usage: gate.sh PROJECT.agrimap.json EXPECT.json [OUT_DIR]}"
out="${3:-gate-out}"
"$cli" check "$project" --expect "$expect" --out "$out" --quiet
