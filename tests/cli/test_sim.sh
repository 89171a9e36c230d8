#!/bin/sh
# CLI checks of `bikedesign sim`: --help, --json keys and values, exit
# codes (0 ok, also for a diverging or falling bicycle, 1 integration
# failed, 2 bad input), files under --out, and nothing written on bad
# input; the linear and the nonlinear model (--model).  Benchmark: Meijaard
# et al. 2007 (stable from 4.292 to 6.024 m/s); seed lab grid 0 to 5 s
# every 0.01 s.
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

# --x0 shorthand: the values not given are 0, so 5,-2 is 5,-2,0,0 and 5 is
# 5,0,0,0, bit for bit (the same --json bytes); white space around the
# values is dropped, as the page's x0 field drops it ("5, -2" is 5,-2).
for x in "5,-2|5,-2,0,0" "5|5,0,0,0" "0,0,28.6479|0,0,28.6479,0" \
    "5, -2|5,-2,0,0" " 5 ,-2,	0 , 0 |5,-2,0,0"; do
    short=${x%|*}; full=${x#*|}
    expect_exit "x0-$short" 0 "$BIKE" sim "$D" --speed 3 --x0 "$short" --json
    mv "$TMP/out" "$TMP/x0_short.json"
    expect_exit "x0-$full" 0 "$BIKE" sim "$D" --speed 3 --x0 "$full" --json
    if cmp -s "$TMP/out" "$TMP/x0_short.json"; then ok "x0-$short-is-$full"; else
        not_ok "x0-$short-is-$full" "the --json output differs"; fi
done
"$BIKE" sim --help | tr -s " \n" "  " | grep -q "the values not given are 0" && ok x0-help || not_ok x0-help "--help does not say so"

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

# An unstable linear response is a result, the same way
# for one physics: at rest the bicycle's linear response passes 1e6 (the
# run stops there), at 2 m/s it stays below the bound over 5 s, at 1 m/s
# over 100 s it passes it; each exits 0 with the warning that the
# small-angle model is far outside its range, and from when (|roll| or
# |steer| past 90 deg), the rows so far still written.
expect_exit diverge-0 0 "$BIKE" sim "$D" --speed 0 --duration 10 --json --out "$TMP/b"
expect_err diverge-0-msg "warning: the response diverges: the small-angle (linear) model is far outside its range from t = "
expect_err diverge-0-stop "the run stopped at t = "
python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['failed'] is False and d['diverged'] is True and d['ended'] is True
assert d['stable'] is False and d['linear_stable'] is False
assert 0.5 < d['out_of_range_time'] < 2 and 2 < d['end_time'] < 4, d
assert len(d['warnings']) == 1 and 'far outside its range' in d['warnings'][0]
" && ok diverge-0-json || not_ok diverge-0-json "$(head -c 300 "$TMP/out")"
[ -s "$TMP/b/simulation.csv" ] && [ -s "$TMP/b/simulation.png" ] && ok diverge-0-files || not_ok diverge-0-files "missing"
n=$(grep -vc '^[t#]' "$TMP/b/simulation.csv")
[ "$n" -gt 100 ] && [ "$n" -lt 1001 ] && ok diverge-0-rows || not_ok diverge-0-rows "$n"
for c in "2" "1 --duration 100"; do
    # shellcheck disable=SC2086
    expect_exit "diverge-$c" 0 "$BIKE" sim "$D" --speed $c --json
    expect_err "diverge-$c-msg" "far outside its range"
    python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['failed'] is False and d['diverged'] is True and d['stable'] is False
assert d['out_of_range_time'] < 2, d['out_of_range_time']
" && ok "diverge-$c-json" || not_ok "diverge-$c-json" "$(head -c 300 "$TMP/out")"
done
# A decaying run has no warning.
expect_exit no-warning 0 "$BIKE" sim "$D" --speed 5 --json
[ "$(json_get "['warnings']")" = "[]" ] && ! grep -q warning "$TMP/err" \
    && ok no-warning-empty || not_ok no-warning-empty "$(json_get "['warnings']")"

# "stable" describes the run.  Roll-rate feedback -20 at
# 2 m/s is stable without a torque limit, but a 2 N m limit lets the
# response diverge (peak roll ~1.5e4 rad): the run is not stable, the
# linear closed loop is (linear_stable), and the text says the limit did it.
expect_exit limit-diverges 0 "$BIKE" sim "$D" --speed 2 --control roll-rate:-20 --torque-limit 2 --json
expect_err limit-diverges-msg "steer torque limit of 2 N m makes the response diverge"
python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['stable'] is False and d['linear_stable'] is True
assert d['limit_diverges'] is True and d['decays'] is False
assert d['peak_roll'] > 1e3 and d['peak_steer_torque'] == 2
" && ok limit-diverges-json || not_ok limit-diverges-json "$(head -c 300 "$TMP/out")"
expect_exit limit-holds 0 "$BIKE" sim "$D" --speed 2 --control roll-rate:-20 --json
[ "$(json_get "['stable']")" = true ] && [ "$(json_get "['limit_diverges']")" = false ] \
    && ok limit-holds-stable || not_ok limit-holds-stable "$(json_get "['stable']")"

# ---- the nonlinear model ------------------------------------
# Meijaard et al. 2007 section 6: upright at 4.6 m/s, roll rate 0.5 rad/s
# (28.6479 deg/s), 5 s: inside the stable range the lean dies out, the
# forward speed changes only a little (4.55 to 4.7 m/s in their Fig. 5);
# total energy is conserved (no inputs) and the front wheel stays on the
# ground.
expect_exit nl-classic 0 "$BIKE" sim "$D" --model nonlinear --speed 4.6 --x0 0,0,28.6479,0 --duration 5 --out "$TMP/nl" --json
python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['model'] == 'nonlinear' and d['hold_speed'] is False
assert d['fell'] is False and d['fall_time'] is None and d['failed'] is False
assert d['decays'] is True and d['stable'] is True and d['rows'] == 501
assert 0 < d['energy_drift'] < 1e-8, d['energy_drift']
assert 0 <= d['max_contact_residual'] < 1e-9, d['max_contact_residual']
lo, hi = d['speed_range']
assert 4.55 < lo <= 4.6 + 1e-12 and 4.6 < hi < 4.7, d['speed_range']
assert abs(d['x0'][2] - 0.5) < 1e-6
" && ok nl-classic-json || not_ok nl-classic-json "$(head -c 400 "$TMP/out")"
for f in simulation.csv simulation.png simulation.svg simulation_path.png simulation_path.svg summary.json; do
    [ -s "$TMP/nl/$f" ] && ok "nl-file-$f" || not_ok "nl-file-$f" "missing"
done
[ "$(head -n 1 "$TMP/nl/simulation.csv")" = "t,phi,delta,phi_dot,delta_dot,T_delta,T_phi,forward_speed,yaw,pitch,rear_x,rear_y,front_x,front_y,kinetic_energy,potential_energy,total_energy,input_work,T_drive,contact_residual,normal_rear,normal_front" ] \
    && ok nl-csv-header || not_ok nl-csv-header "$(head -n 1 "$TMP/nl/simulation.csv")"
python3 -c "
import csv
rows = list(csv.DictReader(open('$TMP/nl/simulation.csv')))
assert len(rows) == 501
r0, r1 = rows[0], rows[-1]
assert float(r0['forward_speed']) == 4.6 and float(r0['rear_x']) == 0
assert abs(float(r0['front_x']) - 1.02) < 1e-12   # the wheelbase w
e = [float(r['total_energy']) for r in rows]
assert max(abs(x - e[0]) for x in e) < 1e-8 * e[0]
k = float(r1['kinetic_energy']) + float(r1['potential_energy'])
assert abs(k - float(r1['total_energy'])) < 1e-9 * k
assert 15 < float(r1['rear_x']) < 23.1
" && ok nl-csv-values || not_ok nl-csv-values "see the CSV"
# The speed held by the rear drive: constant, the drive's work counted.
expect_exit nl-hold 0 "$BIKE" sim "$D" --model nonlinear --hold-speed --speed 4.6 --x0 0,0,28.6479,0 --json
python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['hold_speed'] is True and abs(d['final_speed'] - 4.6) < 1e-9
assert d['energy_drift'] < 1e-8
" && ok nl-hold-json || not_ok nl-hold-json "$(head -c 300 "$TMP/out")"
# A bicycle that falls over is a result: at rest, falling to the side
# within about a second, its rear wheel leaves the ground (a falling
# pendulum's foot does) before the handlebar reaches it: exit 0, ended
# for that reason (not "fell": no part is on the ground), the rows up to
# the end written, the last at the end time.
expect_exit nl-falls 0 "$BIKE" sim "$D" --model nonlinear --speed 0 --json --out "$TMP/nlf"
python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['ended'] is True and d['failed'] is False and d['stable'] is False
assert d['end_reason'] == 'rear_wheel_lifts', d['end_reason']
assert d['fell'] is False and d['fall_time'] is None
assert 0.5 < d['end_time'] < 2 and 'the rear wheel left the ground' in d['end_message']
assert abs(d['final_time'] - d['end_time']) < 1e-12
" && ok nl-falls-json || not_ok nl-falls-json "$(head -c 300 "$TMP/out")"
[ -s "$TMP/nlf/simulation_path.png" ] && ok nl-falls-files || not_ok nl-falls-files "missing"
python3 -c "
import csv, json
rows = list(csv.DictReader(open('$TMP/nlf/simulation.csv')))
d = json.load(open('$TMP/nlf/summary.json'))
assert abs(float(rows[-1]['t']) - d['end_time']) < 1e-12 and len(rows) == d['rows']
assert abs(float(rows[-1]['normal_rear'])) < 1e-6
assert all(float(r['normal_rear']) > 0 and float(r['normal_front']) > 0 for r in rows[:-1])
assert max(abs(float(r['phi'])) for r in rows) == d['peak_roll']
" && ok nl-falls-rows || not_ok nl-falls-rows "the rows do not end at the end"
# The README's fall case (2 m/s, a roll rate of 0.5 rad/s): at every
# tolerance from 1e-6 to 1e-12 the same end, a physical one (speed free:
# the handlebar whips round and the rear wheel leaves the ground; held:
# the front wheel does), at the same time within 1e-6 s from 1e-9 to
# 1e-12, and without the energy warning.
for h in "" "--hold-speed"; do
    : > "$TMP/ends"
    for r in 1e-6 1e-7 1e-8 1e-9 1e-10 1e-11 1e-12; do
        # shellcheck disable=SC2086
        "$BIKE" sim "$D" --model nonlinear --speed 2 --x0 0,0,28.6479,0 --rtol $r --atol 1e-14 $h --json > "$TMP/out" 2> "$TMP/err"
        python3 -c "
import json; d=json.load(open('$TMP/out'))
print('$r', d['end_reason'], repr(d['end_time']), d['energy_drift'], len(d['warnings']))
" >> "$TMP/ends"
    done
    python3 -c "
rows = [l.split() for l in open('$TMP/ends')]
want = 'front_wheel_lifts' if '$h' else 'rear_wheel_lifts'
assert len(rows) == 7 and all(r[1] == want for r in rows), rows
t = [float(r[2]) for r in rows if float(r[0]) <= 1e-9]
assert len(t) == 4 and max(t) - min(t) < 1e-6, t
assert all(r[4] == '0' for r in rows), rows
assert float(rows[-1][3]) < 1e-8, rows[-1]
" && ok "nl-fall-case$h" || not_ok "nl-fall-case$h" "$(cat "$TMP/ends")"
done
# A kick no wheel can follow (1e5 deg/s of roll rate) ends at once: the
# front wheel leaves the ground at t = 0, on the only row, whose roll is
# the peak.
expect_exit nl-kick 0 "$BIKE" sim "$D" --model nonlinear --speed 2 --x0 0,0,1e5,0 --json
python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['rows'] == 1 and d['end_time'] == 0 and d['final_time'] == 0
assert d['end_reason'] == 'front_wheel_lifts' and d['peak_roll'] == 0
assert d['end_message'].endswith('at t = 0 s')
" && ok nl-kick-json || not_ok nl-kick-json "$(head -c 300 "$TMP/out")"
# The work bound: a run needing more right-hand sides
# than --max-work fails there (exit 1) saying so and how to raise it; the
# default bound stops a motion far too fast for the tolerances (1e6 m/s
# from 0.01 deg of roll needs about 1.4e8) within seconds; 0 is bad usage.
expect_exit nl-work 1 "$BIKE" sim "$D" --model nonlinear --speed 4.6 --x0 0,0,28.6479,0 --max-work 2000 --json
expect_err nl-work-msg "right-hand-side evaluations (the work bound of this run) by t = "
expect_err nl-work-hint "(--max-work raises the bound)"
python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['failed'] is True and 'work bound' in d['fail_message'] and d['final_time'] < 5
" && ok nl-work-json || not_ok nl-work-json "$(head -c 300 "$TMP/out")"
expect_exit work-zero 2 "$BIKE" sim "$D" --speed 5 --max-work 0
expect_err work-zero-msg "--max-work"
# The default bound grows with the rows: a calm run of 700,001 rows (the
# linear benchmark at 5 m/s, 8 right-hand sides a row: 5.6e6 in all) ends
# at its duration, as it did before the work bound (with the bound fixed
# at 5e6 it failed at t = 625 s).
expect_exit long-calm 0 "$BIKE" sim "$D" --speed 5 --duration 700 --step 1e-3 --json
python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['failed'] is False and d['final_time'] == 700 and d['rows'] == 700001, d
" && ok long-calm-json || not_ok long-calm-json "$(head -c 300 "$TMP/out")"
# A long run shows its progress on a terminal (stderr, every 2^20
# right-hand sides, as the search's progress line), not in a pipe.
expect_exit nl-no-progress 1 "$BIKE" sim "$D" --model nonlinear --speed 1e6 --x0 0.01,0,0,0 --max-work 1100000
! grep -q "right-hand sides (bound" "$TMP/err" && ok nl-no-progress-pipe || not_ok nl-no-progress-pipe "a progress line in a pipe"
if command -v script > /dev/null 2>&1; then
    script -qec "$BIKE sim $D --model nonlinear --speed 1e6 --x0 0.01,0,0,0 --max-work 1100000" /dev/null > "$TMP/tty" 2>&1
    tr '\r' '\n' < "$TMP/tty" | grep -q "^sim: t = [0-9.e-]* of 5 s, 1048576 right-hand sides (bound 1100000)" \
        && ok nl-progress-tty || not_ok nl-progress-tty "$(tr '\r' '\n' < "$TMP/tty" | head -3)"
else
    ok "nl-progress-tty (skipped: no script(1))"
fi
# An unresolved run (steps of 0.5 s at rtol 1e-2) says so: its energy
# drift above 1e-6 is a warning on stderr and in the JSON.
expect_exit nl-drift 0 "$BIKE" sim "$D" --model nonlinear --speed 4.6 --x0 0,0,28.6479,0 --step 0.5 --duration 20 --rtol 1e-2 --atol 1e-2 --json
expect_err nl-drift-msg "warning: the energy minus the inputs' work drifts by"
python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['energy_drift'] > 1e-6 and len(d['warnings']) == 1
assert 'not resolved' in d['warnings'][0]
" && ok nl-drift-json || not_ok nl-drift-json "$(head -c 300 "$TMP/out")"
# Control laws drive the nonlinear model too (roll-rate feedback at 2 m/s
# holds it up; the work of the steer torque keeps the energy balance).
expect_exit nl-control 0 "$BIKE" sim "$D" --model nonlinear --speed 2 --control roll-rate:-25 --json
python3 -c "
import json; d=json.load(open('$TMP/out'))
assert d['fell'] is False and d['decays'] is True and d['peak_steer_torque'] > 0
assert d['energy_drift'] < 1e-6
" && ok nl-control-json || not_ok nl-control-json "$(head -c 300 "$TMP/out")"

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
# Beyond the simulator's bounds (1e4 s, 1e7 rows): refused up front,
# naming the option as typed, with --force too (a 300-digit size in MB, and
# with --force "<design>: duration: ...", before).
bad duration-1e300 "--duration '1e300': needs a decimal time > 0 and <= 10000 [s]" "$D" --speed 5 --duration 1e300
bad duration-1e300-force "--duration '1e300': needs a decimal time > 0 and <= 10000 [s]" "$D" --speed 5 --duration 1e300 --force
bad rows-force "--duration 10000 / --step 0.0001: 1e+08 rows, more than the 10000000 the simulator writes" "$D" --speed 5 --duration 1e4 --step 1e-4 --force
bad rows-tiny-step "--duration 5 / --step 1e-300: 5e+300 rows, more than the 10000000" "$D" --speed 5 --step 1e-300
if grep -q "$D" "$TMP/err"; then not_ok bad-rows-not-the-design "$(cat "$TMP/err")"; else ok bad-rows-not-the-design; fi
bad step-0 "--step" "$D" --speed 5 --step 0
bad step-big "--step" "$D" --speed 5 --duration 1 --step 2
# --x0 takes 1 to 4 numbers, the rest 0 (as the page's field); none or
# more than 4 are refused with the rule.
bad x0-five "--x0 '1,2,3,4,5': needs 1 to 4 finite numbers" "$D" --speed 5 --x0 1,2,3,4,5
bad x0-empty "--x0 '': needs 1 to 4 finite numbers" "$D" --speed 5 --x0 ''
bad x0-trailing-comma "--x0 '5,-2,': needs 1 to 4" "$D" --speed 5 --x0 5,-2,
bad x0-text "--x0" "$D" --speed 5 --x0 1,a,0,0
# Spaces go around a value, not inside it or in place of a comma.
bad x0-space-not-comma "--x0 '5 -2': needs 1 to 4 finite numbers" "$D" --speed 5 --x0 '5 -2'
bad x0-space-in-number "--x0 '5, - 2': needs 1 to 4 finite numbers" "$D" --speed 5 --x0 '5, - 2'
bad x0-blank-value "--x0 '5, ,-2': needs 1 to 4 finite numbers" "$D" --speed 5 --x0 '5, ,-2'
bad control "--control" "$D" --speed 5 --control pid:3
bad gain "--control" "$D" --speed 5 --control roll-rate:
bad gain-inf "--control" "$D" --speed 5 --control roll-angle:inf
bad limit-0 "--torque-limit" "$D" --speed 5 --torque-limit 0
bad rtol "--rtol" "$D" --speed 5 --rtol -1
bad atol "--atol" "$D" --speed 5 --atol 0
bad option "unknown option" "$D" --speed 5 --wobble
bad no-file "no design file" --speed 5
bad model "--model 'exact': needs linear, nonlinear or rider-lean" "$D" --speed 5 --model exact
bad hold-linear "--hold-speed needs --model nonlinear" "$D" --speed 5 --hold-speed
bad nl-roll "--x0 95,0,0,0: the nonlinear model cannot start there: roll 95 deg" "$D" --speed 5 --model nonlinear --x0 95,0,0,0
bad nl-steer "$D: --x0 80,90,0,0: the nonlinear model cannot start there: roll 80 deg, steer 90 deg: no contact, the front wheel cannot touch the ground" "$D" --speed 5 --model nonlinear --x0 80,90,0,0
bad nl-x0-nan "--x0" "$D" --speed 5 --model nonlinear --x0 nan,0,0,0
# Each value of magnitude below 1e6 rad, rad/s (57295780 deg, deg/s), where
# a run ends as blown up: the rule of every model and of the page's x0
# (bike_sim_check_x0), found before the run and naming --x0.
bad x0-blowup "--x0 6e+07,0,0,0: its roll must be finite and of magnitude below 1e+06 rad (57295780 deg), the bound at which a run ends as blown up" "$D" --speed 5 --x0 6e7
bad x0-blowup-rate "--x0 0,0,0,-6e+07: its steer rate must be finite and of magnitude below 1e+06 rad/s (57295780 deg/s)" "$D" --speed 5 --x0 0,0,0,-6e7
bad x0-blowup-lean "--x0 6e+07,0,0,0: its roll" "$D" --speed 5 --x0 6e7 --model nonlinear
expect_exit x0-below-blowup 0 "$BIKE" sim "$D" --speed 5 --x0 0,0,5.7e7 --duration 0.1 --json
"$BIKE" sim --help | tr -s " \n" "  " | grep -qF "a start (--x0, and the page's x0) is below it: each value of magnitude below 57295780 [deg, deg/s]" && ok x0-help-bound || not_ok x0-help-bound "--help does not say the bound"
bad missing-file "nope.json" "$TMP/nope.json" --speed 5
printf '{"w": 1.02}' > "$TMP/broken.json"
bad broken-design "broken.json" "$TMP/broken.json" --speed 5

expect_exit speed-negative 2 "$BIKE" sim "$D" --speed -1
expect_err speed-negative-msg "--speed"

finish
