#!/bin/sh
# CLI tests of what every command and report says of a design's rider
# ("with rider Jason (83.5 kg)", "rider lumped into B", "without rider"),
# compare's warning when ridden and riderless bicycles are compared, and
# the speeds without and with a rider side by side for the measured
# bicycles that carry one apart (designs/measured/riders.sh): their speeds
# with the rider against BicycleParameters 1.4.0.dev0's
# add_rider(NAME, reCalc=True) under the exact rule
# (tests/data/riders/add_rider.json, written by
# tests/data/riders/reference.py) to 1e-4 m/s.
. "$(dirname "$0")/lib.sh"
D="$(cd "$(dirname "$0")/../../designs" && pwd)"
RD="$(cd "$(dirname "$0")/../data/riders" && pwd)"
BP="$(cd "$(dirname "$0")/../data/bp/bicycles" && pwd)"
LUMPED='rider lumped into B (mB = 85 kg >= 25 kg)'
NONE='without rider (mB = 10 kg < 25 kg)'
APART='without rider (rider Child, 18.96 kg, described apart)'

# The first line of each command names the rider.
for c in "eig" "sim --speed 5" "gains --speed 3 --feedback roll-rate" \
    "sensitivity" "handling --speed 5"; do
    name=$(echo "$c" | cut -d' ' -f1)
    # shellcheck disable=SC2086
    "$BIKE" $c "$D/benchmark.json" > "$TMP/out" 2> "$TMP/err" < /dev/null
    head -n 1 "$TMP/out" | grep -qF "design: benchmark ($D/benchmark.json), $LUMPED" &&
        ok "${name}_says_lumped" || not_ok "${name}_says_lumped" "$(head -n 1 "$TMP/out")"
    # shellcheck disable=SC2086
    "$BIKE" $c "$D/tms.json" > "$TMP/out" 2> "$TMP/err" < /dev/null
    head -n 1 "$TMP/out" | grep -qF "$NONE" &&
        ok "${name}_says_none" || not_ok "${name}_says_none" "$(head -n 1 "$TMP/out")"
    # shellcheck disable=SC2086
    "$BIKE" $c "$D/measured/gyro.json" --json > "$TMP/out" 2> "$TMP/err" < /dev/null
    [ "$(json_get '["rider"]["text"]')" = "\"$APART\"" ] &&
        ok "${name}_json_rider" || not_ok "${name}_json_rider" "$(json_get '["rider"]' 2>&1)"
done

# eig and analyze show the other bicycle of the pair.
expect_exit eig_gyro 0 "$BIKE" eig "$D/measured/gyro.json"
grep -qF 'with rider Child (18.96 kg): self-stable speeds [m/s] (exact): [3.491641, 5.940554]' \
    "$TMP/out" && ok eig_gyro_with_rider || not_ok eig_gyro_with_rider "$(cat "$TMP/out")"
expect_exit analyze_gyro 0 "$BIKE" analyze "$D/measured/gyro.json" \
    --out "$TMP/an" --samples 20
grep -qF "The 26 parameters: $APART." "$TMP/an/report.md" &&
    ok analyze_report_says || not_ok analyze_report_says "$(head -n 3 "$TMP/an/report.md")"
grep -qF 'The same bicycle with rider Child (18.96 kg)' "$TMP/an/report.md" &&
    ok analyze_report_with_rider || not_ok analyze_report_with_rider "no line"
python3 - "$TMP/an/summary.json" <<'END' && ok analyze_json_with_rider || not_ok analyze_json_with_rider "see above"
import json, sys
j = json.load(open(sys.argv[1]))
w = j["with_rider"]
assert j["rider"]["status"] == "without rider", j["rider"]
assert abs(w["weave_speed"] - 3.4916412783553827) < 1e-4, w
assert abs(w["total_mass"] - (7.34819640 + 18.96)) < 1e-6, w
END

# A ridden design (import --rider): the bicycle without its rider.
expect_exit import_browser 0 "$BIKE" import "$BP/Browser/RawData/BrowserMeasured.txt" \
    --rider "$RD/Jason/RawData/JasonYeadonMeas.txt" \
    --rider-config "$RD/Jason/RawData/JasonBrowserYeadonCFG.txt" -o "$TMP/bj.json"
