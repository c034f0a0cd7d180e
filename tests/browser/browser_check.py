"""Headless chromium driven over the DevTools protocol, for the report pages.

Python standard library only (run it with Debian's /usr/bin/python3). The
protocol goes over a pipe (--remote-debugging-pipe: NUL-terminated JSON on
file descriptors 3 and 4), so there is no port, no websocket and nothing to
install beyond chromium itself.

check_page() loads one URL and returns the problems found, each a string
(empty list = the page is fine):
  - console errors, uncaught exceptions and browser log errors;
  - failed resource loads (Network.loadingFailed, e.g. a missing image or
    video file) and <img> elements that did not decode;
  - a blank screenshot (the PNG is decoded here and its pixels counted);
  - with expect_video: the <video> must reach readyState >= 2 and, once
    play() resolves, its currentTime must advance.

Also a command line: browser_check.py URL [--video] [--screenshot FILE].
"""

import argparse
import base64
import ctypes
import json
import os
import select
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zlib

# Why each flag:
#   --headless=new          the real browser without a display
#   --no-sandbox            running as root in a container: chromium's sandbox
#                           needs an unprivileged user namespace or a setuid
#                           helper and refuses root otherwise
#   --remote-debugging-pipe DevTools on fds 3/4: no port to pick, no websocket
#   --user-data-dir         a fresh temporary profile, removed afterwards
#   --autoplay-policy=...   play() without a user gesture
#   --disable-dev-shm-usage containers often have a 64 MB /dev/shm
#   the rest                no first-run UI, no network traffic of its own
CHROMIUM_FLAGS = [
    "--headless=new",
    "--no-sandbox",
    "--remote-debugging-pipe",
    "--autoplay-policy=no-user-gesture-required",
    "--disable-dev-shm-usage",
    "--no-first-run",
    "--no-default-browser-check",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-default-apps",
    "--mute-audio",
    "--hide-scrollbars",
]

VIEWPORT = (1280, 900)  # CSS pixels
SCREENSHOT_SCALE = 0.5  # the PNG is decoded in Python: keep it small
BLANK_FRACTION = 0.01   # a page is blank when fewer pixels than this differ from the dominant colour
COLOUR_STEP = 24        # a pixel differs when a channel is this far from the dominant colour [0, 255]
VIDEO_READY_TIMEOUT_S = 10.0
VIDEO_PLAY_S = 1.0
VIDEO_MIN_ADVANCE_S = 0.25  # currentTime gained over VIDEO_PLAY_S of wall time


PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


class BrowserError(RuntimeError):
    """The browser died, did not answer in time, or a command failed."""


