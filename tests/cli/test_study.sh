#!/bin/sh
# CLI tests of `bikedesign study`: a tiny study (a trail sweep through the
# benchmark's own trail, a trail x tilt map, a front of three small
# searches) run with 1 and 3 threads, and under `mpirun -np 2` and
# `-np 3` (oversubscribed, as root where needed), whose result folders
# must be byte for byte the same; the benchmark's speeds at its own trail
# (Meijaard et al. 2007, Table 2a: 4.29238253634111 and 6.02426201538837
# m/s); --json against summary.json; the front's design files loaded by
# `eig`; that plain bikedesign links no MPI and refuses an MPI launch it
# cannot hand on; bad input under mpirun reported once.
. "$(dirname "$0")/lib.sh"
D=$(cd "$(dirname "$0")/../../designs" && pwd)
T=$(cd "$(dirname "$0")/.." && pwd)
MPIBIN=$(dirname "$BIKE")/bikedesign-mpi
OMPI_ALLOW_RUN_AS_ROOT=1
OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_ALLOW_RUN_AS_ROOT OMPI_ALLOW_RUN_AS_ROOT_CONFIRM

same() {
    if [ "$2" = "$3" ]; then ok "$1"; else not_ok "$1" "got '$2', want '$3'"; fi
}

# same_dir NAME A B: the two result folders hold the same files, byte for
# byte.
same_dir() {
    if diff -r "$2" "$3" > "$TMP/diff" 2>&1; then ok "$1"; else
        not_ok "$1" "$(head -c 400 "$TMP/diff")"; fi
}

cat > "$TMP/tiny.json" << EOF
{"name": "tiny", "base": "$D/benchmark.json", "threads": 2,
 "sweeps": [{"name": "trail", "variable": "c", "range": [0.0, 0.2],
             "points": 21}],
 "maps": [{"x": {"variable": "c", "range": [-0.02, 0.2], "points": 12},
           "y": {"variable": "lambda", "range": [0.0, 0.6], "points": 9}}],
 "fronts": [{"name": "cruise", "search": "$T/data/study_search.json",
             "goal": "cruise_speed", "range": [4.5, 6.5], "points": 3}]}
EOF

expect_exit "--help exit 0" 0 "$BIKE" study --help
if grep -q "^Usage: bikedesign study" "$TMP/out"; then ok "--help on stdout"; else
    not_ok "--help on stdout" "$(head -c 200 "$TMP/out")"; fi
expect_exit "no config exit 2" 2 "$BIKE" study

# --- one process ----------------------------------------------------------------
expect_exit "tiny study, 1 thread, --json" 0 "$BIKE" study "$TMP/tiny.json" \
    --out "$TMP/t1" --threads 1 --json
cp "$TMP/out" "$TMP/t1.json"
expect_err "human text on stderr with --json" "front cruise: 3 points"
for f in sweep_trail.csv sweep_trail.png sweep_trail.svg map_c_lambda.csv \
    map_c_lambda.png front_cruise.csv front_cruise.png \
    front_cruise_designs.png fronts/cruise_00.json fronts/cruise_02.json \
    report.md summary.json; do
    if [ -s "$TMP/t1/$f" ]; then ok "wrote $f"; else not_ok "wrote $f" "missing"; fi
done
check=$(python3 - "$TMP/t1.json" "$TMP/t1/summary.json" "$TMP/t1" << 'EOF'
import csv, json, sys
d = json.load(open(sys.argv[1])); s = json.load(open(sys.argv[2]))
bad = []
if d.pop("out", None) != sys.argv[3]: bad.append("out")
if d != s: bad.append("--json differs from summary.json")
w = s["sweeps"][0]
if len(w["results"]) != 21: bad.append("sweep points")
p = w["results"][8]          # c = 0.08 m, the benchmark's own trail
if abs(p["value"] - 0.08) > 1e-15: bad.append("grid value")
if abs(p["weave_speed"] - 4.29238253634111) > 1e-12: bad.append("weave")
if abs(p["capsize_speed"] - 6.02426201538837) > 1e-12: bad.append("capsize")
rows = list(csv.DictReader(open(sys.argv[3] + "/sweep_trail.csv")))
if len(rows) != 21 or abs(float(rows[8]["weave_speed"]) - p["weave_speed"]) > 0:
    bad.append("sweep csv")
m = s["maps"][0]
if m["stable_points"] + m["none_points"] + m["unrealizable_points"] != 108:
    bad.append("map counts")
if m["none_points"] == 0 or m["stable_points"] == 0: bad.append("map mixed")
rows = list(csv.DictReader(open(sys.argv[3] + "/map_c_lambda.csv")))
if len(rows) != 108: bad.append("map csv rows")
f = s["fronts"][0]
if [r["level"] for r in f["results"]] != [4.5, 5.5, 6.5]: bad.append("levels")
if not all(r["feasible"] for r in f["results"]): bad.append("feasible")
print(" ".join(bad) if bad else "ok")
EOF
)
same "summary.json, --json, CSV and the benchmark's speeds" "$check" ok

