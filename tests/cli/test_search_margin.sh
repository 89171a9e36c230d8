# CLI test of a margin search: the default config
# (designs/searches/lowspeed.json, its full budget) with "sigma": 0.1 added
# runs on the exact margin set and its report is about one set everywhere:
# the headline, the result table, the candidates, the starts, the terminal
# lines and summary.json all give the margin set's speeds as the scored
# ones and the plain stable set as the wider one around it.  The margin
# set's ends are checked independently: the eigenvalues (`eig`, its own
# sweep) at the ends have max Re = -0.1 1/s.  Then the gradient-based
# local stage (item 3): "optimizer.local": "LD_SLSQP" gives the same
# summary.json with 1 and 2 threads, and a global algorithm there is bad
# input.
. "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$TMP/designs/searches"
cp "$root/designs/benchmark.json" "$TMP/designs/benchmark.json"
python3 - "$root/designs/searches/lowspeed.json" \
    "$TMP/designs/searches/sigma.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["name"] = "lowspeed_sigma"
c["constraints"] = {"sigma": 0.1}
json.dump(c, open(sys.argv[2], "w"), indent=2)
PY
expect_exit "sigma 0.1 search on the default config succeeds" 0 \
    "$BIKE" search "$TMP/designs/searches/sigma.json" --out "$TMP/res" \
    --json --quiet
cp "$TMP/err" "$TMP/human"
if python3 - "$TMP/out" "$TMP/res/summary.json" "$TMP/res/report.md" \
    "$TMP/human" <<'PY'
import json, re, sys
out = json.load(open(sys.argv[1]))
s = json.load(open(sys.argv[2]))
rep = open(sys.argv[3]).read()
human = open(sys.argv[4]).read()
for k in ("lowest_stable_speed", "stable_intervals", "margin", "prices"):
    assert out[k] == s[k], k
assert s["scored_set"] == "margin", s["scored_set"]
m = s["margin"]
assert m["sigma"] == 0.1 and m["scored"] is True, m
lo = s["lowest_stable_speed"]
# the scored interval is the margin set's interval that holds the cruise
# speed, and it lies inside the plain stable set
iv = [x for x in m["intervals"] if x[0] <= 6.0 <= (x[1] or 1e9)]
assert len(iv) == 1 and iv[0][0] == lo, (m["intervals"], lo)
plain = s["stable_intervals"]
assert any(p[0] < iv[0][0] and (p[1] is None or iv[0][1] < p[1])
           for p in plain), (plain, iv)
# headline: the margin set's numbers, and the plain set named as such
head = re.search(r"has every mode decaying at least as fast as "
                 r"e\^\(-0\.1 t\).*?from \*\*([0-9.]+) m/s\*\* to "
                 r"([0-9.]+) m/s", rep)
assert head, rep[:600]
assert abs(float(head.group(1)) - iv[0][0]) < 1e-6, head.group(1)
assert abs(float(head.group(2)) - iv[0][1]) < 1e-6, head.group(2)
assert "Without a margin (every Re < 0) it is self-stable on [%.6f, %.6f]" \
    % (plain[0][0], plain[0][1]) in rep
# the table's two rows
row = re.search(r"\| margin set \[m/s\] \(exact: every Re < -0\.1 1/s, the "
                r"set this search scores\) \| [^|]* \| \[([0-9.]+), "
                r"([0-9.]+)\] \|", rep)
assert row and abs(float(row.group(1)) - lo) < 1e-6, row
row = re.search(r"\| self-stable speeds \[m/s\] \(exact: every Re < 0\) "
                r"\| [^|]* \| \[([0-9.]+), ([0-9.]+)\] \|", rep)
assert row and abs(float(row.group(1)) - plain[0][0]) < 1e-6, row
# candidates: margin-set speeds, the winner first
assert "lowest speed, margin set [m/s]" in rep
cand = re.search(r"\| 1 \| [0-9]+ \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) "
                 r"\| yes \|", rep)
assert cand and abs(float(cand.group(1)) - lo) < 6e-7, cand
assert abs(float(cand.group(3)) - s["score"]) < 1e-8, cand.group(3)
# each start's best is a score of the same kind as the overall one (no
# ranking penalty): none below the winner's, all feasible ones near it
for st in s["start_results"]:
    assert st["best"] >= s["score"] - 1e-12, st
    assert st["best_feasible"] and st["best"] < 100.0, st
