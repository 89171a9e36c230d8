#!/bin/sh
# CLI checks of `bikedesign sim`: --help, --json keys and values, exit
# codes (0 ok, 1 integration failed, 2 bad input), files under --out, and
# nothing written on bad input.  Benchmark: Meijaard et al. 2007 (stable
# from 4.292 to 6.024 m/s); seed lab grid 0 to 5 s every 0.01 s.
. "$(dirname "$0")/lib.sh"
D="$(cd "$(dirname "$0")/../.." && pwd)/designs/benchmark.json"

expect_exit help 0 "$BIKE" sim --help
grep -q "Usage: bikedesign sim" "$TMP/out" && ok help-text || not_ok help-text "no usage on stdout"

# Stable speed, no control: decays, 501 rows, the JSON keys of DESIGN.md.
expect_exit json-stable 0 "$BIKE" sim "$D" --speed 5 --json
for k in final_state peak_steer_torque decays peak_roll peak_steer \
         slowest_time_constant eigenvalues failed fail_time stable; do
    if json_get "['$k']" > /dev/null 2>&1; then ok "key-$k"; else
        not_ok "key-$k" "missing"; fi
done
[ "$(json_get "['decays']")" = true ] && ok decays-5 || not_ok decays-5 "$(json_get "['decays']")"
[ "$(json_get "['failed']")" = false ] && ok not-failed || not_ok not-failed "failed"
[ "$(json_get "['rows']")" = 501 ] && ok rows-501 || not_ok rows-501 "$(json_get "['rows']")"
[ "$(json_get "['peak_steer_torque']")" = 0 ] && ok no-torque || not_ok no-torque "$(json_get "['peak_steer_torque']")"
# slowest mode at 5 m/s: capsize -0.3229 1/s, tau = 3.097 s
python3 -c "import json; d=json.load(open('$TMP/out')); assert abs(d['slowest_time_constant']-1/0.322866)<1e-3; assert len(d['final_state'])==4" \
    && ok tau-5 || not_ok tau-5 "$(json_get "['slowest_time_constant']")"

# Unstable speed: does not decay, still exit 0 (an outcome, not an error).
expect_exit json-unstable 0 "$BIKE" sim "$D" --speed 2 --json
[ "$(json_get "['decays']")" = false ] && ok decays-2 || not_ok decays-2 "true"

# Roll-rate feedback stabilizes at 2 m/s; the torque limit holds.
expect_exit roll-rate 0 "$BIKE" sim "$D" --speed 2 --control roll-rate:-25 --json
[ "$(json_get "['decays']")" = true ] && ok decays-rr || not_ok decays-rr "false"
expect_exit limit 0 "$BIKE" sim "$D" --speed 2 --control roll-rate:-25 --torque-limit 0.5 --json
# Without the limit the peak is 4.25 N m (tests/golden), so the limit is
# reached: the peak is the limit itself, not merely below it (0 would be).
python3 -c "import json; d=json.load(open('$TMP/out')); assert d['peak_steer_torque']==0.5" \
    && ok limit-held || not_ok limit-held "$(json_get "['peak_steer_torque']")"
expect_exit roll-angle 0 "$BIKE" sim "$D" --speed 8 --control roll-angle:-10 --json
[ "$(json_get "['stable']")" = true ] && ok stable-ra || not_ok stable-ra "false"

# --out writes the table, the figure and the summary.
expect_exit out 0 "$BIKE" sim "$D" --speed 4.5 --duration 2 --step 0.05 --x0 1,0,0,0 --out "$TMP/r"
for f in simulation.csv simulation.png simulation.svg summary.json; do
    [ -s "$TMP/r/$f" ] && ok "file-$f" || not_ok "file-$f" "missing"
done
[ "$(head -n 1 "$TMP/r/simulation.csv")" = "t,phi,delta,phi_dot,delta_dot,T_delta,T_phi" ] \
    && ok csv-header || not_ok csv-header "$(head -n 1 "$TMP/r/simulation.csv")"
[ "$(grep -vc '^[t#]' "$TMP/r/simulation.csv")" = 41 ] && ok csv-rows || not_ok csv-rows "$(wc -l < "$TMP/r/simulation.csv")"
python3 -c "
import csv, math
rows = [r for r in csv.reader(open('$TMP/r/simulation.csv')) if not r[0].startswith(('t', '#'))]
assert abs(float(rows[0][1]) - math.radians(1)) < 1e-15
assert float(rows[-1][0]) == 2.0
" && ok csv-values || not_ok csv-values "x0 or last time wrong"

# Integration failure: at rest the bicycle falls past 1e6 rad: exit 1, the
# rows so far still written, fail_time reported.
expect_exit blowup 1 "$BIKE" sim "$D" --speed 0 --duration 10 --json --out "$TMP/b"
expect_err blowup-msg "blew up"
[ "$(json_get "['failed']")" = true ] && ok blowup-failed || not_ok blowup-failed "false"
python3 -c "import json; d=json.load(open('$TMP/out')); assert 2 < d['fail_time'] < 4" \
    && ok blowup-time || not_ok blowup-time "$(json_get "['fail_time']")"
[ -s "$TMP/b/simulation.csv" ] && [ -s "$TMP/b/simulation.png" ] && ok blowup-files || not_ok blowup-files "missing"
n=$(grep -vc '^[t#]' "$TMP/b/simulation.csv")
[ "$n" -gt 100 ] && [ "$n" -lt 1001 ] && ok blowup-rows || not_ok blowup-rows "$n"

# Bad input: exit 2, a message naming the option, nothing written.
bad() {
    name=$1; msg=$2; shift 2
    expect_exit "bad-$name" 2 "$BIKE" sim "$@" --out "$TMP/bad"
    expect_err "bad-$name-msg" "$msg"
    [ ! -e "$TMP/bad" ] && ok "bad-$name-nothing" || { not_ok "bad-$name-nothing" "written"; rm -rf "$TMP/bad"; }
}
bad no-speed "--speed" "$D"
bad speed-text "--speed" "$D" --speed fast
bad speed-inf "--speed" "$D" --speed inf
bad speed-nan "--speed" "$D" --speed nan
bad duration-0 "--duration" "$D" --speed 5 --duration 0
bad duration-neg "--duration" "$D" --speed 5 --duration -1
bad step-0 "--step" "$D" --speed 5 --step 0
bad step-big "--step" "$D" --speed 5 --duration 1 --step 2
bad x0-short "--x0" "$D" --speed 5 --x0 1,2,3
bad x0-text "--x0" "$D" --speed 5 --x0 1,a,0,0
bad control "--control" "$D" --speed 5 --control pid:3
bad gain "--control" "$D" --speed 5 --control roll-rate:
bad gain-inf "--control" "$D" --speed 5 --control roll-angle:inf
bad limit-0 "--torque-limit" "$D" --speed 5 --torque-limit 0
bad rtol "--rtol" "$D" --speed 5 --rtol -1
bad atol "--atol" "$D" --speed 5 --atol 0
bad option "unknown option" "$D" --speed 5 --wobble
bad no-file "no design file" --speed 5
bad missing-file "nope.json" "$TMP/nope.json" --speed 5
printf '{"w": 1.02}' > "$TMP/broken.json"
bad broken-design "broken.json" "$TMP/broken.json" --speed 5

expect_exit speed-negative 2 "$BIKE" sim "$D" --speed -1
expect_err speed-negative-msg "--speed"

finish
