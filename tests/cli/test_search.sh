# CLI tests of `bikedesign search`: bad configs exit 2 naming the key and
# write nothing; a small search succeeds and its best.json loads with eig.
. "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
cp "$root/designs/benchmark.json" "$TMP/benchmark.json"
cp "$root/designs/tms.json" "$TMP/tms.json"
mkdir -p "$TMP/s"

bad() { # bad NAME KEY JSON
    printf '%s\n' "$3" > "$TMP/s/$1.json"
    expect_exit "bad config $1 exits 2" 2 "$BIKE" search "$TMP/s/$1.json" \
        --out "$TMP/out_$1" --quiet
    expect_err "bad config $1 names $2" "\"$2\""
    expect_err "bad config $1 names the file" "$TMP/s/$1.json"
    if [ -e "$TMP/out_$1" ]; then not_ok "bad config $1 writes nothing" \
        "$TMP/out_$1 exists"; else ok "bad config $1 writes nothing"; fi
}
V='"variables": {"w": [1.0, 1.1]}'
bad nobase base "{$V}"
bad missingbase base "{\"base\": \"../nope.json\", $V}"
bad lohi variables.w '{"base": "../benchmark.json", "variables": {"w": [1.2, 1.1]}}'
bad unknownvar variables.wheel '{"base": "../benchmark.json", "variables": {"wheel": [1, 2]}}'
bad unreal variables.mH '{"base": "../benchmark.json", "variables": {"mH": [-1, 2]}}'
bad alg optimizer.global "{\"base\": \"../benchmark.json\", $V, \"optimizer\": {\"global\": \"GN_NOPE\"}}"
bad budget optimizer.max_evals "{\"base\": \"../benchmark.json\", $V, \"optimizer\": {\"max_evals\": -1}}"
bad unknownkey colour "{\"base\": \"../benchmark.json\", $V, \"colour\": 1}"
# A key of another row says where it belongs.
bad misplaced objective.min_width "{\"base\": \"../benchmark.json\", $V, \"objective\": {\"type\": \"cruise\", \"min_width\": 1}}"
expect_err "bad config misplaced says where it goes" \
    '"objective.min_width": unknown key (it is a constraint: put it under "constraints")'

expect_exit "no config is a usage error" 2 "$BIKE" search
expect_exit "help" 0 "$BIKE" search --help
for row in cruise lowest widest realizable mass_centre fork_offset sigma min_width \
    max_weave_freq total_mass; do
    grep -q "^  $row\( (always)\)\?:" "$TMP/out" && ok "help lists $row" ||
        not_ok "help lists $row" "$(head -c 300 "$TMP/out")"
done

# Each objective and each constraint row in summary.json (its keys where
# a config has them, its words in "goals") and in report.md: a lowest
# objective with the total_mass and fork_offset constraints, then every
# other constraint row under the cruise objective, one at a time.
goal_run() { # NAME OBJECTIVE CONSTRAINTS
    printf '{"base": "../benchmark.json", "variables": {"lambda": [0.2, 0.45], "c": [0.03, 0.10]}, "objective": {%s}, "constraints": {%s}, "optimizer": {"starts": 1, "max_evals": 300}, "verify": {"nonlinear": false, "gains": []}}\n' \
        "$2" "$3" > "$TMP/s/$1.json"
    expect_exit "goals $1: search runs" 0 "$BIKE" search "$TMP/s/$1.json" \
        --out "$TMP/g_$1" --quiet
}
goal_check() { # NAME PYTHON (s: summary.json, md: report.md)
    if python3 - "$TMP/g_$1/summary.json" "$TMP/g_$1/report.md" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
md = open(sys.argv[2]).read()
# every goal, the always-on ones too, in report.md in its own words
names = [g["name"] for g in s["goals"]]
assert names[:3] == [s["objective"]["type"], "realizable", "mass_centre"], names
for g in s["goals"]:
    assert g["text"] in md, g["text"]
# the constraints that are on and have keys, as a config has them
assert set(s["constraints"]) <= set(names), (s["constraints"], names)
exec(sys.argv[3])
PY
    then ok "goals $1: summary.json and report.md"
    else not_ok "goals $1: summary.json and report.md" "see above"; fi
}
goal_run lowest '"type": "lowest", "cruise_speed": 6' \
    '"total_mass": [90, 95], "fork_offset": [0.0, 0.08]'
