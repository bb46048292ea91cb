#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the UI tests in a real Blender window under Xvfb (event simulation, no user input):
#   bash blender_tests/ui/run_ui_tests.sh OUTDIR
# Each test writes OUTDIR/<test>/ui_test_result.json and its screenshots; this script exits
# non-zero unless every test's Blender exited 0 AND its result file says it passed.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
out="${1:-$repo/test-output}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
BLENDER="${BLENDER:-blender}"
TIMEOUT_S="${UI_TEST_TIMEOUT:-300}"
PY=/usr/bin/python3

if ! command -v xvfb-run >/dev/null 2>&1; then
    echo "run_ui_tests: xvfb-run is missing (apt-get install xvfb)" >&2
    exit 2
fi

status=0
for test in "$here"/test_*.py; do
    name="$(basename "$test" .py)"
    dir="$out/ui/$name"
    rm -rf "$dir"
    mkdir -p "$dir"
    echo "run_ui_tests: $name (log: $dir/blender.log)"
    timeout --kill-after=10 "$TIMEOUT_S" \
        xvfb-run -a -s "-screen 0 1280x1024x24" \
        "$BLENDER" --factory-startup --enable-event-simulate --python-exit-code 1 \
        -p 0 0 1280 1000 --python "$test" -- --out "$dir" >"$dir/blender.log" 2>&1
    rc=$?
    grep -E '^\[ui-test' "$dir/blender.log" || true
    if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
        echo "run_ui_tests: FAIL $name: timed out after ${TIMEOUT_S}s" >&2
        status=1
        continue
    fi
    if ! "$PY" - "$dir/ui_test_result.json" <<'PYEOF'
import json, sys
try:
    with open(sys.argv[1]) as f:
        result = json.load(f)
except (OSError, ValueError) as exc:
    print(f"no result file: {exc}")
    sys.exit(1)
sys.exit(0 if result.get("passed") is True else 1)
PYEOF
    then
        echo "run_ui_tests: FAIL $name (exit code $rc); see $dir/blender.log" >&2
        status=1
    elif [ "$rc" -ne 0 ]; then
        echo "run_ui_tests: FAIL $name: Blender exited $rc" >&2
        status=1
    else
        echo "run_ui_tests: PASS $name (screenshots in $dir)"
    fi
done
exit "$status"
