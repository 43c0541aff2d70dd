"""The page tests' helpers, once (as trimesh's tests/generic.py): the explorer's state and canvas
read through its test hook (web/js/testhook.js), a real click on one pixel of the view, the page
opened as a new document at an address. The fixtures are in conftest.py."""
import json
import subprocess


from conftest import SERVER, drawer, open_all_groups
from reference.scene import load_params
from reference.tools.browser import canvas_pixels


def hook(page, name):
    """window.lightingExplorer.NAME as the page holds it now."""
    return page.evaluate(f"window.lightingExplorer.{name}")


def state(page):
    """The page's scene now, as plain data (what a scene file holds once validated)."""
    return json.loads(page.evaluate("JSON.stringify(window.lightingExplorer.scene)"))


def pixels(page):
    """(h, w, 4) uint8 of the canvas as the store is now, row 0 at the top."""
    return canvas_pixels(page)


def click_pixel(page, x, y, until=None, settle_ms=0):
    """A real click on pixel (x, y) of the view (its full picture's pixels, whatever the drawing buffer
    while something moves); the probe's numbers after it (None where the click found no surface).
    until: a condition to wait for first (JavaScript); settle_ms: then a wait for what follows the
    store's change (the overlays, the diagram)."""
    box = page.locator("#view").bounding_box()
    w, h = hook(page, "viewSize")
    page.mouse.click(box["x"] + (x + 0.5) * box["width"] / w, box["y"] + (y + 0.5) * box["height"] / h)
    if until:
        page.wait_for_function(until)
    if settle_ms:
        page.wait_for_timeout(settle_ms)
    return hook(page, "probe")


def open_at(page, hash_text):
    """The explorer opened as a new document at index.html#HASH_TEXT (a link's settings), drawn."""
    page.goto("about:blank")                  # a new document, not a hash change of the old one
    page.goto(SERVER["url"] + "index.html#" + hash_text)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    return page


def explorer_document(browser):
    """The tab at the explorer (any address of index.html from the session's server, ready), for a
    test that only calls the page's own modules (import('./js/...')): opened afresh only where the
    tab shows another document, so a run of such tests shares one page load."""
    page = browser.page
    if not (page.url.startswith(browser.url + "index.html")
            and page.evaluate("!!(window.lightingExplorer && window.lightingExplorer.ready)")):
        browser.open()
    return page


def run_here(capsys, *args):
    """build.main(argv) in this process (already inside .venv: nothing re-executed), as
    subprocess.run gives a process's answer: (status, stdout, stderr). An exception other than the exit escapes: the
    traceback a user would have seen fails the test."""
    import build
    assert build.inside_venv()
    capsys.readouterr()
    try:
        status = build.main([str(a) for a in args]) or 0
    except SystemExit as e:
        status = e.code
    out = capsys.readouterr()
    return subprocess.CompletedProcess(args, status, out.out, out.err)


def open_en(browser, scene="all-terms.json", extra=""):
    """The explorer on a golden scene file in English (extra: more hash settings), errors cleared,
    every group of the controls open."""
    browser.console_errors.clear()
    browser.page.goto("about:blank")          # a new document, not a hash change of the old one
    assert browser.open(f"{scene}#lang=en{extra}") is None
    page = browser.page
    open_all_groups(page)
    return page


# ---------------------------------------------------------------------------------------------
# A scene set through the controls, as a person sets it

def leaves(value, spec, path):
    """(path, field spec, value) of every leaf of a validated scene, in params.json order."""
    if spec["type"] == "object":
        for f in spec["fields"]:
            yield from leaves(value[f["key"]], f, path + [f["key"]])
    elif spec["type"] == "list":
        for i, item in enumerate(value):
            yield from leaves(item, spec["item"], path + [i])
    else:
        yield path, spec, value


def set_number(page, key, value):
    box = page.locator(f'[data-path="{key}"][data-role="number"]')
    box.fill(repr(float(value)) if not float(value).is_integer() else str(int(value)))
    box.blur()