goal_check lowest '
assert s["objective"] == {"type": "lowest", "cruise_speed": 6}, s["objective"]
assert s["constraints"] == {"total_mass": [90, 95], "fork_offset": [0, 0.08]}, s["constraints"]
assert "cruise_speed" not in s and "min_width" not in s["objective"]
assert "total mass (bicycle and rider) from 90 to 95 kg" in md
# a lowest objective is never a cruise objective
for w in ("cruise speed", "cruise requirement", "cruise objective"):
    assert w not in md, w
assert s["costs"]["decay_at_cruise"] == [None, None]
'
# The widest objective: the band's width counted up to top_speed.
goal_run widest '"type": "widest", "top_speed": 8' ''
goal_check widest '
assert s["objective"] == {"type": "widest", "top_speed": 8}, s["objective"]
assert s["constraints"] == {}, s["constraints"]
assert "top_speed = 8 m/s" in md and "value, minus the band" in md
for w in ("cruise speed", "cruise requirement"):
    assert w not in md, w
lo, hi = s["stable_intervals"][0]
assert abs(s["score"] - (lo - min(hi if hi is not None else 1e9, 8))) < 1e-12, s["score"]
'
for c in '"sigma": 0.05' '"min_width": 0.5' '"max_weave_freq": 2' \
    '"total_mass": [80, 100]' '"fork_offset": [0.0, 0.08]'; do
    key=$(echo "$c" | sed 's/^"\([a-z_]*\)".*/\1/')
    goal_run "$key" '"type": "cruise", "cruise_speed": 6' "$c"
    goal_check "$key" "
assert s['objective'] == {'type': 'cruise', 'cruise_speed': 6, 'margin': 0.5}, s['objective']
assert list(s['constraints']) == ['$key'], s['constraints']
assert s['constraints']['$key'] == json.loads('{$c}')['$key'], s['constraints']
assert 'cruise speed 6 m/s, margin 0.5 m/s, the default: the config gives none' in md
"
done

# The cruise objective with margin 0: the interval need only reach the
# cruise speed (the benchmark's own set ends at 6.024 m/s).
cat > "$TMP/s/small.json" <<'JSON'
{
  "base": "../benchmark.json",
  "variables": {"lambda": [0.2, 0.45], "c": [0.03, 0.10]},
  "objective": {"type": "cruise", "cruise_speed": 6, "margin": 0},
  "optimizer": {"starts": 2, "max_evals": 1500}
}
JSON
expect_exit "small search succeeds" 0 "$BIKE" search "$TMP/s/small.json" \
    --out "$TMP/res" --json --quiet
lo=$(json_get '["lowest_stable_speed"]')
if python3 -c "import sys; v=float('$lo'); sys.exit(0 if 3.0 < v < 4.292382 else 1)"; then
    ok "small search beats the benchmark's 4.292382 m/s"; else
    not_ok "small search beats the benchmark" "lowest $lo"; fi
# The same without "margin": the default 0.5 m/s, so the winner's set
# reaches 6.5 m/s (not neutral at its cruise speed) and the report says
# the margin is the default.
sed 's/, "margin": 0//' "$TMP/s/small.json" > "$TMP/s/small_default.json"
expect_exit "small search, default margin" 0 "$BIKE" search \
    "$TMP/s/small_default.json" --out "$TMP/res_default" --json --quiet
