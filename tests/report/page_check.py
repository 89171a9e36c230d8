"""page_check.py: report.html pages in a real browser (Debian's headless
Chromium, driven by tests/serve/cdp.py over the DevTools protocol).

    python3 tests/report/page_check.py SHOTS_DIR PAGE.html [PAGE.html...]

Each page (written by bikedesign beside its Markdown twin PAGE.md) is opened
from its file at a desktop width (1280 px) and at a phone's (390 px,
mobile).  A page passes when:
  - the browser reports no console error or warning, no exception and no
    error log entry (a blocked load would be one: the page's
    Content-Security-Policy allows data: images only), and the page
    loaded no resource at all;
  - it shows as many figures (inline <svg> or <img>) and tables as the
    Markdown twin has images and tables, each figure with a nonzero box of
    the aspect of its viewBox (SVG) or of its pixels (PNG: decoded, not a
    broken image), and every glyph or clip path an inline SVG refers to is
    inside that same SVG (the ids of one figure do not capture another's);
  - its ids are unique and every in-page link (the table of contents)
    leads to one;
  - at the phone's width the page does not scroll sideways (wide tables
    scroll inside their own box) and no figure is wider than the screen.
Screenshots (desktop: the top of the page and the first figure; phone: the
top and the first wide table) go to SHOTS_DIR/<folder>_<page>_*.png.
Prints "ok NAME" / "not ok NAME: why" lines (tests/cli/lib.sh style) and
exits 1 on any failure.
"""

import base64
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "serve"))
import cdp  # noqa: E402
import page_test as pt  # noqa: E402  (its ok / not_ok / check lines)

check, not_ok = pt.check, pt.not_ok

DESKTOP = (1280, 900)
PHONE = (390, 844)


# What the page shows, measured by the browser.
PROBE = r"""
(() => {
  const r = {figs: [], dup: [], dead: [], resources: 0};
  for (const e of document.querySelectorAll('main svg.fig, main img.fig')) {
    const b = e.getBoundingClientRect();
    const f = {tag: e.tagName.toLowerCase(), w: b.width, h: b.height,
               why: ''};
    if (!(b.width > 0 && b.height > 0)) {
      f.why = 'empty box ' + b.width + ' x ' + b.height;
    } else if (f.tag === 'img') {
      if (!(e.complete && e.naturalWidth > 0)) {
        f.why = 'broken image';
      } else if (Math.abs(b.height / b.width -
                          e.naturalHeight / e.naturalWidth) > 0.01) {
        f.why = 'aspect ' + (b.height / b.width);
      }
    } else {
      const vb = e.viewBox.baseVal;
      if (!vb || !(vb.width > 0)) {
        f.why = 'no viewBox';
      } else if (Math.abs(b.height / b.width - vb.height / vb.width) >
                 0.01) {
        f.why = 'aspect ' + (b.height / b.width) + ', viewBox ' +
                (vb.height / vb.width);
      }
      const refs = [];
      for (const u of e.querySelectorAll('use')) {
        refs.push(u.href.baseVal);
      }
      for (const c of e.querySelectorAll('[clip-path], [mask], [fill]')) {
        for (const a of ['clip-path', 'mask', 'fill']) {
          const m = /url\(#([^)]*)\)/.exec(c.getAttribute(a) || '');
          if (m) refs.push('#' + m[1]);
        }
      }
      f.refs = refs.length;
      for (const h of refs) {
        const t = h.startsWith('#') ? document.getElementById(h.slice(1))
                                    : null;
        if (!t || !e.contains(t)) {
          f.why = 'refers to ' + h + ' outside itself';
          break;
        }
      }
    }
    r.figs.push(f);
  }
  const seen = new Set();
  for (const e of document.querySelectorAll('[id]')) {
    if (seen.has(e.id)) r.dup.push(e.id);
    seen.add(e.id);
  }
  for (const a of document.querySelectorAll('a[href^="#"]')) {
    if (!document.getElementById(a.getAttribute('href').slice(1))) {
      r.dead.push(a.getAttribute('href'));
    }
  }
  r.toc = document.querySelectorAll('nav.toc a').length;
  r.tables = document.querySelectorAll('main table').length;
  r.resources = performance.getEntriesByType('resource').length;
  r.overflow = document.documentElement.scrollWidth - window.innerWidth;
  r.inner = window.innerWidth;
  r.widest = Math.max(0, ...r.figs.map(f => f.w));
  const t = [...document.querySelectorAll('.scroll')].find(
      s => s.scrollWidth > s.clientWidth + 1);
  r.wide_table_y = t ? t.getBoundingClientRect().top + window.scrollY : -1;
  const g = document.querySelector('figure');
  r.fig_y = g ? g.getBoundingClientRect().top + window.scrollY : -1;
  r.fig_h = g ? g.getBoundingClientRect().height : 0;
  return r;
})()
"""


