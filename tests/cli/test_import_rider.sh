#!/bin/sh
# CLI tests of `import BIKE_MEASURED.txt --rider MEAS.txt --rider-config
# CFG.txt`: a measured bicycle with its Yeadon rider, against
# BicycleParameters 1.4.0.dev0's Bicycle(BIKE, forceRawCalc=True).add_rider
# (RIDER, reCalc=True) for every pair the package places (Jason on Browser,
# Browserins, Rigid and Balanceassistv1; Charlie and Luke on Rigidcl;
# Child on Gyro), under both rules (tests/data/riders/add_rider.json,
# written by tests/data/riders/reference.py: "package" the packages as
# they are, "exact" yeadon with its three defects corrected): the 26
# parameters to 1e-6 relative, their standard deviations (the package's
# ufloats, the rider exact) to 1e-6 relative where the geometry is w,
# gamma and f (Browser, Browserins: from the h-d offsets the package gives
# lambda the standard deviation of its first guess as a new independent
# variable, import the exact first order), the weave and capsize speeds
# to 1e-4 m/s; Jason on Stratos refused, naming what the arms cannot reach;
# the design's "rider" and "fit" read back; the option rules.
. "$(dirname "$0")/lib.sh"
BP="$(cd "$(dirname "$0")/../data/bp/bicycles" && pwd)"
RD="$(cd "$(dirname "$0")/../data/riders" && pwd)"

# Every pair under both rules: import, then eig --json on the design.
python3 - "$RD/add_rider.json" > "$TMP/cases" <<'END'
import json, sys
for c in json.load(open(sys.argv[1]))["cases"]:
    print(c["bike"], c["rider"], c["rule"])
END
n=0
while read -r bike rider rule; do
    n=$((n + 1))
    expect_exit "import_${bike}_${rider}_$rule" 0 "$BIKE" import \
        "$BP/$bike/RawData/${bike}Measured.txt" \
        --rider "$RD/$rider/RawData/${rider}YeadonMeas.txt" \
        --rider-config "$RD/$rider/RawData/${rider}${bike}YeadonCFG.txt" \
        --rider-rule "$rule" -o "$TMP/${bike}_${rider}_$rule.json" < /dev/null
    grep -qF "with rider $rider (" "$TMP/out" && ok "import_says_${bike}_${rider}_$rule" ||
        not_ok "import_says_${bike}_${rider}_$rule" "$(cat "$TMP/out")"
    "$BIKE" eig "$TMP/${bike}_${rider}_$rule.json" --json \
        > "$TMP/eig_${bike}_${rider}_$rule.json" 2> /dev/null < /dev/null
done < "$TMP/cases"
[ "$n" -eq 14 ] && ok pairs_14 || not_ok pairs_14 "$n cases"
python3 - "$RD/add_rider.json" "$TMP" <<'END' && ok against_add_rider || not_ok against_add_rider "see above"
import json, sys
ref, tmp = json.load(open(sys.argv[1]))["cases"], sys.argv[2]
bad, worst = 0, {"value": 0.0, "sigma": 0.0, "speed": 0.0}
speeds = {}
for c in ref:
    tag = "%s_%s_%s" % (c["bike"], c["rider"], c["rule"])
    d = json.load(open("%s/%s.json" % (tmp, tag)))
    e = json.load(open("%s/eig_%s.json" % (tmp, tag)))
    for k, (v, s) in c["parameters"].items():
        rv = abs(d[k] - v) / max(abs(v), 1e-300) if v != 0 else abs(d[k])
        got_s = d.get("uncertainty", {}).get(k, 0.0)
        rs = abs(got_s - s) / s if s > 0 else abs(got_s)
        if c["bike"] not in ("Browser", "Browserins"):
            rs = 0.0  # lambda's sigma by another rule (see above)
        worst["value"] = max(worst["value"], rv)
        worst["sigma"] = max(worst["sigma"], rs)
        if rv > 1e-6 or rs > 1e-6:
            print("%s %s: %r +/- %r, want %r +/- %r" % (tag, k, d[k], got_s, v, s))
            bad += 1
    for key in ("weave", "capsize"):
        want = c[key]
        got = e[key + "_speed"]
        if want < 0:
            ok = got is None or got > 15.0
        else:
            ok = got is not None and abs(got - want) <= 1e-4
            worst["speed"] = max(worst["speed"], abs(got - want) if got is not None else 1)
        if not ok:
            print("%s %s speed %r, want %r" % (tag, key, got, want))
            bad += 1
        speeds[(c["bike"], c["rider"], c["rule"], key)] = got
    r = d["rider"]
    if not (r["included"] is True and r["name"] == c["rider"] and r["rule"] == c["rule"]):
        print("%s: rider object %r" % (tag, {k: r.get(k) for k in ("included", "name", "rule")}))
        bad += 1