if python3 - "$TMP/out" "$TMP/res_default/report.md" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
md = open(sys.argv[2]).read()
lo, hi = s["stable_intervals"][0]
assert hi is None or hi >= 6.5 - 1e-9, hi
assert s["objective"] == {"type": "cruise", "cruise_speed": 6, "margin": 0.5}, s["objective"]
assert "margin 0.5 m/s, the default: the config gives none" in md
assert "[5.5, 6.5] m/s" in md
PY
then ok "default margin: the set reaches 6.5 m/s and the report says so"
else not_ok "default margin: the set reaches 6.5 m/s and the report says so" "see above"; fi
for f in best.json summary.json history.csv report.md eigenvalues.png geometry.png; do
    if [ -s "$TMP/res/$f" ]; then ok "wrote $f"; else not_ok "wrote $f" missing; fi
done
# Verification of the winner: time responses inside and
# just below the stable range, the default gains (roll-rate at 2 m/s,
# roll-angle at 8 m/s: both outside this winner's stable range).
for f in sim_inside.csv sim_inside.png sim_below.csv sim_below.png \
    gains_rollrate_2ms_rootlocus.csv gains_rollrate_2ms_rootlocus.png \
    gains_rollrate_2ms_gains.png gains_rollrate_2ms_simulation.csv \
    gains_rollrate_2ms_simulation.png gains_rollangle_8ms_rootlocus.png \
    gains_rollangle_8ms_gains.png gains_rollangle_8ms_simulation.png; do
    if [ -s "$TMP/res/$f" ]; then ok "wrote $f"; else not_ok "wrote $f" missing; fi
done
[ "$(json_get '["verified"]')" = "true" ] && ok "search --json: verified" ||
    not_ok "search --json: verified" "$(json_get '["verified"]')"
if python3 - "$TMP/res/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
v = s["verification"]
assert v["passed"] is True, v["passed"]
sims = {x["name"]: x for x in v["simulations"]}
assert set(sims) == {"sim_inside", "sim_below"}, sims.keys()
lo = s["lowest_stable_speed"]
hi = s["stable_intervals"][0][1]
i, b = sims["sim_inside"], sims["sim_below"]
assert lo < i["speed"] < min(hi if hi is not None else 1e9, 6.0), i["speed"]
assert abs(b["speed"] - 0.9 * lo) < 1e-12 * lo, b["speed"]
for x in (i, b):
    for k in ("eigenvalues", "max_real_part", "weave_frequency_hz",
              "measured_rate", "measured_frequency_hz", "decays",
              "peak_steer_torque", "expected_stable", "agrees"):
        assert k in x, k
    assert x["agrees"] is True and x["control"] == "none"
assert i["decays"] and i["max_real_part"] < 0 and i["expected_stable"]
assert not b["decays"] and b["max_real_part"] > 0 and not b["expected_stable"]
# the measured growth of the weave below the range matches its eigenvalue
assert abs(b["measured_rate"] - b["max_real_part"]) < 0.1 * b["max_real_part"]
g = {x["name"]: x for x in v["gains"]}
assert set(g) == {"gains_rollrate_2ms", "gains_rollangle_8ms"}, g.keys()
for x in g.values():
    assert x["self_stable"] is False and x["ok"] is True
    assert x["gain"] < 0 and "into the fall" in x["sign_meaning"]
    assert len(x["closed_loop_eigenvalues"]) == 4
    assert all(re < 0 for re, im in x["closed_loop_eigenvalues"])
    assert x["peak_steer_torque"] > 0 and x["simulation"]["decays"]
    assert len(x["stabilizing_gains"]) >= 1
