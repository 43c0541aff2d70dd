"""The single file (`python3 build.py bundle`): web/ as one HTML page that works from a file://
address, offline, by double-click. Standard library only (build.py runs it without .venv).

What goes in: index.html with its two style sheets inlined; every module of web/js/ as text, each
relative import rewritten to a marker the loader replaces with the imported module's blob: URL
(modules made leaves first: the layout test keeps the graph free of cycles); every file the page
reads (data/, i18n/, shaders/, lesson/*.json, pitfalls/, scenes/*.json and scenes/meshes/,
bench/bench.json and its charts) in one table. The loader, a classic script, answers the page's
fetch of its own files, its worker and its chart images from that table (the page's modules are
the same text as served), then imports main.js.

It also writes index.html's file note (file_note_block), the one line a page opened from file://
shows in place of "Loading...", from the word files' "fileNote".
"""
import base64
import json
import posixpath
import re
from pathlib import Path

WEB = Path(__file__).resolve().parent.parent.parent / "web"
# The files the page fetches (or shows as an image), by glob under web/.
PAGE_FILES = ["data/*", "i18n/*.json", "shaders/*", "lesson/*.json", "pitfalls/*.json", "scenes/*.json",
              "scenes/meshes/*", "bench/bench.json", "bench/*.png"]
TEXT = {".json", ".txt", ".tsv", ".glsl", ".vert", ".frag", ".obj", ".off"}
# A relative import or re-export (tests/test_startup.py reads the graph with the same pattern).
IMPORT = re.compile(r'(^\s*(?:import|export)\s[^;]*?from\s+|^\s*import\s+)"(\.\.?/[^"]+)"', re.M)
MODULE_MARK = "@lx-module/"     # "@lx-module/js/x.js": the loader puts x.js's blob: URL there
AT_MARK = "@lx-at/"             # "@lx-at/js/x.js": the address x.js has beside index.html (import.meta.url)
NOTE_BEGIN = "<!-- file note: made by `python3 build.py bundle` from web/i18n/*.json \"fileNote\" -->"
NOTE_END = "<!-- end of the file note -->"


def file_note_block(web=WEB):
    """index.html's classic script: opened from file://, the note in the reader's language (the
    link's lang=, else the browser's first of the word files' languages, else Italian)."""
    words = {p.stem: json.loads(p.read_text("utf-8"))["fileNote"] for p in sorted((web / "i18n").glob("*.json"))}
    table = json.dumps(dict(sorted(words.items(), key=lambda kv: kv[0] != "it")), ensure_ascii=False)
    return f"""{NOTE_BEGIN}
  <script id="file-note-script">
  // A file:// address runs no module (the browser blocks them): say in one line how to open the page.
  if (location.protocol === "file:") document.addEventListener("DOMContentLoaded", () => {{
    const words = {table};
    const asked = (/(?:^#|&)lang=([a-z]+)/.exec(location.hash) || [])[1];
    const lang = [asked, ...(navigator.languages || [navigator.language]).map((l) => l.slice(0, 2))].find((l) => l in words) || "it";
    const note = document.getElementById("file-note");
    note.textContent = words[lang];
    note.hidden = false;
    for (const part of document.querySelectorAll("header, main")) part.style.display = "none";   // nothing there runs
  }});
  </script>
  {NOTE_END}"""


def write_file_note(web=WEB):
    """Put file_note_block() into web/index.html between its markers; True if it changed."""
    index = web / "index.html"
    html = index.read_text("utf-8")
    start, end = html.index(NOTE_BEGIN), html.index(NOTE_END) + len(NOTE_END)
    new = html[:start] + file_note_block(web) + html[end:]
    if new == html:
        return False
    from .files import atomic_write
    atomic_write(index, new)
    return True


def modules(web=WEB):
    """[(name, text)] of every module under web/js/ ("js/main.js", ...), leaves first, its
    relative imports as MODULE_MARK + the imported module's name, import.meta.url as AT_MARK + its own."""
    texts, deps = {}, {}
    for path in sorted((web / "js").rglob("*.js")):
        name = path.relative_to(web).as_posix()
        here = posixpath.dirname(name)
        found = []

        def mark(m):
            target = posixpath.normpath(posixpath.join(here, m.group(2)))
            found.append(target)
            return f'{m.group(1)}"{MODULE_MARK}{target}"'
        text = IMPORT.sub(mark, path.read_text("utf-8"))
        texts[name] = text.replace("import.meta.url", json.dumps(AT_MARK + name))
        deps[name] = found
    order = []

    def visit(name):
        if name not in order:
            for d in deps[name]:
                visit(d)
            order.append(name)
    for name in texts:
        visit(name)
    return [(n, texts[n]) for n in order]


