"""Start-up (issue 9, time to first frame): index.html asks at once for every module main.js
imports and every file it reads. These tests keep
those lists true: a module added to the import graph, or a data file no longer read, fails here,
and in the page each preloaded file is fetched once (the preload is used, not fetched again)."""
import posixpath
import re
from pathlib import Path

from reference.paths import WEB

JS = WEB / "js"
IMPORT = re.compile(r'^\s*(?:import|export)\s[^;]*?from\s+"(\.\.?/[^"]+)"|^\s*import\s+"(\.\.?/[^"]+)"', re.M)
HEAD = (WEB / "index.html").read_text()


def import_closure(entry):
    """Every module `entry` (a path under web/js/, e.g. "main.js" or "gl/renderer.js") imports,
    directly or not, entry included, as paths under web/js/."""
    seen, todo = [], [entry]
    while todo:
        name = todo.pop(0)
        if name in seen:
            continue
        seen.append(name)
        here = posixpath.dirname(name)
        todo += [posixpath.normpath(posixpath.join(here, m.group(1) or m.group(2)))
                 for m in IMPORT.finditer((JS / name).read_text())]
    return seen


def links(rel):
    return re.findall(rf'<link rel="{rel}" href="([^"]+)"', HEAD)


def test_every_module_main_imports_is_preloaded_and_nothing_else():
    scripts = re.findall(r'<script type="module" src="js/([^"]+)"', HEAD)
    assert scripts == ["main.js"]
    wanted = set(import_closure("main.js")) - set(scripts)
    preloaded = [h.removeprefix("js/") for h in links("modulepreload")]
    assert len(preloaded) == len(set(preloaded))
    assert set(preloaded) == wanted, (sorted(wanted - set(preloaded)), sorted(set(preloaded) - wanted))


def test_every_preloaded_file_is_one_the_modules_fetch():
    sources = "\n".join(p.read_text() for p in JS.rglob("*.js"))
    for href in links("preload"):
        assert (WEB / href).is_file(), href
        name = Path(href).name
        if href.startswith("i18n/"):     # the word files: ui/i18n.js reads those index.html preloads
            assert 'href^="i18n/"' in sources, href
            continue
        assert name in sources, f"{href} is preloaded but no module names it"
    assert re.findall(r'<link rel="preload" href="[^"]+" as="fetch" crossorigin>', HEAD) != []
    assert len(re.findall(r'<link rel="preload"[^>]*>', HEAD)) == len(re.findall(r'<link rel="preload" href="[^"]+" as="fetch" crossorigin>', HEAD))


def test_the_page_fetches_each_preloaded_file_once(page):
    entries = page.evaluate("performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname)")
    for href in [*links("preload"), *links("modulepreload")]:
        assert entries.count("/" + href) == 1, (href, entries.count("/" + href))
