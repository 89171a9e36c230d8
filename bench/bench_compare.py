"""bench_compare.py: what got slower since the previous make bench.

    python3 bench/bench_compare.py PREVIOUS.txt NEW.txt

Pairs the lines of two bench.txt files by their words (a line with its
numbers, its spacing and a target's verdict -- met, MISSED -- taken out is
its label: "eigenvalues of one 4x4 A(v), LAPACKE_dgeev: # /s (# us
each)"; lines alike but for their numbers by their order), and compares the first time of each
pair (a number followed by ns, us, ms or s).  Prints one line for every
figure more than SLOWER times the previous one, one for every figure the
previous file lacks or the new one dropped, and a summary; the load
average at the start is printed beside it, since two runs on a shared
machine differ by that much.  Exit 0 always: a figure is read by people.
"""
import os
import re
import sys

SLOWER = 1.25
UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
NUM = re.compile(r"[-+]?\d[\d,]*\.?\d*(?:e[-+]?\d+)?")
# A target's verdict changes with the figure, not the label.
VERDICT = re.compile(r"\b(?:not met|met|MISSED|missed)\b")
TIME = re.compile(r"([-+]?\d[\d,]*\.?\d*(?:e[-+]?\d+)?) ?(ns|us|ms|s)\b")


def figures(path):
    """{label: (seconds, the line)} of the lines of path that hold a
    time."""
    out = {}
    heading = ""
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("bikedesign bench:"):
                heading = line
            m = TIME.search(line)
            if m is None:
                continue
            label = heading + " | " + " ".join(
                VERDICT.sub("", NUM.sub("#", line)).split())
            # Lines that read alike but for their numbers ("order  4:",
            # "order  5:", ...) are told apart by their place.
            k, base = 1, label
            while label in out:
                k += 1
                label = "%s (%d)" % (base, k)
            out[label] = (float(m.group(1).replace(",", "")) *
                          UNIT[m.group(2)], " ".join(line.split()))
    return out


def main():
    if len(sys.argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    prev_path, new_path = sys.argv[1], sys.argv[2]
    if not os.path.exists(prev_path):
        print("against the previous bench.txt: none (%s is not there)"
              % prev_path)
        return 0
    before, now = figures(prev_path), figures(new_path)
    slower, compared = [], 0
    for label, (t, line) in now.items():
        if label not in before or before[label][0] <= 0:
            continue
        compared += 1
        b = before[label][0]
        if t > SLOWER * b:
            slower.append((t / b, line, b, t))
    for ratio, line, b, t in sorted(slower, reverse=True):
        print("slower than the previous bench.txt (%.2fx: %.3g s against "
              "%.3g s): %s" % (ratio, t, b, line))
    new_only = sum(1 for k in now if k not in before)
    gone = sum(1 for k in before if k not in now)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print("against the previous bench.txt: %d figures compared, %d more "
          "than %.2fx slower%s; %d new, %d no longer measured (load "
          "average now %.2f on %d cores: a loaded machine slows every "
          "figure)" % (compared, len(slower), SLOWER,
                       " (listed above)" if slower else "", new_only, gone,
                       load, os.cpu_count() or 0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
