#!/bin/sh
# CLI tests of `import` and `export` (BicycleParameters benchmark text).
# Input: data/benchmark_bp.txt, the benchmark of Meijaard et al. 2007
# Table 1 in the package's layout.  Weave speed 4.292382 m/s, capsize
# 6.024262 m/s: Meijaard et al. 2007, Table 2.
. "$(dirname "$0")/lib.sh"
DATA="$(cd "$(dirname "$0")" && pwd)/data"

expect_exit import_help 0 "$BIKE" import --help
expect_exit export_help 0 "$BIKE" export --help
expect_exit import_no_file 2 "$BIKE" import
expect_exit import_bad_opt 2 "$BIKE" import --bogus "$DATA/benchmark_bp.txt"

expect_exit import_ok 0 "$BIKE" import "$DATA/benchmark_bp.txt" -o "$TMP/a.json"
grep -q '"name": "benchmark_bp"' "$TMP/a.json" && ok import_name || not_ok import_name "$(head -3 "$TMP/a.json")"
# The +/- standard deviations are kept (here all 0.0), the design is marked
# measured.
grep -q '"uncertainty": {' "$TMP/a.json" && grep -q '"IFyy": 0$' "$TMP/a.json" \
    && grep -q '"measured": true' "$TMP/a.json" \
    && ok import_keeps_uncertainty || not_ok import_keeps_uncertainty "$(tail -5 "$TMP/a.json")"

# The imported design is the benchmark: eig finds the published speeds.
expect_exit import_eig 0 "$BIKE" eig "$TMP/a.json" --json
w=$(json_get '["weave_speed"]'); c=$(json_get '["capsize_speed"]')
python3 -c "import sys; sys.exit(not(abs($w-4.292382)<5e-6 and abs($c-6.024262)<5e-6))" \
    && ok import_speeds || not_ok import_speeds "weave $w capsize $c"

# import -> export -> import -> export: identical text and parameters.
expect_exit export_ok 0 "$BIKE" export "$TMP/a.json" -o "$TMP/a.txt"
expect_exit reimport 0 "$BIKE" import "$TMP/a.txt" -o "$TMP/b.json" --name benchmark_bp
expect_exit export2 0 "$BIKE" export "$TMP/b.json" -o "$TMP/b.txt"
if cmp -s "$TMP/a.txt" "$TMP/b.txt"; then ok export_round_trip; else
    not_ok export_round_trip "$(diff "$TMP/a.txt" "$TMP/b.txt" | head -5)"; fi
