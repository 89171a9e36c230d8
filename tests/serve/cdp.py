"""cdp.py: drives Debian's headless Chromium through the DevTools protocol
over --remote-debugging-pipe (JSON messages ending in NUL on the
browser's file descriptors 3 (commands in) and 4 (events and replies out)),
with python3's standard library only.  Used by tests/serve/page_test.py
(make test) and bench/bench_serve.py (make bench).

The browser is the system's /usr/bin/chromium (never downloaded), with a
fresh profile in a temporary folder, no network services of its own, and
is killed (by its process id) when the session closes.
"""

import base64
import fcntl
import json
import os
import select
import shutil
import subprocess
import tempfile
import time

CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")

FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-extensions",
    "--disable-default-apps",
    "--mute-audio",
    "--hide-scrollbars",
    "--remote-debugging-pipe",
]


class CdpError(Exception):
    pass


class Browser:
    def __init__(self, width=1440, height=1000, timeout=60.0):
        self.timeout = timeout
        self.profile = tempfile.mkdtemp(prefix="bike-chromium-")
        to_r, self.to_w = os.pipe()
        self.from_r, from_w = os.pipe()
        # Move the browser's ends above 9, clear of the 3 and 4 they are
        # redirected to.
        to_r, from_w = [self._high(fd) for fd in (to_r, from_w)]
        # bash (dash knows one-digit descriptors only) moves the pipes to the descriptors 3 and 4 Chromium
        # reads and writes, then becomes the browser.
        cmd = " ".join([CHROMIUM] + FLAGS + [
            "--user-data-dir=" + self.profile,
            "--window-size=%d,%d" % (width, height),
            "about:blank",
        ])
        shell = "exec %s 3<&%d 4>&%d %d<&- %d>&-" % (
            cmd, to_r, from_w, to_r, from_w)
        self.log = open(os.path.join(self.profile, "stderr.log"), "wb")
        self.proc = subprocess.Popen(
            ["bash", "-c", shell], pass_fds=(to_r, from_w),
            stdin=subprocess.DEVNULL, stdout=self.log, stderr=self.log)
        os.close(to_r)
        os.close(from_w)
        self.buf = b""
        self.next_id = 0
        self.events = []
        self.session = None
        self.width, self.height = width, height

    @staticmethod
    def _high(fd):
        hi = fcntl.fcntl(fd, fcntl.F_DUPFD, 10)
        os.close(fd)
        return hi

    # ---- the wire ---------------------------------------------------------
    def _send(self, method, params=None, session=True):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session is not None:
            msg["sessionId"] = self.session
        data = json.dumps(msg).encode() + b"\0"
        while data:
            n = os.write(self.to_w, data)
            data = data[n:]
        return self.next_id

    def _read_one(self, deadline):
        while b"\0" not in self.buf:
            left = deadline - time.monotonic()
            if left <= 0:
                raise CdpError("timeout waiting for the browser")
            r, _, _ = select.select([self.from_r], [], [], left)
            if not r:
                continue
            chunk = os.read(self.from_r, 1 << 20)
            if not chunk:
                raise CdpError("the browser closed the pipe (see %s)" %
                               self.log.name)
            self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def call(self, method, params=None, session=True, timeout=None):
        mid = self._send(method, params, session)
        deadline = time.monotonic() + (timeout or self.timeout)
        while True:
            msg = self._read_one(deadline)
            if msg.get("id") == mid:
                if "error" in msg:
                    raise CdpError("%s: %s" % (method, msg["error"]))
                return msg.get("result", {})
            if "method" in msg:
                self.events.append(msg)

    def wait_event(self, method, timeout=None):
        deadline = time.monotonic() + (timeout or self.timeout)
        for i, ev in enumerate(self.events):
            if ev["method"] == method:
                return self.events.pop(i)
        while True:
            msg = self._read_one(deadline)
            if msg.get("method") == method:
                return msg
            if "method" in msg:
                self.events.append(msg)

    def pump(self, seconds=0.0):
        """Reads the events that arrived (for up to `seconds`)."""
        deadline = time.monotonic() + seconds
        while True:
            r, _, _ = select.select([self.from_r], [], [],
                                    max(0.0, deadline - time.monotonic()))
            if not r:
                if b"\0" in self.buf:
                    self.events.append(self._read_one(deadline + 1))
                    continue
                return
            self.events.append(self._read_one(deadline + 5))

    # ---- a page -------------------------------------------------------------
    def open(self, url):
        t = self.call("Target.createTarget", {"url": "about:blank"},
                      session=False)
        a = self.call("Target.attachToTarget",
                      {"targetId": t["targetId"], "flatten": True},
                      session=False)
        self.session = a["sessionId"]
        self.call("Runtime.enable")
        self.call("Log.enable")
        self.call("Page.enable")
        self.call("Emulation.setDeviceMetricsOverride", {
            "width": self.width, "height": self.height,
            "deviceScaleFactor": 1, "mobile": False})
        self.call("Page.navigate", {"url": url})
        self.wait_event("Page.loadEventFired")

    def eval(self, expr, timeout=None):
        """Evaluates expr (awaiting a promise) and returns its value."""
        r = self.call("Runtime.evaluate", {
            "expression": expr, "awaitPromise": True,
            "returnByValue": True}, timeout=timeout)
        if "exceptionDetails" in r:
            raise CdpError("page: %s: %s" % (
                expr[:80], r["exceptionDetails"].get("text", "")
                + " " + json.dumps(r["exceptionDetails"].get(
                    "exception", {}).get("description", ""))))
        return r.get("result", {}).get("value")

    def wait_for(self, expr, timeout=None, interval=0.05):
        deadline = time.monotonic() + (timeout or self.timeout)
        while time.monotonic() < deadline:
            v = self.eval(expr)
            if v:
                return v
            time.sleep(interval)
        raise CdpError("timeout waiting for: " + expr)

    def screenshot(self, path, full=True):
        """Saves a PNG of the page (the whole page when full)."""
        if full:
            m = self.call("Page.getLayoutMetrics")
            h = int(m["cssContentSize"]["height"] + 0.5)
            self.call("Emulation.setDeviceMetricsOverride", {
                "width": self.width, "height": max(h, self.height),
                "deviceScaleFactor": 1, "mobile": False})
            # Let the page redraw its canvases at the new size.
            self.eval("new Promise(r => requestAnimationFrame(() => "
                      "requestAnimationFrame(() => r(1))))")
            time.sleep(0.3)
        shot = self.call("Page.captureScreenshot", {"format": "png"})
        with open(path, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        if full:
            self.call("Emulation.setDeviceMetricsOverride", {
                "width": self.width, "height": self.height,
                "deviceScaleFactor": 1, "mobile": False})

    def problems(self):
        """Console errors and warnings, exceptions and error log entries
        seen so far, as text lines."""
        self.pump(0.0)
        out = []
        for ev in self.events:
            m, p = ev["method"], ev.get("params", {})
            if m == "Runtime.consoleAPICalled" and p.get("type") in (
                    "error", "warning", "assert"):
                out.append("console.%s: %s" % (p["type"], " ".join(
                    str(a.get("value", a.get("description", "")))
                    for a in p.get("args", []))))
            elif m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                out.append("exception: %s %s" % (d.get("text", ""), d.get(
                    "exception", {}).get("description", "")))
            elif m == "Log.entryAdded" and p.get("entry", {}).get(
                    "level") in ("error", "warning"):
                e = p["entry"]
                out.append("log.%s (%s): %s %s" % (
                    e.get("level"), e.get("source"), e.get("text"),
                    e.get("url", "")))
        return out

    def close(self):
        try:
            self.call("Browser.close", session=False, timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        for fd in (self.to_w, self.from_r):
            try:
                os.close(fd)
            except OSError:
                pass
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)


class Server:
    """Runs `bikedesign serve --port 0` on a designs folder and reads its
    address from the first line it prints."""

    def __init__(self, bike, designs, extra=()):
        self.proc = subprocess.Popen(
            [bike, "serve", "--port", "0", "--designs", designs] +
            list(extra), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        line = self.proc.stdout.readline().decode()
        if not line.startswith("bikedesign serve: http"):
            err = self.proc.stderr.read().decode()
            self.proc.kill()
            raise RuntimeError("server did not start: %r %s" % (line, err))
        self.url = line.split()[2]
        self.pid = self.proc.pid

    def rss_kb(self):
        with open("/proc/%d/status" % self.pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
        return -1

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        return self.proc.returncode
