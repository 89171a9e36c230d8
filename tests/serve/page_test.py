"""page_test.py: the design page in a real browser (headless Chromium via
tests/serve/cdp.py), against a running `bikedesign serve`.

    python3 tests/serve/page_test.py BIKE DESIGNS_DIR SHOTS_DIR

DESIGNS_DIR is a scratch copy of designs/ (the test saves and overwrites
files in it).  The scenario: the page loads the benchmark bicycle and shows
its weave and capsize speeds (Meijaard et al. 2007, Table 2: 4.292382 and
6.024262 m/s); the trail is edited in the table and the weave speed, the
figure and the drawing change to what `bikedesign eig` computes for that
design; a slider moves the tilt; a bad value shows the loader's message
and a good one clears it; the time responses and the root locus are
drawn (with a constant gain and with a gain schedule), with the linear
and (at 4.6 m/s, then 2 m/s where it falls) the
nonlinear model, its forward speed and contact paths from above, the
falling run sent without a step and ending where `sim --model nonlinear`
ends; opening a search config over unsaved edits asks first, then sets
its bounds (no slider outside its range); a tiny
search runs to its end and its winner is shown beside its
base design, the config's goals in the words of the server's rows; two designs are compared; a design is saved (and saving over a
file the server did not write asks first); a config whose base lies
outside its bounds loads the base moved onto them (named in the page), a
value typed outside is marked, and "Load its base" replaces it; five
values in the x0 field are refused by the field with `sim --x0`'s rule
and nothing is sent; over unsaved edits "Open the winner", "Save the
winner" and loading a design of the list ask first and change nothing
until the answer ("Keep my edits" keeps them, the action replaces
them), and without unsaved edits act at once.  No console error, exception or
failed request other than the two provoked ones (the bad value: 400; the
save over a foreign file: 409).  Screenshots of each stage go to SHOTS_DIR.
Prints "ok NAME" / "not ok NAME: why" lines (tests/cli/lib.sh style) and
exits 1 on any failure.
"""

import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402

failures = 0


def ok(name):
    print("ok " + name, flush=True)


def not_ok(name, why):
    global failures
    failures += 1
    print("not ok %s: %s" % (name, why), flush=True)


def check(name, cond, why=""):
    if cond:
        ok(name)
    else:
        not_ok(name, why)
    return cond


