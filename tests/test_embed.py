"""The page inside a lecturer's slides (issue 20, part 3): index.html?embed in an iframe of a host
page (a deck of another origin, as Reveal.js, Google Slides or a Moodle page put it), one load of
the host for the module: the frame shows the view and the step's controls only, fits the frame
down to 640x360, and takes the keys only once a click has given it the focus."""
import functools
import http.server

import pytest

from reference.tools.server import BackgroundServer

PARTS = 20                                # PageDown presses to leave a step at most (its parts first)

HOST_PAGE = """<!doctype html><html><head><meta charset="utf-8"><title>deck</title></head>
<body style="margin:0;background:#ccc">
<button id="deck" type="button">slide 3</button> <span id="pressed">0</span>
<iframe id="demo" src="URL" width="960" height="540" style="border:0;display:block"></iframe>
<script>
  // the deck's own PageDown, as Reveal.js listens for it: counted while the focus is in the deck
  let n = 0;
  document.addEventListener("keydown", (e) => { if (e.key === "PageDown") document.getElementById("pressed").textContent = ++n; });
</script></body></html>"""

# What the frame shows, as the frame's own box: [x, y, w, h] of each element a person sees.
BOXES = """(sels) => sels.map((s) => { const e = document.querySelector(s);
  if (!e || !e.checkVisibility()) return null;
  const r = e.getBoundingClientRect(); return [s, r.x, r.y, r.width, r.height]; })"""
STEP_CONTROLS = ["#view", "#lesson-prev", "#lesson-count", "#lesson-next", "#lesson-title", "#lesson-controls-toggle"]


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def deck(browser, tmp_path_factory):
    """(page, frame): the host page, loaded once from a server of its own (another origin than the
    page's, as a real deck), with the explorer's frame at 960x540, step 1."""
    folder = tmp_path_factory.mktemp("deck")
    (folder / "slides.html").write_text(HOST_PAGE.replace("URL", browser.url + "index.html?embed#step=1"))
    context = browser.new_context(viewport={"width": 1100, "height": 700})
    with BackgroundServer(handler=functools.partial(QuietHandler, directory=str(folder))) as host:
        page = context.new_page()
        page.errors = []
        page.on("console", lambda m: m.type == "error" and page.errors.append(m.text))
        page.on("pageerror", lambda e: page.errors.append(str(e)))
        page.goto(host + "slides.html")
        page.focus("#deck")                        # the lecturer's focus in the deck, as a slide opens
        frame = page.locator("#demo").element_handle().content_frame()
        frame.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
        yield page, frame
        context.close()


@pytest.fixture
def embedded(deck):
    page, frame = deck
    page.errors.clear()
    yield page, frame
    assert page.errors == []


def resize(page, frame, w, h):
    """The iframe set to w x h (as a deck scales its slide), the page's view redrawn for it."""
    page.evaluate("([w, h]) => { const f = document.getElementById('demo'); f.width = w; f.height = h; }", [w, h])
    frame.wait_for_function("([w, h]) => innerWidth === w && innerHeight === h", arg=[w, h])
    frame.wait_for_timeout(300)                # the resize's frame drawn


def inside(frame, w, h, sels):
    """The selectors shown whole inside the w x h frame, and the frame's document not scrollable."""
    boxes = frame.evaluate(BOXES, sels)
    for sel, box in zip(sels, boxes):
        assert box is not None, f"{sel} not shown"
        _, x, y, bw, bh = box
        assert bw > 0 and bh > 0 and x >= -0.5 and y >= -0.5 and x + bw <= w + 0.5 and y + bh <= h + 0.5, box
    sw, sh = frame.evaluate("[document.documentElement.scrollWidth, document.documentElement.scrollHeight]")
    assert sw <= w and sh <= h, (sw, sh)


def view_share(frame, w, h):
    box = frame.evaluate(BOXES, ["#view"])[0]
    return box[3] * box[4] / (w * h)