PY
then ok "summary.json verification"; else not_ok "summary.json verification" "see above"; fi
# The rider's handling of the winner and the base (Hess, Moore & Hubbard
# 2012; the peak HQM of Moore, Hubbard & Hess 2016) at the cruise speed
# 6 m/s, the paper's 5 m/s and 1.1 x the winner's lowest self-stable
# speed: each number is what `handling --json` says of best.json and of
# the base design file at that speed (exactly: the same computation), and
# report.md prints them (3 significant digits) in its section "Handling".
hs=""
for v in $(python3 -c "
import json
for h in json.load(open('$TMP/res/summary.json'))['handling']: print(repr(h['speed']))"); do
    for who in best:res/best.json base:benchmark.json; do
        expect_exit "handling ${who%%:*} at $v" 0 "$BIKE" handling \
            "$TMP/${who#*:}" --speed "$v" --json
        cp "$TMP/out" "$TMP/hq_${who%%:*}_$v.json"
    done
    hs="$hs $v"
done
if python3 - "$TMP/res/summary.json" "$TMP/res/report.md" "$TMP" $hs <<'PY2'
import json, sys
s = json.load(open(sys.argv[1]))
md = open(sys.argv[2]).read()
tmp, speeds = sys.argv[3], sys.argv[4:]
h = s["handling"]
lo = s["lowest_stable_speed"]
got = [x["speed"] for x in h]
want = sorted([6.0, 5.0, 1.1 * lo])
assert len(got) == 3 and all(abs(a - b) <= 1e-9 * b for a, b in zip(got, want)), (got, want)
assert h[2]["chosen_as"] == ["the cruise speed"], h[2]["chosen_as"]
assert "## Handling" in md and "**Handling.**" in md
keys = ("hqm_peak", "hqm_peak_frequency", "level", "closed_loop_stable",
        "gains_found", "gains", "no_gain_loop")
def cell(p):
    if not p["gains_found"]:
        return "no gains (the %s loop)" % p["no_gain_loop"]
    return "%.3g at %.3g rad/s (level %d)" % (p["hqm_peak"],
                                              p["hqm_peak_frequency"], p["level"])
for x, v in zip(h, speeds):
    row = "| %.4g |" % x["speed"]
    for who, side in (("best", "winner"), ("base", "base")):
        c = json.load(open("%s/hq_%s_%s.json" % (tmp, who, v)))
        assert c["speed"] == x["speed"], (c["speed"], x["speed"])
        for k in keys:
            assert x[side][k] == c[k], (v, side, k, x[side][k], c[k])
    row += " %s | %s |" % (cell(x["base"]), cell(x["winner"]))
    assert row in md, row
PY2
then ok "handling: summary.json equals handling --json, report.md prints it"
else not_ok "handling: summary.json equals handling --json, report.md prints it" "see above"; fi
if [ ! -s "$TMP/res/report.md" ]; then not_ok "report has no TODO" "no report.md"
elif grep -q "TODO" "$TMP/res/report.md"; then not_ok "report has no TODO" "TODO found"
else ok "report has no TODO"; fi
for t in "Verification passed" "sim_inside.png" "sim_below.png" \
    "gains_rollrate_2ms_rootlocus.png" "Chosen gain" "peak steer torque" \
    "steers into the fall" "### The nonlinear bicycle" "nl_inside.png" \
    "The largest roll-rate kick it recovers from" "nl_below.png" \
    "nl_above.png" "returns upright"; do
    grep -qF "$t" "$TMP/res/report.md" && ok "report: $t" ||
        not_ok "report: $t" "missing"
done
# The nonlinear evidence.  The winner returns upright from the
# lab's x0 inside its range; the largest recovered kicks of winner and base
# (the benchmark) are bracketed at the quartiles of the verified interval;
# the files of each nonlinear response are written.
for f in nl_inside.csv nl_inside.png nl_inside_path.png nl_below.png \
    nl_below_path.png nl_above.png nl_above_path.png; do
    [ -s "$TMP/res/$f" ] && ok "wrote $f" || not_ok "wrote $f" missing
done
if python3 - "$TMP/res/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
v = s["verification"]
assert v["requirements_met"] is True and v["failures"] == [], v["failures"]
n = v["nonlinear"]
assert abs(n["ground_roll_deg"] - 73.7308) < 1e-4 and "returns upright" in n["rule"]
assert "a wheel leaves the ground" in n["rule"]
r = n["responses"]
assert [x["name"] for x in r] == ["nl_inside"], r
assert r[0]["returns_upright"] and r[0]["passed"] and not r[0]["fell"] and not r[0]["ended"]
assert r[0]["energy_drift"] < 1e-6 and r[0]["max_contact_residual"] < 1e-8
assert len(n["kicks"]) == 3
lo = s["lowest_stable_speed"]
for k in n["kicks"]:
    w, b = k["winner"], k["base"]
    assert lo < k["speed"] < 6.0
    assert w["linear_stable"] and w["largest_kick"] > 0.01
    if not w["at_least"]:
        assert w["smallest_not_returning"] - w["largest_kick"] <= 0.01 * w["smallest_not_returning"] + 1e-12
    assert b is not None and b["runs"] >= 1
# the base (the benchmark) is self-stable on [4.292, 6.024] m/s (Meijaard
# et al. 2007 Table 2); where its linear model is not, no kick returns
for k in n["kicks"]:
    b = k["base"]
    assert b["linear_stable"] == (4.292383 < k["speed"] < 6.024262), k
    if not b["linear_stable"]:
        assert b["largest_kick"] == 0, k
e = {x["name"]: x for x in n["edges"]}
assert set(e) == {"nl_below", "nl_above"}
assert not e["nl_below"]["returns_upright"] and not e["nl_above"]["returns_upright"]
PY
then ok "summary.json nonlinear"; else not_ok "summary.json nonlinear" "see above"; fi

# Listed speeds, a gain inside the stable range (no control needed) and
# one that cannot be had (roll-angle feedback at 2 m/s):
# a gain the design cannot have is a requirement not met, not a failed
# verification: exit 0, a warning naming it, "verified" true and
# "requirements_met" false; the report says both.
cat > "$TMP/s/plan.json" <<'JSON'
{
  "base": "../benchmark.json",
  "variables": {"c": [0.07, 0.09]},
  "objective": {"type": "cruise", "cruise_speed": 6, "margin": 0},
  "optimizer": {"starts": 1, "max_evals": 200},
  "verify": {"sim_speeds": [5.0, 2.5],
             "gains": [["roll-rate", 5.0], ["roll-angle", 2.0]],
             "nonlinear": false}
}
JSON
expect_exit "search with a verification plan" 0 "$BIKE" search \
    "$TMP/s/plan.json" --out "$TMP/plan" --json --quiet
[ "$(json_get '["verified"]')" = "true" ] && ok "plan: verified" ||
    not_ok "plan: verified" "$(json_get '["verified"]')"
[ "$(json_get '["requirements_met"]')" = "false" ] && ok "plan: requirements not met" ||
    not_ok "plan: requirements not met" "$(json_get '["requirements_met"]')"
expect_err "plan: warning on stderr" "warning: requirements not met"
expect_err "plan: the requirement on stderr" "roll-angle feedback at 2 m/s: no gain stabilizes"
for f in sim_5ms.png sim_2p5ms.png gains_rollangle_2ms_rootlocus.png; do
    [ -s "$TMP/plan/$f" ] && ok "plan: wrote $f" || not_ok "plan: wrote $f" missing
done
[ ! -e "$TMP/plan/gains_rollrate_5ms_rootlocus.png" ] &&
    ok "plan: no gain where self-stable" || not_ok "plan: no gain where self-stable" exists
if python3 - "$TMP/plan/summary.json" <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))["verification"]
assert v["passed"] is True and v["failures"] == []
assert v["requirements_met"] is False
assert v["unmet_requirements"] == ["roll-angle feedback at 2 m/s: no gain stabilizes"]
assert v["nonlinear"] is None
sims = {x["name"]: x for x in v["simulations"]}
assert sims["sim_5ms"]["expected_stable"] and sims["sim_5ms"]["agrees"]
assert not sims["sim_2p5ms"]["expected_stable"] and sims["sim_2p5ms"]["agrees"]
g = {x["name"]: x for x in v["gains"]}
assert g["gains_rollrate_5ms"]["self_stable"] and g["gains_rollrate_5ms"]["ok"]
ra = g["gains_rollangle_2ms"]
assert not ra["self_stable"] and not ra["ok"] and ra["gain"] is None
PY
then ok "plan: summary.json"; else not_ok "plan: summary.json" "see above"; fi
grep -qF "**Verification passed**" "$TMP/plan/report.md" && ok "plan: report says passed" ||
    not_ok "plan: report says passed" missing
