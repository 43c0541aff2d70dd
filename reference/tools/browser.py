"""The page in headless Chromium (Debian's package, SwiftShader's WebGL2), driven by Playwright."""
import base64
import os
import shutil
import zlib
from pathlib import Path

import numpy as np

from .server import BackgroundServer

CHROMIUM = "/usr/bin/chromium"
# WebGL2 in SwiftShader and the page composited in software: what Chromium does on a machine without
# a GPU, where a student's laptop often is. Compositing the page in SwiftShader as well cost the GPU
# process seven times the processor time of software compositing (a lesson walked at 1920x1080).
CHROMIUM_ARGS = ["--headless=new", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-gpu-compositing", "--no-sandbox", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run", "--disable-quic"]


class BrowserError(RuntimeError):
    pass


def canvas_pixels(page):
    """(h, w, 4) uint8 of the explorer's canvas in that Playwright page as its store is now, row 0
    at the top (the test hook's readPixels, which sends it deflated)."""
    px = page.evaluate("window.lightingExplorer.readPixels()")
    data = np.frombuffer(zlib.decompress(base64.b64decode(px["deflated"]), -15), np.uint8)
    return data.reshape(px["height"], px["width"], 4).copy()


# Where a Browser adds a line "PID COUNT", the pages it loaded, when it closes (tests/conftest.py sets
# it, so that the suite's summary counts the loads of build.py commands run as processes too).
LOADS_FILE = "LIGHTING_PAGE_LOADS"


# Run before the page's own scripts at each load of the tests' tab: no language remembered.
FIRST_VISIT = "try { localStorage.removeItem('lighting-explorer.lang'); } catch (e) { /* no storage */ }"


class Browser:
    """`with Browser(scenes_dir) as b: b.render("NAME.json")`; collects console errors. The page
    finds scenes_dir at scenes/, so a mesh file a scene names relative to itself is served too.
    keep: path prefixes the browser may keep between pages (server.KEPT_BY_TESTS in a test session,
    where each test opens the page afresh); by default it fetches everything every time."""

    def __init__(self, scenes_dir, keep=()):
        self.scenes_dir = Path(scenes_dir)
        self.keep = keep
        self.console_errors = []
        self.loads = 0          # documents loaded from a server (about:blank not counted), in every tab

    def __enter__(self):
        from playwright.sync_api import sync_playwright
        exe = shutil.which("chromium") or CHROMIUM
        self._server = BackgroundServer(self.scenes_dir, keep=self.keep)
        self.url = self._server.__enter__()
        self._pw = sync_playwright().start()
        self._browser = self._pw.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
        # The page opens in the browser's language (ui/i18n.js preferredLanguage): the tests' browser is
        # an Italian one, as the lecture's class, and forgets a language chosen on an earlier load, so
        # that every test opens the page as a first visit does (tests/test_italian.py checks both).
        self.page = self._browser.new_page(locale="it-IT")
        self.page.add_init_script(FIRST_VISIT)
        self._count_loads(self.page)
        self.page.on("console", lambda m: m.type == "error" and self.console_errors.append(m.text))
        self.page.on("pageerror", lambda e: self.console_errors.append(str(e)))
        return self

    def __exit__(self, *exc):
        self._browser.close()
        self._pw.stop()
        self._server.__exit__(*exc)
        if os.environ.get(LOADS_FILE):
            with open(os.environ[LOADS_FILE], "a") as f:
                f.write(f"{os.getpid()} {self.loads}\n")

    def _count_loads(self, page):
        """Count each document `page` loads from a server (its load event; about:blank is not one)."""
        page.on("load", lambda p: setattr(self, "loads", self.loads + p.url.startswith("http")))

    def new_context(self, **options):
        """A fresh browser context (its own pages, storage and init scripts) in the same Chromium:
        for a test that must change what the page finds before it starts. The caller closes it."""
        context = self._browser.new_context(**{"locale": "it-IT", **options})
        context.on("page", self._count_loads)
        return context

    def open(self, scene_file=None, timeout_ms=60000):
        """Load index.html?scene=scenes/<scene_file> (or ?scene=<scene_file> where it names a
        folder of web/: lesson/01-lambert.json) and wait until it has drawn (or failed)."""
        query = ""
        if scene_file:
            query = f"?scene={scene_file}" if "/" in scene_file.split("#")[0] else f"?scene=scenes/{scene_file}"
        self.page.goto(self.url + "index.html" + query)
        self.page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready",
                                    timeout=timeout_ms)
        return self.page.evaluate("window.lightingExplorer.error")

    def render(self, scene_file):
        """(h, w, 4) uint8, row 0 at the top, of the page's canvas for that scene."""
        error = self.open(scene_file)
        if error:
            raise BrowserError(error)
        return self.pixels()

    def pixels(self):
        """(h, w, 4) uint8 of the page's canvas as it is now, row 0 at the top."""
        return canvas_pixels(self.page)

    def renderer_info(self):
        return self.page.evaluate("""() => { const gl = document.createElement('canvas').getContext('webgl2');
            const ext = gl.getExtension('WEBGL_debug_renderer_info');
            return ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER); }""")
