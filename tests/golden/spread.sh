#!/bin/sh
# tests/golden/spread.sh [BIKEDESIGN]: measures how far the golden outputs
# move under last-bit changes, the evidence behind tolerances.txt (not
# part of make test; takes about a minute).  Three kinds of runs, each
# compared with the golden files by compare.py --stats:
#   1. OpenBLAS kernels of other CPUs (OPENBLAS_CORETYPE: the eigenvalues
#      of dgeev differ in their last bits from one kernel to the next);
#   2. glibc's libm without its FMA and AVX2 variants (GLIBC_TUNABLES), as
#      on an older CPU, alone and with OpenBLAS's oldest kernel;
#   3. every parameter of the input designs moved by one ulp up or down
#      (nextafter; three fixed draws): a harder test than 1 and 2, since
#      it changes the inputs themselves.
# Prints, for each value path, the largest absolute and relative
# difference seen and the rule that applies, sorted by the share of the
# tolerance used; the last lines say whether any run failed the test.
set -u
GOLDEN_ROOT=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$GOLDEN_ROOT/bikedesign}
BIKE=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
S=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$S"' EXIT; echo "scratch: $S"
tab=$(printf '\t')
here=$GOLDEN_ROOT/tests/golden

# runall ROOT TAG [ENV=VALUE]: every case from ROOT, compared with the
# golden files of the tree; the stats go to $S/TAG.stats.
runall() {
    root=$1; tag=$2; shift 2
    w=$S/w_$tag
    mkdir -p "$w"
    : > "$S/triples"
    (GOLDEN_ROOT=$root; . "$here/lib.sh"; golden_cases) > "$S/cases"
    while IFS="$tab" read -r name code files args; do
        case $tag in ulp*) case $name in import_bp|export_bp|reimport_bp)
            continue ;; esac ;; esac   # these echo their input exactly
        rc=$(export GOLDEN_ROOT="$root" BIKE="$BIKE" "$@";
             . "$here/lib.sh"; golden_run "$w" "$name" "$args")
        [ "$rc" = "$code" ] || echo "$tag: $name: exit $rc, want $code"
        for f in $files; do
            printf '%s\n%s\n%s\n' "$name/$(basename "$f")" \
                "$here/$name/$(basename "$f")" "$w/$name/$f" >> "$S/triples"
        done
    done < "$S/cases"
    # shellcheck disable=SC2046
    python3 "$here/compare.py" check --stats --subst "$w=@W@" \
        $(cat "$S/triples") > "$S/$tag.stats" 2>&1
    echo "$tag: $(grep -c '^not ok' "$S/$tag.stats") files outside the tolerance"
}

for core in Prescott Nehalem Sandybridge Haswell Zen SkylakeX Cooperlake; do
    runall "$GOLDEN_ROOT" "blas_$core" OPENBLAS_CORETYPE=$core
done

NOFMA=glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX512F,-AVX
runall "$GOLDEN_ROOT" libm_nofma GLIBC_TUNABLES=$NOFMA
runall "$GOLDEN_ROOT" oldcpu GLIBC_TUNABLES=$NOFMA OPENBLAS_CORETYPE=Prescott

# Copies of the inputs with every parameter one ulp off.
for seed in 1 2 3; do
    r=$S/root_$seed
    mkdir -p "$r/tests/cli" "$r/tests/golden"
    cp -r "$GOLDEN_ROOT/designs" "$r/"
    cp -r "$GOLDEN_ROOT/tests/cli/data" "$r/tests/cli/"
    cp -r "$here/inputs" "$here/cases.txt" "$r/tests/golden/"
    python3 - "$seed" "$r/designs/benchmark.json" "$r/designs/tms.json" \
        "$r/tests/golden/inputs/longtrail.json" << 'PY'
import json, math, random, sys
rnd = random.Random(int(sys.argv[1]))
for path in sys.argv[2:]:
    d = json.load(open(path))
    for k, v in d.items():
        if isinstance(v, (int, float)) and v != 0:
            d[k] = math.nextafter(float(v), rnd.choice((-1, 1)) * math.inf)
    json.dump(d, open(path, "w"), indent=2)
PY
    runall "$r" "ulp_$seed"
done

PYTHONDONTWRITEBYTECODE=1 python3 - "$S" "$here/compare.py" << 'PY'
import glob, os, re, sys
sys.path.insert(0, os.path.dirname(sys.argv[2]))
import compare
spec = compare.Spec()
worst = {}
line = re.compile(r"^stats (\S+): largest \|diff\| (\S+), relative (\S+) "
                  r"\(rule (\S+)\)$")
for f in glob.glob(os.path.join(sys.argv[1], "*.stats")):
    tag = os.path.basename(f)[:-6]
    for s in open(f):
        m = line.match(s.strip())
        if not m:
            continue
        where, d, rel, pat = m.group(1), float(m.group(2)), \
            float(m.group(3)), m.group(4)
        r = spec.rule(where)
        key = where
        old = worst.get(key, (0.0, 0.0, "", pat, r[2], r[3]))
        worst[key] = (max(old[0], d), max(old[1], rel),
                      tag if rel > old[1] else old[2], pat, r[2], r[3])
rows = sorted(worst.items(), key=lambda kv: -(kv[1][1] / kv[1][4]
                                               if kv[1][4] else kv[1][1]))
print("%-70s %9s %9s  %-8s  %s" % ("value", "max|diff|", "max rel",
                                    "rtol", "worst run"))
for k, (d, rel, tag, pat, rtol, atol) in rows[:60]:
    print("%-70s %9.2g %9.2g  %-8g  %s" % (k[:70], d, rel, rtol, tag))
print("(%d value paths moved; the 60 that used the most of their rtol are "
      "shown)" % len(rows))
PY