expect_exit eig_ridden 0 "$BIKE" eig "$TMP/bj.json" --json
python3 - "$TMP/out" "$D/measured/browser.json" <<'END' && ok eig_without_rider || not_ok eig_without_rider "see above"
import json, sys
j, bare = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
w = j["without_rider"]
assert j["rider"]["status"] == "with rider" and "with_rider" not in j, j["rider"]
# The Parameters file's Browser equals the raw computation to 5e-12
# (README), its mass 18.21 kg.
mass = bare["mR"] + bare["mB"] + bare["mH"] + bare["mF"]
assert abs(w["total_mass"] - mass) < 1e-9, (w, mass)
assert abs(w["weave_speed"] - 4.195376) < 1e-5, w
assert abs(w["capsize_speed"] - 4.350112) < 1e-5, w
END

# compare: ridden with riderless warns (stderr, compare.md, JSON); the
# same kind does not.
expect_exit compare_mixed 0 "$BIKE" compare "$D/benchmark.json" "$D/tms.json" \
    --out "$TMP/mix" --json
expect_err compare_mixed_warns 'warning: these designs mix bicycles with a rider (benchmark) and without one (tms)'
[ "$(json_get '["rider_warning"]')" != null ] && ok compare_mixed_json ||
    not_ok compare_mixed_json "rider_warning null"
grep -qF '**Warning**: these designs mix bicycles with a rider (benchmark) and without one (tms)' \
    "$TMP/mix/compare.md" && ok compare_mixed_md || not_ok compare_mixed_md "no warning"
grep -qF '| benchmark | `' "$TMP/mix/compare.md" &&
    grep -qF '| lumped into B (mB rule) | [4.292, 6.024] |' "$TMP/mix/compare.md" &&
    ok compare_rider_column || not_ok compare_rider_column "$(grep benchmark "$TMP/mix/compare.md" | head -n 2)"
expect_exit compare_same 0 "$BIKE" compare "$D/measured/fisher.json" "$D/tms.json" --json
[ "$(json_get '["rider_warning"]')" = null ] && ok compare_same_json ||
    not_ok compare_same_json "$(json_get '["rider_warning"]')"
expect_absent compare_same_quiet "$TMP/err" "warning: these designs mix"