def page_files(web=WEB):
    """{name: {"t": text} or {"b": base64}} of every file the page reads."""
    out = {}
    for pattern in PAGE_FILES:
        for path in sorted(web.glob(pattern)):
            if path.is_file():
                name = path.relative_to(web).as_posix()
                out[name] = {"t": path.read_text("utf-8")} if path.suffix in TEXT else \
                    {"b": base64.b64encode(path.read_bytes()).decode("ascii")}
    return out


LOADER = """<script>
// The single file's loader: the page's own files from the table above, its modules as blob: URLs.
(() => {
  const { files, modules } = JSON.parse(document.getElementById("lx-page").textContent);
  const base = new URL(".", document.baseURI).href;
  const TYPES = { json: "application/json", png: "image/png", js: "text/javascript" };
  const type = (name) => TYPES[name.split(".").pop()] || "text/plain";
  // The page's own file an address names (without its query), or null.
  const own = (address) => {
    const u = new URL(address, document.baseURI);
    u.search = ""; u.hash = "";
    return u.href.startsWith(base) ? decodeURIComponent(u.href.slice(base.length)) : null;
  };
  const bytes = (b) => Uint8Array.from(atob(b), (c) => c.charCodeAt(0));
  // fetch: a page file from the table (404 for one not in it), anything else as the browser does.
  const browserFetch = window.fetch.bind(window);
  window.fetch = (input, init) => {
    const name = own(input instanceof Request ? input.url : String(input));
    if (name === null) return browserFetch(input, init);
    const f = files[name];
    if (!f) return Promise.resolve(new Response("", { status: 404 }));
    return Promise.resolve(new Response(f.t !== undefined ? f.t : bytes(f.b), { headers: { "content-type": type(name) } }));
  };
  // The modules, leaves first: each import names the blob: URL of the module it imports.
  const link = (text, urlOf) => text.replace(/"@lx-module\\/([^"]+)"/g, (m, dep) => JSON.stringify(urlOf(dep)))
    .replace(/"@lx-at\\/([^"]+)"/g, (m, at) => JSON.stringify(base + at));
  const urls = {};
  for (const [name, text] of modules) {
    urls[name] = URL.createObjectURL(new Blob([link(text, (dep) => urls[dep])], { type: "text/javascript" }));
  }
  // A worker of the page's own (mesh/worker.js): from a data: URL, its imports data: URLs too (a
  // file:// page's blob: URLs start no module worker); its few modules, each made once.
  const texts = Object.fromEntries(modules), dataUrls = {};
  const dataUrl = (name) => dataUrls[name] || (dataUrls[name] = "data:text/javascript;base64," + btoa(
    Array.from(new TextEncoder().encode(link(texts[name], dataUrl)), (b) => String.fromCharCode(b)).join("")));
  const BrowserWorker = window.Worker;
  window.Worker = class extends BrowserWorker {
    constructor(address, options) { const name = own(String(address)); super(name in texts ? dataUrl(name) : address, options); }
  };
  // An image of the page's own (the bench's charts) from the table.
  const src = Object.getOwnPropertyDescriptor(HTMLImageElement.prototype, "src");
  Object.defineProperty(HTMLImageElement.prototype, "src", { ...src, set(address) {
    const name = own(String(address)), f = name !== null && files[name];
    src.set.call(this, f && f.b ? `data:${type(name)};base64,${f.b}` : address);
  } });
  import(urls["js/main.js"]).catch((e) => {
    const fatal = document.getElementById("fatal");
    fatal.textContent = String(e && e.message || e);
    fatal.hidden = false;
    throw e;
  });
})();
</script>"""


def bundle_html(web=WEB):
    """The single file's text: index.html, its style sheets, the table and the loader."""
    html = (web / "index.html").read_text("utf-8")
    start, end = html.index(NOTE_BEGIN), html.index(NOTE_END) + len(NOTE_END)
    html = html[:start] + html[end:]
    html = re.sub(r'<link rel="stylesheet" href="([^"]+)">',
                  lambda m: "<style>\n" + (web / m.group(1)).read_text("utf-8") + "</style>", html)
    html = re.sub(r'\s*<script type="module" src="[^"]+"></script>', "", html)
    html = re.sub(r'\s*<link rel="modulepreload" href="[^"]+">', "", html)
    # the word files' links stay, for ui/i18n.js reads its languages from them, but fetch nothing
    html = re.sub(r'\s*<link rel="preload" href="(?!i18n/)[^"]+"[^>]*>', "", html)
    html = re.sub(r'(<link rel="preload" href="i18n/[^"]+"[^>]*)>', r'\1 media="not all">', html)
    table = json.dumps({"files": page_files(web), "modules": modules(web)}, ensure_ascii=False)
    table = table.replace("</", "<\\/")        # no "</script>" inside the script
    page = f'<script type="application/json" id="lx-page">{table}</script>\n{LOADER}\n'
    return html.replace("</body>", page + "</body>")


def bundle_command(out):
    """Write the single file to `out`; returns its path."""
    from .files import atomic_write
    path = atomic_write(out, bundle_html())
    path.chmod(0o644)       # readable as any downloaded page
    return path