# A front design is a design file every command loads: eig finds the
# speed the study reported.
expect_exit "eig loads fronts/cruise_01.json" 0 "$BIKE" eig \
    "$TMP/t1/fronts/cruise_01.json" --json
check=$(python3 - "$TMP/out" "$TMP/t1/summary.json" << 'EOF'
import json, sys
e = json.load(open(sys.argv[1])); s = json.load(open(sys.argv[2]))
want = s["fronts"][0]["results"][1]["lowest_stable_speed"]
print("ok" if abs(e["lowest_stable_speed"] - want) <= 1e-12 * want else
      "eig %r, study %r" % (e["lowest_stable_speed"], want))
EOF
)
same "the front design's lowest stable speed" "$check" ok

# The front's table lists the winners' variables (w, c, mR of
# study_search.json, each row the CSV's); a front that holds the margin
# sigma labels its columns: the margin set's lowest end, then the plain
# set, which starts lower.
check=$(python3 - "$TMP/t1/report.md" "$TMP/t1/front_cruise.csv" << 'EOF'
import csv, sys
md = open(sys.argv[1]).read().splitlines()
rows = list(csv.DictReader(open(sys.argv[2])))
head = [l for l in md if l.startswith("| point | w [m] | c [m] | mR [kg] |")]
if len(head) != 1: print("no variables table"); sys.exit()
i = md.index(head[0]) + 2
for r in rows:
    cells = [c.strip() for c in md[i].strip("|").split("|")]
    i += 1
    if cells[0] != r["point"]: print("row", cells); sys.exit()
    for k, name in enumerate(("w", "c", "mR")):
        if abs(float(cells[k + 1]) - float(r[name])) > 1e-3 * abs(float(r[name])) + 1e-12:
            print("value", name, cells, r[name]); sys.exit()
print("ok")
EOF
)
same "the front's table lists the variables" "$check" ok
cat > "$TMP/margin.json" << EOF
{"name": "margin", "base": "$D/benchmark.json", "threads": 2,
 "fronts": [{"name": "margin", "search": "$T/data/study_search.json",
             "goal": "sigma", "range": [0.1, 0.35], "points": 2}]}
EOF
expect_exit "a margin front" 0 "$BIKE" study "$TMP/margin.json" \
    --out "$TMP/tm" --quiet
check=$(python3 - "$TMP/tm/report.md" << 'EOF'
import sys
md = open(sys.argv[1]).read().splitlines()
h = [l for l in md if l.startswith("| point | level of sigma")]
if len(h) != 1: print("no table"); sys.exit()
cols = [c.strip() for c in h[0].strip("|").split("|")]
if cols[3] != "lowest speed with the margin [m/s]" or \
        cols[4] != "self-stable speeds, no margin [m/s]":
    print(cols); sys.exit()
i = md.index(h[0]) + 2
for k in range(2):
    c = [x.strip() for x in md[i + k].strip("|").split("|")]
    low, plain = float(c[3]), float(c[4].strip("[").split(",")[0])
    if not low > plain: print("margin end", low, "not above plain", plain); sys.exit()
if not any("Lowest speed with the margin: the lowest end of the winner's margin set" in l for l in md):
    print("no sentence"); sys.exit()
print("ok")
EOF
)
same "a margin front's columns say which set" "$check" ok
# (the report names its config and base design by path: the checkout's
# and the scratch folder's names are taken out first)
sed -e "s|$D||g" -e "s|$T||g" -e "s|$TMP||g" "$TMP/t1/report.md" \
    > "$TMP/t1_report_nopaths.md"
