#!/bin/sh
# CLI tests of `bikedesign sim --model rider-lean`: the leaning rider of
# Moore 2012 (the model eig --model rider-lean takes) simulated as its
# linear model of order 6.  Measured Gyro with its rider Child (described
# apart): self-stable with the default joint (k9 = 128 N m/rad, c9 = 50
# N m s/rad) on [3.463663, 5.919223] m/s (eig --model rider-lean, see
# tests/cli/test_rider_reports.sh).  Inside the set the roll decays,
# outside it grows, at the rate of the slowest eigenvalue of eig; with a
# very stiff joint the roll and steer are the rigid rider's (the design
# imported ridden, sim --model linear); a design without a described
# rider is refused as eig refuses it.  gains --model rider-lean: the
# exact stabilizing gains of the same model, checked by sim.
. "$(dirname "$0")/lib.sh"
D=$(cd "$(dirname "$0")/../../designs" && pwd)
G=$D/measured/gyro.json
BP=$(cd "$(dirname "$0")/../data/bp/bicycles" && pwd)
RD=$(cd "$(dirname "$0")/../data/riders" && pwd)

# eig's eigenvalues at the speeds of the runs: inside (4.5) and outside
# the stable set (3, below the weave speed; 6.5, above the capsize speed).
expect_exit eig_lean 0 "$BIKE" eig "$G" --model rider-lean \
    --speeds 3,4.5,6.5 --json
cp "$TMP/out" "$TMP/eig.json"
for v in 3 4.5 6.5; do
    expect_exit "sim_lean_$v" 0 "$BIKE" sim "$G" --speed "$v" \
        --model rider-lean --json --out "$TMP/s$v"
    cp "$TMP/out" "$TMP/sim$v.json"
done
python3 - "$TMP" <<'END' && ok lean_sim_matches_eig || not_ok lean_sim_matches_eig "see above"
import csv, json, math, sys
T = sys.argv[1]
e = json.load(open(T + "/eig.json"))
for i, v in enumerate(e["speeds"]):
    s = json.load(open("%s/sim%g.json" % (T, v)))
    maxre = max(row[i] for row in e["real"])     # e["real"][mode][speed]
    assert s["model"] == "rider-lean", s["model"]
    assert len(s["eigenvalues"]) == 6, s["eigenvalues"]
    assert abs(s["max_real_part"] - maxre) < 1e-9, (v, s["max_real_part"], maxre)
    inside = 3.463663 < v < 5.919223
    assert (maxre < 0) == inside, (v, maxre)
    # the lean starts at 0, the bicycle at the default x0
    assert s["x0"][0] == 5 * math.pi / 180 and "final_lean" in s, s
    roll0, roll = abs(s["x0"][0]), abs(s["final_state"][0])
    assert (roll < roll0) if inside else (roll > roll0), (v, roll0, roll)
    assert s["decays"] == inside and s["stable"] == inside, (v, s["decays"])
    rows = list(csv.DictReader(open("%s/s%g/simulation.csv" % (T, v))))
    assert list(rows[0])[-2:] == ["lean", "lean_rate"], list(rows[0])
    assert float(rows[0]["lean"]) == 0.0 and float(rows[0]["lean_rate"]) == 0.0
    assert abs(float(rows[-1]["lean"]) - s["final_lean"]) < 1e-15
    if v == 6.5:
        # A real capsize root: |roll| grows as e^(max Re t) once the
        # faster roots (Re <= -2.17 1/s) have died out.
        r4 = float(rows[400]["phi"]); r5 = float(rows[500]["phi"])
        rate = math.log(abs(r5 / r4)) / 1.0
        assert abs(rate - maxre) < 0.05 * abs(maxre), (rate, maxre)
END

# The time response's figure draws the rider's lean as a sixth panel (the
# figure 1.2 times taller, as the nonlinear model's with its speed; it
# was the bicycle's five alone).
python3 - "$TMP/s4.5/simulation.png" "$TMP/s3/simulation.png" <<'END' && ok lean_figure_panel || not_ok lean_figure_panel "see above"
import struct, sys
for f in sys.argv[1:]:
    w, h = struct.unpack(">II", open(f, "rb").read(24)[16:24])
    assert (w, h) == (1200, 960), (f, w, h)
END

# A very stiff joint: the rigid rider.  Gyro imported with Child ridden
# (the rider in its 26 parameters), simulated by the benchmark model,
# against the leaning rider of the design with the rider apart.
R=$RD/Child/RawData
expect_exit import_ridden 0 "$BIKE" import "$BP/Gyro/RawData/GyroMeasured.txt" \
    --rider "$R/ChildYeadonMeas.txt" --rider-config "$R/ChildGyroYeadonCFG.txt" \
    -o "$TMP/ridden.json"
# Open loop at 4.5 m/s (inside the set), and at 3 m/s (outside it) with
# the roll-rate feedback T_delta = -K phi_dot, K = -3 N m s/rad (steering
# into the fall) that makes the closed loop stable (max Re -0.19 1/s).
for c in none:4.5 roll-rate:-3:3; do
    law=${c%:*}
    v=${c##*:}
    expect_exit "rigid_$c" 0 "$BIKE" sim "$TMP/ridden.json" --speed "$v" \
        --control "$law" --out "$TMP/rigid_$c"
    expect_exit "stiff_$c" 0 "$BIKE" sim "$G" --speed "$v" --model rider-lean \
        --k9 1e7 --c9 1e4 --control "$law" --out "$TMP/stiff_$c"
    python3 - "$TMP/rigid_$c/simulation.csv" "$TMP/stiff_$c/simulation.csv" <<'END' \
        && ok "stiff_is_rigid_$c" || not_ok "stiff_is_rigid_$c" "see above"
import csv, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) == 501, (len(a), len(b))
# measured: 8e-8 rad and 3e-6 rad/s open loop at 4.5 m/s (the joint's
# O(1/k9))
for col, tol in (("phi", 1e-5), ("delta", 1e-5), ("phi_dot", 1e-4),
                 ("delta_dot", 1e-4), ("T_delta", 1e-3)):
    d = max(abs(float(x[col]) - float(y[col])) for x, y in zip(a, b))
    assert d < tol, (col, d)
