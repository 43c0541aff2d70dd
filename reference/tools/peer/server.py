"""The peer benchmark's server, on 127.0.0.1 only: web/ at / (the page's own modules, as a user
gets them), the benchmark pages at /peer/, the cached three.js build at /three/."""
import functools
from pathlib import Path
from urllib.parse import unquote, urlsplit

from ..server import BackgroundServer, Handler

PAGES = Path(__file__).resolve().parent / "pages"


class PeerHandler(Handler):
    def __init__(self, *args, three_build=None, **kwargs):
        self.three_build = Path(three_build)
        super().__init__(*args, quiet=True, **kwargs)

    def translate_path(self, path):
        p = unquote(urlsplit(path).path)
        for prefix, folder in (("/peer/", PAGES), ("/three/", self.three_build)):
            if p.startswith(prefix):
                rel = Path(p[len(prefix):])
                return str(folder / ("__denied__" if ".." in rel.parts else rel))
        return super().translate_path(path)


class PeerServer(BackgroundServer):
    """`with PeerServer(three_build) as url:` a server on a free loopback port in a thread."""

    def __init__(self, three_build):
        super().__init__(handler=functools.partial(PeerHandler, three_build=three_build))
