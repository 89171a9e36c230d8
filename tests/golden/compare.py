#!/usr/bin/env python3
"""compare.py: golden files of bikedesign, normalized and compared with
stated tolerances (tests/golden/README.md; the rules are in
tests/golden/tolerances.txt).  Standard library only.

  compare.py normalize [--subst OLD=NEW]... NAME IN OUT
      writes IN as the golden file OUT: strings with OLD replaced by NEW
      (the scratch folder becomes @W@), JSON without the ignored keys (wall
      clock times), CSV thinned to every Nth data row and the last.
  compare.py check [--subst OLD=NEW]... [--strict] [--stats]
                   NAME GOLDEN NEW [NAME GOLDEN NEW]...
      compares each new output NEW (normalized the same way) with its
      GOLDEN file and prints "ok NAME" or "not ok NAME: ..." after the
      differences.  Exit 0 when all agree, 1 when a key, column or row
      disappeared, a value of another type, other text or a number outside
      its tolerance appeared; new keys and columns are reported as notes
      (failures with --strict).  --stats also prints, for each value path
      that changed, the largest absolute and relative difference (relative
      to the peak for a 'peak' rule) and the largest share of the
      tolerance used.

NAME is CASE/FILE (e.g. eig_benchmark/stdout.json): the rules match
"CASE/FILE:PATH", where PATH is a JSON path such as
stable_intervals[][] (array indexes written as []) or a CSV column name.
A number passes when |new - golden| <= atol + rtol |golden|.
"""
import csv
import io
import json
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SPEC = os.path.join(HERE, "tolerances.txt")
MAX_SHOWN = 12  # failures printed per file


def glob_re(pattern):
    """A glob where only '*' is special (it matches anything)."""
    return re.compile("^" + ".*".join(re.escape(p)
                                      for p in pattern.split("*")) + "$")


class Spec:
    """tolerances.txt: 'ignore KEY', 'thin GLOB N' and 'GLOB RTOL ATOL
    [peak]' lines; the first matching tolerance line applies.  With 'peak'
    the relative part is taken of the largest |golden value| of that path
    in the file (a CSV column, or e.g. final_state[]) instead of the value
    itself: the error of a time response scales with its amplitude, not
    with the value near a zero crossing."""

    def __init__(self, path=SPEC):
        self.ignore = set()
        self.thin = []
        self.rules = []
        with open(path) as f:
            for n, line in enumerate(f, 1):
                words = line.split("#", 1)[0].split()
                if not words:
                    continue
                try:
                    if words[0] == "ignore" and len(words) == 2:
                        self.ignore.add(words[1])
                    elif words[0] == "thin" and len(words) == 3:
                        self.thin.append((glob_re(words[1]), int(words[2])))
                    elif len(words) in (3, 4):
                        if len(words) == 4 and words[3] != "peak":
                            raise ValueError("the 4th word may only be peak")
                        self.rules.append((words[0], glob_re(words[0]),
                                           float(words[1]), float(words[2]),
                                           len(words) == 4))
                    else:
                        raise ValueError("expected GLOB RTOL ATOL [peak]")
                except ValueError as e:
                    sys.exit("%s:%d: %s" % (path, n, e))

    def rule(self, where):
        for r in self.rules:
            if r[1].match(where):
                return r
        sys.exit("compare.py: no tolerance rule matches %s" % where)

    def thin_every(self, name):
        for rx, n in self.thin:
            if rx.match(name):
                return n
        return 1


def subst(s, pairs):
    for old, new in pairs:
        s = s.replace(old, new)
    return s


# ---- normalization -------------------------------------------------------

def norm_json(v, spec, pairs):
    if isinstance(v, dict):
        return {k: norm_json(x, spec, pairs) for k, x in v.items()
                if k not in spec.ignore}
    if isinstance(v, list):
        return [norm_json(x, spec, pairs) for x in v]
    if isinstance(v, str):
        return subst(v, pairs)
    return v