def markdown_counts(md_path):
    """Images and tables of the Markdown twin (its alignment rows)."""
    text = open(md_path, encoding="utf-8").read()
    images = len(re.findall(r"!\[", text))
    tables = len(re.findall(r"^\|(?:\s*:?-+:?\s*\|)+\s*$", text, re.M))
    return images, tables


def shot(b, path, y, w, h):
    r = b.call("Page.captureScreenshot", {
        "format": "png", "captureBeyondViewport": True,
        "clip": {"x": 0, "y": max(0, y), "width": w, "height": h,
                 "scale": 1}})
    with open(path, "wb") as f:
        f.write(base64.b64decode(r["data"]))


def metrics(b, size, mobile):
    b.call("Emulation.setDeviceMetricsOverride", {
        "width": size[0], "height": size[1], "deviceScaleFactor": 1,
        "mobile": mobile})


def page(b, path, shots):
    folder = os.path.basename(os.path.dirname(os.path.abspath(path)))
    tag = "%s/%s" % (folder, os.path.basename(path))
    stem = "%s_%s" % (folder, os.path.splitext(os.path.basename(path))[0])
    want_figs, want_tables = markdown_counts(
        os.path.splitext(path)[0] + ".md")
    b.events = []
    b.open("file://" + os.path.abspath(path))
    r = b.eval(PROBE)
    check("%s: no console error or exception" % tag, not b.problems(),
          "; ".join(b.problems())[:600])
    check("%s: loads nothing (%d resources)" % (tag, r["resources"]),
          r["resources"] == 0)
    check("%s: %d figures as in the Markdown" % (tag, want_figs),
          len(r["figs"]) == want_figs,
          "%d in the page" % len(r["figs"]))
    bad = ["%d (%s): %s" % (i + 1, f["tag"], f["why"])
           for i, f in enumerate(r["figs"]) if f["why"]]
    check("%s: every figure drawn in its own box" % tag, not bad,
          "; ".join(bad)[:600])
    check("%s: %d tables as in the Markdown" % (tag, want_tables),
          r["tables"] == want_tables, "%d in the page" % r["tables"])
    check("%s: ids unique" % tag, not r["dup"], " ".join(r["dup"][:10]))
    check("%s: in-page links lead somewhere (%d in the contents)" % (
        tag, r["toc"]), not r["dead"], " ".join(r["dead"][:10]))
    if shots:
        shot(b, os.path.join(shots, stem + "_desktop_top.png"), 0,
             DESKTOP[0], DESKTOP[1])
        if r["fig_y"] >= 0:
            shot(b, os.path.join(shots, stem + "_desktop_figure.png"),
                 r["fig_y"] - 20, DESKTOP[0],
                 min(1400, int(r["fig_h"]) + 40))
    # The phone.
    metrics(b, PHONE, True)
    b.call("Page.reload")
    b.wait_event("Page.loadEventFired")
    r = b.eval(PROBE)
    check("%s: phone: no sideways scrolling" % tag, r["overflow"] <= 0,
          "page %d px wider than the screen" % r["overflow"])
    check("%s: phone: figures fit the screen" % tag,
          r["widest"] <= r["inner"] + 0.5,
          "widest %.0f px, screen %d px" % (r["widest"], r["inner"]))
    bad = ["%d: %s" % (i + 1, f["why"]) for i, f in enumerate(r["figs"])
           if f["why"]]
    check("%s: phone: every figure drawn" % tag, not bad,
          "; ".join(bad)[:600])
    check("%s: phone: no console error" % tag, not b.problems(),
          "; ".join(b.problems())[:600])
    if shots:
        shot(b, os.path.join(shots, stem + "_phone_top.png"), 0,
             PHONE[0], PHONE[1])
        if r["wide_table_y"] >= 0:
            shot(b, os.path.join(shots, stem + "_phone_table.png"),
                 r["wide_table_y"] - 40, PHONE[0], 600)
    metrics(b, DESKTOP, False)


def main():
    if len(sys.argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    shots = sys.argv[1]
    os.makedirs(shots, exist_ok=True)
    b = cdp.Browser(width=DESKTOP[0], height=DESKTOP[1])
    try:
        for path in sys.argv[2:]:
            page(b, path, shots)
    except cdp.CdpError as e:
        not_ok("browser", str(e))
    finally:
        b.close()
    return 1 if pt.failures else 0


if __name__ == "__main__":
    sys.exit(main())
