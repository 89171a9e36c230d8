#!/bin/sh
# CLI test of the figures' geometry: every kind of figure bikedesign
# writes, drawn on small inputs with BIKE_PLOT_RECORD set, and the record
# (report_plot.c: every data line piece, marker, data fill and legend box
# in page pixels) read by figure_check.py: no legend box covers a line, a
# marker, a data fill or another legend, and none leaves the page.  The
# kinds, by the writer that draws them: eig's figure over a grid (and
# with --ylim, --combined), at speeds asked for, with the uncertainty and for a closed loop
# (report_eig.c), the overlay of several designs (report_overlay.c), the
# side view (report_geom.c), the time response (report_sim.c; linear,
# nonlinear and with a leaning rider), the root
# locus and the closed loop against gain (report_rlocus.c), the nonlinear
# runs and their paths (report_nonlinear.c), the ranked ranges
# (report_ranges.c), the elasticities (report_sens.c), the HQM figures
# (report_handling.c), the balance-assist bicycle against its
# measurements (report_assist.c), a sweep, a map, a front and its designs,
# an atlas's two figures (report_study.c).  Then the checker itself: a
# record with a legend on a line, on a marker and off the page fails, a
# clean one passes.
. "$(dirname "$0")/lib.sh"
D=$(cd "$(dirname "$0")/../../designs" && pwd)
T=$(cd "$(dirname "$0")/.." && pwd)
CHECK=$(cd "$(dirname "$0")" && pwd)/figure_check.py
BIKE_PLOT_RECORD=$TMP/record
export BIKE_PLOT_RECORD

run() {
    name=$1
    shift
    expect_exit "$name" 0 "$BIKE" "$@" --formats png
}

run "eig over a grid" eig "$D/benchmark.json" --points 401 --out "$TMP/eig"
run "eig, an axis asked for, combined" eig "$D/benchmark.json" --points 401 \
    --ylim -10,2 --combined --out "$TMP/eig_ylim"
run "eig at speeds" eig "$D/benchmark.json" --speeds 1,3,5,7 \
    --out "$TMP/eig_points"
run "eig with the uncertainty" eig "$D/measured/browser.json" \
    --points 401 --samples 100 --out "$TMP/eig_uncert"
run "eig of a closed loop" eig "$D/measured/balanceassistv1.json" \
    --control roll-rate:0=0/1.5=-12.48/4.7=0 --points 401 \
    --out "$TMP/eig_control"
run "sim, linear" sim "$D/benchmark.json" --speed 3 --out "$TMP/sim"
run "sim, nonlinear" sim "$D/benchmark.json" --speed 4.6 \
    --model nonlinear --x0 0,0,28,0 --duration 2 --out "$TMP/sim_nl"
run "sim, leaning rider" sim "$D/measured/browser.json" --speed 5 \
    --model rider-lean --out "$TMP/sim_lean"
run "gains" gains "$D/benchmark.json" --speed 2 --feedback roll-rate \
    --out "$TMP/gains"
run "handling" handling "$D/benchmark.json" --speed 3,6 --out "$TMP/hqm"
run "experiments" experiments --out "$TMP/experiments"
run "sensitivity" sensitivity "$D/benchmark.json" --out "$TMP/sens"
run "compare, ranked" compare "$D/benchmark.json" "$D/tms.json" \
    "$D/measured/browser.json" --points 401 --rank lowest \
    --out "$TMP/compare"
cat > "$TMP/tiny.json" << EOF
{"name": "tiny", "base": "$D/benchmark.json", "threads": 2,
 "sweeps": [{"name": "trail", "variable": "c", "range": [0.0, 0.2],
             "points": 21}],
 "maps": [{"x": {"variable": "c", "range": [-0.02, 0.2], "points": 12},
           "y": {"variable": "lambda", "range": [0.0, 0.6], "points": 9}}],
 "fronts": [{"name": "cruise", "search": "$T/data/study_search.json",
             "goal": "cruise_speed", "range": [4.5, 6.5], "points": 3}],
 "atlases": [{"name": "box", "search": "$T/data/atlas_box.json",
              "designs": 20000, "vmax": 12, "bins": 24, "var_bins": 4}]}
EOF
run "study" study "$TMP/tiny.json" --out "$TMP/study" --quiet
run "search" search "$T/golden/inputs/search_small.json" --out "$TMP/search" \
    --quiet

python3 "$CHECK" "$BIKE_PLOT_RECORD" eigenvalues eigenvalues_combined \
    eigenvalues_overlay \
    geometry simulation rootlocus gains_rollrate_2ms_gains \
    nl_inside nl_inside_path hqm hqm_speed sensitivity stable_ranges \
    sweep_trail map_c_lambda front_cruise front_cruise_designs \
    atlas_box atlas_box_variables > "$TMP/check" 2>&1
rc=$?
cat "$TMP/check"
[ "$rc" -eq 0 ] && ok "every figure's legends cover nothing" ||
    not_ok "every figure's legends cover nothing" \
        "$(grep -c '^not ok' "$TMP/check") figure(s) fail"

# The search's geometry and a front's designs are one overlaid panel each
# that fits a paper column (stacked, they were 1200 x 2320 and 1200 x
# 4880 px).
for f in search/geometry.png study/front_cruise_designs.png; do
    dims=$(python3 -c "import struct, sys; d = open(sys.argv[1], 'rb').read(24); print(*struct.unpack('>II', d[16:24]))" "$TMP/$f" 2>&1)
    w=${dims% *}
    h=${dims#* }
    if [ "$w" = 1200 ] && [ "$h" -le 1400 ] 2>/dev/null; then ok "$f fits a column ($w x $h)"
    else not_ok "$f fits a column" "$dims"; fi
done

# The checker fails on a legend over a line, over a marker, over another
# legend and off the page, and passes a clean figure.
bad() {
    printf 'figure bad.png 100 100\n%s\nend\n' "$2" > "$TMP/bad"
    if python3 "$CHECK" "$TMP/bad" > "$TMP/bad.out" 2>&1; then
        not_ok "checker refuses $1" "$(cat "$TMP/bad.out")"
    else ok "checker refuses $1"; fi
}
bad "a legend on a line" "seg 0 50 100 50
legend 40 40 60 60"
bad "a legend on a marker" "mark 45 45 48 48
legend 40 40 60 60"
bad "two legends on each other" "legend 10 10 30 30
legend 20 20 40 40"
bad "a legend off the page" "legend 90 10 120 30"
bad "an incomplete record" "figure x.png 10 10 incomplete"
printf 'figure good.png 100 100\nseg 0 50 100 50\nmark 5 5 8 8\nlegend 40 10 60 30\nlegend 70 10 90 30\nend\n' \
    > "$TMP/good"
if python3 "$CHECK" "$TMP/good" > "$TMP/good.out" 2>&1; then
    ok "checker passes a clean figure"
else not_ok "checker passes a clean figure" "$(cat "$TMP/good.out")"; fi
finish
