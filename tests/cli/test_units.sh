#!/bin/sh
# A quantity without a unit (kF, kR, xB_frac, a probability: "1" in the
# core's tables) is written with none: nothing after a number in prose, an
# empty unit cell in a table, no brackets after its name (bike_text_unit).
# They were written "0.2 to 0.5 -" (the study and atlas reports), "[1]"
# (templates, --help) and "1" (the search report's unit cells).  The JSON
# keeps "unit": "1" (data, read by the page).
. "$(dirname "$0")/lib.sh"
D=$(cd "$(dirname "$0")/../../designs" && pwd)

# A study: a sweep and a map over xB_frac, an atlas whose box has it.
cat > "$TMP/study.json" << EOF
{"name": "units", "base": "$D/benchmark.json",
 "sweeps": [{"name": "xb", "variable": "xB_frac", "range": [0.2, 0.5], "points": 5}],
 "maps": [{"name": "m", "x": {"variable": "xB_frac", "range": [0.2, 0.5], "points": 4},
           "y": {"variable": "c", "range": [0.05, 0.1], "points": 3}}],
 "atlases": [{"name": "box", "search": "$D/studies/searches/atlas_box.json",
              "designs": 2000, "vmax": 12, "bins": 24, "var_bins": 4}]}
EOF
expect_exit study 0 "$BIKE" study "$TMP/study.json" --out "$TMP/st" --quiet
R=$TMP/st/report.md
if grep -qxF "### Sweep xb: xB_frac from 0.2 to 0.5" "$R"; then
    ok "study: the sweep's heading ends with the number"; else
    not_ok "study: the sweep's heading ends with the number" "$(grep -n '### Sweep' "$R")"; fi
for want in "xB_frac (rear frame mass centre xB / w) from 0.2 to 0.5 (xB = xB_frac w)" \
    "(xB_frac = 0.2941) the design" \
    "xB_frac (rear frame mass centre xB / w) from 0.2 to 0.5 and c (trail) from 0.05 to 0.1 m." \
    "| xB_frac | 0.2 to 0.5 | "; do
    if grep -qF -- "$want" "$R"; then ok "study: '$want'"; else
        not_ok "study: '$want'" "$(grep -n xB_frac "$R" | head -c 600)"; fi
done
if grep -n 'xB_frac[^|]*[0-9] -\|\[-\]\|\[1\]' "$R" > "$TMP/hits"; then
    not_ok "study: no '-' or [1] as a unit" "$(head -c 400 "$TMP/hits")"; else
    ok "study: no '-' or [1] as a unit"; fi

# A search over kF and xB_frac: the variables' and the prices' unit cells
# empty, nothing after their bounds in the prose, "per unit" on stdout.
cat > "$TMP/search.json" << EOF
{"name": "units", "base": "$D/benchmark.json",
 "variables": {"xB_frac": [0.25, 0.4], "kF": [0.6, 0.9], "c": [0.03, 0.1]},
 "objective": {"type": "lowest"},
 "optimizer": {"starts": 2, "max_evals": 200, "seed": 3}}
EOF
"$BIKE" search "$TMP/search.json" --out "$TMP/se" --quiet > "$TMP/out" 2> "$TMP/err"
R=$TMP/se/report.md
for want in "| xB_frac |  | 0.25 | 0.4 |" "| kF |  | 0.6 | 0.9 |" \
    "| xB_frac | lower | 0.25 |  |" "kF at its upper bound 0.9 (0."; do
    if grep -qF -- "$want" "$R"; then ok "search: '$want'"; else
        not_ok "search: '$want'" "$(grep -n 'xB_frac\|kF' "$R" | head -c 600)"; fi
done
if grep -qF "xB_frac = 0.25 at its lower bound (price " "$TMP/out" &&
    grep -q "xB_frac = 0.25 at its lower bound (price [0-9.]* m/s per unit)" "$TMP/out"; then
    ok "search: the price of xB_frac per unit"; else
    not_ok "search: the price of xB_frac per unit" "$(grep xB_frac "$TMP/out")"; fi
