"""The static server of the page (stdlib only, so that `build.py serve` needs nothing installed).

/            -> web/, as any static host serves it: the golden scenes are web/scenes/ and the
                lesson web/lesson/, so index.html?scene=scenes/NAME.json opens a golden scene
                with nothing of this server's own.
/scenes/...  -> another folder of scene files, only where one is given (the bench's study
                scenes, tests/studies/): a tool's convenience, never the page's.
"""
import functools
import http.server
import sys
import threading
from pathlib import Path
from urllib.parse import unquote, urlsplit

from ..paths import SCENES, WEB

# What a test session's browser may keep from one page to the next: the page's own code and data,
# which nothing changes while tests run (not index.html, nor the scenes and meshes tests write).
# `build.py serve` keeps nothing, so that a maintainer's shader edit shows at once.
KEPT_BY_TESTS = ("/js/", "/shaders/", "/data/", "/lesson/", "/style.css", "/layout.css")


class Handler(http.server.SimpleHTTPRequestHandler):
    # Connections kept open between requests, as any static host keeps them: the page asks for its
    # eighty files at once, and HTTP/1.0's connection per file cost the first frame tens of ms.
    protocol_version = "HTTP/1.1"
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                      ".js": "text/javascript", ".glsl": "text/plain; charset=utf-8",
                      ".json": "application/json", ".tsv": "text/tab-separated-values; charset=utf-8",
                      ".txt": "text/plain; charset=utf-8"}

    def __init__(self, *args, scenes_dir=SCENES, quiet=False, keep=(), **kwargs):
        self.scenes_dir = Path(scenes_dir)
        self.quiet = quiet
        self.keep = keep     # path prefixes a browser may keep for an hour
        super().__init__(*args, directory=str(WEB), **kwargs)

    def translate_path(self, path):
        p = unquote(urlsplit(path).path)
        if p.startswith("/scenes/") and self.scenes_dir != SCENES:
            rel = Path(p[len("/scenes/"):])
            if ".." in rel.parts:
                return str(self.scenes_dir / "__denied__")
            return str(self.scenes_dir / rel)
        return super().translate_path(path)

    def end_headers(self):
        kept = self.keep and urlsplit(self.path).path.startswith(self.keep)
        self.send_header("Cache-Control", "max-age=3600" if kept else "no-store")
        super().end_headers()

    def log_message(self, fmt, *args):
        if not self.quiet:
            super().log_message(fmt, *args)


class Server(http.server.ThreadingHTTPServer):
    """A browser that hangs up mid-answer (a page closed, a preload it no longer needs) is normal:
    not an error to print. Any other failure of a request is printed as before."""

    def handle_error(self, request, client_address):
        if isinstance(sys.exc_info()[1], ConnectionError):    # BrokenPipeError, ConnectionResetError
            return
        super().handle_error(request, client_address)


def make_server(host="127.0.0.1", port=8000, scenes_dir=SCENES, quiet=False, keep=()):
    handler = functools.partial(Handler, scenes_dir=scenes_dir, quiet=quiet, keep=keep)
    return Server((host, port), handler)


class BackgroundServer:
    """A server on a free loopback port in a daemon thread: `with BackgroundServer() as url:`.
    `handler` (a request handler class or partial) replaces the project's own; `keep`: see
    KEPT_BY_TESTS."""

    def __init__(self, scenes_dir=SCENES, handler=None, keep=()):
        if handler is None:
            self.server = make_server(port=0, scenes_dir=scenes_dir, quiet=True, keep=keep)
        else:
            self.server = Server(("127.0.0.1", 0), handler)

    def __enter__(self):
        threading.Thread(target=self.server.serve_forever, daemon=True).start()
        host, port = self.server.server_address[:2]
        return f"http://{host}:{port}/"

    def __exit__(self, *exc):
        self.server.shutdown()
        self.server.server_close()