print("worst: parameters %.2g relative, sigmas %.2g relative, speeds %.2g m/s"
      % (worst["value"], worst["sigma"], worst["speed"]))
# The exact rule against the package's, as the README states them.
for c in ref:
    if c["rule"] != "exact":
        continue
    b, r = c["bike"], c["rider"]
    def f(x):
        return "none" if x is None else "%.3f" % x
    print("%s on %s: weave %s (exact) / %s (package), capsize %s / %s m/s"
          % (r, b, f(speeds[(b, r, "exact", "weave")]), f(speeds[(b, r, "package", "weave")]),
             f(speeds[(b, r, "exact", "capsize")]), f(speeds[(b, r, "package", "capsize")])))
sys.exit(bad)
END

# Jason on Stratos: refused, naming what cannot be reached; nothing
# written.
expect_exit stratos_refused 2 "$BIKE" import "$BP/Stratos/RawData/StratosMeasured.txt" \
    --rider "$RD/Jason/RawData/JasonYeadonMeas.txt" \
    --rider-config "$RD/Jason/RawData/JasonStratosYeadonCFG.txt" -o "$TMP/stratos.json"
expect_err stratos_names_reach "the grips are out of reach of the arms by 25.8 mm"
expect_err stratos_names_keys '"La2L"'
[ ! -e "$TMP/stratos.json" ] && ok stratos_nothing_written || not_ok stratos_nothing_written "file written"

# The design reads back: eig says whose it is; --json carries the rider.
J="$TMP/Browser_Jason_exact.json"
expect_exit eig_ridden 0 "$BIKE" eig "$J"
grep -q "with rider Jason (83.5 kg)" "$TMP/out" && ok eig_says_rider || not_ok eig_says_rider "$(head -3 "$TMP/out")"
expect_exit import_json 0 "$BIKE" import "$BP/Browser/RawData/BrowserMeasured.txt" \
    --rider "$RD/Jason/RawData/JasonYeadonMeas.txt" \
    --rider-config "$RD/Jason/RawData/JasonBrowserYeadonCFG.txt" --json
python3 - "$TMP/out" <<'END' && ok import_json_rider || not_ok import_json_rider "$(head -c 300 "$TMP/out")"
import json, sys
d = json.load(open(sys.argv[1]))
r = d["rider"]
assert r["status"] == "with rider" and r["name"] == "Jason", r
assert abs(r["mass"] - 83.5) < 1e-9, r
assert r["text"] == "with rider Jason (83.5 kg)", r
# The riderless bicycle beside it: Browser's own rear frame.
assert abs(d["riderless_parameters"]["mB"] - 9.86) < 1e-12, d["riderless_parameters"]["mB"]
END
grep -q '"fit": {"hbb": 0.295, "lcs": 0.46' "$J" && ok fit_kept || not_ok fit_kept "$(grep -n fit "$J")"
grep -q '"upper_body": {' "$J" && ok upper_body_kept || not_ok upper_body_kept "$(grep -c upper "$J")"

