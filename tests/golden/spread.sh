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
# Prints, for each kind of change and each rule of tolerances.txt, the
# largest share of the tolerance that a value used (above 1 fails), with
# its absolute and relative difference and where it was.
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

PYTHONDONTWRITEBYTECODE=1 python3 - "$S" << 'PY'
import glob, os, re, sys
line = re.compile(r"^stats (\S+): largest \|diff\| (\S+), relative (\S+), "
                  r"(\S+) of the tolerance \(rule (\S+)\)$")
kinds = (("blas_", "OpenBLAS kernels"), ("libm_", "libm without FMA"),
         ("oldcpu", "libm without FMA + Prescott"), ("ulp_", "1 ulp inputs"))
worst = {}   # (kind, rule) -> (share, diff, rel, where, run)
for f in sorted(glob.glob(os.path.join(sys.argv[1], "*.stats"))):
    tag = os.path.basename(f)[:-6]
    kind = [k for p, k in kinds if tag.startswith(p)][0]
    for s in open(f):
        m = line.match(s.strip())
        if not m:
            continue
        where, d, rel, share, rule = m.groups()
        if kind == "1 ulp inputs" and where.startswith("search_small/"):
            where, rule = where, "search_small (path changes: see README)"
        key = (kind, rule)
        if float(share) > worst.get(key, (-1,))[0]:
            worst[key] = (float(share), float(d), float(rel), where, tag)
print("%-30s %-42s %8s %9s %9s  %s" % ("change", "rule", "share",
                                          "|diff|", "rel", "where"))
for (kind, rule), (share, d, rel, where, tag) in sorted(worst.items()):
    print("%-30s %-42s %8.2g %9.2g %9.2g  %s (%s)" % (kind, rule[:42], share,
                                                     d, rel, where, tag))
print("share: the largest |diff| / (atol + rtol |golden| or peak) seen;"
      " above 1 fails")
PY