expect_absent "a plain front says nothing of a margin" \
    "$TMP/t1_report_nopaths.md" "margin"

expect_exit "tiny study, 3 threads" 0 "$BIKE" study "$TMP/tiny.json" \
    --out "$TMP/t3" --threads 3 --quiet
same_dir "1 and 3 threads write the same bytes" "$TMP/t1" "$TMP/t3"

# The fronts/ subfolder belongs to the result folder (its marker lists
# "dir: fronts"): a second run replaces the folder whole, and a file of the
# user's inside fronts/ makes the folder not bikedesign's.
grep -qx "dir: fronts" "$TMP/t3/.bikedesign" && ok "marker lists dir: fronts" ||
    not_ok "marker lists dir: fronts" "$(head -c 300 "$TMP/t3/.bikedesign")"
expect_exit "study again into its own folder: replaced" 0 "$BIKE" study \
    "$TMP/tiny.json" --out "$TMP/t3" --threads 3 --quiet
same_dir "... with the same bytes" "$TMP/t1" "$TMP/t3"
echo "mine" > "$TMP/t3/fronts/notes.txt"
expect_exit "a user's file in fronts/: refused" 2 "$BIKE" study \
    "$TMP/tiny.json" --out "$TMP/t3" --threads 3 --quiet
expect_err "... naming the folder" "t3"
[ "$(cat "$TMP/t3/fronts/notes.txt" 2>/dev/null)" = "mine" ] &&
    ok "... and the user's file is kept" ||
    not_ok "... and the user's file is kept" "notes.txt changed or gone"
rm -f "$TMP/t3/fronts/notes.txt"

# --- MPI ------------------------------------------------------------------------
if command -v ldd > /dev/null 2>&1; then
    same "plain bikedesign links no MPI" \
        "$(ldd "$BIKE" | grep -c 'libmpi')" 0
fi
mkdir -p "$TMP/solo"
cp "$BIKE" "$TMP/solo/bikedesign"
OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=0 expect_exit \
    "an MPI launch without bikedesign-mpi: exit 2" 2 \
    "$TMP/solo/bikedesign" study "$TMP/tiny.json" --out "$TMP/solo/out"
expect_err "... and says why" "built without MPI"
[ ! -e "$TMP/solo/out" ] && ok "... and writes nothing" ||
    not_ok "... and writes nothing" "$TMP/solo/out exists"

if [ -x "$MPIBIN" ] && command -v mpirun > /dev/null 2>&1; then
    expect_exit "bikedesign-mpi without mpirun" 0 "$MPIBIN" study \
        "$TMP/tiny.json" --out "$TMP/m0" --threads 2 --quiet
    same_dir "bikedesign-mpi alone writes the same bytes" "$TMP/t1" "$TMP/m0"
    expect_exit "mpirun -np 2" 0 mpirun --oversubscribe -np 2 "$BIKE" study \
        "$TMP/tiny.json" --out "$TMP/m2" --threads 1 --quiet
    same "... on 2 ranks" "$(grep -c 'jobs on 2 ranks' "$TMP/out")" 1
    same_dir "mpirun -np 2 writes the same bytes" "$TMP/t1" "$TMP/m2"
    expect_exit "mpirun -np 3, 2 threads each" 0 mpirun --oversubscribe \
        -np 3 "$BIKE" study "$TMP/tiny.json" --out "$TMP/m3" --threads 2
    same_dir "mpirun -np 3 writes the same bytes" "$TMP/t1" "$TMP/m3"
    same "... one rank prints" "$(grep -c '^study: tiny' "$TMP/out")" 1
    printf '{"sweeps": []}' > "$TMP/bad.json"
    expect_exit "mpirun -np 2, bad config: exit 2" 2 mpirun --oversubscribe \
        -np 2 "$BIKE" study "$TMP/bad.json" --out "$TMP/mbad"
    same "... said once" "$(grep -c 'bikedesign: study:' "$TMP/err")" 1
    [ ! -e "$TMP/mbad" ] && ok "... nothing written" ||
        not_ok "... nothing written" "$TMP/mbad exists"
else
    echo "summary: study: the MPI runs skipped (no $MPIBIN or no mpirun:" \
        "build with libopenmpi-dev)"
fi
finish
