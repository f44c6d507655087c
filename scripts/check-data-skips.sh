#!/usr/bin/env bash
# Fails (one line naming them) when a ctest test labelled `data` was skipped in a run that
# wrote its JUnit report to JUNIT: those tests read ../shared/data, which CI must have.
# Usage: scripts/check-data-skips.sh BUILD_DIR JUNIT
set -euo pipefail
build="$1"
junit="$2"
message="$(cd "$build" && ctest -L data --show-only=json-v1 | /usr/bin/python3 -c '
import json, sys, xml.etree.ElementTree as ET
data = {t["name"] for t in json.load(sys.stdin)["tests"]}
cases = ET.parse(sys.argv[1]).getroot().iter("testcase")
skipped = sorted(c.get("name") for c in cases
                 if c.get("name") in data and c.find("skipped") is not None)
names = ", ".join(skipped)
if skipped:
    print(f"{len(skipped)} test(s) labelled \"data\" skipped (no shared data folder: put it at"
          f" ../shared/data or set AGRIMAP_SHARED_DATA_DIR): {names}")
' "$junit")"
if [[ -n "$message" ]]; then
  echo "error: $message" >&2
  exit 1
fi
