#!/usr/bin/env python3
"""A smoke tour of the web build (dist/) in a second engine: Firefox ESR through WebDriver.

    xvfb-run -a -s "-screen 0 1400x900x24" web/e2e/.venv/bin/python web/e2e/firefox.py

(`web/setup.sh --firefox` installs Firefox ESR, Xvfb, Mesa, geckodriver and Selenium; without a
DISPLAY the script runs itself again under xvfb-run.) Firefox is not headless: headless Firefox
finds no GL driver here, so there is no WebGL; under Xvfb with Mesa and `webgl.force-enabled`
it draws the app.

Serves dist/ itself on 127.0.0.1 (a free port). For every lesson it opens `#lesson=<id>`, waits
for the app's ready signals (those of e2e.mjs), checks that the canvas is drawn (a screenshot
with many colours), steps with Right and Left and checks the link's at= follows, and checks
that nothing was logged as an error (the page's console reaches geckodriver's log through
`devtools.console.stdout.content`; uncaught errors also come through WebDriver BiDi).
Then Your code: a student's script from a link runs in the script worker and its verdict comes
back; then stepping like a debugger: a breakpoint from a link is run to (Shift+Right), a span is
stepped out of (Up) and a click on a pixel lists the steps behind it. Last, in a headless Firefox with `webgl.disabled`, the page must explain that WebGL is
missing.
Screenshots of a few lessons go to target/e2e/firefox-<id>.png.
Env: PIXELSTEP_ROOT (project dir; default two levels up), PIXELSTEP_DIST (default $ROOT/dist),
FIREFOX (default /usr/bin/firefox-esr), GECKODRIVER (default: on PATH, else ~/.cargo/bin),
PIXELSTEP_LESSONS (a comma-separated subset of the lessons, while debugging).
Last line: "firefox: N passed, M failed"; exit code 1 when M > 0.
"""

import functools
import http.server
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = Path(os.environ.get("PIXELSTEP_ROOT") or HERE.parent.parent).resolve()
DIST = Path(os.environ.get("PIXELSTEP_DIST") or ROOT / "dist").resolve()
SHOTS = ROOT / "target" / "e2e"
FIREFOX = os.environ.get("FIREFOX", "/usr/bin/firefox-esr")
FIRST_READY_S = 60
READY_S = 30
KEY_S = 10
VIEWPORT = (1280, 800)
RIGHTS = 3

# Every lesson id, in the registry's order, from `pixelstep list`: the browser tests' one
# source (harness.mjs asks the same way; cargo builds the binary first if it is not built).
def lessons_of_the_app():
    out = subprocess.run(
        ["cargo", "run", "--quiet", "--locked", "--bin", "pixelstep", "--", "list"],
        cwd=ROOT, capture_output=True, text=True, timeout=1800, check=True,
    )
    return [line.split()[0] for line in out.stdout.splitlines() if line.strip()]


SCREENSHOTS = {"dda-line", "triangle-fill", "raytrace"}

# geckodriver's log holds Firefox's stdout: the page's console (devtools.console.stdout.content:
# `console.warn: "ERROR: [pixelstep] ..."`, eframe logs errors with console.warn; the content's
# arguments are printed quoted, Firefox's own consoles print a prefix such as `RSLoader:`), its
# uncaught errors (`JavaScript error: http://127.0.0.1:PORT/...`) and its engine warnings
# (`JavaScript warning: ...`), among Firefox's own chatter.
ERROR_WORDS = re.compile(r"error|panicked|failed to start", re.I)
PAGE_CONSOLE = re.compile(r'^console\.(error|warn|log|info|debug): "')

WARNED = set()

MIME = {
    ".html": "text/html; charset=utf-8",
    ".js": "text/javascript; charset=utf-8",
    ".mjs": "text/javascript; charset=utf-8",
    ".wasm": "application/wasm",
    ".css": "text/css; charset=utf-8",
    ".png": "image/png",
    ".svg": "image/svg+xml",
    ".ico": "image/x-icon",
    ".json": "application/json",
    ".webmanifest": "application/manifest+json",
}