THIN_NOTE = re.compile(r"^# golden: every (\d+)(?:th|st|nd|rd) of (\d+) "
                       r"data rows")


def read_csv(text):
    """(header, rows, total data rows of the original, thinning)."""
    lines = text.splitlines()
    total, every = None, 1
    if lines and lines[0].startswith("# golden:"):
        m = THIN_NOTE.match(lines[0])
        if m:
            every, total = int(m.group(1)), int(m.group(2))
        lines = lines[1:]
    rows = list(csv.reader(lines))
    if not rows:
        return [], [], 0, every
    header, data = rows[0], rows[1:]
    return header, data, (len(data) if total is None else total), every


def thin_rows(rows, every):
    if every <= 1:
        return rows
    n = len(rows)
    return [r for i, r in enumerate(rows) if i % every == 0 or i == n - 1]


def normalize(name, text, spec, pairs):
    """The file's content as it is kept: (kind, object)."""
    if name.endswith(".json"):
        return "json", norm_json(json.loads(text), spec, pairs)
    if name.endswith(".csv"):
        header, data, _, _ = read_csv(subst(text, pairs))
        every = spec.thin_every(name)
        return "csv", (header, thin_rows(data, every), len(data), every)
    return "text", subst(text, pairs)


def dump_json(v, ind=0):
    """JSON with one key a line and lists of scalars on one line (short
    diffs); json.dumps writes a float as repr, the shortest text that reads
    back exactly."""
    pad = " " * (ind + 1)
    if isinstance(v, dict):
        if not v:
            return "{}"
        return "{\n" + ",\n".join(pad + json.dumps(k) + ": " +
                                   dump_json(x, ind + 1)
                                   for k, x in v.items()) + \
            "\n" + " " * ind + "}"
    if isinstance(v, list) and any(isinstance(x, (dict, list)) for x in v):
        return "[\n" + ",\n".join(pad + dump_json(x, ind + 1)
                                   for x in v) + "\n" + " " * ind + "]"
    return json.dumps(v)


def dump(kind, obj):
    if kind == "json":
        return dump_json(obj) + "\n"
    if kind == "csv":
        header, data, total, every = obj
        out = io.StringIO()
        if every > 1:
            out.write("# golden: every %dth of %d data rows (and the last)\n"
                      % (every, total))
        w = csv.writer(out, lineterminator="\n")
        w.writerow(header)
        w.writerows(data)
        return out.getvalue()
    return obj


# ---- comparison ----------------------------------------------------------

def as_number(x):
    if isinstance(x, bool) or x is None:
        return None
    if isinstance(x, (int, float)):
        return float(x)
    if isinstance(x, str):
        try:
            return float(x)
        except ValueError:
            return None
    return None