# The measured ranking: the speeds with the rider of every measured
# bicycle that carries one, against add_rider (exact rule).
expect_exit compare_measured 0 "$BIKE" compare "$D"/measured/*.json --rank lowest \
    --out "$TMP/meas" --json --samples 20
python3 - "$TMP/out" "$RD/add_rider.json" <<'END' && ok measured_with_rider || not_ok measured_with_rider "see above"
import json, sys
j = json.load(open(sys.argv[1]))
ref = {(c["bike"].lower(), c["rider"]): c
       for c in json.load(open(sys.argv[2]))["cases"] if c["rule"] == "exact"}
assert j["rider_warning"] is None
seen = []
for d in j["designs"]:
    r = d["rider"]
    if "with_rider" not in d:
        assert r["status"] == "without rider" and r["known_from"] == "rule", d["design"]
        continue
    assert r["included"] is False, r
    c = ref[(d["design"], r["name"])]
    w = d["with_rider"]
    dw, dc = abs(w["weave_speed"] - c["weave"]), abs(w["capsize_speed"] - c["capsize"])
    # Balanceassistv1's Parameters file rounds its values (README,
    # designs/measured): its speeds with Jason are 9 and 22 mm/s off those
    # of the raw measurements.
    tol = 0.03 if d["design"] == "balanceassistv1" else 1e-4
    if dw > tol or dc > tol:
        print("%s: weave %r capsize %r, want %r %r" % (d["design"], w["weave_speed"],
              w["capsize_speed"], c["weave"], c["capsize"]))
        sys.exit(1)
    seen.append(d["design"])
want = ["balanceassistv1", "browser", "browserins", "gyro", "rigid", "rigidcl"]
assert sorted(seen) == want, seen
END
grep -qF '## Without and with rider' "$TMP/meas/compare.md" &&
    grep -qF '| 1 | gyro | Child (18.96 kg) | [2.909, 4.439] | 2.909 | 4.439 | 7.348 | 1 | [3.492, 5.941] | 3.492 | 5.941 | 26.308 |' \
        "$TMP/meas/compare.md" && ok measured_side_by_side ||
    not_ok measured_side_by_side "$(grep -A 6 'Without and with' "$TMP/meas/compare.md")"

# The gallery's rider column.
mkdir "$TMP/gal"
cp "$D/benchmark.json" "$D/tms.json" "$D/measured/gyro.json" "$TMP/gal/"
expect_exit gallery 0 "$BIKE" gallery --designs "$TMP/gal"
grep -qF '| gyro | [gyro.json](gyro.json) | none (Child, 18.96 kg, apart) |' "$TMP/gal/README.md" &&
    grep -qF '| tms | [tms.json](tms.json) | none (mB rule) |' "$TMP/gal/README.md" &&
    ok gallery_rider || not_ok gallery_rider "$(grep json "$TMP/gal/README.md")"

# eig --model rider-lean: the leaning rider of Moore 2012 on a design's
# described rider (the core model against BicycleParameters is
# tests/test_lean.c): six roots; the default joint k9 = 128 N m/rad, c9 =
# 50 N m s/rad stated; a stiff joint gives back the rigid rider's weave
# speed (the ridden Gyro, 3.491641 m/s above, by O(1/k9)); the refusals.
expect_exit lean_gyro 0 "$BIKE" eig "$D/measured/gyro.json" --model rider-lean \
    --out "$TMP/lean"
grep -qF 'model: the leaning rider of Moore 2012: upper body 12.08 kg leaning on a hinge 0.4512 m above the ground, k9 = 128 N m/rad, c9 = 50 N m s/rad' \
    "$TMP/out" && ok lean_says || not_ok lean_says "$(head -n 3 "$TMP/out")"
grep -qF 'self-stable speeds [m/s] (exact): [3.463663, 5.919223]' "$TMP/out" &&
    ok lean_speeds || not_ok lean_speeds "$(cat "$TMP/out")"
[ "$(head -n 1 "$TMP/lean/eigenvalues.csv" | tr ',' '\n' | grep -c '^mode')" = 6 ] &&
    ok lean_six_roots || not_ok lean_six_roots "$(head -n 1 "$TMP/lean/eigenvalues.csv")"
expect_exit lean_stiff 0 "$BIKE" eig "$D/measured/gyro.json" --model rider-lean \
    --k9 1e7 --c9 1e4 --json
python3 - "$TMP/out" <<'END' && ok lean_stiff_is_rigid || not_ok lean_stiff_is_rigid "see above"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["model"]["k9"] == 1e7 and j["model"]["name"] == "rider-lean", j["model"]
assert abs(j["weave_speed"] - 3.491641) < 1e-4, j["weave_speed"]
END
expect_exit lean_lumped 2 "$BIKE" eig "$D/benchmark.json" --model rider-lean
expect_err lean_lumped_msg 'the leaning-rider model needs the design'"'"'s rider described'
expect_exit lean_k9_alone 2 "$BIKE" eig "$D/benchmark.json" --k9 3
expect_exit lean_control 2 "$BIKE" eig "$D/measured/gyro.json" --model rider-lean \
    --control roll-rate:1
expect_exit lean_bad_model 2 "$BIKE" eig "$D/measured/gyro.json" --model lean

# Each measured design's description says first what the bicycle is (the
# table of riders.sh, from the package's files and the works that measured
# them), then, for the 12 with correlations, how they were computed.
python3 - "$D/measured" <<'END' && ok measured_descriptions || not_ok measured_descriptions "see above"
import glob, json, os, sys
designs = sorted(glob.glob(os.path.join(sys.argv[1], "*.json")))
assert len(designs) == 13, designs
for f in designs:
    d = json.load(open(f))
    text = d.get("description", "")
    what, _, corr = text.partition(". The correlations of the parameters")
    assert what and not text.startswith("The correlations"), (f, text)
    assert ("correlation" in d) == bool(corr), (f, text)
    assert not text.endswith("."), (f, text)
assert json.load(open(os.path.join(sys.argv[1], "browser.json")))[
    "description"].startswith("Batavus Browser, a Dutch city bicycle")
END

# designs/measured/riders.sh writes the designs as they are (run again
# on them: it replaces the rider and fit they have).
mkdir -p "$TMP/repo/designs/measured" "$TMP/repo/tests/data/bp"
cp -r "$RD" "$TMP/repo/tests/data/"
cp -r "$BP" "$TMP/repo/tests/data/bp/"
cp "$D"/measured/*.json "$TMP/repo/designs/measured/"
(cd "$TMP/repo" && sh "$D/measured/riders.sh" "$BIKE") > "$TMP/out" 2> "$TMP/err" &&
    ok riders_sh || not_ok riders_sh "$(cat "$TMP/err")"
same=0
for f in "$D"/measured/*.json; do
    cmp -s "$f" "$TMP/repo/designs/measured/$(basename "$f")" ||
        { not_ok "riders_sh_$(basename "$f")" "differs"; same=1; }
done
[ "$same" -eq 0 ] && ok riders_sh_same

finish