# Without --rider a raw file imports as before, its fit geometry kept.
expect_exit plain_raw 0 "$BIKE" import "$BP/Browser/RawData/BrowserMeasured.txt" -o "$TMP/plain.json"
grep -qF "without rider (mB = 9.86 kg < 25 kg)" "$TMP/out" && ok plain_says || not_ok plain_says "$(cat "$TMP/out")"
python3 - "$TMP/plain.json" "$TMP/Browser_Jason_exact.json" <<'END' && ok plain_is_riderless || not_ok plain_is_riderless "see above"
import json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert "rider" not in a and a["fit"] == b["fit"], (a.get("rider"), a.get("fit"))
assert a["mB"] == 9.86 and abs(b["mB"] - 93.36) < 1e-9, (a["mB"], b["mB"])
END

# The rider as design variables (rider_mass, rider_height) on the ridden
# Browser: the winner's "rider" is the scaled rider (its mass and height
# the winner's variables, its source says so), its B is the Browser's own
# frame joined with that rider (the frame without the rider is the base's
# to 1e-12: only the rider changed), eig names the scaled rider; the
# benchmark (rider lumped) and mB beside rider_mass refused, exit 2.
cat > "$TMP/riders.json" <<'END'
{"name": "riders", "base": "Browser_Jason_exact.json",
 "variables": {"rider_mass": [60, 100], "rider_height": [1.55, 1.9]},
 "objective": {"type": "lowest"},
 "verify": {"nonlinear": false},
 "optimizer": {"threads": 2, "seed": 1}}
END
expect_exit rider_search 0 "$BIKE" search "$TMP/riders.json" --out "$TMP/riders" --quiet
python3 - "$TMP/Browser_Jason_exact.json" "$TMP/riders/best.json" "$TMP/riders/summary.json" <<'END' && ok rider_winner || not_ok rider_winner "see above"
import json, sys
base, best, summ = (json.load(open(f)) for f in sys.argv[1:4])
r0, r1 = base["rider"], best["rider"]
x = {k: v["value"] for k, v in summ["variables"].items()}
assert r1["included"] is True and r1["name"] == "Jason", r1
assert abs(r1["mass"] - x["rider_mass"]) < 1e-12 * r1["mass"], (r1["mass"], x)
assert abs(r1["height"] - x["rider_height"]) < 1e-12, (r1["height"], x)
assert "scaled by the search" in r1["source"], r1["source"]
def body(d):
    return d["mB"], d["xB"], d["zB"], d["IBxx"], d["IByy"], d["IBzz"], d["IBxz"]
def rb(r):
    I = r["inertia"]
    return r["mass"], r["mass_centre"][0], r["mass_centre"][2], I[0][0], I[1][1], I[2][2], I[0][2]
def minus(b, r):
    m, x, z, ixx, iyy, izz, ixz = b
    mr, xr, zr, rxx, ryy, rzz, rxz = r
    M = m - mr
    xc, zc = (m * x - mr * xr) / M, (m * z - mr * zr) / M
    # parallel axes about the frame's own centre
    def par(I, ma, a, b2): return I + ma * (a * a + b2 * b2)
    jxx = ixx + m * (z - zc) ** 2 - (rxx + mr * (zr - zc) ** 2)
    jyy = iyy + m * ((x - xc) ** 2 + (z - zc) ** 2) - (ryy + mr * ((xr - xc) ** 2 + (zr - zc) ** 2))
    jzz = izz + m * (x - xc) ** 2 - (rzz + mr * (xr - xc) ** 2)
    jxz = ixz - m * (x - xc) * (z - zc) - (rxz - mr * (xr - xc) * (zr - zc))
    return M, xc, zc, jxx, jyy, jzz, jxz
f0, f1 = minus(body(base), rb(r0)), minus(body(best), rb(r1))
for a, b in zip(f0, f1):
    assert abs(a - b) <= 1e-10 * (abs(a) + 1e-3), (f0, f1)
assert abs(f0[0] - 9.86) < 1e-9, f0
# the rider grew about the bottom bracket: its centre moved away from it
assert (r1["height"] > r0["height"]) == (r1["mass_centre"][2] < r0["mass_centre"][2]), (r0, r1)
END
expect_exit rider_winner_eig 0 "$BIKE" eig "$TMP/riders/best.json"
grep -qF "with rider Jason (" "$TMP/out" && ok rider_winner_says || not_ok rider_winner_says "$(head -5 "$TMP/out")"
printf '{"name": "b", "base": "%s", "variables": {"rider_mass": [60, 100]}, "objective": {"type": "lowest"}}\n' \
    "$(cd "$(dirname "$0")/../.." && pwd)/designs/benchmark.json" > "$TMP/lumped.json"
