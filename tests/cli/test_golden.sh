#!/bin/sh
# test_golden.sh: every case of tests/golden/cases.txt run again and
# compared with its golden files (tests/golden/README.md): the exit code
# must be the recorded one, every kept file must be written, no key,
# column or row may disappear and every number must agree within the
# tolerance of tests/golden/tolerances.txt (wall-clock keys excluded by
# name).  New keys are listed as notes and do not fail.  Regenerate on
# purpose with `make golden` (tests/golden/update.sh prints the diff it
# accepts).
. "$(dirname "$0")/lib.sh"
GOLDEN_ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$GOLDEN_ROOT/tests/golden/lib.sh"
W=$TMP/golden
mkdir -p "$W"
tab=$(printf '\t')
ncase=0
nfile=0
: > "$TMP/triples"
: > "$TMP/cmp"
golden_cases > "$TMP/cases"
while IFS="$tab" read -r name code files args; do
    ncase=$((ncase + 1))
    rc=$(golden_run "$W" "$name" "$args")
    if [ "$rc" != "$code" ]; then
        not_ok "$name: exit" "exit $rc, want $code: $(head -c 400 "$W/$name/stderr.txt")"
        continue
    fi
    if grep -qE 'AddressSanitizer|LeakSanitizer|runtime error:' "$W/$name/stderr.txt"; then
        not_ok "$name: sanitizer" "$(head -c 400 "$W/$name/stderr.txt")"
        continue
    fi
    for f in $files; do
        base=$(basename "$f")
        nfile=$((nfile + 1))
        if [ ! -s "$W/$name/$f" ]; then
            not_ok "$name/$base" "missing or empty: $W/$name/$f"
        else
            printf '%s\n%s\n%s\n' "$name/$base" "$GOLDEN_DIR/$name/$base" \
                "$W/$name/$f" >> "$TMP/triples"
        fi
    done
done < "$TMP/cases"
# One python3 for all files (its start-up costs 0.3 s here).
if [ -s "$TMP/triples" ]; then
    # shellcheck disable=SC2046
    python3 "$GOLDEN_DIR/compare.py" check --subst "$W=@W@" \
        $(cat "$TMP/triples") > "$TMP/cmp" 2>&1
    crc=$?
    cat "$TMP/cmp"
    nbad=$(grep -c '^not ok ' "$TMP/cmp")
    nok=$(grep -c '^ok ' "$TMP/cmp")
    failures=$((failures + nbad))
    if [ $((nok + nbad)) -ne "$(($(wc -l < "$TMP/triples") / 3))" ] ||
        { [ "$crc" -ne 0 ] && [ "$nbad" -eq 0 ]; }; then
        not_ok "compare.py" "exit $crc, did not report on every file: $(tail -n 5 "$TMP/cmp")"
    fi
fi
# Every golden folder belongs to a case (a case renamed leaves none behind).
for d in "$GOLDEN_DIR"/*/; do
    d=$(basename "$d")
    case $d in inputs|__pycache__) continue ;; esac
    if ! grep -q "^$d$tab" "$TMP/cases"; then
        not_ok "golden folder $d" "no case of that name in cases.txt"
    fi
done
[ "$ncase" -ge 15 ] || not_ok "case count" "only $ncase cases in cases.txt"
echo "summary: golden: $ncase runs, $nfile files compared," \
    "$(grep -c '^note ' "$TMP/cmp") new keys or columns noted"
finish