grep -v source "$TMP/a.json" > "$TMP/a.strip"; grep -v source "$TMP/b.json" > "$TMP/b.strip"
# (Both must hold the 26 parameters: two missing files would compare equal.)
if [ "$(grep -c '": ' "$TMP/a.strip")" -ge 26 ] && cmp -s "$TMP/a.strip" "$TMP/b.strip"; then
    ok import_round_trip; else
    not_ok import_round_trip "$(diff "$TMP/a.strip" "$TMP/b.strip" | head -5)"; fi
grep -q '^lam = 0.3141592653589793+/-0.0$' "$TMP/a.txt" && ok export_lam || not_ok export_lam "$(grep lam "$TMP/a.txt")"

expect_exit import_name_opt 0 "$BIKE" import "$DATA/benchmark_bp.txt" --name myb --json
[ "$(json_get '["name"]')" = '"myb"' ] && ok import_json_name || not_ok import_json_name "$(cat "$TMP/out")"
[ "$(json_get '["uncertain_parameters"]')" = '26' ] && ok import_json_unc || not_ok import_json_unc "$(cat "$TMP/out")"
[ "$(json_get '["notes"]')" = '[]' ] && ok import_json_notes || not_ok import_json_notes "$(cat "$TMP/out")"

expect_exit export_json 0 "$BIKE" export "$TMP/a.json" --json
json_get '["text"]' | grep -q 'IFyy = 0.28' && ok export_json_text || not_ok export_json_text "$(cat "$TMP/out")"

# Bad lines exit 2 and name the line.
sed 's/^xB = /xb = /' "$DATA/benchmark_bp.txt" > "$TMP/unknown.txt"
expect_exit bad_unknown 2 "$BIKE" import "$TMP/unknown.txt" -o "$TMP/x.json"
expect_err bad_unknown_line 'line 11: "xb": unknown parameter name'
sed 's/^mB = 85.0+\/-0.0/mB = heavy/' "$DATA/benchmark_bp.txt" > "$TMP/nonum.txt"
expect_exit bad_nonum 2 "$BIKE" import "$TMP/nonum.txt"
expect_err bad_nonum_line 'line 13: "mB": expected a number'
{ cat "$DATA/benchmark_bp.txt"; echo "c = 0.09"; } > "$TMP/dup.txt"
expect_exit bad_dup 2 "$BIKE" import "$TMP/dup.txt"
expect_err bad_dup_line 'line 29: "c": duplicate (first on line 4)'
grep -v '^IByy' "$DATA/benchmark_bp.txt" > "$TMP/missing.txt"
expect_exit bad_missing 2 "$BIKE" import "$TMP/missing.txt"
expect_err bad_missing_msg '"IByy": missing parameter'
sed 's/^g = 9.81+\/-0.0/g = nan/' "$DATA/benchmark_bp.txt" > "$TMP/nan.txt"
expect_exit bad_nan 2 "$BIKE" import "$TMP/nan.txt"
expect_err bad_nan_line 'line 6: "g": must be a finite number'
sed 's/^IBxx = 9.2/IBxx = 0.2/' "$DATA/benchmark_bp.txt" > "$TMP/unreal.txt"
expect_exit bad_unphysical 2 "$BIKE" import "$TMP/unreal.txt"
expect_exit import_missing_file 2 "$BIKE" import "$TMP/nope.txt"
expect_exit export_bad_design 2 "$BIKE" export "$TMP/unknown.txt"
[ ! -e "$TMP/x.json" ] && ok no_output_on_error || not_ok no_output_on_error "file written"

# A decimal comma (c = 0,08: the values 0 and 8) is refused naming the file
# and the line; --allow-spread averages it (c = 4, as the package would)
# and says so.  Every averaged line is noted with its spread.
sed 's/^c = 0.08+\/-0.0/c = 0,08/' "$DATA/benchmark_bp.txt" > "$TMP/comma.txt"
expect_exit comma_refused 2 "$BIKE" import "$TMP/comma.txt" -o "$TMP/comma.json"
expect_err comma_msg "$TMP/comma.txt: line 4: \"c\": the repeated values 0 and 8 differ by 10 standard deviations"
expect_err comma_hint 'give --allow-spread to average them'
[ ! -e "$TMP/comma.json" ] && ok comma_nothing_written || not_ok comma_nothing_written "file written"
expect_exit comma_allowed 0 "$BIKE" import "$TMP/comma.txt" -o "$TMP/comma.json" --allow-spread --json
python3 -c "import json; d = json.load(open('$TMP/comma.json')); assert d['c'] == 4, d['c']; assert 'c' not in d['uncertainty']" \
    && ok comma_allowed_mean || not_ok comma_allowed_mean "$(grep '"c"' "$TMP/comma.json")"
json_get '["notes"]' | grep -q 'line 4: \\"c\\": repeated values beyond the rule (10 sd apart' \
    && ok comma_allowed_note || not_ok comma_allowed_note "$(cat "$TMP/out")"
sed 's/^w = 1.02+\/-0.0/w = 1.00+\/-0.003, 1.04+\/-0.004/' "$DATA/benchmark_bp.txt" > "$TMP/avg.txt"
expect_exit averaged 0 "$BIKE" import "$TMP/avg.txt" -o "$TMP/avg.json"
expect_err averaged_note 'note: repeated values averaged (the mean; sigma = sqrt(sum sigma_i^2) / n): w (line 3: 2 values, 8 sd apart)'
expect_err averaged_wide_note 'note: repeated values more than 3 standard deviations of their stated uncertainty apart, averaged as they are within 10 % of each other: w (line 3'

# A line without +/- has no uncertainty, and the import says so.
sed 's/^c = 0.08+\/-0.0/c = 0.08/' "$DATA/benchmark_bp.txt" > "$TMP/nosigma.txt"
expect_exit no_sigma 0 "$BIKE" import "$TMP/nosigma.txt" -o "$TMP/nosigma.json" --json
expect_err no_sigma_note 'note: no +/- uncertainty on c (line 4): it is taken as exact'
[ "$(json_get '["uncertain_parameters"]')" = '25' ] && ok no_sigma_count || not_ok no_sigma_count "$(cat "$TMP/out")"

# A byte-order mark before the first line is skipped: the same design.
printf '\357\273\277' | cat - "$DATA/benchmark_bp.txt" > "$TMP/bom.txt"
expect_exit bom 0 "$BIKE" import "$TMP/bom.txt" -o "$TMP/bom.json" --name benchmark_bp
grep -v source "$TMP/bom.json" > "$TMP/bom.strip"
cmp -s "$TMP/a.strip" "$TMP/bom.strip" && ok bom_same_design || not_ok bom_same_design "$(diff "$TMP/a.strip" "$TMP/bom.strip" | head -5)"

# What eig refuses, import refuses (naming the line and the parameter at
# fault; eig blamed "rR" for a tiny w and "IHxx" for a huge mB).
for case in "w 1e-320 3 too_small" "w 1e-300 3 too_small" "mB 1e308 13 too_large" "c 1e300 4 too_large"; do
    set -- $case
    sed "s/^$1 = [^+]*/$1 = $2/" "$DATA/benchmark_bp.txt" > "$TMP/ovf.txt"
    expect_exit "overflow_$1_$2" 2 "$BIKE" import "$TMP/ovf.txt" -o "$TMP/ovf.json"
    expect_err "overflow_$1_$2_msg" "$TMP/ovf.txt: line $3: \"$1\": "
    expect_err "overflow_$1_$2_rule" "is $(echo "$4" | tr _ ' ') for the model"
    [ ! -e "$TMP/ovf.json" ] && ok "overflow_$1_$2_nothing" || not_ok "overflow_$1_$2_nothing" "file written"
done

# The design JSON stays UTF-8: --name with bytes that are not is refused;
# a file name with such bytes gives a name with U+FFFD (Python's json reads
# the design and the --json summary).
expect_exit name_not_utf8 2 "$BIKE" import "$DATA/benchmark_bp.txt" --name "$(printf 'a\377b')"
expect_err name_not_utf8_msg "--name 'a?b': needs a name of 1 to 127 bytes of UTF-8"
expect_exit source_not_utf8 2 "$BIKE" import "$DATA/benchmark_bp.txt" --source "$(printf 'a\300\200b')"
bad=$(printf 'x\377y')
cp "$DATA/benchmark_bp.txt" "$TMP/$bad.txt"
expect_exit file_name_not_utf8 0 "$BIKE" import "$TMP/$bad.txt" -o "$TMP/u.json" --json
python3 -c "import json; d = json.load(open('$TMP/u.json')); assert d['name'] == 'x\ufffdy', d['name']; s = json.load(open('$TMP/out')); assert s['name'] == 'x\ufffdy'" \
    && ok file_name_not_utf8_json || not_ok file_name_not_utf8_json "$(head -3 "$TMP/u.json")"
# --description: the design's "description" (what the bicycle is), as
# given, escaped as JSON; 1 to 511 bytes of UTF-8 (bike_design holds 512
# with the NUL), else refused naming the option, nothing written.
expect_exit description_ok 0 "$BIKE" import "$DATA/benchmark_bp.txt" --description 'The "benchmark", a bicycle \ of 2007' -o "$TMP/desc.json"
python3 -c "import json; assert json.load(open('$TMP/desc.json'))['description'] == 'The \"benchmark\", a bicycle \\\\ of 2007'" \
    && ok description_kept || not_ok description_kept "$(head -3 "$TMP/desc.json")"
expect_exit description_reads 0 "$BIKE" eig "$TMP/desc.json" --json
long=$(python3 -c "print('d' * 511)")
expect_exit description_511 0 "$BIKE" import "$DATA/benchmark_bp.txt" --description "$long" -o "$TMP/d511.json"
for bad in "d$long" "" "$(printf 'a\377b')"; do
    rm -f "$TMP/dbad.json"
    expect_exit "description_bad_${#bad}" 2 "$BIKE" import "$DATA/benchmark_bp.txt" --description "$bad" -o "$TMP/dbad.json"
    expect_err "description_bad_${#bad}_msg" "--description"
    expect_err "description_bad_${#bad}_rule" "needs a text of 1 to 511 bytes of UTF-8"
    [ ! -e "$TMP/dbad.json" ] && ok "description_bad_${#bad}_nothing" || not_ok "description_bad_${#bad}_nothing" "written"
done
expect_exit name_utf8_ok 0 "$BIKE" import "$DATA/benchmark_bp.txt" --name 'Résumé 自転車' -o "$TMP/r.json"
python3 -c "import json; assert json.load(open('$TMP/r.json'))['name'] == 'Résumé 自転車'" \
    && ok name_utf8_kept || not_ok name_utf8_kept "$(head -3 "$TMP/r.json")"

finish
