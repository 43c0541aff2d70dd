"""The page's settings (web/js/scene/settings.js, one table): a link made through the page's own
controls reopens every setting of the table and the same picture, and no other module holds a copy
of the table."""
import re

import numpy as np

from conftest import drawer
from helpers import next_step, pixels
from reference.paths import WEB

SIZE = {"width": 1280, "height": 720}


def copied_link(page):
    """The address the page's copy-link button writes (and copies); the drawer closed again, as a
    fresh page opens it (at 1280 wide the open drawer takes a column from the view: issue 18)."""
    drawer(page).click("#copy-link")
    url = page.evaluate("location.href")
    close_drawer(page)
    return url


def reopened(browser, url):
    """A fresh page (a new browser context of the same Chromium) opened at url: (context, page)."""
    context = browser.new_context(viewport=SIZE)
    fresh = context.new_page()
    errors = []
    fresh.on("console", lambda m: m.type == "error" and errors.append(m.text))
    fresh.on("pageerror", lambda e: errors.append(str(e)))
    fresh.goto(url)
    fresh.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    assert fresh.evaluate("window.lightingExplorer.error") is None
    return context, fresh, errors


def test_a_link_to_a_wipe_comparison_reopens_as_a_wipe(browser, page):
    page.select_option("#view-mode", "split")
    page.select_option("#split-layout", "wipe")
    url = copied_link(page)
    context, fresh, errors = reopened(browser, url)
    try:
        assert fresh.evaluate("window.lightingExplorer.ui.split") == "wipe"
        assert fresh.locator("#split-layout").input_value() == "wipe"
        assert fresh.locator("#divider").is_visible()
        assert np.array_equal(pixels(fresh), pixels(page))
        assert errors == []
    finally:
        context.close()


def table(page):
    """The settings table as the page holds it (web/js/scene/settings.js, through the test hook)."""
    return page.evaluate("JSON.parse(JSON.stringify(window.lightingExplorer.settings))")


def ui(page):
    return page.evaluate("JSON.parse(JSON.stringify(window.lightingExplorer.ui))")


def close_drawer(page):
    if page.get_attribute("#drawer-button", "aria-expanded") == "true":
        page.click("#drawer-button")
        page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")


def slider_up(page, sel):
    """One step up of a slider, by its arrow key."""
    page.focus(sel)
    page.keyboard.press("ArrowRight")


def drag_divider(page, share):
    close_drawer(page)
    page.locator("#view").scroll_into_view_if_needed()
    box = page.locator("#view").bounding_box()
    divider = page.locator("#divider").bounding_box()
    page.mouse.move(divider["x"] + divider["width"] / 2, divider["y"] + 20)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] * share, box["y"] + 20, steps=4)
    page.mouse.up()


def click_the_object(page):
    """A click on the object, left of the divider, near the middle of what it covers there."""
    close_drawer(page)
    px = pixels(page)
    h, w = px.shape[:2]
    ys, xs = np.nonzero(px[..., 3] == 255)
    left = xs < ui(page)["divider"] * w - 4
    ys, xs = ys[left], xs[left]
    k = np.argmin((ys - ys.mean()) ** 2 + (xs - xs.mean()) ** 2)
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + (xs[k] + 0.5) * box["width"] / w, box["y"] + (ys[k] + 0.5) * box["height"] / h)
    page.wait_for_function("window.lightingExplorer.ui.probe !== null")


def play_a_moment(page):
    """The animation played and paused (a link opens still: the table gives `playing` no URL key)."""
    drawer(page).click("#play")
    page.wait_for_function("window.lightingExplorer.ui.playing === true")
    page.wait_for_timeout(200)
    drawer(page).click("#play")
    page.wait_for_function("window.lightingExplorer.ui.playing === false")


def add_a_light_and_plot_it(page):
    drawer(page).click('[data-action="add-light"]')
    close_drawer(page)
    page.select_option("#plot-light", "1")


# Each setting of the table, set to a value other than its default through the page's own controls
# (key -> what a person does), in two links: a pitfall leaves the lesson, so `step` has a link of its
# own. The probe comes last (the view, the resolution, the pitfall and the split style drop it).
ROUNDS = [
    {"view": lambda p: p.select_option("#view-mode", "split"),
     "compare": lambda p: p.select_option("#compare", "pitfall"),
     "pitfall": lambda p: (drawer(p).select_option("#pitfall", index=1),
                           p.wait_for_function("window.lightingExplorer.ui.pitfall !== ''")),
     "split": lambda p: (close_drawer(p), p.select_option("#split-layout", "wipe")),
     "res": lambda p: drawer(p).select_option("#resolution", "scene"),
     "adapt": lambda p: drawer(p).uncheck("#adaptive"),
     "lang": lambda p: drawer(p).select_option("#language", "en"),
     "large": lambda p: p.click("#large-text"),
     "handles": lambda p: drawer(p).uncheck("#show-handles"),
     "guides": lambda p: drawer(p).check("#show-guides"),
     "wire": lambda p: drawer(p).check("#show-wire"),
     "light": add_a_light_and_plot_it,
     "tennis": lambda p: slider_up(p, "#tennis-n"),
     "tilt": lambda p: slider_up(p, "#tennis-tilt"),
     "turn": lambda p: drawer(p).select_option("#turn", "object"),
     "speed": lambda p: (drawer(p), slider_up(p, "#turn-speed")),
     "playing": play_a_moment,
     "divider": lambda p: drag_divider(p, 0.3),
     "probe": click_the_object},
    {"step": lambda p: (next_step(p), next_step(p),
                        p.wait_for_function("window.lightingExplorer.ui.step === 3")),
     "blinnMatch": lambda p: (p.select_option("#view-mode", "split"), p.select_option("#compare", "phong-blinn"),
                              p.check("#blinn-match"))},
    # an exercise leaves the lesson; opening one draws the seed that its link then carries
    {"exercise": lambda p: (p.click("#exercises-button"), p.click("#exercise-tab-compute")),
     "seed": lambda p: p.wait_for_function("window.lightingExplorer.ui.seed > 0"),
     "try": lambda p: (p.click("#compute-new"), p.wait_for_function("window.lightingExplorer.ui.try === 1"))},
]