expect_exit rider_var_lumped 2 "$BIKE" search "$TMP/lumped.json" --out "$TMP/lumped"
expect_err rider_var_lumped_msg '"variables.rider_mass": needs a base design whose "rider" has "included": true'
sed 's/"rider_height": \[1.55, 1.9\]/"mB": [90, 95]/' "$TMP/riders.json" > "$TMP/riders_mB.json"
expect_exit rider_var_mB 2 "$BIKE" search "$TMP/riders_mB.json" --out "$TMP/riders_mB"
expect_err rider_var_mB_msg 'and "mB" both move the rear frame'
[ ! -e "$TMP/lumped" ] && [ ! -e "$TMP/riders_mB" ] && ok rider_var_nothing_written || not_ok rider_var_nothing_written "written"
# The rear frame varied on the ridden base (mB in [85, 90] with Jason's
# 83.5 kg in it): B no longer comes apart into the bicycle and the rider
# (the frame's mass centre would be 2.3 m below the ground), so the
# winner's rider is lumped, and best.json loads in every command (with the
# rider described it was refused: "the bicycle without this rider ... is
# not a bicycle").
sed 's/"rider_mass": \[60, 100\], "rider_height": \[1.55, 1.9\]/"mB": [85, 90], "c": [0.03, 0.1]/' "$TMP/riders.json" > "$TMP/frame.json"
expect_exit frame_search 0 "$BIKE" search "$TMP/frame.json" --out "$TMP/frame" --quiet
expect_exit frame_winner_loads 0 "$BIKE" eig "$TMP/frame/best.json"
grep -qF "rider lumped into B" "$TMP/out" && ok frame_winner_lumped || not_ok frame_winner_lumped "$(head -3 "$TMP/out")"

# Option rules (exit 2, nothing written).
expect_exit no_config 2 "$BIKE" import "$BP/Browser/RawData/BrowserMeasured.txt" \
    --rider "$RD/Jason/RawData/JasonYeadonMeas.txt" -o "$TMP/x.json"
expect_err no_config_msg "--rider: needs --rider-config"
expect_exit config_alone 2 "$BIKE" import "$BP/Browser/RawData/BrowserMeasured.txt" \
    --rider-config "$RD/Jason/RawData/JasonBrowserYeadonCFG.txt"
expect_err config_alone_msg "--rider-config: needs --rider"
expect_exit bad_rule 2 "$BIKE" import "$BP/Browser/RawData/BrowserMeasured.txt" \
    --rider "$RD/Jason/RawData/JasonYeadonMeas.txt" \
    --rider-config "$RD/Jason/RawData/JasonBrowserYeadonCFG.txt" --rider-rule yeadon
expect_err bad_rule_msg "--rider-rule"
expect_exit parameter_file 2 "$BIKE" import "$BP/Browser/Parameters/BrowserBenchmark.txt" \
    --rider "$RD/Jason/RawData/JasonYeadonMeas.txt" \
    --rider-config "$RD/Jason/RawData/JasonBrowserYeadonCFG.txt"
expect_err parameter_file_msg "placing a rider needs the raw measurements"
cp "$RD/Jason/RawData/JasonYeadonMeas.txt" "$TMP/meas.txt"
expect_exit out_is_rider_file 2 "$BIKE" import "$BP/Browser/RawData/BrowserMeasured.txt" \
    --rider "$TMP/meas.txt" --rider-config "$RD/Jason/RawData/JasonBrowserYeadonCFG.txt" \
    -o "$TMP/meas.txt" --force
cmp -s "$TMP/meas.txt" "$RD/Jason/RawData/JasonYeadonMeas.txt" && ok rider_file_kept || not_ok rider_file_kept "overwritten"
[ ! -e "$TMP/x.json" ] && ok nothing_written || not_ok nothing_written "x.json written"
finish