def test_the_deck_keeps_its_pagedown_until_a_click_in_the_frame(embedded):
    page, frame = embedded
    resize(page, frame, 960, 540)
    # the page took no focus of its own on loading inside the frame
    assert page.evaluate("document.activeElement.id") == "deck"
    for _ in range(3):
        page.keyboard.press("PageDown")
    assert page.inner_text("#pressed") == "3"                     # the deck had them
    assert frame.evaluate("window.lightingExplorer.step") == 1
    assert frame.locator("#question").is_hidden() and frame.inner_text("#lesson-reveals") == ""   # no part shown
    # a click in the frame gives it the keys: PageDown shows the step's parts, then the next step
    box = frame.locator("#view").bounding_box()
    page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    for _ in range(PARTS):
        page.keyboard.press("PageDown")
        if frame.evaluate("window.lightingExplorer.step") != 1:
            break
    assert frame.evaluate("window.lightingExplorer.step") == 2
    assert page.inner_text("#pressed") == "3"                     # none of them reached the deck


def test_the_frame_shows_the_view_and_the_steps_controls_only(embedded):
    page, frame = embedded
    resize(page, frame, 960, 540)
    for sel in ("header.top", "#drawer-button", ".side .probe", ".side .plots", ".side .speed", "#lesson-caption",
                "#lesson-exit", "#lesson-figure", "#drawer"):
        assert not frame.locator(sel).first.is_visible(), sel
    inside(frame, 960, 540, STEP_CONTROLS)
    # the step's title on one line
    lines = frame.evaluate("""() => { const r = document.createRange();
        r.selectNodeContents(document.getElementById('lesson-title')); return new Set([...r.getClientRects()].map((b) => Math.round(b.top))).size; }""")
    assert lines == 1
    assert view_share(frame, 960, 540) >= 0.8


@pytest.mark.parametrize("lang", ["it", "en"])
def test_at_640x360_nothing_is_cut_off(embedded, lang):
    page, frame = embedded
    resize(page, frame, 640, 360)
    box = frame.locator("#view").bounding_box()
    page.mouse.click(box["x"] + 5, box["y"] + 5)                 # the keys to the frame
    if frame.evaluate("window.lightingExplorer.ui.lang") != lang:
        page.keyboard.press("l")                                  # the page's language key
    assert frame.evaluate("window.lightingExplorer.ui.lang") == lang
    page.keyboard.type("4")
    page.keyboard.press("Enter")                                  # step 4: the most controls of the lesson
    assert frame.evaluate("window.lightingExplorer.step") == 4
    inside(frame, 640, 360, STEP_CONTROLS)
    assert view_share(frame, 640, 360) >= 0.8                     # the view scaled to the frame
    # the step's own controls, opened over the view, whole inside the frame
    frame.click("#lesson-controls-toggle")
    sliders = frame.locator("#lesson-controls input[type=range]")
    assert sliders.count() >= 3
    inside(frame, 640, 360, ["#lesson-controls"])
    for x, y, bw, bh in frame.evaluate("""() => [...document.querySelectorAll('#lesson-controls .ctl, #lesson-controls input')]
            .map((e) => e.getBoundingClientRect()).map((r) => [r.x, r.y, r.width, r.height])"""):
        assert x >= 0 and y >= 0 and x + bw <= 640.5 and y + bh <= 360.5, (x, y, bw, bh)
    frame.click("#lesson-controls-toggle")
    assert frame.locator("#lesson-controls").is_hidden()
    # the step's question, over the view, whole: read without scrolling its box
    for _ in range(PARTS):
        if frame.locator("#question").is_visible():
            break
        page.keyboard.press("PageDown")
    inside(frame, 640, 360, ["#question", "#question-choices"])
    assert frame.evaluate("(() => { const q = document.getElementById('question'); return q.scrollHeight <= q.clientHeight; })()")
