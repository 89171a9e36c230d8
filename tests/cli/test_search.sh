# CLI tests of `bikedesign search`: bad configs exit 2 naming the key and
# write nothing; a small search succeeds and its best.json loads with eig.
. "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
cp "$root/designs/benchmark.json" "$TMP/benchmark.json"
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

expect_exit "no config is a usage error" 2 "$BIKE" search
expect_exit "help" 0 "$BIKE" search --help

cat > "$TMP/s/small.json" <<'JSON'
{
  "base": "../benchmark.json",
  "variables": {"lambda": [0.2, 0.45], "c": [0.03, 0.10]},
  "optimizer": {"starts": 2, "max_evals": 1500}
}
JSON
expect_exit "small search succeeds" 0 "$BIKE" search "$TMP/s/small.json" \
    --out "$TMP/res" --json --quiet
lo=$(json_get '["lowest_stable_speed"]')
if python3 -c "import sys; v=float('$lo'); sys.exit(0 if 3.0 < v < 4.292382 else 1)"; then
    ok "small search beats the benchmark's 4.292382 m/s"; else
    not_ok "small search beats the benchmark" "lowest $lo"; fi
for f in best.json summary.json history.csv report.md eigenvalues.png geometry.png; do
    if [ -s "$TMP/res/$f" ]; then ok "wrote $f"; else not_ok "wrote $f" missing; fi
done
# Verification of the winner (issue 5 item 7): time responses inside and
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
if [ ! -s "$TMP/res/report.md" ]; then not_ok "report has no TODO" "no report.md"
elif grep -q "TODO" "$TMP/res/report.md"; then not_ok "report has no TODO" "TODO found"
else ok "report has no TODO"; fi
for t in "Verification passed" "sim_inside.png" "sim_below.png" \
    "gains_rollrate_2ms_rootlocus.png" "Chosen gain" "peak steer torque" \
    "steers into the fall"; do
    grep -qF "$t" "$TMP/res/report.md" && ok "report: $t" ||
        not_ok "report: $t" "missing"
done

# Listed speeds, a gain inside the stable range (no control needed) and
# one that cannot be had (roll-angle feedback at 2 m/s): the failure is
# reported, not hidden.
cat > "$TMP/s/plan.json" <<'JSON'
{
  "base": "../benchmark.json",
  "variables": {"c": [0.07, 0.09]},
  "optimizer": {"starts": 1, "max_evals": 200},
  "verify": {"sim_speeds": [5.0, 2.5],
             "gains": [["roll-rate", 5.0], ["roll-angle", 2.0]]}
}
JSON
expect_exit "search with a verification plan" 1 "$BIKE" search \
    "$TMP/s/plan.json" --out "$TMP/plan" --json --quiet
[ "$(json_get '["verified"]')" = "false" ] && ok "plan: not verified" ||
    not_ok "plan: not verified" "$(json_get '["verified"]')"
expect_err "plan: failure on stderr" "FAILED verification"
for f in sim_5ms.png sim_2p5ms.png gains_rollangle_2ms_rootlocus.png; do
    [ -s "$TMP/plan/$f" ] && ok "plan: wrote $f" || not_ok "plan: wrote $f" missing
done
[ ! -e "$TMP/plan/gains_rollrate_5ms_rootlocus.png" ] &&
    ok "plan: no gain where self-stable" || not_ok "plan: no gain where self-stable" exists
if python3 - "$TMP/plan/summary.json" <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))["verification"]
assert v["passed"] is False
sims = {x["name"]: x for x in v["simulations"]}
assert sims["sim_5ms"]["expected_stable"] and sims["sim_5ms"]["agrees"]
assert not sims["sim_2p5ms"]["expected_stable"] and sims["sim_2p5ms"]["agrees"]
g = {x["name"]: x for x in v["gains"]}
assert g["gains_rollrate_5ms"]["self_stable"] and g["gains_rollrate_5ms"]["ok"]
ra = g["gains_rollangle_2ms"]
assert not ra["self_stable"] and not ra["ok"] and ra["gain"] is None
PY
then ok "plan: summary.json"; else not_ok "plan: summary.json" "see above"; fi
grep -qF "Verification FAILED" "$TMP/plan/report.md" && ok "plan: report says FAILED" ||
    not_ok "plan: report says FAILED" missing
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
finish
