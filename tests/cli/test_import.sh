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
expect_err import_note "26 uncertainties dropped"
grep -q '"name": "benchmark_bp"' "$TMP/a.json" && ok import_name || not_ok import_name "$(head -3 "$TMP/a.json")"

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
grep -q '^lam = 0.3141592653589793$' "$TMP/a.txt" && ok export_lam || not_ok export_lam "$(grep lam "$TMP/a.txt")"

expect_exit import_name_opt 0 "$BIKE" import "$DATA/benchmark_bp.txt" --name myb --json
[ "$(json_get '["name"]')" = '"myb"' ] && ok import_json_name || not_ok import_json_name "$(cat "$TMP/out")"
[ "$(json_get '["uncertainties_dropped"]')" = '26' ] && ok import_json_unc || not_ok import_json_unc "$(cat "$TMP/out")"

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

finish