assert min(st["best"] for st in s["start_results"]) == s["score"]
# the terminal lines
assert "lowest speed of the margin set (every Re < -0.1 1/s): %.10g" % lo \
    in human, human
assert "self-stable speeds [m/s] (exact, no margin)" in human, human
# every binding bound has its price, in the report and in summary.json
bound = [k for k, v in s["variables"].items() if v["at_bound"] != "none"]
priced = [b["variable"] for b in s["prices"]["bounds"]]
assert bound and sorted(bound) == sorted(priced), (bound, priced)
for b in s["prices"]["bounds"]:
    assert b["price"] > 0, b
    # (the unit cell empty for a variable without a unit, kF's)
    assert re.search(r"\| %s \| %s \| [^|]+ \| [^|]* \| [0-9.e-]+ \|"
                     % (b["variable"], b["bound"]), rep), b
assert "## Discussion: what the design gains and what it costs" in rep
print("lowest %.9f, margin %s, plain %s" % (lo, m["intervals"], plain))
PY
then ok "report, summary and terminal agree on the margin set"; else
    not_ok "report, summary and terminal agree on the margin set" \
        "see above"; fi
# The margin set's ends against eigenvalues from `eig` (its own sweep):
# the slowest mode decays at 0.1 1/s there.
lo=$(python3 -c "import json; s=json.load(open('$TMP/res/summary.json')); print(repr(s['margin']['intervals'][0][0]))")
hi=$(python3 -c "import json; s=json.load(open('$TMP/res/summary.json')); print(repr(s['margin']['intervals'][0][1]))")
for v in "$lo" "$hi"; do
    to=$(python3 -c "print(repr($v + 1e-9))")
    expect_exit "eig at $v" 0 "$BIKE" eig "$TMP/res/best.json" --from "$v" \
        --to "$to" --points 2 --out "$TMP/eig_$v"
    if python3 - "$TMP/eig_$v/eigenvalues.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
re_cols = [k for k in rows[0] if k.startswith("re")]
mx = max(float(rows[0][k]) for k in re_cols)
assert abs(mx + 0.1) < 1e-7, mx
PY
    then ok "max Re = -0.1 1/s at the margin end $v"; else
        not_ok "max Re = -0.1 1/s at the margin end $v" \
            "$(head -3 "$TMP/eig_$v/eigenvalues.csv")"; fi
done

# The gradient-based local stage on a small config: the same result with
# 1 and 2 threads (every key but the wall time).
cat > "$TMP/designs/searches/grad.json" <<'JSON'
{
  "base": "../benchmark.json",
  "variables": {"c": [0.03, 0.10], "lambda": [0.2618, 0.4363],
                "xB_frac": [0.25, 0.40], "mH": [2.0, 15.0],
                "hH": [0.5, 1.0]},
  "optimizer": {"local": "LD_SLSQP", "starts": 3, "max_evals": 3000}
}
JSON
for n in 1 2; do
    expect_exit "LD_SLSQP search, $n threads" 0 "$BIKE" search \
        "$TMP/designs/searches/grad.json" --out "$TMP/grad$n" --threads "$n" \
        --quiet
done
if python3 - "$TMP/grad1/summary.json" "$TMP/grad2/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for s in (a, b):
    s.pop("seconds")
assert a == b, [k for k in a if a[k] != b.get(k)]
assert a["local"] == "LD_SLSQP"
assert sum(s["gradient_evaluations"] for s in a["start_results"]) > 0
assert a["prices"]["status"] == "ok" and len(a["prices"]["bounds"]) > 0
PY
then ok "LD_SLSQP: the thread count does not change summary.json"; else
    not_ok "LD_SLSQP: the thread count does not change summary.json" \
        "see above"; fi
python3 - "$TMP/designs/searches/grad.json" "$TMP/designs/searches/badl.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["optimizer"]["local"] = "GN_ISRES"
json.dump(c, open(sys.argv[2], "w"))
PY
expect_exit "a global algorithm as the local stage exits 2" 2 "$BIKE" \
    search "$TMP/designs/searches/badl.json" --out "$TMP/badl" --quiet
expect_err "it names optimizer.local" '"optimizer.local"'
if [ -e "$TMP/badl" ]; then not_ok "bad local stage writes nothing" \
    "$TMP/badl exists"; else ok "bad local stage writes nothing"; fi
finish