def cli_eig(bike, design):
    """The weave and capsize speeds of a design by the CLI (bikedesign eig
    --json), an independent path from the page's."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(design, f)
        path = f.name
    try:
        out = subprocess.run([bike, "eig", path, "--json"], check=True,
                             capture_output=True, text=True).stdout
    finally:
        os.unlink(path)
    j = json.loads(out)
    return j["weave_speed"], j["capsize_speed"]


def cli_sim(bike, design, args):
    """`bikedesign sim DESIGN args --json` of a design (the page's run
    compared with the CLI's)."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(design, f)
        path = f.name
    try:
        out = subprocess.run([bike, "sim", path] + args + ["--json"],
                             check=True, capture_output=True,
                             text=True).stdout
    finally:
        os.unlink(path)
    return json.loads(out)


# Records every /api/sim request the page sends and its answer
# (window.simLog: [{body, answer}], in the order the answers came), and
# counts the requests of the time responses sent (window.simSent:
# /api/sim and /api/gains, answered or not).
RECORD_SIMS = """(() => {
  window.simLog = [];
  window.simSent = 0;
  const f = window.fetch;
  window.fetch = async (path, init) => {
    if (path === '/api/sim' || path === '/api/gains') { window.simSent++; }
    const r = await f(path, init);
    if (path === '/api/sim' && r.ok) {
      const answer = await r.clone().json();
      window.simLog.push({ body: JSON.parse(init.body), answer });
    }
    return r;
  };
})()"""


def sliders_inside(b):
    """The quantities whose number lies outside its slider's range (as
    'name value (min..max)'), none when every value is inside."""
    return b.eval("""[...document.querySelectorAll('#sliders input[type=range]')]
      .map((s) => { const n = document.getElementById('qn-' + s.dataset.q);
        const x = Number(n.value), lo = Number(s.min), hi = Number(s.max);
        const tol = 1e-6 * (hi - lo);
        return (x < lo - tol || x > hi + tol) ? s.dataset.q + ' ' + x + ' (' +
          lo + '..' + hi + ')' : null; }).filter((x) => x !== null)""")


def asked(b, timeout=5):
    """Whether the banner asks a question (its second choice shown)
    within timeout seconds."""
    try:
        b.wait_for("!document.querySelector('#banner').classList"
                   ".contains('hidden') && !document.querySelector("
                   "'#banner-action2').classList.contains('hidden')",
                   timeout=timeout)
        return True
    except cdp.CdpError:
        return False


def state(b):
    """The page's design as shown: its name and trail [m] (the table)."""
    return (b.eval("document.querySelector('#design-name').textContent"),
            b.eval("Number(document.querySelector('#p-c').value)"))


def near(st, want):
    """Whether the shown (name, trail) is want's (the trail as the table
    rounds it, to 10 digits)."""
    return st[0] == want[0] and abs(st[1] - want[1]) <= 1e-9 * abs(want[1])


def click(b, sel):
    b.eval("document.querySelector(%s).click()" % json.dumps(sel))


def asking(b):
    """Whether the banner asks a question now."""
    return b.eval("!document.querySelector('#banner').classList"
                  ".contains('hidden') && !document.querySelector("
                  "'#banner-action2').classList.contains('hidden')")


def banner_shown(b):
    return not b.eval("document.querySelector('#banner').classList"
                      ".contains('hidden')")


def canvas_hash(b, cid):
    return hashlib.sha1(b.eval(
        "document.getElementById('%s').toDataURL()" % cid).encode()
    ).hexdigest()


def set_input(b, sel, value, event="input"):
    b.eval("(() => { const e = document.querySelector(%s); e.value = %s; "
           "e.dispatchEvent(new Event(%s, {bubbles: true})); })()" % (
               json.dumps(sel), json.dumps(str(value)), json.dumps(event)))


def draws(b):
    return b.eval("window.bikeStats.draws")


def text(b, sel):
    return b.eval("document.querySelector(%s).textContent" % json.dumps(sel))


def settle(b):
    """Waits until the time responses follow the last redraw."""
    n = b.eval("window.bikeStats.sims")
    try:
        b.wait_for("window.bikeStats.sims > %d" % n, timeout=10)
    except cdp.CdpError:
        pass  # no edit since the last time responses: nothing pending
    time.sleep(0.2)


def main():
    bike, designs, shots = sys.argv[1:4]
    os.makedirs(shots, exist_ok=True)
    srv = cdp.Server(bike, designs)
    b = cdp.Browser(width=1440, height=1000)
    try:
        scenario(b, srv, bike, designs, shots)
    except Exception as e:  # a step that could not run is a failure
        not_ok("scenario", "%s: %s" % (type(e).__name__, e))
    finally:
        b.close()
        rc = srv.stop()
        check("server stops cleanly on SIGTERM", rc == 0, "exit %s" % rc)
    print("summary: page scenario, %d failure(s)" % failures)
    return 1 if failures else 0


def scenario(b, srv, bike, designs, shots):
    b.open(srv.url)
    b.wait_for("document.body.dataset.ready === '1' && "
               "window.bikeStats.draws > 0 && "
               "document.querySelector('#sim-summary').textContent !== ''",
               timeout=30)
    b.eval(RECORD_SIMS)
    check("page loads the benchmark",
          text(b, "#design-name") == "benchmark", text(b, "#design-name"))
    # Meijaard et al. 2007, Table 2: 4.292382 and 6.024262 m/s.
    w0 = text(b, "#weave-speed")
    check("weave speed of the benchmark (4.2924 m/s)",
          w0.startswith("4.2924"), w0)
    check("capsize speed of the benchmark (6.0243 m/s)",
          text(b, "#capsize-speed").startswith("6.0243"),
          text(b, "#capsize-speed"))
    check("the parameter table shows lambda in degrees (18)",
          b.eval("document.querySelector('#p-lambda').value") == "18",
          b.eval("document.querySelector('#p-lambda').value"))
    # A quantity without a unit shows none (its unit cell empty, no dash);
    # the wheelbase's slider says m.
    units = b.eval("['kF', 'xB_frac', 'w'].map((q) => document"
                   ".querySelector('#qn-' + q).nextElementSibling"
                   ".textContent).join('|')")
    check("the sliders of kF and xB_frac show no unit, w's shows m",
          units == "||m", units)
    b.screenshot(os.path.join(shots, "01_benchmark.png"))
    h_eig0, h_geo0 = canvas_hash(b, "eig-plot"), canvas_hash(b, "geom-plot")

    # Edit the trail in the table: 0.08 -> 0.06 m.
    n = draws(b)
    set_input(b, "#p-c", "0.06")
    b.wait_for("window.bikeStats.draws > %d" % n)
    b.wait_for("document.querySelector('#weave-speed').textContent !== %s"
               % json.dumps(w0))
    w1 = text(b, "#weave-speed")
    design = b.eval("(async () => { const r = await fetch('/api/design?"
                    "file=benchmark.json'); return (await r.json()).design; "
                    "})()")
    design["c"] = 0.06
    cw, cc = cli_eig(bike, design)
    check("the weave speed changes with the trail", w1 != w0, w1)
    check("the new weave speed is the CLI's (bikedesign eig)",
          abs(float(w1.split()[0]) - cw) < 1e-3 * cw, "%s vs %r" % (w1, cw))
    h_eig1, h_geo1 = canvas_hash(b, "eig-plot"), canvas_hash(b, "geom-plot")
    b.eval("window.bikePage.redraw()")
    # Changed by the edit, and what a fresh redraw of the new state gives.
    check("the eigenvalue figure is redrawn for the new design",
          h_eig1 != h_eig0 and canvas_hash(b, "eig-plot") == h_eig1)
    check("the drawing is redrawn for the new design",
          h_geo1 != h_geo0 and canvas_hash(b, "geom-plot") == h_geo1)
    check("the trail slider follows the table",
          b.eval("Number(document.querySelector('#qn-c').value)") == 0.06)
    check("the design is marked as edited",
          not b.eval("document.querySelector('#edited').classList"
                     ".contains('hidden')"))
    stats = b.eval("window.bikeStats.last")
    print("summary: edit to redraw %.1f ms (server %.2f ms, transfer %.1f ms,"
          " drawing %.1f ms), 1001 speeds" % (
              stats["edit_to_redraw_ms"], stats["server_ms"],
              stats["fetch_ms"], stats["draw_ms"]))
    settle(b)
    b.screenshot(os.path.join(shots, "02_trail_60mm.png"))

    # A slider: the steer-axis tilt to 24 degrees.
    n = draws(b)
    set_input(b, "#qs-lambda", "24")
    b.wait_for("window.bikeStats.draws > %d" % n)
    lam = b.eval("document.querySelector('#p-lambda').value")
    check("the tilt slider sets lambda (24 deg)", abs(float(lam) - 24) < 1e-9,
          lam)

    # A bad value: the loader's message, then a good one clears it.
    set_input(b, "#p-mB", "-5")
    b.wait_for("!document.querySelector('#banner').classList.contains("
               "'hidden')")
    msg = text(b, "#banner-text")
    check("a negative mass shows the loader's message",
          msg.startswith("design: ") and "mB" in msg, msg)
    check("the bad field is marked",
          b.eval("document.querySelector('#p-mB').classList.contains('bad')"))
    n = draws(b)
    set_input(b, "#p-mB", "85")
    b.wait_for("window.bikeStats.draws > %d" % n)
    check("a good value clears the message",
          b.eval("document.querySelector('#banner').classList.contains("
                 "'hidden')"))

    # Time responses and the root locus at 3 m/s (below the weave speed).
    n_sim = text(b, "#sim-summary")
    set_input(b, "#sim-speed", "2.5")
    b.wait_for("document.querySelector('#sim-summary').textContent !== %s "
               "&& document.querySelector('#sim-summary').textContent"
               ".startsWith('v = 2.5')" % json.dumps(n_sim))
    s = text(b, "#sim-summary")
    check("without feedback the design is unstable at 2.5 m/s",
          "No feedback: max Re" in s and "(unstable)" in s.split("With")[0],
          s)
    check("the root-locus gain stabilizes it", "(stable), response decays"
          in s.split("With")[1], s)
    check("the linear model draws no forward-speed or top-view panel",
          b.eval("document.querySelector('#sim-nl').classList"
                 ".contains('hidden')"))
    # A gain schedule in place of k (sim --control roll-rate:SCHEDULE):
    # the balance-assist law of Haitjema et al. 2026, k(2.5) = -12.48 (4.7
    # - 2.5) / 3.2 = -8.58, then back to the constant gain.
    set_input(b, "#sim-sched", "0=0/1.5=-12.48/4.7=0", "change")
    b.wait_for("document.querySelector('#sim-summary').textContent"
               ".includes('scheduled')")
    s = text(b, "#sim-summary")
    check("a schedule runs with its gain at the speed (-8.58)",
          "k = -8.58 (scheduled" in s, s)
    set_input(b, "#sim-sched", "", "change")
    b.wait_for("!document.querySelector('#sim-summary').textContent"
               ".includes('scheduled')")
    # The nonlinear Whipple model at 4.6 m/s from a roll rate of 28.65
    # deg/s (0.5 rad/s; MPRS07 section 6: inside the stable range, the
    # lean dies out).
    blank = b.eval("(() => { const c = document.createElement('canvas'); "
                   "c.width = 300; c.height = 150; return c.toDataURL(); "
                   "})()")
    set_input(b, "#sim-x0", "0, 0, 28.6479", "change")
    set_input(b, "#sim-speed", "4.6")
    b.eval("(() => { const e = document.querySelector('#sim-model'); "
           "e.value = 'nonlinear'; e.dispatchEvent(new Event('change', "
           "{bubbles: true})); })()")
    b.wait_for("document.querySelector('#sim-summary').textContent"
               ".startsWith('v = 4.6 m/s, nonlinear')", timeout=20)
    s = text(b, "#sim-summary")
    check("the nonlinear model runs: speed range and energy drift shown",
          "energy drift" in s and "No feedback:" in s and
          "fell over" not in s, s)
    vis = b.eval("(() => { const r = (id) => document.getElementById(id)"
                 ".getBoundingClientRect(); return [r('sim-fwd').width, "
                 "r('sim-fwd').height, r('sim-path').width, "
                 "r('sim-path').height]; })()")
    check("the forward-speed and top-view panels are shown",
          min(vis) > 100, str(vis))
    drawn = [b.eval("document.getElementById('%s').toDataURL()" % c)
             for c in ("sim-fwd", "sim-path")]
    check("the forward-speed and top-view plots are drawn",
          all(d != blank and len(d) > 5000 for d in drawn),
          str([len(d) for d in drawn]))
    h_path = canvas_hash(b, "sim-path")
    b.screenshot(os.path.join(shots, "02b_nonlinear.png"))
    # Below the weave speed the free bicycle falls over: its rear wheel
    # leaves the ground as the handlebar whips round (sim's rule).
    set_input(b, "#sim-speed", "2")
    b.wait_for("document.querySelector('#sim-summary').textContent"
               ".startsWith('v = 2 m/s, nonlinear')", timeout=20)
    s = text(b, "#sim-summary")
    check("at 2 m/s the bicycle without feedback falls over",
          "the rear wheel left the ground at" in s.split("With")[0], s)
    check("the top view is redrawn", canvas_hash(b, "sim-path") != h_path)
    # The page's run is sim's: no "step" sent (the server's default is
    # sim's output step and tolerances), so `sim --model nonlinear` of
    # the same design, speed and x0 ends at the same time for the same
    # reason (with the page's former step, duration / 1000 = 5 ms, the
    # end time differs in the ninth digit).
    runs = [r for r in b.eval("window.simLog") if
            r["body"]["model"] == "nonlinear" and
            r["body"]["control"] == "none" and r["body"]["speed"] == 2]
    if check("the page ran the falling run (recorded)", bool(runs)):
        page = runs[-1]
        cli = cli_sim(bike, page["body"]["design"],
                      ["--model", "nonlinear", "--speed", "2",
                       "--x0", "0,0,28.6479,0"])
        ans = page["answer"]
        check("the page sends no step (the server's default, sim's)",
              "step" not in page["body"], str(page["body"].get("step")))
        check("... so the run has sim's step and tolerances",
              (ans["step"], ans["rtol"], ans["atol"]) ==
              (cli["step"], cli["rtol"], cli["atol"]),
              "page %s, sim %s" % ((ans["step"], ans["rtol"], ans["atol"]),
                                   (cli["step"], cli["rtol"], cli["atol"])))
        check("the page's falling run ends as sim --model nonlinear's "
              "(reason, time, rows)",
              ans["x0"] == cli["x0"] and ans["ended"] and
              ans["end_reason"] == cli["end_reason"] and
              ans["end_time"] == cli["end_time"] and
              ans["rows"] == cli["rows"],
              "page %s at %r s (%s rows), sim %s at %r s (%s rows)" % (
                  ans["end_reason"], ans["end_time"], ans["rows"],
                  cli["end_reason"], cli["end_time"], cli["rows"]))
        print("summary: falling run at 2 m/s: page %s at %r s, sim %s at "
              "%r s" % (ans["end_reason"], ans["end_time"],
                        cli["end_reason"], cli["end_time"]))
    b.screenshot(os.path.join(shots, "02c_nonlinear_falls.png"))
    b.eval("(() => { const e = document.querySelector('#sim-model'); "
           "e.value = 'linear'; e.dispatchEvent(new Event('change', "
           "{bubbles: true})); })()")
    set_input(b, "#sim-x0", "5, -2", "change")
    settle(b)
    # Five values in x0: `sim --x0 1,2,3,4,5` refuses them (1 to 4
    # numbers), so the field does, with sim's rule by the field, and
    # nothing is sent (the page used to run the first four).
    sent = b.eval("window.simSent")
    set_input(b, "#sim-x0", "1, 2, 3, 4, 5", "change")
    time.sleep(0.8)  # the page runs 120 ms after a change
    cli = subprocess.run([bike, "sim", os.path.join(designs, "benchmark.json"),
                          "--speed", "3", "--x0", "1,2,3,4,5"],
                         capture_output=True, text=True)
    rule = cli.stderr.split("\n")[0].split("': ", 1)[-1]
    msg = b.eval("(document.querySelector('#sim-x0-msg') || {}).textContent "
                 "|| ''")
    check("five values in x0 are refused by the field with sim --x0's rule",
          cli.returncode == 2 and rule.startswith("needs 1 to 4") and
          rule in msg and b.eval(
              "!document.querySelector('#sim-x0-msg').classList"
              ".contains('hidden') && document.querySelector('#sim-x0')"
              ".classList.contains('bad')"),
          "page %r, sim (exit %d) %r" % (msg, cli.returncode, rule))
    check("... and nothing is sent (no /api/sim, no /api/gains)",
          b.eval("window.simSent") == sent,
          "%d requests" % (b.eval("window.simSent") - sent))
    b.screenshot(os.path.join(shots, "02e_x0_refused.png"))
    n = b.eval("window.bikeStats.sims")
    set_input(b, "#sim-x0", "5, -2", "change")
    b.wait_for("window.bikeStats.sims > %d" % n, timeout=20)
    check("... four or fewer clear the message and run",
          b.eval("document.querySelector('#sim-x0-msg').classList"
                 ".contains('hidden')"))
    settle(b)

    # Search: a tiny one on the lowspeed config, to its end.
    b.eval("document.querySelector('[data-tab=search]').click()")
    b.eval("document.querySelector('#search-config').value = "
           "'searches/lowspeed.json'")
    # The design has unsaved edits (the trail, the tilt, mB): opening the
    # config asks before it replaces them, and changes nothing until then.
    b.eval("document.querySelector('#config-open').click()")
    b.wait_for("!document.querySelector('#banner-action2').classList"
               ".contains('hidden')")
    msg = text(b, "#banner-text")
    check("opening a config over unsaved edits asks first",
          "unsaved edits" in msg and "benchmark.json" in msg and
          text(b, "#banner-action") == "Load its base" and
          text(b, "#banner-action2") == "Keep my edits", msg)
    check("... and applies nothing before the answer",
          text(b, "#slider-source") == "default ranges" and
          text(b, "#config-desc") == "", text(b, "#slider-source"))
    b.screenshot(os.path.join(shots, "02d_config_asks.png"))
    n = draws(b)
    b.eval("document.querySelector('#banner-action2').click()")
    b.wait_for("document.querySelector('#config-desc').textContent !== '' "
               "&& window.bikeStats.draws > %d" % n)
    check("opening a config gives the sliders its bounds and names its "
          "base", text(b, "#slider-source") ==
          "bounds of searches/lowspeed.json, base benchmark.json",
          text(b, "#slider-source"))
    check("... keeping the edits keeps the edited design",
          b.eval("Number(document.querySelector('#qn-c').value)") == 0.06 and
          "your design" in text(b, "#slider-note"), text(b, "#slider-note"))
    out = sliders_inside(b)
    check("... with every slider's value inside its range", not out,
          str(out))
    # The config's goals in the words of the server's rows (the API's
    # "goals"), not a list of the page's own.
    goals = b.eval("fetch('/api/config?file=searches/lowspeed.json')"
                   ".then(r => r.json()).then(j => j.settings.goals)")
    desc = text(b, "#config-desc")
    check("the config shows its goals in the rows' words",
          bool(goals) and all(g["text"] in desc for g in goals),
          "%s / %s" % (desc, goals))
    set_input(b, "#search-starts", "2", "change")
    set_input(b, "#search-evals", "1500", "change")
    b.eval("document.querySelector('#search-run').click()")
    b.wait_for("!document.querySelector('#search-result').classList"
               ".contains('hidden') && document.querySelector('#result-vars')"
               ".rows.length > 1 && document.querySelector('#result-report')"
               ".textContent !== ''", timeout=60)
    st = text(b, "#search-status")
    check("the search runs to its end", ": done, " in st, st)
    rows = b.eval("document.querySelector('#result-vars').rows.length")
    check("the winner's 14 variables beside the base", rows == 15,
          "%s rows" % rows)
    rep = text(b, "#result-report")
    check("the report gives the winner's stable speeds",
          "self-stable from" in rep, rep[:200])
    check("the report names the objective in its row's words",
          bool(goals) and ("objective: " + goals[0]["text"]) in rep,
          rep[-400:])
    check("the progress bar is full",
          b.eval("parseFloat(document.querySelector('#search-bar')"
                 ".style.width)") == 100)
    time.sleep(0.3)
    b.screenshot(os.path.join(shots, "03_search.png"))

    # The winner over unsaved edits (the trail, the tilt): "Open the
    # winner" and "Save the winner" ask first and change nothing until
    # the answer; "Keep my edits" keeps the edited design (no file
    # written).
    res = b.eval("fetch('/api/search/result').then(r => r.json())")
    win, wfile = res["winner_design"], res["name"] + "_web_best.json"
    wstate = (win["name"], win["c"])
    edited = state(b)
    for sel, label in (("#result-open", "Open the winner"),
                       ("#result-save", "Save the winner")):
        click(b, sel)
        q = asked(b)
        msg = text(b, "#banner-text")
        check("\"%s\" over unsaved edits asks first" % label,
              q and "unsaved edits of benchmark" in msg and
              text(b, "#banner-action") == label and
              text(b, "#banner-action2") == "Keep my edits", msg)
        time.sleep(0.3)
        check("... and changes nothing before the answer",
              state(b) == edited and
              not os.path.exists(os.path.join(designs, wfile)),
              "%s, %s written: %s" % (state(b), wfile, os.path.exists(
                  os.path.join(designs, wfile))))
        if sel == "#result-open":
            b.screenshot(os.path.join(shots, "03b_winner_asks.png"))
        click(b, "#banner-action2")
        time.sleep(0.3)
        check("... \"Keep my edits\" keeps the edited design",
              state(b) == edited and not banner_shown(b) and
              not os.path.exists(os.path.join(designs, wfile)), str(state(b)))

    # Compare the edited design with the two-mass-skate bicycle.
    b.eval("document.querySelector('[data-tab=compare]').click()")
    b.eval("document.querySelector('#compare-file').value = 'tms.json'")
    b.eval("document.querySelector('#compare-btn').click()")
    b.wait_for("!document.querySelector('#compare-result').classList"
               ".contains('hidden')")
    ct = text(b, "#compare-table")
    check("the comparison table holds both designs", "tms" in ct and
          "weave speed" in ct, ct[:200])
    time.sleep(0.3)
    b.screenshot(os.path.join(shots, "04_compare.png"))

    # Save: a new file, again (replaced without asking: this server wrote
    # it), then over a file it did not write (asks; Overwrite replaces).
    set_input(b, "#save-name", "web_test.json")
    b.eval("document.querySelector('#save-btn').click()")
    b.wait_for("document.querySelector('#banner-text').textContent"
               ".startsWith('saved web_test.json')")
    saved = json.load(open(os.path.join(designs, "web_test.json")))
    check("the saved file holds the edited design",
          saved["c"] == 0.06 and abs(saved["lambda"] - 24 * 3.14159265358979
                                     / 180) < 1e-12, str(saved)[:200])
    b.eval("document.querySelector('#save-btn').click()")
    b.wait_for("document.querySelector('#banner-text').textContent"
               ".includes('(replaced)')")
    ok("saving again replaces the server's own file")
    set_input(b, "#save-name", "child.json")
    b.eval("document.querySelector('#save-btn').click()")
    b.wait_for("!document.querySelector('#banner-action').classList"
               ".contains('hidden')")
    msg = text(b, "#banner-text")
    check("saving over a file the server did not write asks first",
          "not written by this server" in msg, msg)
    before = open(os.path.join(designs, "child.json")).read()
    check("... and leaves it alone", json.loads(before)["name"] == "child")
    b.eval("document.querySelector('#banner-action').click()")
    b.wait_for("document.querySelector('#banner-text').textContent"
               ".startsWith('saved child.json (replaced)')")
    check("Overwrite replaces it",
          json.load(open(os.path.join(designs, "child.json")))["c"] == 0.06)

    # Just saved (no unsaved edits): the winner opens at once.
    settle(b)
    b.eval("document.querySelector('[data-tab=search]').click()")
    n = draws(b)
    click(b, "#result-open")
    b.wait_for("document.querySelector('#design-name').textContent === %s "
               "&& window.bikeStats.draws > %d" % (json.dumps(win["name"]), n))
    check("without unsaved edits the winner opens at once",
          near(state(b), wstate) and not asking(b), str(state(b)))
    # The winner is not saved: loading child.json from the designs list
    # asks first, changes nothing until the answer, keeps it on "Keep my
    # edits" and loads the file on "Load child.json".
    b.eval("document.querySelector('#design-file').value = 'child.json'")
    click(b, "#load-btn")
    q = asked(b)
    msg = text(b, "#banner-text")
    check("loading a design over unsaved edits asks first",
          q and ("Loading child.json loads it in place of the unsaved edits "
                 "of %s." % win["name"]) == msg and
          text(b, "#banner-action") == "Load child.json" and
          text(b, "#banner-action2") == "Keep my edits", msg)
    time.sleep(0.3)
    check("... and changes nothing before the answer", near(state(b), wstate),
          str(state(b)))
    b.screenshot(os.path.join(shots, "05a_load_asks.png"))
    click(b, "#banner-action2")
    time.sleep(0.3)
    check("... \"Keep my edits\" keeps the winner",
          near(state(b), wstate) and not banner_shown(b), str(state(b)))
    click(b, "#load-btn")
    asked(b)
    n = draws(b)
    click(b, "#banner-action")
    # (child.json holds the edited benchmark since the overwrite)
    b.wait_for("Number(document.querySelector('#p-c').value) === 0.06 "
               "&& window.bikeStats.draws > %d" % n)
    check("... \"Load child.json\" loads it",
          state(b) == ("benchmark", 0.06), str(state(b)))
    # Without unsaved edits a design of the list loads at once.
    b.eval("document.querySelector('#design-file').value = 'benchmark.json'")
    n = draws(b)
    click(b, "#load-btn")
    b.wait_for("document.querySelector('#design-name').textContent === "
               "'benchmark' && window.bikeStats.draws > %d" % n)
    check("without unsaved edits a design of the list loads at once",
          state(b) == ("benchmark", 0.08) and not asking(b),
          str(state(b)))
    # An edit, then the winner: asked, "Open the winner" replaces it.
    n = draws(b)
    set_input(b, "#p-c", "0.07")
    b.wait_for("window.bikeStats.draws > %d" % n)
    click(b, "#result-open")
    q = asked(b)
    time.sleep(0.3)
    check("\"Open the winner\" over a new edit asks, the edit kept until "
          "the answer", q and state(b) == ("benchmark", 0.07), str(state(b)))
    n = draws(b)
    click(b, "#banner-action")
    b.wait_for("document.querySelector('#design-name').textContent === %s "
               "&& window.bikeStats.draws > %d" % (json.dumps(win["name"]), n))
    check("... \"Open the winner\" replaces it", near(state(b), wstate),
          str(state(b)))
    # The winner opened is not saved: "Save the winner" asks, writes
    # nothing before the answer, then saves it.
    click(b, "#result-save")
    q = asked(b)
    time.sleep(0.3)
    check("\"Save the winner\" over unsaved edits asks, writing nothing "
          "before the answer", q and
          not os.path.exists(os.path.join(designs, wfile)))
    click(b, "#banner-action")
    b.wait_for("document.querySelector('#banner-text').textContent"
               ".startsWith(%s)" % json.dumps("saved " + wfile))
    check("... \"Save the winner\" saves it",
          abs(json.load(open(os.path.join(designs, wfile)))["c"] - win["c"]) < 1e-12 and
          near(state(b), wstate), str(state(b)))
    # Without unsaved edits "Save the winner" replaces the design at once.
    b.eval("document.querySelector('#design-file').value = 'benchmark.json'")
    n = draws(b)
    click(b, "#load-btn")
    b.wait_for("document.querySelector('#design-name').textContent === "
               "'benchmark' && window.bikeStats.draws > %d" % n)
    click(b, "#result-save")
    b.wait_for("document.querySelector('#banner-text').textContent"
               ".startsWith(%s)" % json.dumps("saved " + wfile + " (replaced)"))
    check("without unsaved edits \"Save the winner\" saves it at once",
          near(state(b), wstate) and not asking(b), str(state(b)))
    b.eval("document.querySelector('[data-tab=sim]').click()")
    settle(b)
    b.screenshot(os.path.join(shots, "05_saved.png"))

    # A config whose base lies outside its bounds (cargo: the benchmark's
    # w = 1.02 m and mH = 4 kg, bounds [1.10, 1.60] m and [20, 40] kg),
    # opened with no unsaved edits (just saved): its base is loaded at
    # once, the two values moved onto the nearer bound and named.
    b.eval("document.querySelector('[data-tab=search]').click()")
    b.eval("document.querySelector('#search-config').value = "
           "'searches/cargo.json'")
    n = draws(b)
    b.eval("document.querySelector('#config-open').click()")
    b.wait_for("document.querySelector('#slider-source').textContent"
               ".includes('cargo') && window.bikeStats.draws > %d" % n)
    b.wait_for("Number(document.querySelector('#qn-w').value) === 1.1")
    check("a config opened without unsaved edits loads its base at once",
          text(b, "#design-name") == "benchmark" and
          b.eval("document.querySelector('#banner-action2').classList"
                 ".contains('hidden')") and
          text(b, "#slider-source") ==
          "bounds of searches/cargo.json, base benchmark.json",
          text(b, "#design-name") + " / " + text(b, "#slider-source"))
    note = text(b, "#slider-note")
    check("... its values outside the bounds moved onto them and named",
          b.eval("Number(document.querySelector('#qn-mH').value)") == 20 and
          "moved into them: w 1.02 \u2192 1.1 m" in note and
          "mH 4 \u2192 20 kg" in note, note)
    out = sliders_inside(b)
    check("... no slider's value outside its range", not out, str(out))
    check("... the trail is the base's again (0.08 m)",
          b.eval("Number(document.querySelector('#qn-c').value)") == 0.08)
    time.sleep(0.3)
    b.screenshot(os.path.join(shots, "06_config_base.png"))
    # A value typed outside the bounds is marked and named, not hidden at
    # the slider's end; opening the config again asks (the design is
    # edited) and "Load its base" moves it back.
    n = draws(b)
    set_input(b, "#qn-w", "1.8", "change")
    b.wait_for("window.bikeStats.draws > %d" % n)
    check("a value outside the bounds is marked and named",
          b.eval("document.querySelector('#ql-w').classList"
                 ".contains('outside')") and
          "w 1.8 m (1.1 to 1.6)" in text(b, "#slider-outside"),
          text(b, "#slider-outside"))
    b.screenshot(os.path.join(shots, "07_outside_bounds.png"))
    b.eval("document.querySelector('#config-open').click()")
    b.wait_for("!document.querySelector('#banner-action2').classList"
               ".contains('hidden')")
    n = draws(b)
    b.eval("document.querySelector('#banner-action').click()")
    b.wait_for("window.bikeStats.draws > %d && Number(document.querySelector"
               "('#qn-w').value) === 1.1" % n)
    check("\"Load its base\" replaces the edits with the base in the bounds",
          not sliders_inside(b) and b.eval(
              "document.querySelector('#slider-outside').classList"
              ".contains('hidden')"), text(b, "#slider-outside"))

    # No console errors; the only failed requests are the provoked ones.
    probs = b.problems()
    expected = [p for p in probs if p.startswith("log.error (network)") and
                ("status of 400" in p or "status of 409" in p)]
    others = [p for p in probs if p not in expected]
    check("no console error, exception or unexpected failed request",
          not others, "; ".join(others)[:600])
    check("exactly the two provoked failed requests (400, 409)",
          len(expected) == 2, "; ".join(expected)[:600])


if __name__ == "__main__":
    sys.exit(main())