def find_chromium():
    path = os.environ.get("CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    if not os.path.exists(path):
        raise BrowserError(path + ": chromium not found (scripts/setup.sh installs Debian's chromium)")
    return path


class Browser:
    """One chromium process; Page objects are its tabs."""

    def __init__(self, chromium=None, log_path=None, timeout_s=15.0, profile_parent=None):
        """`profile_parent`: where the temporary profile goes (default the temp
        directory); removed on close, left only if this process is SIGKILLed."""
        self.timeout_s = timeout_s
        self.profile = tempfile.mkdtemp(prefix="odori-chromium-", dir=profile_parent)
        self.next_id = 0
        self.buffer = b""
        self.events = {}  # sessionId -> [message]
        self.log = open(log_path or os.devnull, "wb")
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()

        def child_fds():
            # the browser reads commands on fd 3 and writes answers on fd 4
            a, b = os.dup(to_child_r), os.dup(from_child_w)
            os.dup2(a, 3)
            os.dup2(b, 4)
            # killed with this process, even by SIGKILL (a ctest timeout)
            ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)

        cmd = [chromium or find_chromium()] + CHROMIUM_FLAGS + ["--user-data-dir=" + self.profile, "about:blank"]
        self.process = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=self.log, stderr=self.log,
                                        pass_fds=(3, 4), preexec_fn=child_fds, start_new_session=True)
        os.close(to_child_r)
        os.close(from_child_w)
        self.call("Browser.getVersion")

    # -- protocol
    def send(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        try:
            os.write(self.to_child, json.dumps(message).encode() + b"\0")
        except OSError as e:
            raise BrowserError("chromium is gone (%s) sending %s" % (e, method))
        return self.next_id

    def receive(self, deadline):
        while b"\0" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError("chromium did not answer in time")
            ready, _, _ = select.select([self.from_child], [], [], left)
            if ready:
                chunk = os.read(self.from_child, 1 << 20)
                if not chunk:
                    raise BrowserError("chromium closed the DevTools pipe (crashed?)")
                self.buffer += chunk
        end = self.buffer.index(b"\0")
        message = json.loads(self.buffer[:end])
        self.buffer = self.buffer[end + 1:]
        if "id" not in message:
            self.events.setdefault(message.get("sessionId"), []).append(message)
        return message

    def call(self, method, params=None, session=None, timeout_s=None):
        wanted = self.send(method, params, session)
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        while True:
            message = self.receive(deadline)
            if message.get("id") == wanted:
                if "error" in message:
                    raise BrowserError("%s: %s" % (method, message["error"].get("message")))
                return message.get("result", {})

    def wait_event(self, session, method, timeout_s):
        deadline = time.monotonic() + timeout_s
        seen = 0
        while True:
            queue = self.events.get(session, [])
            for message in queue[seen:]:
                if message.get("method") == method:
                    return message
            seen = len(queue)
            self.receive(deadline)

    def pump(self, seconds):
        """Collects events for `seconds` (late errors, network failures)."""
        deadline = time.monotonic() + seconds
        try:
            while True:
                self.receive(deadline)
        except BrowserError as e:
            if "in time" not in str(e):
                raise

    # -- lifetime
    def close(self):
        try:
            if self.process.poll() is None:
                self.send("Browser.close")
                self.process.wait(timeout=5)
        except (BrowserError, subprocess.TimeoutExpired):
            pass
        finally:
            if self.process.poll() is None:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()
            # the renderers and helpers share the process group
            try:
                os.killpg(self.process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            for fd in (self.to_child, self.from_child):
                try:
                    os.close(fd)
                except OSError:
                    pass
            self.log.close()
            shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        # SIGTERM / SIGINT unwind through close(): no chromium, no profile left behind
        def stop(signum, frame):
            raise SystemExit(128 + signum)
        for signum in (signal.SIGTERM, signal.SIGINT):
            signal.signal(signum, stop)
        return self

    def __exit__(self, *exc):
        self.close()


class Page:
    """A tab with Runtime, Log, Network and Page events on."""

    def __init__(self, browser):
        self.browser = browser
        self.target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = browser.call("Target.attachToTarget", {"targetId": self.target, "flatten": True})["sessionId"]
        for domain in ("Runtime", "Log", "Network", "Page"):
            self.call(domain + ".enable")
        width, height = VIEWPORT
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    def call(self, method, params=None, timeout_s=None):
        return self.browser.call(method, params, self.session, timeout_s)

    def load(self, url, timeout_s=15.0):
        self.browser.events[self.session] = []
        result = self.call("Page.navigate", {"url": url})
        if result.get("errorText"):
            return result["errorText"]
        self.browser.wait_event(self.session, "Page.loadEventFired", timeout_s)
        return None

    def evaluate(self, expression, timeout_s=None):
        result = self.call("Runtime.evaluate", {"expression": expression, "awaitPromise": True,
                                                "returnByValue": True}, timeout_s)
        if "exceptionDetails" in result:
            raise BrowserError("evaluate: " + describe_exception(result["exceptionDetails"]))
        return result["result"].get("value")

    def screenshot(self):
        width, height = VIEWPORT
        clip = {"x": 0, "y": 0, "width": width, "height": height, "scale": SCREENSHOT_SCALE}
        return base64.b64decode(self.call("Page.captureScreenshot", {"format": "png", "clip": clip})["data"])

    def errors(self):
        """Console errors, exceptions, log errors and failed loads seen so far."""
        problems = []
        for m in self.browser.events.get(self.session, []):
            method, p = m.get("method"), m.get("params", {})
            if method == "Runtime.exceptionThrown":
                problems.append("uncaught exception: " + describe_exception(p.get("exceptionDetails", {})))
            elif method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
                problems.append("console.%s: %s" % (p.get("type"), text))
            elif method == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                entry = p["entry"]
                problems.append("log error (%s): %s %s" % (entry.get("source"), entry.get("text"), entry.get("url", "")))
            elif method == "Network.loadingFailed" and not p.get("canceled"):
                problems.append("failed to load: %s (%s)" % (self_url(self, p.get("requestId")), p.get("errorText")))
            elif method == "Network.responseReceived":
                status = p.get("response", {}).get("status", 0)
                if status >= 400:
                    problems.append("HTTP %d: %s" % (status, p["response"].get("url")))
        return problems

    def close(self):
        try:
            self.browser.call("Target.closeTarget", {"targetId": self.target})
        except BrowserError:
            pass


def self_url(page, request_id):
    for m in page.browser.events.get(page.session, []):
        if m.get("method") == "Network.requestWillBeSent" and m["params"].get("requestId") == request_id:
            return m["params"]["request"]["url"]
    return "request " + str(request_id)


def describe_exception(details):
    exception = details.get("exception", {})
    return exception.get("description") or details.get("text", "?")


# -- PNG: enough of the format for chromium's screenshots (8-bit, no interlace)
def decode_png(data):
    """(width, height, channels, rows) with rows a list of bytes objects."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    at, idat, header = 8, [], None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        at += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    width, height, depth, colour, _, _, interlace = header
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace:
        raise ValueError("unsupported PNG (depth %d, colour type %d, interlace %d)" % (depth, colour, interlace))
    raw = zlib.decompress(b"".join(idat))
    stride, bpp = width * channels, channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if kind == 1:  # Sub
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif kind == 2:  # Up
            line = bytearray((a + b) & 255 for a, b in zip(line, previous))
        elif kind == 3:  # Average
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + previous[i]) >> 1)) & 255
        elif kind == 4:  # Paeth
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = previous[i]
                c = previous[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def screenshot_stats(png):
    """(fraction of pixels away from the dominant colour, number of distinct colours)."""
    width, height, channels, rows = decode_png(png)
    counts = {}
    for row in rows:
        for x in range(0, width * channels, channels):
            pixel = row[x:x + min(channels, 3)]
            counts[pixel] = counts.get(pixel, 0) + 1
    dominant = max(counts, key=counts.get)
    away = sum(n for pixel, n in counts.items() if max(abs(a - b) for a, b in zip(pixel, dominant)) > COLOUR_STEP)
    return away / float(width * height), len(counts)


# -- the checks
IMAGES_JS = """Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src'))"""

VIDEO_JS = """(async () => {
  const v = document.querySelector('video');
  if (!v) return {found: false};
  const sleep = ms => new Promise(r => setTimeout(r, ms));
  const start = performance.now();
  while (v.readyState < 2 && !v.error && performance.now() - start < %(ready_ms)d) await sleep(50);
  const out = {found: true, readyState: v.readyState, width: v.videoWidth, height: v.videoHeight, duration: v.duration};
  if (v.error) { out.error = 'MediaError ' + v.error.code + ' ' + v.error.message; return out; }
  if (v.readyState < 2) return out;
  let frames = 0;
  const count = () => { frames++; v.requestVideoFrameCallback(count); };
  if (v.requestVideoFrameCallback) v.requestVideoFrameCallback(count);
  v.muted = true;
  v.currentTime = 0;
  try { await v.play(); } catch (e) { out.error = 'play() rejected: ' + e; return out; }
  const t0 = v.currentTime, w0 = performance.now();
  await sleep(%(play_ms)d);
  out.advanced = v.currentTime - t0;
  out.wall = (performance.now() - w0) / 1000;
  out.paused = v.paused;
  out.frames = v.requestVideoFrameCallback ? frames : null;
  v.pause();
  return out;
})()"""


def check_page(browser, url, expect_video=False, screenshot_path=None, video_ready_timeout_s=VIDEO_READY_TIMEOUT_S):
    """The problems of the page at `url` (see the module comment); [] = fine."""
    page = Page(browser)
    try:
        problems = []
        error = page.load(url)
        if error:
            return ["navigation failed: " + error]
        browser.pump(0.3)  # late loads and errors
        if page.evaluate("document.readyState") != "complete":
            problems.append("the page did not finish loading")
        for src in page.evaluate(IMAGES_JS):
            problems.append("image did not load: " + str(src))

        # a screenshot that is not one colour
        png = page.screenshot()
        if screenshot_path:
            with open(screenshot_path, "wb") as out:
                out.write(png)
        away, colours = screenshot_stats(png)
        if away < BLANK_FRACTION:
            problems.append("blank screenshot: %.2f %% of pixels differ from the dominant colour (%d colours)"
                            % (100 * away, colours))

        # the video plays
        if expect_video:
            v = page.evaluate(VIDEO_JS % {"ready_ms": video_ready_timeout_s * 1000, "play_ms": VIDEO_PLAY_S * 1000},
                              timeout_s=video_ready_timeout_s + VIDEO_PLAY_S + 10)
            if not v.get("found"):
                problems.append("no <video> element")
            elif v.get("error"):
                problems.append("video: " + v["error"] + " (readyState %d)" % v["readyState"])
            elif v["readyState"] < 2:
                problems.append("video: readyState %d < 2 after %.0f s" % (v["readyState"], video_ready_timeout_s))
            elif v["advanced"] < VIDEO_MIN_ADVANCE_S:
                problems.append("video: currentTime advanced %.3f s in %.2f s of playing (paused %s)"
                                % (v["advanced"], v["wall"], v["paused"]))
            elif v.get("frames") == 0:
                problems.append("video: no frame presented while playing")
            check_page.last_video = v
        browser.pump(0.2)
        problems += page.errors()
        return problems
    finally:
        page.close()


check_page.last_video = None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("urls", nargs="+", help="file:// URLs or paths")
    parser.add_argument("--video", action="store_true", help="the page must have a playing <video>")
    parser.add_argument("--screenshot", help="save the (first) page's screenshot here")
    args = parser.parse_args()
    status = 0
    with Browser() as browser:
        for i, url in enumerate(args.urls):
            if "://" not in url:
                url = "file://" + os.path.abspath(url)
            problems = check_page(browser, url, args.video, args.screenshot if i == 0 else None)
            print(("FAIL " if problems else "ok   ") + url)
            for p in problems:
                print("     " + p)
            status |= bool(problems)
    return status


if __name__ == "__main__":
    sys.exit(main())