class Result:
    """The comparison of one file.  A value has a rule path (array indexes
    written [], e.g. regimes[].speed; or a CSV column), by which the rule
    is chosen, and a label (regimes[2].speed; row 7, phi) for messages.
    The peak of a 'peak' rule is taken over the siblings of the value: the
    innermost array it is in (final_state[0..3]) or its CSV column."""

    def __init__(self, name, spec, strict):
        self.name, self.spec, self.strict = name, spec, strict
        self.fails, self.notes = [], []
        self.peak = {}  # sibling group -> largest |golden value| there
        # rule path -> (largest |diff|, rel. diff, share of the tolerance,
        # rule)
        self.stats = {}

    def fail(self, msg):
        self.fails.append(msg)

    def note(self, msg):
        (self.fails if self.strict else self.notes).append(msg)

    def number(self, path, g, n, label, group):
        pat, _, rtol, atol, peak = self.spec.rule("%s:%s" % (self.name,
                                                             path))
        if math.isnan(g) or math.isnan(n) or math.isinf(g) or math.isinf(n):
            if not (g == n or (math.isnan(g) and math.isnan(n))):
                self.fail("%s: %r, golden %r" % (label, n, g))
            return
        base = self.peak.get(group, 0.0) if peak else abs(g)
        tol = atol + rtol * base
        d = abs(n - g)
        rel = d / base if base != 0 else (0.0 if d == 0 else math.inf)
        share = d / tol if tol > 0 else (0.0 if d == 0 else math.inf)
        old = self.stats.get(path, (0.0, 0.0, 0.0, pat))
        self.stats[path] = (max(old[0], d), max(old[1], rel),
                            max(old[2], share), pat)
        if d > tol:
            self.fail("%s: %.17g, golden %.17g (diff %.3g, rel %.3g; "
                      "allowed rtol %g%s atol %g, rule %s)"
                      % (label, n, g, n - g, rel, rtol,
                         " of the peak %.3g" % base if peak else "", atol,
                         pat))

    def scalar(self, path, g, n, label, group, cell=False):
        """g and n: JSON values, or CSV cells (cell=True: text that reads
        as a number is compared as a number)."""
        gn, nn = as_number(g), as_number(n)
        if (isinstance(g, (int, float)) and not isinstance(g, bool) and
                isinstance(n, (int, float)) and not isinstance(n, bool)):
            self.number(path, float(g), float(n), label, group)
        elif cell and gn is not None and nn is not None:
            self.number(path, gn, nn, label, group)
        elif type(g) is not type(n) or g != n:
            self.fail("%s: %s, golden %s" % (label, json.dumps(n),
                                              json.dumps(g)))

    def record_peak(self, group, x):
        x = as_number(x)
        if x is not None and math.isfinite(x):
            self.peak[group] = max(self.peak.get(group, 0.0), abs(x))

    def json_peaks(self, label, g, group):
        if isinstance(g, dict):
            for k, x in g.items():
                sub = "%s.%s" % (label, k) if label else k
                self.json_peaks(sub, x, sub)
        elif isinstance(g, list):
            for i, x in enumerate(g):
                self.json_peaks("%s[%d]" % (label, i), x, label + "[]")
        elif not isinstance(g, (bool, str)):
            self.record_peak(group, g)

    def json(self, path, label, group, g, n):
        if isinstance(g, dict):
            if not isinstance(n, dict):
                self.fail("%s: %s, golden an object" % (label or "top",
                                                         type(n).__name__))
                return
            for k in g:
                p = "%s.%s" % (path, k) if path else k
                lab = "%s.%s" % (label, k) if label else k
                if k not in n:
                    self.fail("%s: key disappeared" % lab)
                else:
                    self.json(p, lab, lab, g[k], n[k])
            for k in n:
                if k not in g:
                    self.note("%s: new key (not in the golden file)" %
                              ("%s.%s" % (label, k) if label else k))
        elif isinstance(g, list):
            if not isinstance(n, list):
                self.fail("%s: %s, golden a list" % (label, json.dumps(n)))
            elif len(n) != len(g):
                self.fail("%s: %d elements, golden %d" % (label, len(n),
                                                          len(g)))
            else:
                for i, (a, b) in enumerate(zip(g, n)):
                    self.json(path + "[]", "%s[%d]" % (label, i),
                              label + "[]", a, b)
        else:
            self.scalar(path, g, n, label, group)

    def csv(self, g, n):
        gh, grows, gtotal, gevery = g
        nh, nrows, ntotal, nevery = n
        for a in grows:
            for c, x in zip(gh, a):
                self.record_peak(c, x)
        if ntotal != gtotal:
            self.fail("%d data rows, golden %d" % (ntotal, gtotal))
            return
        if nevery != gevery:
            self.fail("thinned every %d rows, golden every %d (rules "
                      "changed? run tests/golden/update.sh)" % (nevery,
                                                                gevery))
            return
        idx = {c: i for i, c in enumerate(nh)}
        for c in gh:
            if c not in idx:
                self.fail("column %s disappeared" % c)
        for c in nh:
            if c not in gh:
                self.note("column %s: new (not in the golden file)" % c)
        for r, (a, b) in enumerate(zip(grows, nrows)):
            if len(a) != len(gh) or len(b) != len(nh):
                self.fail("row %d: %d cells, golden %d" % (r, len(b),
                                                           len(a)))
                continue
            row = min(r * gevery, gtotal - 1)  # in the original file
            for j, c in enumerate(gh):
                if c in idx:
                    self.scalar(c, a[j], b[idx[c]],
                                "data row %d, %s" % (row, c), c, cell=True)

    def text(self, g, n):
        gl, nl = g.splitlines(), n.splitlines()
        for i, (a, b) in enumerate(zip(gl, nl)):
            if a != b:
                self.fail("line %d: %r, golden %r" % (i + 1, b, a))
        if len(gl) != len(nl):
            self.fail("%d lines, golden %d" % (len(nl), len(gl)))