# ---- assertions ----------------------------------------------------------------------------------
passed = 0
failed = 0


def ok(name, cond, detail=""):
    global passed, failed
    if cond:
        passed += 1
        print(f"  ok    {name}", flush=True)
    else:
        failed += 1
        print(f"  FAIL  {name}{': ' + detail if detail else ''}", flush=True)
    return bool(cond)


def check(name, fn):
    """Runs fn: None or True passes, False or a string (the detail) fails, so does an exception."""
    try:
        res = fn()
    except Exception as e:  # noqa: BLE001 (any failure is the check's)
        msg = str(e).strip().splitlines()
        return ok(name, False, f"{type(e).__name__}: {msg[0] if msg else ''}")
    return ok(name, res is None or res is True, "condition false" if res is False else str(res))


# ---- static server -------------------------------------------------------------------------------
# A module the test adds to the page: it copies Your code's state, the debugger's and the layout
# into the page's DOM, where WebDriver reads them (a script WebDriver runs imports the app's
# module afresh, uninitialised).
PROBE_JS = """
const m = await import('./pixelstep.js');
setInterval(() => {
  const d = document.documentElement.dataset;
  d.yours = m.pixelstep_your_code();
  d.debug = m.pixelstep_debug();
  d.layout = m.pixelstep_layout();
}, 100);
"""

# Adds the probe (PROBE_JS) to the page.
ADD_PROBE_JS = ("const s = document.createElement('script'); s.type = 'module'; s.src = '/__probe.js';"
                "document.head.appendChild(s);")


class Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, **MIME}
    bad = []  # requests answered with 4xx/5xx

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        super().end_headers()

    def do_GET(self):  # noqa: N802 (the name http.server calls)
        if self.path != "/__probe.js":
            return super().do_GET()
        body = PROBE_JS.encode()
        self.send_response(200)
        self.send_header("Content-Type", "text/javascript; charset=utf-8")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)
        return None

    def log_request(self, code="-", size="-"):
        if isinstance(code, int) and code >= 400 or str(code).startswith(("4", "5")):
            Handler.bad.append(f"{self.path} (HTTP {code})")

    def log_message(self, *args):
        pass


def start_server():
    handler = functools.partial(Handler, directory=str(DIST))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    server.daemon_threads = True
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