assert max(abs(float(y["lean"])) for y in b) < 1e-5
# the run is not trivial: the rigid response moves
assert max(abs(float(x["phi"])) for x in a) > 0.05
END
done

# gains --model rider-lean: the exact stabilizing gains of the leaning
# rider (roll-rate feedback T_delta = -k phi_dot).  A gain inside the set
# makes sim --model rider-lean's closed loop stable, one outside it
# unstable (the ends +-0.05 N m s/rad); a stiff joint gives back the rigid
# rider's finite interval of roll-angle feedback at 3 m/s (the ridden
# import's gains, [0.564877, 0.577509] N m/rad; the order-6 model adds an
# interval below -3e6 N m/rad, where the joint's own dynamics count).
for v in 3 4.5; do
    expect_exit "gains_lean_$v" 0 "$BIKE" gains "$G" --speed "$v" \
        --feedback roll-rate --model rider-lean --json
    cp "$TMP/out" "$TMP/gains$v.json"
    ends=$(python3 -c "import json
j = json.load(open('$TMP/gains$v.json'))
assert j['model']['name'] == 'rider-lean' and j['model']['k9'] == 128, j['model']
(lo, hi), = j['stabilizing_gains']
assert lo is None and hi is not None, j['stabilizing_gains']
print(hi - 0.05, hi + 0.05)")
    [ -n "$ends" ] && ok "gains_lean_set_$v" || not_ok "gains_lean_set_$v" "not (-inf, k]"
    set -- ${ends:-0 0}
    for k in "$1" "$2"; do
        expect_exit "gains_sim_${v}_$k" 0 "$BIKE" sim "$G" --speed "$v" \
            --model rider-lean --control "roll-rate:$k" --json
        python3 -c "import json
j = json.load(open('$TMP/out'))
assert (j['max_real_part'] < 0) == ($k < $2 - 0.05), j['max_real_part']" &&
            ok "gains_sim_agrees_${v}_$k" || not_ok "gains_sim_agrees_${v}_$k" "see above"
    done
done
expect_exit gains_stiff 0 "$BIKE" gains "$G" --speed 3 --feedback roll-angle \
    --model rider-lean --k9 1e7 --c9 1e4 --json
cp "$TMP/out" "$TMP/gstiff.json"
expect_exit gains_rigid 0 "$BIKE" gains "$TMP/ridden.json" --speed 3 \
    --feedback roll-angle --json
python3 - "$TMP/gstiff.json" "$TMP/out" <<'END' && ok gains_stiff_is_rigid || not_ok gains_stiff_is_rigid "see above"
import json, sys
s = json.load(open(sys.argv[1]))["stabilizing_gains"]
r = json.load(open(sys.argv[2]))["stabilizing_gains"]
finite = [iv for iv in s if iv[0] is not None and abs(iv[0]) < 1e3]
assert len(r) == 1 and len(finite) == 1, (s, r)
assert abs(r[0][0] - 0.564877) < 1e-5 and abs(r[0][1] - 0.577509) < 1e-5, r
assert all(abs(a - b) < 1e-5 for a, b in zip(finite[0], r[0])), (finite, r)
END
expect_exit gains_lean_lumped 2 "$BIKE" gains "$D/benchmark.json" --speed 5 \
    --feedback roll-rate --model rider-lean
expect_err gains_lean_lumped_msg 'the leaning-rider model needs the design'"'"'s rider described'
expect_exit gains_lean_out 2 "$BIKE" gains "$G" --speed 5 --feedback roll-rate \
    --model rider-lean --out "$TMP/gout"
[ ! -e "$TMP/gout" ] && ok gains_lean_out_nothing || not_ok gains_lean_out_nothing "$(ls "$TMP/gout")"
expect_exit gains_k9_alone 2 "$BIKE" gains "$G" --speed 5 --feedback roll-rate --c9 3

# The refusals: a design whose rider is lumped into B (eig's message,
# exit 2, nothing written); --k9 without the model; the nonlinear speed
# hold with the linear leaning rider.
expect_exit lean_lumped 2 "$BIKE" sim "$D/benchmark.json" --speed 5 \
    --model rider-lean --out "$TMP/lumped"
expect_err lean_lumped_msg 'the leaning-rider model needs the design'"'"'s rider described'
[ ! -e "$TMP/lumped" ] && ok lean_lumped_nothing || not_ok lean_lumped_nothing "$(ls "$TMP/lumped")"
expect_exit lean_k9_alone 2 "$BIKE" sim "$G" --speed 5 --k9 3
expect_err lean_k9_alone_msg '--k9 is the lean joint'"'"'s: it needs --model rider-lean'
expect_exit lean_hold 2 "$BIKE" sim "$G" --speed 5 --model rider-lean --hold-speed
expect_exit lean_bad_model 2 "$BIKE" sim "$G" --speed 5 --model lean
expect_exit lean_help 0 "$BIKE" sim --help
grep -qF -- "--model linear|nonlinear|rider-lean" "$TMP/out" &&
    ok lean_help_lists || not_ok lean_help_lists "$(head -c 300 "$TMP/out")"
finish