grep -qF "**Requirements not met**: roll-angle feedback at 2 m/s: no gain stabilizes" "$TMP/plan/report.md" &&
    ok "plan: report names the requirement" || not_ok "plan: report names the requirement" missing
expect_absent "plan: no nonlinear evidence when off" "$TMP/plan/report.md" "nl_"
[ -s "$TMP/plan/report.md" ] && [ ! -e "$TMP/plan/nl_5ms.png" ] &&
    ok "plan: no nonlinear figure when off" ||
    not_ok "plan: no nonlinear figure when off" "nl_5ms.png written (or no report)"

# A winner that fails verification: at 6.0 m/s, just inside the
# benchmark's capsize speed 6.024 m/s, its nonlinear bicycle does not
# return upright from the lab's x0 (the capsize mode decays at 0.003/s):
# exit 1, the reason on stderr and in the report.
cat > "$TMP/s/nlfail.json" <<'JSON'
{
  "base": "../benchmark.json",
  "variables": {"c": [0.08, 0.0801]},
  "optimizer": {"starts": 1, "max_evals": 50},
  "verify": {"sim_speeds": [6.0], "gains": []}
}
JSON
expect_exit "nonlinear failure exits 1" 1 "$BIKE" search "$TMP/s/nlfail.json" \
    --out "$TMP/nlfail" --json --quiet