def parse_args(argv):
    pairs, flags, rest = [], set(), []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--subst" and i + 1 < len(argv):
            old, sep, new = argv[i + 1].partition("=")
            if not sep or not old:
                sys.exit("compare.py: --subst needs OLD=NEW")
            pairs.append((old, new))
            i += 2
        elif a in ("--strict", "--stats"):
            flags.add(a)
            i += 1
        else:
            rest.append(a)
            i += 1
    # Longest first, so that /tmp/x/y is replaced before /tmp/x.
    pairs.sort(key=lambda p: -len(p[0]))
    return pairs, flags, rest


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def main(argv):
    if len(argv) < 2 or argv[1] not in ("normalize", "check"):
        sys.exit(__doc__)
    pairs, flags, rest = parse_args(argv[2:])
    spec = Spec()
    if argv[1] == "normalize":
        if len(rest) != 3:
            sys.exit(__doc__)
        name, src, dst = rest
        kind, obj = normalize(name, read(src), spec, pairs)
        with open(dst, "w", encoding="utf-8") as f:
            f.write(dump(kind, obj))
        return 0
    if len(rest) < 3 or len(rest) % 3 != 0:
        sys.exit(__doc__)
    bad = 0
    for i in range(0, len(rest), 3):
        bad += check_one(spec, flags, pairs, *rest[i:i + 3])
    return 1 if bad else 0


def check_one(spec, flags, pairs, name, gpath, npath):
    """Compares one file; prints notes, failures and a closing "ok NAME" or
    "not ok NAME: ..." line (the format of tests/cli/lib.sh).  Returns 1 on
    failure."""
    res = Result(name, spec, "--strict" in flags)
    try:
        gold = read(gpath)
    except OSError:
        print("not ok %s: no golden file %s (make golden writes it)" %
              (name, gpath))
        return 1
    try:
        kind, new = normalize(name, read(npath), spec, pairs)
    except (OSError, ValueError) as e:
        print("not ok %s: the new output cannot be read: %s" % (name, e))
        return 1
    if kind == "json":
        gold = json.loads(gold)
        res.json_peaks("", gold, "")
        res.json("", "", "", gold, new)
    elif kind == "csv":
        res.csv(read_csv(gold), new)
    else:
        res.text(gold, new)
    for m in res.notes:
        print("note %s: %s" % (name, m))
    for m in res.fails[:MAX_SHOWN]:
        print("  %s: %s" % (name, m))
    if len(res.fails) > MAX_SHOWN:
        print("  %s: ... and %d more" % (name, len(res.fails) - MAX_SHOWN))
    if "--stats" in flags:
        for path, (d, rel, share, pat) in sorted(res.stats.items()):
            if d > 0:
                print("stats %s:%s: largest |diff| %.3g, relative %.3g, "
                      "%.3g of the tolerance (rule %s)" % (name, path, d,
                                                          rel, share, pat))
    if res.fails:
        print("not ok %s: %d differences from the golden file" %
              (name, len(res.fails)))
        return 1
    print("ok %s" % name)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