# ---- PNG -----------------------------------------------------------------------------------------
def sampled_colours(png, every=8):
    """The colours of an 8-bit RGB/RGBA non-interlaced PNG, sampled every `every` pixels each way."""
    if png[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    at, idat = 8, []
    width = height = channels = 0
    while at < len(png):
        (length,) = struct.unpack(">I", png[at:at + 4])
        kind = png[at + 4:at + 8]
        data = png[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", data)
            if depth != 8 or interlace != 0:
                raise ValueError(f"PNG depth {depth}, interlace {interlace}")
            channels = {2: 3, 6: 4}.get(colour)
            if not channels:
                raise ValueError(f"PNG colour type {colour}")
        elif kind == b"IDAT":
            idat.append(data)
        at += 12 + length
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    prev = bytearray(stride)
    seen = set()
    for y in range(height):
        start = y * (stride + 1)
        filt = raw[start]
        line = bytearray(raw[start + 1:start + 1 + stride])
        if filt == 1:
            for i in range(channels, stride):
                line[i] = (line[i] + line[i - channels]) & 255
        elif filt == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif filt == 3:
            for i in range(stride):
                a = line[i - channels] if i >= channels else 0
                line[i] = (line[i] + ((a + prev[i]) >> 1)) & 255
        elif filt == 4:
            for i in range(stride):
                a = line[i - channels] if i >= channels else 0
                b = prev[i]
                c = prev[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        if y % every == 0:
            for x in range(0, width, every):
                i = x * channels
                seen.add(bytes(line[i:i + 3]))
        prev = line
    return len(seen), width, height


# ---- the browser ---------------------------------------------------------------------------------
def geckodriver_path():
    found = os.environ.get("GECKODRIVER") or shutil.which("geckodriver")
    if not found:
        cargo = Path.home() / ".cargo" / "bin" / "geckodriver"
        found = str(cargo) if cargo.exists() else None
    if not found:
        raise RuntimeError("no geckodriver: run `bash web/setup.sh --firefox`")
    return found


def start_firefox(log_path):
    from selenium import webdriver
    from selenium.webdriver.firefox.options import Options
    from selenium.webdriver.firefox.service import Service

    opts = Options()
    opts.binary_location = FIREFOX
    opts.enable_bidi = True  # uncaught page errors as events (WebDriver BiDi)
    prefs = {
        "webgl.force-enabled": True,
        "devtools.console.stdout.content": True,
        # Quiet: no first-run pages, updates, telemetry or other network chatter.
        "browser.shell.checkDefaultBrowser": False,
        "browser.startup.homepage_override.mstone": "ignore",
        "browser.aboutwelcome.enabled": False,
        "app.update.auto": False,
        "app.update.enabled": False,
        "datareporting.policy.dataSubmissionEnabled": False,
        "datareporting.healthreport.uploadEnabled": False,
        "toolkit.telemetry.enabled": False,
        "browser.safebrowsing.malware.enabled": False,
        "browser.safebrowsing.phishing.enabled": False,
        "network.captive-portal-service.enabled": False,
        "network.connectivity-service.enabled": False,
        "extensions.update.enabled": False,
        "browser.newtabpage.enabled": False,
    }
    for k, v in prefs.items():
        opts.set_preference(k, v)
    service = Service(executable_path=geckodriver_path(), log_output=str(log_path), service_args=["--log", "info"])
    driver = webdriver.Firefox(options=opts, service=service)
    # The page's viewport as e2e.mjs's (1280x800): the window is that plus Firefox's toolbars.
    driver.set_window_rect(0, 0, *VIEWPORT)
    inner = driver.execute_script("return [innerWidth, innerHeight];")
    driver.set_window_rect(0, 0, 2 * VIEWPORT[0] - inner[0], 2 * VIEWPORT[1] - inner[1])
    return driver


def wait_for(fn, timeout, every=0.1, what="condition"):
    deadline = time.monotonic() + timeout
    while True:
        last = fn()
        if last:
            return last
        if time.monotonic() > deadline:
            raise TimeoutError(f"{what} not met within {timeout} s")
        time.sleep(every)


READY_JS = """
const c = document.getElementById('pixelstep_canvas');
return /[#&]at=/.test(location.hash) && !document.getElementById('pixelstep_status') &&
  c !== null && !(c.width === 300 && c.height === 150);
"""
STEP_JS = "const s = new URLSearchParams(location.hash.slice(1)).get('at'); return s === null ? null : Number(s) - 1;"
PARAM_JS = "return new URLSearchParams(location.hash.slice(1)).get(arguments[0]);"
STATUS_JS = "const s = document.getElementById('pixelstep_status'); return s ? s.innerText : null;"


class Log:
    """geckodriver's log, read from where the last look stopped."""

    def __init__(self, path):
        self.path = path
        self.at = 0

    def new_lines(self):
        try:
            with open(self.path, "rb") as f:
                f.seek(self.at)
                data = f.read()
        except FileNotFoundError:
            return []
        # Only whole lines; the rest is read next time.
        end = data.rfind(b"\n") + 1
        self.at += end
        return data[:end].decode("utf-8", "replace").splitlines()


class Events:
    """The page's console errors and warnings and its uncaught errors, from WebDriver BiDi."""

    def __init__(self):
        self.js, self.console = [], []

    def clear(self):
        del self.js[:], self.console[:]

    def on_js(self, e):
        self.js.append(str(getattr(e, "text", e)))

    def on_console(self, e):
        if getattr(e, "level", "") in ("error", "warn"):
            self.console.append(f"console.{e.level}: {getattr(e, 'text', e)}")

    def errors(self):
        return self.js + self.console


def page_lines(lines, base):
    """(errors, warnings): the log lines from the page that name an error, and its engine warnings."""
    errors, warnings = [], []
    for line in lines:
        if line.startswith(f"JavaScript error: {base}/") or (PAGE_CONSOLE.match(line) and ERROR_WORDS.search(line)):
            errors.append(line)
        elif re.search(r"panicked at|failed to start", line):
            errors.append(line)
        elif line.startswith(f"JavaScript warning: {base}/"):
            warnings.append(line)
    return errors, warnings


def tour_lesson(driver, base, lesson, first, log, events):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    # A fresh load each time (a hash-only change would keep the page and not restart the app).
    driver.get("about:blank")
    log.new_lines()
    events.clear()
    bad_before = len(Handler.bad)
    t0 = time.monotonic()
    driver.get(f"{base}/#lesson={lesson}")
    timeout = FIRST_READY_S if first else READY_S

    def ready():
        try:
            wait_for(lambda: driver.execute_script(READY_JS), timeout, what="ready signals")
        except TimeoutError:
            status = driver.execute_script(STATUS_JS)
            errs = page_lines(log.new_lines(), base)[0] + events.errors()
            return f"not ready after {timeout} s; status {status!r}; {' | '.join(errs[:3]) or 'nothing logged'}"
        print(f"  firefox: {lesson} ready after {time.monotonic() - t0:.1f} s", flush=True)
        return None

    if not check(f"{lesson}: app starts (status gone, canvas sized, hash has at=)", ready):
        path = SHOTS / f"firefox-{lesson}-failed.png"
        driver.save_screenshot(str(path))
        print(f"  firefox: screenshot of the failure in {path}", flush=True)
        check(f"{lesson}: nothing logged as an error", lambda: " | ".join(page_lines(log.new_lines(), base)[0] + events.errors())[:600] or None)
        return

    check(f"{lesson}: hash keeps lesson={lesson}",
          lambda: (driver.execute_script(PARAM_JS, "lesson") == lesson) or f"lesson={driver.execute_script(PARAM_JS, 'lesson')}")
    canvas = driver.find_element(By.ID, "pixelstep_canvas")

    def drawn():
        # A couple of frames after the first, so that the frame is not the very first one.
        driver.execute_async_script(
            "const done = arguments[0]; requestAnimationFrame(() => requestAnimationFrame(() => done()));")
        png = canvas.screenshot_as_png
        n, w, h = sampled_colours(png)
        if w < 200 or h < 150:
            return f"canvas screenshot {w}x{h}"
        return n >= 12 or f"{n} colours sampled in {w}x{h}"

    check(f"{lesson}: the frame is drawn (many colours in a screenshot of the canvas)", drawn)

    def focused():
        driver.execute_script("document.getElementById('pixelstep_canvas').focus();")
        active = driver.execute_script("return document.activeElement ? document.activeElement.id : null;")
        return active == "pixelstep_canvas" or f"focused element is {active!r}"

    check(f"{lesson}: canvas focused", focused)
    if first:
        check(f"{lesson}: the app draws with WebGL 2 (not eframe's WebGL 1 fallback)",
              lambda: driver.execute_script(
                  "return document.getElementById('pixelstep_canvas').getContext('webgl2') !== null;") or
              "the canvas has no webgl2 context")

    def press(key, expect):
        before = driver.execute_script(STEP_JS)
        ActionChains(driver).send_keys(key).perform()
        try:
            after = wait_for(lambda: (lambda s: s if s is not None and s != before else None)(driver.execute_script(STEP_JS)),
                             KEY_S, every=0.05, what="step change")
        except TimeoutError:
            return f"step stayed {before}"
        return after == expect(before) or f"step {before} -> {after}"

    start = driver.execute_script(STEP_JS)
    for i in range(1, RIGHTS + 1):
        check(f"{lesson}: ArrowRight #{i} -> step {start + i}", lambda: press(Keys.ARROW_RIGHT, lambda b: b + 1))
    check(f"{lesson}: ArrowLeft -> step {start + RIGHTS - 1}", lambda: press(Keys.ARROW_LEFT, lambda b: b - 1))
    if lesson in SCREENSHOTS:
        driver.save_screenshot(str(SHOTS / f"firefox-{lesson}.png"))

    # The errors: the page's console and uncaught errors since it was opened, failed requests.
    time.sleep(0.2)
    errs, warnings = page_lines(log.new_lines(), base)
    for w in dict.fromkeys(warnings):
        # Engine warnings (not the page's console): reported once, not failures. glow asks for
        # every supported extension, WEBGL_debug_renderer_info among them, which Firefox deprecates.
        if w not in WARNED:
            WARNED.add(w)
            print(f"  firefox: {lesson}: Firefox warned (reported once, not a failure): "
                  f"{w[len('JavaScript warning: '):][:300]}", flush=True)
    check(f"{lesson}: nothing logged as an error in geckodriver's log (console, panics)", lambda: " | ".join(errs)[:600] or None)
    check(f"{lesson}: no console errors or warnings (WebDriver BiDi)", lambda: " | ".join(events.console)[:600] or None)
    check(f"{lesson}: no uncaught JavaScript errors (WebDriver BiDi)", lambda: " | ".join(events.js)[:600] or None)
    check(f"{lesson}: no failed requests", lambda: " | ".join(Handler.bad[bad_before:]) or None)


def your_code(driver, base, events):
    """Your code in Firefox: a student's DDA with one line broken, from a link, runs in the
    script worker (a module worker) and the first difference comes back."""
    import base64
    solution = (ROOT / "src/student/solutions/dda-line.rhai").read_text()
    broken = solution.replace("while q[i] < end {", "while q[i] <= end {")
    packer = zlib.compressobj(9, zlib.DEFLATED, -15)
    packed = base64.urlsafe_b64encode(packer.compress(broken.encode()) + packer.flush()).decode().rstrip("=")
    events.clear()
    driver.get(f"{base}/#lesson=dda-line&x1=17&yours=1&code={packed}")
    wait_for(lambda: driver.execute_script(READY_JS), READY_S, what="ready signals")
    driver.execute_script(ADD_PROBE_JS)

    def verdict():
        import json
        text = driver.execute_script("return document.documentElement.dataset.yours || '';")
        state = json.loads(text) if text and text.startswith("{") else {}
        v = state.get("verdict")
        return v if v and not state.get("running") else None

    def differs():
        v = wait_for(verdict, READY_S, what="the verdict on the student's code")
        return (v.get("verdict") == "differs" and v.get("pixel") == [17, 9]) or str(v)

    check("your code: a student's broken DDA runs in the worker and its first difference comes back", differs)
    driver.save_screenshot(str(SHOTS / "firefox-yours.png"))
    check("your code: no errors in the console", lambda: not events.errors() or "; ".join(events.errors()[:3]))


def probed(driver, name):
    """What the probe copied last from `pixelstep_<name>` (a dict; empty before the first)."""
    import json
    text = driver.execute_script(f"return document.documentElement.dataset.{name} || '';")
    return json.loads(text) if text and text.startswith("{") else {}


def stepping(driver, base, events):
    """Stepping like a debugger in Firefox: the triangle fill with a breakpoint on line 15 from
    the link; Shift+Right runs to it, Up steps out of the span, a click on a pixel lists the
    steps behind it."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    driver.get("about:blank")
    events.clear()
    driver.get(f"{base}/#lesson=triangle-fill&step=0&bp=15")
    wait_for(lambda: driver.execute_script(READY_JS), READY_S, what="ready signals")
    driver.execute_script(ADD_PROBE_JS)
    wait_for(lambda: probed(driver, "debug").get("bp") == "15" or None, READY_S, what="the probe")
    driver.execute_script("document.getElementById('pixelstep_canvas').focus();")

    def debug_until(test, what):
        return wait_for(lambda: (lambda d: d if test(d) else None)(probed(driver, "debug")), KEY_S, every=0.05, what=what)

    def run_to():
        ActionChains(driver).key_down(Keys.SHIFT).send_keys(Keys.ARROW_RIGHT).key_up(Keys.SHIFT).perform()
        d = debug_until(lambda d: d.get("line") == 15, "line 15")
        return d.get("step") == 9 or str(d)

    def out():
        ActionChains(driver).send_keys(Keys.ARROW_UP).perform()
        d = debug_until(lambda d: d.get("line") == 6, "line 6")
        return d.get("step") == 15 or str(d)

    def why():
        places = probed(driver, "layout").get("places", [])
        first = next(p for p in places if p["name"] == "grid pixel 0 0")
        last = next(p for p in places if p["name"].startswith("grid pixel ") and p is not first)
        lx, ly = (int(v) for v in last["name"].split()[2:])
        centre = lambda p: (p["rect"][0] + p["rect"][2] / 2, p["rect"][1] + p["rect"][3] / 2)
        (ax, ay), (bx, by) = centre(first), centre(last)
        x, y = ax + (bx - ax) * 8 / lx, ay + (by - ay) * 5 / ly
        canvas = driver.find_element(By.ID, "pixelstep_canvas")
        r = canvas.rect
        ActionChains(driver).move_to_element_with_offset(
            canvas, int(x - r["width"] / 2), int(y - r["height"] / 2)).click().perform()
        d = debug_until(lambda d: (d.get("why") or {}).get("pixel") == [8, 5], "the list for pixel (8, 5)")
        steps = d["why"]["steps"]
        return any(role == "writes it" for _, _, role in steps) or str(steps)

    check("stepping: Shift+Right runs to the breakpoint on line 15 (step 10)", run_to)
    check("stepping: Up steps out of the span to the next row (step 16, line 6)", out)
    check("stepping: a click on pixel (8, 5) lists the steps that wrote it", why)
    time.sleep(0.5)  # (the list's window is laid out in a frame of its own before it shows)
    driver.save_screenshot(str(SHOTS / "firefox-stepping.png"))
    check("stepping: no errors in the console", lambda: not events.errors() or "; ".join(events.errors()[:3]))


def without_webgl(base):
    """Firefox with WebGL turned off (about:config webgl.disabled): the page must say so and how
    to turn it on (web/boot.js), not stay blank, and not download the wasm. Headless: no need to
    draw."""
    from selenium import webdriver
    from selenium.webdriver.firefox.options import Options
    from selenium.webdriver.firefox.service import Service

    opts = Options()
    opts.binary_location = FIREFOX
    opts.add_argument("-headless")
    opts.set_preference("webgl.disabled", True)
    log_path = Path(os.devnull)
    driver = webdriver.Firefox(options=opts, service=Service(executable_path=geckodriver_path(), log_output=str(log_path)))
    try:
        driver.set_window_rect(0, 0, *VIEWPORT)
        driver.get(f"{base}/#lesson=circle")
        gl = driver.execute_script(
            "return ['webgl2', 'webgl'].some((k) => document.createElement('canvas').getContext(k) !== null);")
        ok("webgl.disabled: no webgl2 or webgl context", not gl, "getContext gave a context")

        def message():
            text = wait_for(lambda: driver.execute_script(
                "const s = document.getElementById('pixelstep_status');"
                "return s && s.classList.contains('message') && s.getBoundingClientRect().height > 0 ? s.innerText : null;"),
                READY_S, what="the no-WebGL message")
            wasm = driver.execute_script(
                "return performance.getEntriesByType('resource').some((e) => e.name.endsWith('.wasm'));")
            return (("WebGL 2" in text and "hardware acceleration" in text and "cargo run --release" in text and not wasm)
                    or f"wasm requested: {wasm}; {text[:200]!r}")

        check("webgl.disabled: the page explains what is missing and how to turn it on, no wasm loaded", message)
        driver.save_screenshot(str(SHOTS / "firefox-nowebgl.png"))
    finally:
        driver.quit()


def main():
    if not (DIST / "index.html").is_file():
        ok("dist/index.html exists", False, f"{DIST}/index.html missing: run web/build.sh first")
        return
    SHOTS.mkdir(parents=True, exist_ok=True)

    lessons = lessons_of_the_app()
    ok("lessons: `pixelstep list` names them", len(lessons) > 1, str(lessons))

    server = start_server()
    base = f"http://127.0.0.1:{server.server_address[1]}"
    print(f"firefox: serving {DIST} at {base}", flush=True)
    tmp = Path(tempfile.mkdtemp(prefix="pixelstep-firefox-"))
    log_path = tmp / "geckodriver.log"
    t0 = time.monotonic()
    driver = None
    try:
        driver = start_firefox(log_path)
        caps = driver.capabilities
        print(f"firefox: {caps.get('browserName')} {caps.get('browserVersion')}, geckodriver log {log_path}", flush=True)
        events = Events()
        driver.script.add_javascript_error_handler(events.on_js)
        driver.script.add_console_message_handler(events.on_console)
        log = Log(log_path)
        webgl = driver.execute_script("return [!!document.createElement('canvas').getContext('webgl2')];")
        print(f"  firefox: about:blank webgl2 {webgl}", flush=True)
        only = [x for x in os.environ.get("PIXELSTEP_LESSONS", "").split(",") if x]
        for n, lesson in enumerate(only or lessons):
            try:
                tour_lesson(driver, base, lesson, n == 0, log, events)
            except Exception as e:  # noqa: BLE001
                ok(f"{lesson}: tour", False, f"{type(e).__name__}: {str(e).strip().splitlines()[0] if str(e).strip() else ''}")
        try:
            your_code(driver, base, events)
        except Exception as e:  # noqa: BLE001
            ok("your code: in Firefox", False, f"{type(e).__name__}: {str(e).strip().splitlines()[0] if str(e).strip() else ''}")
        try:
            stepping(driver, base, events)
        except Exception as e:  # noqa: BLE001
            ok("stepping: in Firefox", False, f"{type(e).__name__}: {str(e).strip().splitlines()[0] if str(e).strip() else ''}")
        driver.quit()
        driver = None
        try:
            without_webgl(base)
        except Exception as e:  # noqa: BLE001
            ok("webgl.disabled: the page explains", False, f"{type(e).__name__}: {e}")
    finally:
        if driver is not None:
            driver.quit()
        server.shutdown()
    print(f"firefox: screenshots in {SHOTS}, {time.monotonic() - t0:.1f} s in the browser", flush=True)
    if failed == 0:
        shutil.rmtree(tmp, ignore_errors=True)
    else:
        print(f"firefox: geckodriver's log kept in {log_path}", flush=True)


def under_x():
    """Runs this script again under xvfb-run when there is no X display."""
    if os.environ.get("DISPLAY") or os.environ.get("PIXELSTEP_UNDER_XVFB"):
        return
    xvfb = shutil.which("xvfb-run")
    if not xvfb:
        print("firefox: no DISPLAY and no xvfb-run: run `bash web/setup.sh --firefox`", flush=True)
        sys.exit(1)
    env = {**os.environ, "PIXELSTEP_UNDER_XVFB": "1"}
    cmd = [xvfb, "-a", "-s", "-screen 0 1400x900x24", sys.executable, str(Path(__file__).resolve()), *sys.argv[1:]]
    sys.exit(subprocess.run(cmd, env=env, check=False).returncode)


if __name__ == "__main__":
    under_x()
    started = time.monotonic()
    try:
        main()
    except Exception as e:  # noqa: BLE001
        ok("firefox run", False, f"{type(e).__name__}: {e}")
    print(f"firefox: the tour took {time.monotonic() - started:.0f} s", flush=True)
    print(f"firefox: {passed} passed, {failed} failed", flush=True)
    sys.exit(1 if failed else 0)