expect_err "nonlinear failure: FAILED" "FAILED verification"
expect_err "nonlinear failure: the reason" "does not return upright from x0 = [5 deg, -2 deg, 0, 0]"
[ "$(json_get '["verified"]')" = "false" ] && ok "nonlinear failure: not verified" ||
    not_ok "nonlinear failure: not verified" "$(json_get '["verified"]')"
grep -qF "Does not return upright (verification failed)" "$TMP/nlfail/report.md" &&
    ok "nonlinear failure: report says why" || not_ok "nonlinear failure: report says why" missing

# No design meets the constraints: the two-mass-skate
# has its rear mass behind the rear contact's mirror, x_T = (10 x 1.2 +
# 1 x 1.02) / 11 = 1.1836 m > w = 1 m (Kooijman et al. 2011 Table S1), and
# varying the steer axis tilt cannot move it: exit 1, the constraint named.
cat > "$TMP/s/tms.json" <<'JSON'
{
  "base": "../tms.json",
  "variables": {"lambda": [0.05, 0.2]},
  "optimizer": {"starts": 1, "max_evals": 100}
}
JSON
expect_exit "infeasible search exits 1" 1 "$BIKE" search "$TMP/s/tms.json" \
    --out "$TMP/tms" --json --quiet
expect_err "infeasible: names the constraint" "it fails mass_centre: x_T = 1.184 m >= w = 1 m"
python3 -c "
import json; d = json.load(open('$TMP/out'))
assert d['feasible'] is False
assert any(u.startswith('mass_centre: x_T = 1.184 m >= w = 1 m') for u in d['unmet_constraints']), d['unmet_constraints']
" && ok "infeasible: unmet_constraints" || not_ok "infeasible: unmet_constraints" "$(head -c 300 "$TMP/out")"
grep -qF "mass_centre: x_T = 1.184 m >= w = 1 m" "$TMP/tms/report.md" &&
    ok "infeasible: report names it" || not_ok "infeasible: report names it" missing
grep -qF "needs no control" "$TMP/plan/report.md" && ok "plan: report says self-stable" ||
    not_ok "plan: report says self-stable" missing

expect_exit "best.json loads with eig" 0 "$BIKE" eig "$TMP/res/best.json" --json
lo2=$(json_get '["lowest_stable_speed"]')
# (Equal and a number: two empty answers would also be equal.)
if [ -n "$lo" ] && [ "$lo" != null ] && [ "$lo" = "$lo2" ]; then
    ok "eig agrees on the lowest speed"; else
    not_ok "eig agrees" "$lo vs $lo2"; fi