python3 - "$TMP/se/summary.json" << 'END' && ok "search: the JSON keeps unit 1" || not_ok "search: the JSON keeps unit 1" "see above"
import json, sys
v = json.load(open(sys.argv[1]))["variables"]
assert v["xB_frac"]["unit"] == "1" and v["c"]["unit"] == "m", v
END

# A front over max_hqm (unit "1"): its levels, its table's heading, what
# "achieved" is in, and its design files' descriptions without a unit.
cat > "$TMP/front.json" << EOF
{"name": "f", "fronts": [{"name": "h", "search": "$D/studies/searches/geometry.json",
 "goal": "max_hqm", "better": "lower", "range": [4.0, 4.5], "points": 2,
 "optimizer": {"starts": 1, "max_evals": 10}}]}
EOF
"$BIKE" study "$TMP/front.json" --out "$TMP/fr" --quiet > "$TMP/out" 2> "$TMP/err"
R=$TMP/fr/report.md
for want in "2 levels of max_hqm from 4 to 4.5, max_hqm held" \
    "| point | level of max_hqm | achieved |" \
    "Achieved: the goal's value at the winner.  "; do
    if grep -qF -- "$want" "$R"; then ok "front: '$want'"; else
        not_ok "front: '$want'" "$(grep -n 'max_hqm\|Achieved' "$R" | head -c 600)"; fi
done
if grep -qF '"description": "Study f, front h, point 1 of 2: the lowest self-stable speed with max_hqm = 4 (search geometry)"' "$TMP/fr/fronts/h_00.json"; then
    ok "front: the design's description, max_hqm = 4 without a unit"; else
    not_ok "front: the design's description" "$(grep description "$TMP/fr/fronts/h_00.json")"; fi

# Its "achieved" is the winner's own peak HQM at 5 m/s (what `handling
# --speed 5` gives for the point's design file), not the level held (the
# report printed the level, 4 and 4.5, for a winner of 3.45), and a
# constraint that does not bind says so.
sed 's/"max_evals": 10/"max_evals": 600/' "$TMP/front.json" > "$TMP/front2.json"
"$BIKE" study "$TMP/front2.json" --out "$TMP/fr2" --quiet > "$TMP/out" 2> "$TMP/err"
R=$TMP/fr2/report.md
"$BIKE" handling "$TMP/fr2/fronts/h_00.json" --speed 5 --json > "$TMP/h00.json" 2> /dev/null
python3 - "$TMP/fr2/front_h.csv" "$TMP/h00.json" << 'END' && ok "front: achieved is the winner's peak HQM" || not_ok "front: achieved is the winner's peak HQM" "see above"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
peak = json.load(open(sys.argv[2]))["hqm_peak"]
a = float(rows[0]["achieved"])
assert rows[0]["feasible"] == "1", rows[0]
assert abs(a - peak) <= 1e-12 * peak, (a, peak)
assert a < float(rows[0]["level"]) - 1e-3, (a, rows[0]["level"])
END
if grep -qF "the held constraint is slack" "$R"; then ok "front: the slack constraint said"; else
    not_ok "front: the slack constraint said" "$(grep -n 'feasible design' "$R" | head -c 600)"; fi

# The templates and --help: "kF": meaning, no [1].
expect_exit template 0 "$BIKE" new search --explain -o "$TMP/n.json"
if grep -qF '"kF": front wheel spin-inertia ratio' "$TMP/out" "$TMP/err"; then
    ok "new search --explain: \"kF\" without [1]"; else
    not_ok "new search --explain: \"kF\" without [1]" "$(grep -h kF "$TMP/out" "$TMP/err")"; fi
"$BIKE" search --help > "$TMP/help" 2>&1
if grep -qF '"max_hqm": the largest peak handling quality metric' "$TMP/help" &&
    ! grep -qF '[1]' "$TMP/help"; then ok "search --help: no [1]"; else
    not_ok "search --help: no [1]" "$(grep -n 'max_hqm\|\[1\]' "$TMP/help")"; fi

finish
