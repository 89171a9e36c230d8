#!/bin/sh
# tests/golden/update.sh [BIKEDESIGN] [CASE...]: regenerates the golden
# files on purpose (`make golden` runs it).  Runs every case of cases.txt
# (or only the CASEs named), checks its exit code, and for each kept file
# first prints what changes against the golden file now in the tree (the
# comparison of tests/cli/test_golden.sh, then a unified diff of the kept
# text), then writes the new golden file.  Review the printed diff and
# commit it with the reason for the change.  A case whose exit code is not
# the one in cases.txt is not accepted (exit 1, nothing written for it).
set -u
GOLDEN_ROOT=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$GOLDEN_ROOT/bikedesign}
[ $# -gt 0 ] && shift
BIKE=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
[ -x "$BIKE" ] || { echo "update.sh: $BIKE: not an executable" >&2; exit 2; }
. "$GOLDEN_ROOT/tests/golden/lib.sh"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
tab=$(printf '\t')
status=0
changed=0
same=0
golden_cases > "$W/cases"
while IFS="$tab" read -r name code files args; do
    if [ $# -gt 0 ]; then
        want=0
        for c in "$@"; do [ "$c" = "$name" ] && want=1; done
        [ "$want" -eq 1 ] || continue
    fi
    rc=$(golden_run "$W" "$name" "$args")
    if [ "$rc" != "$code" ]; then
        echo "update.sh: $name: exit $rc, cases.txt says $code; not accepted:" >&2
        head -c 600 "$W/$name/stderr.txt" >&2
        status=1
        continue
    fi
    mkdir -p "$GOLDEN_DIR/$name"
    for f in $files; do
        base=$(basename "$f")
        gold=$GOLDEN_DIR/$name/$base
        if [ ! -f "$W/$name/$f" ]; then
            echo "update.sh: $name: $f was not written; not accepted" >&2
            status=1
            continue
        fi
        python3 "$GOLDEN_DIR/compare.py" normalize --subst "$W=@W@" \
            "$name/$base" "$W/$name/$f" "$W/kept" || { status=1; continue; }
        if [ -f "$gold" ] && cmp -s "$gold" "$W/kept"; then
            same=$((same + 1))
            continue
        fi
        changed=$((changed + 1))
        if [ -f "$gold" ]; then
            echo "== $name/$base: changes accepted"
            python3 "$GOLDEN_DIR/compare.py" check --subst "$W=@W@" \
                "$name/$base" "$gold" "$W/$name/$f"
            diff -u "$gold" "$W/kept" | head -n 200
        else
            echo "== $name/$base: new golden file ($(wc -l < "$W/kept") lines)"
        fi
        cp "$W/kept" "$gold"
    done
done < "$W/cases"
echo "update.sh: $changed golden files written, $same unchanged"
exit "$status"