expect_exit "same seed, one thread" 0 "$BIKE" search "$TMP/s/small.json" \
    --out "$TMP/res1" --json --quiet --threads 1
lo3=$(json_get '["lowest_stable_speed"]')
if [ -n "$lo" ] && [ "$lo" != null ] && [ "$lo" = "$lo3" ]; then
    ok "thread count does not change the result"; else
    not_ok "thread count" "$lo vs $lo3"; fi
expect_exit "bad --max-evals" 2 "$BIKE" search "$TMP/s/small.json" --max-evals -3

# Variables stay physical: a child's bicycle (designs/child.json: mB 30
# kg, IBxx 1.6 kg m^2; a rear wheel of I / (m r^2) = 1) searched with mB in
# [20, 22] and rR in [0.15, 0.25] m, kR not a variable: the winner's rear
# frame has the base's IBxx / mB and its rear wheel I / (m r^2) = 1 (yy)
# and 0.5 (xx).
cp "$root/designs/child.json" "$TMP/child.json"
cat > "$TMP/s/phys.json" <<'JSON'
{
  "base": "../child.json",
  "variables": {"mB": [20, 22], "rR": [0.15, 0.25], "c": [0.02, 0.08]},
  "objective": {"type": "cruise", "cruise_speed": 4.0},
  "optimizer": {"starts": 1, "max_evals": 300},
  "verify": {"gains": [["roll-rate", 1.5], ["roll-angle", 5.0]]}
}
JSON
expect_exit "physical variables: search succeeds" 0 "$BIKE" search \
    "$TMP/s/phys.json" --out "$TMP/phys" --json --quiet
python3 -c "
import json; d = json.load(open('$TMP/phys/best.json'))
assert 20 <= d['mB'] <= 22 and d['rR'] != 0.2, (d['mB'], d['rR'])
for k, v in (('IBxx', 1.6), ('IByy', 1.9), ('IBzz', 0.5), ('IBxz', 0.42)):
    assert abs(d[k] / d['mB'] - v / 30) < 1e-15, (k, d[k], d['mB'])
k = d['mR'] * d['rR'] ** 2
assert abs(d['IRyy'] / k - 1.0) < 1e-14 and abs(d['IRxx'] / k - 0.5) < 1e-14, (d['IRyy'], d['IRxx'])
" && ok "physical variables: the winner's inertias follow mB and rR" ||
    not_ok "physical variables: the winner's inertias follow mB and rR" \
        "$(head -c 600 "$TMP/phys/best.json")"

# An added load: the benchmark with load_mass in [0, 10] kg at load_x on
# a rack, at least 100 kg in all (so 6 kg or more): the winner's rear frame
# is the benchmark's B (85 kg at (0.3, -0.9), IBxx 9.2, IByy 11, IBzz 2.8,
# IBxz 2.4; Meijaard et al. 2007, Table 1) joined with a 0.3 x 0.3 x 0.2 m
# box of that mass centred at (load_x, zB) by the parallel-axis theorem.
cat > "$TMP/s/load.json" <<'JSON'
{
  "base": "../benchmark.json",
  "variables": {"load_mass": [0, 10], "load_x": [-0.1, 0.4]},
  "objective": {"type": "lowest"},
  "constraints": {"total_mass": [100, 110]},
  "optimizer": {"starts": 1, "max_evals": 200},
  "verify": {"nonlinear": false, "gains": []}
}
JSON
expect_exit "an added load: search succeeds" 0 "$BIKE" search \
    "$TMP/s/load.json" --out "$TMP/load" --json --quiet
