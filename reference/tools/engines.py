"""The page in Firefox ESR (geckodriver) and in WebKitGTK (WebKitWebDriver + MiniBrowser, WebKit
being Safari's engine), driven by Selenium under an Xvfb display: both need an X display for
WebGL2 (Firefox even in its -headless mode), and both draw it with Mesa's llvmpipe.

Set-up (build.py test does it): Debian's firefox-esr, webkit2gtk-driver and xvfb; geckodriver
built once by `cargo install` into ~/.cache/lighting-explorer/geckodriver/ (outside the clone, so
that a fresh clone, as CI's, finds it built).

Console errors: classic WebDriver reads no console in these engines, so the test server serves
index.html with CAPTURE first in its head (nothing else changes): every console.error, uncaught
exception, unhandled rejection and failed resource load lands in window.__engineErrors."""
import base64
import os
import subprocess
import time
import zlib
from pathlib import Path

import numpy as np

from ..paths import WEB
from .server import KEPT_BY_TESTS, BackgroundServer, Handler

GECKODRIVER_PIN = "0.37.1"
GECKODRIVER_ROOT = Path.home() / ".cache" / "lighting-explorer" / "geckodriver"
GECKODRIVER = GECKODRIVER_ROOT / "bin" / "geckodriver"
FIREFOX = "/usr/bin/firefox-esr"
WEBKIT_DRIVER = "/usr/bin/WebKitWebDriver"
MINIBROWSER = "/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser"
ENGINES = ("firefox", "webkit")

CAPTURE = """<script>(() => {
  const errors = window.__engineErrors = [];
  const error = console.error.bind(console);
  console.error = (...a) => { errors.push(a.map(String).join(" ")); error(...a); };
  addEventListener("error", (e) => errors.push(e.message || `failed to load ${e.target.src || e.target.href}`), true);
  addEventListener("unhandledrejection", (e) => errors.push(`unhandled rejection: ${e.reason}`));
})();</script>"""


class CapturingHandler(Handler):
    """The project's static handler; index.html gets CAPTURE first in its head."""

    def do_GET(self):
        if self.path.split("?")[0].split("#")[0] not in ("/", "/index.html"):
            return super().do_GET()
        body = (WEB / "index.html").read_text("utf-8").replace("<head>", "<head>" + CAPTURE, 1).encode()
        self.send_response(200)
        self.send_header("Content-Type", "text/html; charset=utf-8")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)


class Xvfb:
    """`with Xvfb() as display:` an X server on a free display number, stopped at the end."""

    def __enter__(self):
        read, write = os.pipe()
        self.proc = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1920x1080x24",
                                      "-nolisten", "tcp"], pass_fds=(write,), stderr=subprocess.DEVNULL)
        os.close(write)
        with os.fdopen(read) as f:
            number = f.readline().strip()
        if not number:
            raise RuntimeError("Xvfb did not start")
        return f":{number}"

    def __exit__(self, *exc):
        self.proc.terminate()
        self.proc.wait(10)


def start_driver(engine, display):
    """A Selenium driver for `engine` ("firefox" or "webkit") on the X display `display`."""
    from selenium import webdriver
    env = {**os.environ, "DISPLAY": display}
    if engine == "firefox":
        from selenium.webdriver.firefox.options import Options
        from selenium.webdriver.firefox.service import Service
        options = Options()
        options.binary_location = FIREFOX
        options.set_preference("webgl.force-enabled", True)
        return webdriver.Firefox(options=options, service=Service(str(GECKODRIVER), env=env))
    from selenium.webdriver.webkitgtk.options import Options
    from selenium.webdriver.webkitgtk.service import Service
    options = Options()
    options.binary_location = MINIBROWSER
    options.add_argument("--automation")
    return webdriver.WebKitGTK(options=options, service=Service(WEBKIT_DRIVER, env=env))


class EnginePage:
    """`with EnginePage("firefox", display) as p:` the page served by CapturingHandler in that
    engine; `p.driver` is Selenium's driver."""

    def __init__(self, engine, display):
        self.engine, self.display = engine, display

    def __enter__(self):
        self._server = BackgroundServer(handler=lambda *a, **k: CapturingHandler(*a, quiet=True, keep=KEPT_BY_TESTS, **k))
        self.url = self._server.__enter__()
        try:
            self.driver = start_driver(self.engine, self.display)
        except Exception:
            self._server.__exit__(None, None, None)
            raise
        self.driver.set_script_timeout(120)
        return self

    def __exit__(self, *exc):
        self.driver.quit()
        self._server.__exit__(*exc)

    def js(self, script, *args):
        return self.driver.execute_script(script, *args)

    def wait(self, condition, timeout=120):
        """Wait until the JS expression `condition` is true."""
        end = time.monotonic() + timeout
        while not self.js(f"return !!({condition})"):
            if time.monotonic() > end:
                raise TimeoutError(f"{self.engine}: not {condition} after {timeout} s")
            time.sleep(0.05)

    def open(self, address=""):
        """Load index.html + address as a new document and wait until it has drawn (or failed)."""
        self.driver.get("about:blank")
        self.driver.get(self.url + "index.html" + address)
        self.wait("window.lightingExplorer && window.lightingExplorer.ready")
        return self.js("return window.lightingExplorer.error")

    def hook(self, name):
        return self.js(f"return window.lightingExplorer.{name}")

    def errors(self):
        """The console errors since the last call (and clears them)."""
        return self.js("const e = window.__engineErrors || []; return e.splice(0, e.length)")

    def set_hash(self, hash_):
        """location.hash = hash_, waiting for the page's own hashchange handler to have run."""
        self.driver.execute_async_script("""const [h, done] = arguments;
            window.addEventListener("hashchange", () => setTimeout(done, 0), { once: true });
            location.hash = h;""", hash_)

    def pixels(self):
        """(h, w, 4) uint8 of the page's canvas as its store is now, row 0 at the top."""
        px = self.driver.execute_async_script(
            "const done = arguments[0]; window.lightingExplorer.readPixels().then(done, (e) => done(String(e)))")
        if isinstance(px, str):
            raise RuntimeError(f"{self.engine}: readPixels failed: {px}")
        data = np.frombuffer(zlib.decompress(base64.b64decode(px["deflated"]), -15), np.uint8)
        return data.reshape(px["height"], px["width"], 4).copy()


def ensure_geckodriver(run):
    """Build geckodriver GECKODRIVER_PIN into GECKODRIVER_ROOT unless it is there (8-18 minutes,
    once per machine); run(cmd) -> exit status. Returns whether it is there now."""
    if GECKODRIVER.exists():
        return True
    return run(["cargo", "install", "--locked", "geckodriver", "--version", GECKODRIVER_PIN,
                "--root", GECKODRIVER_ROOT]) == 0 and GECKODRIVER.exists()