def test_every_setting_set_through_the_controls_comes_back_through_a_copied_link(browser, page):
    settings = table(page)
    driven = [k for r in ROUNDS for k in r]
    # every setting of the table is set here, once (a setting added to the table fails here until it is)
    assert sorted(driven) == sorted(s["key"] for s in settings), "set each setting of the table here"
    assert sorted(ui(page)) == sorted(s["key"] for s in settings)       # the store holds the table's settings
    for n, rounds in enumerate(ROUNDS):
        if n:
            page.goto(browser.url + "index.html")                      # the page as it opens: the lesson
            page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
        for key, act in rounds.items():
            act(page)
        page.wait_for_timeout(100)
        now = ui(page)
        for s in settings:
            if s["key"] in rounds and s["url"]:
                assert now[s["key"]] != s["default"], (s["key"], now[s["key"]])
        url = copied_link(page)
        scene, picture = page.evaluate("JSON.stringify(window.lightingExplorer.scene)"), pixels(page)
        context, fresh, errors = reopened(browser, url)
        try:
            again = ui(fresh)
            for s in settings:   # the same settings; one a link leaves out opens at its default
                want = now[s["key"]] if s["url"] else s["default"]
                assert again[s["key"]] == want, (s["key"], again[s["key"]], want, url)
            assert fresh.evaluate("JSON.stringify(window.lightingExplorer.scene)") == scene
            assert np.array_equal(pixels(fresh), picture)
            assert errors == []
        finally:
            context.close()


TABLE = "js/scene/settings.js"
STRING = re.compile(r"""["'`]([\w-]+)["'`]""")
LITERAL_PROPERTY = re.compile(r"""(?<![\w.])(\w+)\s*:\s*(?:"[^"]*"|'[^']*'|-?[\d.]+|true|false|null)\s*(?=[,}]|$)""")
MOST = 5   # a list of this many settings' names is a copy of the table (a module following a few is not)


def copies(text, settings):
    """What in a module's text copies the settings table: a list of MOST or more of its keys (a
    subscription list, a URL list), an object giving MOST or more of them literal values (a copy
    of the defaults), or a URL key that is not a setting's name (cmp, div, pit) used as a
    property, a quoted name or `key=` (a copy of the URL mapping)."""
    keys = {s["key"] for s in settings}
    found = []
    for m in re.finditer(r"\[([^\[\]]*)\]", text):
        named = [n for n in STRING.findall(m.group(1)) if n in keys]
        if len(named) >= MOST:
            found.append(f"list {named}")
    for m in re.finditer(r"\{([^{}]*)\}", text):
        named = [n for n in LITERAL_PROPERTY.findall(m.group(1)) if n in keys]
        if len(named) >= MOST:
            found.append(f"values of {named}")
    for u in sorted({s["url"] for s in settings if s["url"]} - keys):
        # a quoted name right after "(" is an argument (createElement("div")), not a URL key
        for m in re.finditer(rf"""(?<![\w-]){u}\s*:|\.{u}\b|(?<![\w-]){u}=|(?<!\()["'`]{u}["'`]""", text):
            found.append(f"URL key {u!r}: {text[max(0, m.start() - 30):m.end() + 10]!r}")
    return found


def test_no_module_holds_a_copy_of_the_settings_table(page):
    settings = table(page)
    assert len({s["url"] for s in settings if s["url"]}) == len([s for s in settings if s["url"]])   # one key each
    assert {r for s in settings for r in s["redraws"]} <= {"frame", "overlays", "toolbar", "pitfall"}
    # the check sees a copy: the URL reader and the defaults as they were before the table
    assert copies("""const CHOICES = { view: ["view", CONTRACT.views], cmp: ["compare", CONTRACT.compares] };
        const URL_SETTINGS = ["scene", "view", "compare", "divider", "lang", "large", "res"];""", settings)
    assert copies('export const DEFAULT_UI = { view: "single", lang: "it", large: false, res: "fit", probe: null };', settings)
    sources = {p.relative_to(WEB).as_posix(): p.read_text(encoding="utf-8") for p in WEB.glob("js/**/*.js")}
    assert TABLE in sources and "js/scene/io.js" in sources      # the folders are scanned
    found = {name: copies(text, settings) for name, text in sources.items() if name != TABLE}
    assert {n: f for n, f in found.items() if f} == {}
    html = (WEB / "index.html").read_text(encoding="utf-8")
    # the sliders' ranges (the tennis balls, the animation's speed) are the table's, set by the page
    assert not re.search(r'<input type="range"[^>]*\b(?:min|max|step)=', html), "a slider's range typed in index.html"
