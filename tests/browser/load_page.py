#!/usr/bin/env python3
"""Load an HTML file in headless Chromium, measure it, take a screenshot.

Talks the DevTools protocol over a pipe (--remote-debugging-pipe: commands
on fd 3, replies on fd 4, each message JSON ended by NUL), with the Python
standard library only. Prints one JSON object:

  {"console_errors": [...], "svgs": [[w, h], ...], "figures": n,
   "badges": [[text, w, h], ...],
   "title": "...", "width": w, "height": h, "screenshot": "path"}

console_errors has every console.error/assert, uncaught exception and
browser log entry of level "error" (a resource that failed to load, a
blocked request). The Rust tests (tests/browser/support.rs) assert on it.

usage: load_page.py CHROMIUM PAGE.html OUT.png [--max-height PX]
"""

import base64
import fcntl
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--no-default-browser-check",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-extensions",
    "--disable-default-apps",
    "--hide-scrollbars",
    "--mute-audio",
    "--remote-debugging-pipe",
]

MEASURE = """JSON.stringify({
  svgs: Array.from(document.querySelectorAll('svg')).map(e => {
    const r = e.getBoundingClientRect(); return [r.width, r.height]; }),
  figures: document.querySelectorAll('figure').length,
  badges: Array.from(document.querySelectorAll('.badge')).map(e => {
    const r = e.getBoundingClientRect(); return [e.textContent, r.width, r.height]; }),
  title: document.title,
  width: document.documentElement.scrollWidth,
  height: document.documentElement.scrollHeight,
})"""


class Browser:
    def __init__(self, chromium, profile):
        # fd 3: our writes (browser reads); fd 4: browser writes (we read).
        to_browser_r, self.w = os.pipe()
        self.r, from_browser_w = os.pipe()
        os.set_inheritable(self.w, False)
        os.set_inheritable(self.r, False)
        # Place the browser's ends at 3 and 4 in the child.
        def child_fds():
            # Move both ends above 4 first (a pipe end may itself be fd 3 or 4,
            # and dup2 onto itself would leave it close-on-exec).
            hi_r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)
            hi_w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)
            os.dup2(hi_r, 3)
            os.dup2(hi_w, 4)
        self.proc = subprocess.Popen(
            [chromium, *FLAGS, f"--user-data-dir={profile}", "about:blank"],
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            preexec_fn=child_fds,
            # Keep fds 3 and 4 open in the child; ours are closed on exec.
            close_fds=False,
        )
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buf = b""
        self.next_id = 0
        self.events = []

    def _read_message(self, deadline):
        while b"\0" not in self.buf:
            if time.monotonic() > deadline:
                raise TimeoutError("no answer from chromium")
            chunk = os.read(self.r, 1 << 20)
            if not chunk:
                err = self.proc.stderr.read().decode(errors="replace")
                raise RuntimeError(f"chromium closed the pipe: {err[-2000:]}")
            self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def send(self, method, params=None, session=None, timeout=60):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.w, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            m = self._read_message(deadline)
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            self.events.append(m)

    def wait_event(self, method, timeout=60):
        deadline = time.monotonic() + timeout
        for i, m in enumerate(self.events):
            if m.get("method") == method:
                return self.events.pop(i)
        while True:
            m = self._read_message(deadline)
            if m.get("method") == method:
                return m
            self.events.append(m)

    def close(self):
        try:
            self.send("Browser.close", timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def console_errors(events):
    out = []
    for m in events:
        p = m.get("params", {})
        if m.get("method") == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            out.append("console." + p["type"] + ": " + " ".join(
                str(a.get("value", a.get("description", ""))) for a in p.get("args", [])))
        elif m.get("method") == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            out.append("exception: " + d.get("exception", {}).get("description", d.get("text", "")))
        elif m.get("method") == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            e = p["entry"]
            out.append(f"log ({e.get('source')}): {e.get('text')} {e.get('url', '')}".strip())
    return out


def main():
    args = sys.argv[1:]
    max_height = 32000
    if "--max-height" in args:
        i = args.index("--max-height")
        max_height = int(args[i + 1])
        del args[i:i + 2]
    if len(args) != 3:
        sys.exit(__doc__)
    chromium, page, out = args
    url = pathlib.Path(page).resolve().as_uri()
    with tempfile.TemporaryDirectory(prefix="chromium-profile-") as profile:
        b = Browser(chromium, profile)
        try:
            target = b.send("Target.createTarget", {"url": "about:blank"})["targetId"]
            s = b.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
            for m in ("Page.enable", "Runtime.enable", "Log.enable"):
                b.send(m, session=s)
            width = 1280
            b.send("Emulation.setDeviceMetricsOverride",
                   {"width": width, "height": 900, "deviceScaleFactor": 1, "mobile": False},
                   session=s)
            b.send("Page.navigate", {"url": url}, session=s)
            b.wait_event("Page.loadEventFired")
            r = b.send("Runtime.evaluate", {"expression": MEASURE, "returnByValue": True},
                       session=s)
            measured = json.loads(r["result"]["value"])
            height = min(int(measured["height"]), max_height)
            b.send("Emulation.setDeviceMetricsOverride",
                   {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False},
                   session=s)
            shot = b.send("Page.captureScreenshot", {"format": "png", "fromSurface": True},
                          session=s, timeout=120)
            pathlib.Path(out).parent.mkdir(parents=True, exist_ok=True)
            pathlib.Path(out).write_bytes(base64.b64decode(shot["data"]))
            # Events that arrived while measuring count too.
            time.sleep(0.2)
            b.send("Runtime.evaluate", {"expression": "1"}, session=s)
            measured["console_errors"] = console_errors(b.events)
            measured["screenshot"] = out
            measured["screenshot_height"] = height
        finally:
            b.close()
    print(json.dumps(measured))


if __name__ == "__main__":
    main()