def set_through_controls(page, scene):
    """Drive the page's controls until its state is `scene` (a validated scene)."""
    drawer(page).select_option("#resolution", "scene")
    lights = len(state(page)["lights"])
    while lights < len(scene["lights"]):
        drawer(page).click('[data-action="add-light"]')
        lights += 1
    while lights > len(scene["lights"]):
        page.click(f'[data-action="remove-light-{lights - 1}"]')
        lights -= 1
    open_all_groups(page)
    # the shape first: picking one places the camera and the light for it (scene/shape-view.js), as a
    # person picks the object and then adjusts the view
    first = lambda leaf: leaf[0] != ["mesh", "shape"]
    for path, spec, value in sorted(leaves(scene, load_params()["scene"], []), key=first):
        if path[-1] in ("file",) or (path[0] == "material" and path[-1] == "preset"):
            continue
        current = state(page)
        for p in path:
            current = current[p]
        if current == value:
            continue
        key = ".".join(map(str, path))
        if spec["type"] in ("number", "int"):
            set_number(page, key, value)
        elif spec["type"] in ("vec3", "rgb"):
            for i, (c, v) in enumerate(zip(current, value)):
                if c != v:
                    set_number(page, f"{key}.{i}", v)
        elif spec["type"] == "enum":
            page.select_option(f'select[data-path="{key}"]', value)
        elif spec["type"] == "bool":
            page.locator(f'input[data-path="{key}"]').set_checked(value)


# ---------------------------------------------------------------------------------------------
# What a person reads

VISIBLE_TEXT = """([skip, attributes]) => {
  const out = [];
  const seen = (e) => e && e.checkVisibility();
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const e = n.parentElement;
    if (n.textContent.trim() && seen(e) && !e.closest(skip)) out.push(n.textContent.trim());
  }
  for (const o of document.querySelectorAll('select option')) out.push(o.textContent.trim());
  for (const e of document.querySelectorAll(attributes.map((a) => `[${a}]`).join(', '))) {
    if (!seen(e) && !e.closest('svg')) continue;
    for (const a of attributes) if (e.getAttribute(a)) out.push(e.getAttribute(a));
  }
  return out.filter(Boolean);
}"""


def visible_texts(page, skip="script, style", attributes=("title", "aria-label", "alt")):
    """Every text the page shows now: visible text nodes (outside `skip`), every menu option, and
    the `attributes` of visible elements (or of SVG figures'), trimmed."""
    return page.evaluate(VISIBLE_TEXT, [skip, list(attributes)])


# ---------------------------------------------------------------------------------------------
# Import graphs (tests/test_layout.py for reference/, tests/test_js_layout.py for web/js/)

def assert_no_cycle(edges):
    """edges: {module: set of modules it imports}; fails naming the first cycle found."""
    state = {}

    def visit(m, trail):
        if state.get(m) == "done":
            return
        assert state.get(m) != "open", "import cycle: " + " -> ".join(trail + [m])
        state[m] = "open"
        for t in sorted(edges.get(m, ())):
            visit(t, trail + [m])
        state[m] = "done"
    for m in sorted(edges):
        visit(m, [])


def clicker_next(page):
    """The clicker's PageDown until the lesson's step changes: a step's parts (its questions and
    their answers, web/lesson/lesson.json `fragments`) come first, one press each."""
    was = hook(page, "step")
    for _ in range(20):
        page.keyboard.press("PageDown")
        if hook(page, "step") != was:
            return
    raise AssertionError(f"PageDown left step {was}")


def next_step(page):
    """The card's "next" button until the lesson's step changes: like the clicker, it shows the
    step's parts first (tests/test_questions.py), one click each."""
    was = hook(page, "step")
    for _ in range(20):
        page.click("#lesson-next")
        if hook(page, "step") != was:
            return
    raise AssertionError(f"the next button left step {was}")


def after_frames(page, n=2):
    """Wait for n animation frames: what the page lays out in a frame after a change (lesson/lesson.js
    fits the step's caption in the frame after the step's figure is built) is then in place."""
    page.evaluate("(n) => new Promise((done) => { const f = (k) => k ? requestAnimationFrame(() => f(k - 1)) : done(); f(n); })", n)
