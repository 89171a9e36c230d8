#!/bin/sh
# test_robust_out.sh: designs at the edge of the valid space (near-singular
# M, tiny and huge inertias, speeds up to 100 m/s) give exit 0 or a clear
# exit-2 message, and never "nan" or "inf" in an output file or in --json.
. "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
python3 - "$root/designs/benchmark.json" "$TMP" <<'PY'
import json, sys
base = json.load(open(sys.argv[1]))
def save(name, **ch):
    d = dict(base); d.update(ch); d["name"] = name
    json.dump(d, open("%s/%s.json" % (sys.argv[2], name), "w"))
f = 1e-12
save("light_front", mH=4*f, IHxx=0.05892*f, IHyy=0.06*f, IHzz=0.00708*f,
     IHxz=-0.00756*f, mF=3*f, IFxx=0.1405*f, IFyy=0.28*f)
save("light_front_no_trail", c=0.0, mH=4e-9, IHxx=0.05892e-9,
     IHyy=0.06e-9, IHzz=0.00708e-9, IHxz=-0.00756e-9, mF=3e-9,
     IFxx=0.1405e-9, IFyy=0.28e-9)
ins = [k for k in base if k.startswith("I")]
save("tiny_inertia", **{k: base[k] * 1e-9 for k in ins})
save("huge_inertia", **{k: base[k] * 1e9 for k in ins})
PY
for d in light_front light_front_no_trail tiny_inertia huge_inertia; do
    rm -rf "$TMP/res"
    "$BIKE" eig "$TMP/$d.json" --to 100 --points 2001 --out "$TMP/res" --json \
        > "$TMP/out" 2> "$TMP/err"; rc=$?
    # tiny_inertia and huge_inertia are realizable (the benchmark's
    # inertias scaled uniformly), and light_front keeps the benchmark's
    # trail, through which the rear frame keeps M's steer row positive
    # (tests/test_robust.c): they must be accepted.  Only the light front
    # without trail may be refused, with a message naming the file.
    case $d in
        light_front_no_trail) refusable=1 ;;
        *) refusable=0 ;;
    esac
    if [ "$refusable" -eq 1 ] && [ "$rc" -eq 2 ] &&
        grep -qF "$TMP/$d.json: " "$TMP/err"; then
        ok "$d: refused: $(head -c 120 "$TMP/err")"
        continue
    fi
    if [ "$rc" -ne 0 ]; then
        not_ok "$d" "exit $rc: $(head -c 300 "$TMP/err")"; continue
    fi
    # Something was computed: stdout is the JSON of eig and the table has
    # its 2001 speeds (an empty or missing output would have no nan).
    if ! python3 -c "import json, sys; d = json.load(open(sys.argv[1])); assert isinstance(d['stable_intervals'], list)" \
        "$TMP/out" 2> /dev/null; then
        not_ok "$d" "stdout is not eig's JSON: $(head -c 200 "$TMP/out")"; continue
    fi
    rows=$(grep -c '^[0-9]' "$TMP/res/eigenvalues.csv" 2> /dev/null)
    if [ "$rows" != 2001 ]; then
        not_ok "$d" "eigenvalues.csv: ${rows:-no} data rows, want 2001"; continue
    fi
    grep -qiE '(^|[^a-z])(nan|inf)' "$TMP/out" "$TMP/res/eigenvalues.csv"
    case $? in
        0) not_ok "$d" "nan/inf in the output" ;;
        1) ok "$d: finite output to 100 m/s" ;;
        *) not_ok "$d" "grep could not read the output" ;;
    esac
done
finish
