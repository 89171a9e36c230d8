#!/bin/sh
# Runs every tests/cli/test_*.sh against the bikedesign binary given as $1.
# Each script gets BIKE (the binary, absolute), TMP (a fresh scratch folder)
# and the helpers of tests/cli/lib.sh; it exits non-zero on failure.
# Prints a closing "N passed, N failed" line.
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
    if sh "$t" > "$TMP.log" 2>&1; then
        pass=$((pass + 1))
        echo "PASS $(basename "$t") ($(grep -c '^ok ' "$TMP.log") checks)"
        sed -n 's/^summary: /    /p' "$TMP.log"
    else
        fail=$((fail + 1))
        echo "FAIL $(basename "$t")"
        tail -n 30 "$TMP.log"
    fi
    rm -rf "$TMP" "$TMP.log"
done
echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