python3 -c "
import json; d = json.load(open('$TMP/load/best.json'))
s = json.load(open('$TMP/load/summary.json'))
m = s['variables']['load_mass']['value']; x = s['variables']['load_x']['value']
assert 6 - 1e-6 <= m <= 10 and -0.1 <= x <= 0.4, (m, x)
M = 85 + m; xc = (85 * 0.3 + m * x) / M; zc = -0.9
want = {'mB': M, 'xB': xc, 'zB': zc,
        'IBxx': 9.2 + m * (0.09 + 0.04) / 12,
        'IByy': 11 + 85 * (0.3 - xc) ** 2 + m * (0.09 + 0.04) / 12 + m * (x - xc) ** 2,
        'IBzz': 2.8 + 85 * (0.3 - xc) ** 2 + m * (0.09 + 0.09) / 12 + m * (x - xc) ** 2,
        'IBxz': 2.4}
for k, v in want.items():
    assert abs(d[k] - v) <= 1e-13 * abs(v), (k, d[k], v)
assert d['mH'] == 4 and d['xH'] == 0.9 and d['IHxx'] == 0.05892, d
" && ok "an added load: the winner's B is the benchmark's with the box" ||
    not_ok "an added load: the winner's B is the benchmark's with the box" \
        "$(head -c 600 "$TMP/load/best.json")"
# The load's box from the config ("loads": {"box": [a, b, h]}): the same
# search with a 0.6 x 0.4 x 0.5 m crate; the winner's inertias follow that
# box, the report and summary.json say it; a box that is not three sides
# > 0, or one for a load that is not varied, is bad input.
sed 's/"verify"/"loads": {"box": [0.6, 0.4, 0.5]}, "verify"/' "$TMP/s/load.json" > "$TMP/s/crate.json"
expect_exit "a crate: search succeeds" 0 "$BIKE" search \
    "$TMP/s/crate.json" --out "$TMP/crate" --quiet
python3 -c "
import json; d = json.load(open('$TMP/crate/best.json'))
s = json.load(open('$TMP/crate/summary.json'))
m = s['variables']['load_mass']['value']; x = s['variables']['load_x']['value']
M = 85 + m; xc = (85 * 0.3 + m * x) / M
want = {'IBxx': 9.2 + m * (0.16 + 0.25) / 12,
        'IByy': 11 + 85 * (0.3 - xc) ** 2 + m * (0.36 + 0.25) / 12 + m * (x - xc) ** 2,
        'IBzz': 2.8 + 85 * (0.3 - xc) ** 2 + m * (0.36 + 0.16) / 12 + m * (x - xc) ** 2}
for k, v in want.items():
    assert abs(d[k] - v) <= 1e-13 * abs(v), (k, d[k], v)
assert s['loads'] == {'box': [0.6, 0.4, 0.5]}, s.get('loads')
" && ok "a crate: the winner's B has the crate's inertia" ||
    not_ok "a crate: the winner's B has the crate's inertia" "$(head -c 600 "$TMP/crate/best.json")"
grep -qF "uniform box of 0.6 x 0.4 x 0.5 m" "$TMP/crate/report.md" && ok "a crate: the report says its box" ||
    not_ok "a crate: the report says its box" "$(grep -n box "$TMP/crate/report.md")"
grep -qF 'uniform box of 0.3 x 0.3 x 0.2 m (along x, y, z; the default' "$TMP/load/report.md" &&
    ok "an added load: the report says the default box" ||
    not_ok "an added load: the report says the default box" "$(grep -n box "$TMP/load/report.md")"
bad box2 loads.box '{"base": "../benchmark.json", "variables": {"load_mass": [0, 10]}, "loads": {"box": [0.3, 0.3]}}'
bad box0 'loads.box[2]' '{"base": "../benchmark.json", "variables": {"load_mass": [0, 10]}, "loads": {"box": [0.3, 0.3, 0]}}'
bad boxunused loads.front_box '{"base": "../benchmark.json", "variables": {"load_mass": [0, 10]}, "loads": {"front_box": [0.3, 0.3, 0.3]}}'
bad boxkey loads.size '{"base": "../benchmark.json", "variables": {"load_mass": [0, 10]}, "loads": {"size": [0.3, 0.3, 0.3]}}'
finish
