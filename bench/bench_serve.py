"""bench_serve.py: speed of `bikedesign serve` (make bench).

    python3 bench/bench_serve.py BIKE

1. The edit-to-redraw round trip in the page (headless Chromium,
   tests/serve/cdp.py): the trail is moved with its slider N_EDITS times,
   one edit after the other; the page measures each from the input event
   to the frame after the redraw (the /api/eig call for 1,001 speeds, the
   JSON, the eigenvalue figure and the drawing).  Target: under 100 ms.
2. 1,000 eig requests (1,001 speeds each) in a row on one connection:
   the latency, and the server's resident memory (VmRSS) before and after
   (after a warm-up of WARMUP requests, so that the allocator's arenas and
   the thread pool have settled), then after 1,000 more.
Prints one line per figure.
"""

import http.client
import json
import os
import shutil
import statistics
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
sys.path.insert(0, os.path.join(root, "tests", "serve"))
import cdp  # noqa: E402

N_EDITS = 200
N_REQUESTS = 1000
WARMUP = 100


def pct(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(p / 100.0 * len(xs)))]


def page(srv):
    b = cdp.Browser(width=1440, height=1000)
    try:
        b.open(srv.url)
        b.wait_for("document.body.dataset.ready === '1' && "
                   "window.bikeStats.draws > 0", timeout=60)
        time.sleep(1.0)
        # One edit, then wait for its redraw, in the page (no DevTools
        # round trip inside the measurement).
        js = """(async (v) => {
          const s = document.querySelector('#qs-c');
          const n = window.bikeStats.draws;
          s.value = v;
          s.dispatchEvent(new Event('input', {bubbles: true}));
          while (window.bikeStats.draws === n) {
            await new Promise(r => setTimeout(r, 0));
          }
          return window.bikeStats.last;
        })(%s)"""
        out = []
        for i in range(N_EDITS):
            v = 0.05 + 0.04 * (i % 50) / 49.0
            out.append(b.eval(js % json.dumps("%.4f" % v), timeout=30))
        probs = b.problems()
    finally:
        b.close()
    return out, probs


def requests(srv):
    host, port = srv.url.split("//")[1].strip("/").split(":")
    with open(os.path.join(root, "designs", "benchmark.json")) as f:
        body = json.dumps({"design": json.load(f), "points": 1001}).encode()
    c = http.client.HTTPConnection(host, int(port))
    hdr = {"Content-Type": "application/json"}

    def one():
        t = time.perf_counter()
        c.request("POST", "/api/eig", body, hdr)
        r = c.getresponse()
        data = r.read()
        if r.status != 200:
            raise RuntimeError("HTTP %d: %s" % (r.status, data[:200]))
        return time.perf_counter() - t, len(data)

    for _ in range(WARMUP):
        one()
    rss0 = srv.rss_kb()
    lat = []
    size = 0
    for _ in range(N_REQUESTS):
        dt, size = one()
        lat.append(1e3 * dt)
    rss1 = srv.rss_kb()
    for _ in range(N_REQUESTS):
        one()
    rss2 = srv.rss_kb()
    c.close()
    return lat, size, rss0, rss1, rss2


def main():
    bike = sys.argv[1]
    tmp = tempfile.mkdtemp(prefix="bike-bench-serve-")
    designs = os.path.join(tmp, "designs")
    shutil.copytree(os.path.join(root, "designs"), designs)
    srv = cdp.Server(bike, designs)
    try:
        load = os.getloadavg()[0]
        edits, probs = page(srv)
        rt = [e["edit_to_redraw_ms"] for e in edits]
        fetch = [e["fetch_ms"] for e in edits]
        draw = [e["draw_ms"] for e in edits]
        server = [e["server_ms"] for e in edits]
        print("serve: edit to redraw (page, 1001 speeds, %d edits): median "
              "%.1f ms, p90 %.1f ms, max %.1f ms (target < 100 ms: %s)" % (
                  len(rt), statistics.median(rt), pct(rt, 90), max(rt),
                  "met" if pct(rt, 90) < 100 else "NOT met"))
        print("serve:   of which request+JSON median %.1f ms, drawing median "
              "%.1f ms, server computation median %.2f ms" % (
                  statistics.median(fetch), statistics.median(draw),
                  statistics.median(server)))
        if probs:
            print("serve:   page problems: " + "; ".join(probs)[:300])
        lat, size, rss0, rss1, rss2 = requests(srv)
        print("serve: %d eig requests in a row (1001 speeds, %d bytes each):"
              " median %.2f ms, p99 %.2f ms" % (
                  len(lat), size, statistics.median(lat), pct(lat, 99)))
        print("serve: RSS after %d warm-up requests %d kB, after %d more %d "
              "kB (%+d kB), after %d more %d kB (%+d kB)" % (
                  WARMUP, rss0, N_REQUESTS, rss1, rss1 - rss0, N_REQUESTS,
                  rss2, rss2 - rss1))
        print("serve: load average at the start %.2f (2 cores)" % load)
    finally:
        srv.stop()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
