#!/bin/sh
# Runs every tests/cli/test_*.sh against the bikedesign binary given as $1.
# Each script gets BIKE (the binary, absolute), TMP (a fresh scratch folder)
# and the helpers of tests/cli/lib.sh; it exits non-zero on failure, and
# fails as well when it printed no "ok" line (it checked nothing) without
# a "summary: ... skipped" line.  Prints each script's checks and wall
# time (seconds), and a closing "N passed, N failed" line.
set -u
# The system python3 (Debian's) starts in a tenth of the time of a version
# manager's shim, and the tests call it for every JSON check.
if [ -x /usr/bin/python3 ]; then
    PATH=/usr/bin:$PATH
    export PATH
fi
BIKE=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
export BIKE
here=$(cd "$(dirname "$0")" && pwd)
pass=0
fail=0
for t in "$here"/test_*.sh; do
    [ -f "$t" ] || continue
    TMP=$(mktemp -d)
    export TMP
    t0=$(date +%s)
    sh "$t" > "$TMP.log" 2>&1
    rc=$?
    secs=$(($(date +%s) - t0))
    nok=$(grep -c '^ok ' "$TMP.log")
    # A script that checked nothing has not passed (unless it says it
    # skipped itself, e.g. valgrind on a sanitized binary).
    if [ "$rc" -eq 0 ] && [ "$nok" -eq 0 ] &&
        ! grep -q '^summary: .*skipped' "$TMP.log"; then
        echo "no checks ran" >> "$TMP.log"
        rc=1
    fi
    if [ "$rc" -eq 0 ]; then
        pass=$((pass + 1))
        echo "PASS $(basename "$t") ($nok checks, $secs s)"
        sed -n 's/^summary: /    /p' "$TMP.log"
    else
        fail=$((fail + 1))
        echo "FAIL $(basename "$t") ($secs s)"
        tail -n 30 "$TMP.log"
    fi
    rm -rf "$TMP" "$TMP.log"
done
echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
