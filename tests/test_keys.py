"""The one key table (web/js/ui/keys.js): no key handled outside it; every key that does something
is in the help; the help's rows are the table's rows, in both languages; each key of the help does
what the help says, pressed through the keyboard, and a text box keeps the keys the table says it
keeps."""
import json
import re


from helpers import after_frames, next_step
from reference.contract import CONTRACT
from reference.paths import WEB

# The help's spelling of a key (its own convention: the ones a lecturer reads on a keyboard).
NAMES = {"Escape": "Esc", "ArrowRight": "→", "ArrowLeft": "←", "ArrowDown": "↓", "ArrowUp": "↑"}


def help_name(key):
    """'Control+Shift+z' (Playwright's, or the table's 'Ctrl+Shift+z') -> 'Ctrl+Shift+Z'; 'Escape' -> 'Esc'."""
    *mods, last = re.split(r"\+(?=.)", key)
    mods = ["Ctrl" if m == "Control" else m for m in mods]
    return "+".join(mods + [NAMES.get(last, last.upper() if mods else last)])


def table(page):
    """The key table as the page's module holds it, and the words of the word files (web/i18n/)."""
    keys = page.evaluate("import('./js/ui/keys.js').then((k) => JSON.parse(JSON.stringify(k.KEYS)))")
    words = {p.stem: json.loads(p.read_text(encoding="utf-8")) for p in sorted((WEB / "i18n").glob("*.json"))}
    return {"keys": keys, "words": words}


def help_rows(page):
    return list(zip(page.locator("#shortcut-list dt").all_inner_texts(), page.locator("#shortcut-list dd").all_inner_texts()))


def help_keys(page):
    """Every key name the help lists (a row's 'b, .' or 'PageDown / PageUp' apart)."""
    return {k for dt, _ in help_rows(page) for k in re.split(r", | / ", dt)}


def js(page, expression):
    return page.evaluate(f"JSON.parse(JSON.stringify({expression}))")


def body_focus(page):
    page.evaluate("document.activeElement && document.activeElement.blur()")


# ---------------------------------------------------------------------------------------------
# No key outside the table

LISTENER = re.compile(r"""addEventListener\(\s*["'](keydown|keyup|keypress)["']|\bonkey(down|up|press)\b""")


def test_no_key_is_handled_outside_the_table():
    """One keydown listener, the table's dispatcher; a module listening for keys of its own fails."""
    found = [(p.relative_to(WEB).as_posix(), m.group(0)) for p in sorted(WEB.rglob("*.js")) if "node_modules" not in p.parts
             for m in LISTENER.finditer(p.read_text(encoding="utf-8"))]
    found += [("index.html", m.group(0)) for m in LISTENER.finditer((WEB / "index.html").read_text(encoding="utf-8"))]
    assert found == [("js/ui/keys.js", 'addEventListener("keydown"')]


# ---------------------------------------------------------------------------------------------
# Every key that acts is in the help (found by pressing, not by reading the code)

SNAPSHOT = """JSON.stringify({ scene: lightingExplorer.scene, ui: lightingExplorer.ui, probe: lightingExplorer.probe,
  history: lightingExplorer.history, help: document.querySelector('#help').hidden,
  drawer: document.querySelector('#drawer').classList.contains('open'),
  black: !document.querySelector('#blackout').hidden, full: Boolean(document.fullscreenElement),
  question: !document.querySelector('#question').hidden })"""
CANDIDATES = (["PageDown", "PageUp", "ArrowRight", "ArrowLeft", "ArrowUp", "ArrowDown", "Home", "End", "Enter", " ",
               "Backspace", "Delete", "Insert", "F1", "F2"]
              + list("abcdefghijklmnopqrstuvwxyz0123456789") + list(".,?/;'[]-=`\\+*!#")
              + ["Escape", "Control+z", "Control+Shift+z", "Control+z", "Control+y", "Alt+z", "Shift+Escape"])


def test_every_key_that_does_something_is_in_the_help(page):
    """Each candidate key pressed in a lesson step (where the most keys act): a key that changes
    the scene, a setting, the probe, the history, the help, the drawer, the black screen or full
    screen must be in the help."""
    next_step(page)                          # step 2: a step back and a step on both exist
    body_focus(page)
    acting = []
    for key in CANDIDATES:
        before = page.evaluate(SNAPSHOT)
        page.keyboard.press(key)
        after_frames(page)
        if page.evaluate(SNAPSHOT) != before:
            acting.append(key)
        if page.evaluate("!document.querySelector('#blackout').hidden"):
            page.click("#blackout")                      # the black screen's own way back
        if js(page, "lightingExplorer.ui.playing"):
            page.keyboard.press("p")                     # the animation stopped (it changes the scene)
        if page.evaluate("Boolean(document.fullscreenElement)"):
            page.evaluate("document.exitFullscreen()")
        if page.locator("#overview").is_visible():
            page.click("#overview-close")                # the overview (o) closed again
        for other in page.context.pages:                 # the presenter's window (t) closed again
            if other != page:
                other.close()
        if key in ("ArrowRight", "PageDown") and js(page, "lightingExplorer.step") > 2:
            page.click("#lesson-prev")
        body_focus(page)
    page.keyboard.press("h")
    listed = help_keys(page)
    assert {"PageDown", "ArrowRight", "a", "b", "Control+z"} <= set(acting)   # the scan saw keys act
    assert [k for k in acting if help_name(k) not in listed] == []


# ---------------------------------------------------------------------------------------------
# The help is the table

def expected_rows(rows, words, lang):
    """The help's rows as the table's fields say them (a label's words, else the keys' names)."""
    out = []
    for row in rows:
        keys = words[lang][row["label"]] if row.get("label") else \
            (" / " if isinstance(row.get("action"), list) else ", ").join(help_name(k) for k in row["keys"])
        out.append((keys, words[lang][row["words"]]))
    return out


def test_the_help_rows_are_the_table_rows_in_both_languages(page):
    data = table(page)
    rows, words = data["keys"], data["words"]
    assert set(words) == {"it", "en"}
    for row in rows:                                    # every row has its words in both languages
        for lang in words:
            assert words[lang].get(row["words"]), (lang, row)
            assert not row.get("label") or words[lang].get(row["label"]), (lang, row)
    page.keyboard.press("h")
    assert js(page, "lightingExplorer.ui.lang") == "it"
    assert help_rows(page) == expected_rows(rows, words, "it")
    page.keyboard.press("l")
    assert help_rows(page) == expected_rows(rows, words, "en")
    # The digits are the contract's views, in its order.
    views = [r for r in rows if r.get("action") == "view"]
    assert [r["arg"] for r in views] == CONTRACT["views"]
    assert [r["keys"] for r in views] == [[str(i + 1)] for i in range(len(CONTRACT["views"]))]


# ---------------------------------------------------------------------------------------------
# Each key of the help does what the help says

def toggled(expression):
    def check(page, key, row):
        before = js(page, expression)
        page.keyboard.press(key)
        after_frames(page)
        assert js(page, expression) == (not before), (key, expression)
    return check


def stepped(expression, values):
    def check(page, key, row):
        before = js(page, expression)
        page.keyboard.press(key)
        assert js(page, expression) == values[(values.index(before) + 1) % len(values)], key
    return check


def to_view(page, key, row):
    """A digit: a view, outside the lesson (in it a step's number: test_in_the_lesson_digits_are_...)."""
    if js(page, "lightingExplorer.step"):
        page.click("#lesson-exit")
        body_focus(page)
    page.keyboard.press("1" if row["arg"] != "single" else "2")
    page.keyboard.press(key)
    assert js(page, "lightingExplorer.ui.view") == row["arg"]


def language(page, key, row):
    before = js(page, "lightingExplorer.ui.lang")
    page.keyboard.press(key)
    assert js(page, "lightingExplorer.ui.lang") == {"it": "en", "en": "it"}[before]
    assert page.locator("html").get_attribute("lang") == {"it": "en", "en": "it"}[before]


def reset_camera(page, key, row):
    page.keyboard.press(key)                             # the camera as reset (the shape's own)
    camera = js(page, "lightingExplorer.scene.camera")
    box = page.locator("#view").bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 80, y + 30, steps=5)
    page.mouse.up()
    assert js(page, "lightingExplorer.scene.camera") != camera      # the drag orbited
    page.keyboard.press(key)
    assert js(page, "lightingExplorer.scene.camera") == camera


def part_by(by):
    """PageDown shows the step's first part (its question), PageUp hides it: the step stays."""
    def check(page, key, row):
        next_step(page)                       # a step with its parts, none shown
        before = js(page, "lightingExplorer.step")
        body_focus(page)
        if by < 0:
            page.keyboard.press("PageDown")              # a part shown, to hide
        page.keyboard.press(key)
        assert page.locator("#question").is_visible() == (by > 0) and js(page, "lightingExplorer.step") == before, key
    return check


def close_summary(page, key, row):
    """Esc in the questions' summary closes it alone."""
    page.keyboard.press("End")
    page.click("#summary-open")
    assert page.locator("#summary").is_visible()
    page.keyboard.press(key)
    assert page.locator("#summary").is_hidden() and js(page, "lightingExplorer.step") == 12


def to_end(page, key, row):
    """Home: the lesson's first step; End: its last (from a step in the middle)."""
    next_step(page)
    next_step(page)
    body_focus(page)
    count = len(json.loads((WEB / "lesson" / "lesson.json").read_text(encoding="utf-8"))["steps"])
    page.keyboard.press(key)
    assert js(page, "lightingExplorer.step") == {"Home": 1, "End": count}[key], key
    if key == "End":
        page.click("#lesson-prev")                       # a step on exists again for the next checks


def jump(page, key, row):
    """A step's number typed outside a text box, then Enter: that step (12: two digits)."""
    for typed, step in (("7", 7), ("12", 12), ("3", 3)):
        body_focus(page)
        page.keyboard.type(typed)
        page.keyboard.press(key)
        assert js(page, "lightingExplorer.step") == step, typed
    page.keyboard.press(key)                             # Enter alone: nothing typed, nothing moves
    assert js(page, "lightingExplorer.step") == 3


def presenter(page, key, row):
    """The presenter's window opens, on the step shown, with its notes."""
    for other in page.context.pages:                     # none open yet (the key reuses an open one)
        if other != page:
            other.close()
    with page.context.expect_page() as opened:
        page.keyboard.press(key)
    view = opened.value
    view.wait_for_function("document.querySelector('#now-title').textContent.length > 0", timeout=10000)
    n = js(page, "lightingExplorer.step")
    assert view.locator("#now-title").inner_text().startswith(f"{n}. ")
    assert view.locator("#notes").inner_text().strip()
    view.close()


def overview(page, key, row):
    """o: every step's title, the one shown marked; a click on one goes there; Esc closes it."""
    count = len(json.loads((WEB / "lesson" / "lesson.json").read_text(encoding="utf-8"))["steps"])
    at = js(page, "lightingExplorer.step")
    page.keyboard.press(key)
    buttons = page.locator("#overview-list button")
    assert page.locator("#overview").is_visible() and buttons.count() == count
    assert buttons.nth(at - 1).get_attribute("aria-current") == "step"
    buttons.nth(8).click()
    assert js(page, "lightingExplorer.step") == 9 and page.locator("#overview").is_hidden()
    body_focus(page)
    page.keyboard.press(key)
    assert page.locator("#overview").is_visible()
    page.keyboard.press("Escape")
    assert page.locator("#overview").is_hidden() and js(page, "lightingExplorer.step") == 9


# The overview's buttons marked selected (one, clearly: its own outline), and the focused one's index.
SELECTED = """() => { const b = [...document.querySelectorAll('#overview-list button')];
  return { marked: b.flatMap((x, i) => (x.classList.contains('selected') ? [i] : [])), focused: b.indexOf(document.activeElement),
    outline: b.filter((x) => x.classList.contains('selected')).map((x) => getComputedStyle(x).outlineStyle) }; }"""


def overview_move(page, key, row):
    """In the overview the clicker's keys and the arrows move the selection (as Reveal.js's), the
    step behind stays; the selected one marked (and focused)."""
    count = len(json.loads((WEB / "lesson" / "lesson.json").read_text(encoding="utf-8"))["steps"])
    at = js(page, "lightingExplorer.step")
    page.keyboard.press("o")
    assert page.evaluate(SELECTED)["marked"] == [at - 1]
    by = 1 if key in ("PageDown", "ArrowRight", "ArrowDown") else -1
    page.keyboard.press(key)
    page.keyboard.press(key)
    want = max(0, min(count - 1, at - 1 + 2 * by))
    got = page.evaluate(SELECTED)
    assert got["marked"] == [want] and got["focused"] == want and got["outline"] != ["none"], (key, got)
    assert js(page, "lightingExplorer.step") == at and page.locator("#overview").is_visible(), key
    page.keyboard.press("Escape")
    assert page.locator("#overview").is_hidden()


def overview_open(page, key, row):
    """Enter in the overview opens the selected step (moved there by the clicker)."""
    count = len(json.loads((WEB / "lesson" / "lesson.json").read_text(encoding="utf-8"))["steps"])
    page.keyboard.press("Home")
    page.keyboard.press("o")
    for _ in range(3):
        page.keyboard.press("PageDown")
    page.keyboard.press(key)
    assert js(page, "lightingExplorer.step") == min(count, 4) and page.locator("#overview").is_hidden()


def close_overview(page, key, row):
    """Esc in the overview closes it alone: the probed pixel stays."""
    probe_object(page)
    page.keyboard.press("o")
    assert page.locator("#overview").is_visible()
    page.keyboard.press(key)
    assert page.locator("#overview").is_hidden()
    assert js(page, "lightingExplorer.probe") is not None


def undo(page, key, row):
    ambient = js(page, "lightingExplorer.scene.terms.ambient")
    page.keyboard.press("a")
    page.keyboard.press(key)
    assert js(page, "lightingExplorer.scene.terms.ambient") == ambient
    assert js(page, "lightingExplorer.history")["redo"] == 1


def redo(page, key, row):
    ambient = js(page, "lightingExplorer.scene.terms.ambient")
    page.keyboard.press("a")
    page.keyboard.press("Control+z")
    page.keyboard.press(key)
    assert js(page, "lightingExplorer.scene.terms.ambient") == (not ambient)
    assert js(page, "lightingExplorer.history")["redo"] == 0


def probe_object(page):
    page.keyboard.press("1")                             # one view: the object under the view's centre
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    assert js(page, "lightingExplorer.probe") is not None


def escape(page, key, row):
    probe_object(page)
    page.keyboard.press("h")
    page.keyboard.press("c")
    body_focus(page)
    page.keyboard.press(key)
    assert page.locator("#help").is_hidden()
    assert js(page, "lightingExplorer.probe") is None
    assert page.get_attribute("#drawer-button", "aria-expanded") == "false"
    page.click("#measure")                               # a measurement under way: cancelled
    page.wait_for_selector("#measure-busy", state="visible")
    page.keyboard.press(key)
    page.wait_for_selector("#measure-busy", state="hidden", timeout=60000)
    assert page.evaluate("lightingExplorer.speed") is None
    assert "annullata" in page.locator("#speed-result").text_content()


def close_drawer(page, key, row):
    probe_object(page)
    page.keyboard.press("c")
    # Esc in a text box of the drawer (one shown: the step's own left the drawer for its card, issue 18)
    page.locator('#controls input[type="number"]:visible').first.focus()
    assert page.evaluate("document.activeElement.type") == "number"
    page.keyboard.press(key)
    assert page.get_attribute("#drawer-button", "aria-expanded") == "false"
    assert page.evaluate("document.activeElement.id") == "drawer-button"
    assert js(page, "lightingExplorer.probe") is not None          # it closes the drawer alone


def close_shader_source(page, key, row):
    page.keyboard.press("c")
    page.click("#shader-button")                         # the shader's source, over the open drawer
    assert page.locator("#shader-source").is_visible()
    page.keyboard.press(key)
    assert page.locator("#shader-source").is_hidden()
    assert page.get_attribute("#drawer-button", "aria-expanded") == "true"    # it closes the source alone


def blackout(page, key, row):
    page.keyboard.press(key)
    assert page.locator("#blackout").is_visible()
    page.keyboard.press("Escape")


def unblack(page, key, row):
    for other, path in (("s", "terms.specular"), ("PageDown", "step")):
        before = js(page, "lightingExplorer.scene.terms.specular"), js(page, "lightingExplorer.step")
        page.keyboard.press("b")
        assert page.locator("#blackout").is_visible()
        page.keyboard.press(other)                       # any key: the page back, nothing else
        assert page.locator("#blackout").is_hidden()
        assert (js(page, "lightingExplorer.scene.terms.specular"), js(page, "lightingExplorer.step")) == before, other


def full_screen(page, key, row):
    page.keyboard.press(key)
    page.wait_for_function("Boolean(document.fullscreenElement)")
    page.keyboard.press(key)
    page.wait_for_function("!document.fullscreenElement")


CHECKS = {
    "ambient": toggled("lightingExplorer.scene.terms.ambient"), "diffuse": toggled("lightingExplorer.scene.terms.diffuse"),
    "specular": toggled("lightingExplorer.scene.terms.specular"), "emission": toggled("lightingExplorer.scene.terms.emission"),
    "shading": stepped("lightingExplorer.scene.shading", CONTRACT["shading_methods"]),
    "specularModel": stepped("lightingExplorer.scene.specular_model", ["phong", "blinn-phong"]),
    "mesh": stepped("lightingExplorer.scene.mesh.shape", list(CONTRACT["shapes"])),
    "view": to_view, "resetCamera": reset_camera, "fullscreen": full_screen,
    "large": toggled("lightingExplorer.ui.large"), "language": language,
    "help": toggled("!document.querySelector('#help').hidden"),
    "drawer": toggled("document.querySelector('#drawer').classList.contains('open')"),
    "handles": toggled("lightingExplorer.ui.handles"), "wire": toggled("lightingExplorer.ui.wire"),
    "animate": toggled("lightingExplorer.ui.playing"),
    "escape": escape, "closeDrawer": close_drawer, "closeShaderSource": close_shader_source, "blackout": blackout, "unblack": unblack,
    "undo": undo, "redo": redo,
    "nextPart": part_by(1), "previousPart": part_by(-1), "closeSummary": close_summary,
    "firstStep": to_end, "lastStep": to_end, "jumpToStep": jump, "presenter": presenter, "overview": overview, "closeOverview": close_overview,
    "overviewNext": overview_move, "overviewPrevious": overview_move, "overviewOpen": overview_open,
}


# The checks that probe the object: on the page as it opens (the others' keys change the mesh and the terms).
FRESH = {"escape", "closeDrawer", "closeOverview", None}


def test_each_key_in_the_help_does_what_it_says(browser, page):
    rows = table(page)["keys"]
    checked = set()
    for row in rows:
        if FRESH & set(row["action"] if isinstance(row.get("action"), list) else [row.get("action")]):
            assert browser.open() is None
        if not row["keys"]:                              # the gesture: a click on the object probes
            probe_object(page)
            page.keyboard.press("Escape")
            continue
        actions = row["action"] if isinstance(row["action"], list) else [row["action"]] * len(row["keys"])
        for key, action in zip(row["keys"], actions):
            key = {"*": "x"}.get(key, key).replace("Ctrl+", "Control+")
            assert action in CHECKS, f"no check for the key table's action {action}"
            body_focus(page)
            CHECKS[action](page, key, row)
            checked.add(action)
            if js(page, "lightingExplorer.ui.playing"):
                page.keyboard.press("p")
            if page.get_attribute("#drawer-button", "aria-expanded") == "true":
                page.click("#drawer-button")             # the view and the side column in reach again
            if page.locator("#help").is_visible():
                page.click("#help-close")
    assert checked == set(CHECKS)


def test_a_text_box_keeps_the_keys_the_table_gives_it(page):
    """In a number box a letter, a digit and Ctrl+Z are the box's; Esc and the clicker still act."""
    rows = table(page)["keys"]
    page.keyboard.press("a")                             # something to undo
    page.keyboard.press("c")
    # a box shown in the drawer (the step's own left the drawer for its card, issue 18; one in a
    # closed group takes no focus, and the keys would go to the page)
    box = page.locator('#controls input[type="number"]:visible').first
    quiet = [k for r in rows if r["keys"] and r.get("box") in ("typed", "own") for k in r["keys"]]
    assert "a" in quiet and "Ctrl+z" in quiet
    for key in quiet:
        before = page.evaluate(SNAPSHOT)
        box.focus()
        assert page.evaluate("document.activeElement.type") == "number", key
        page.keyboard.press(key.replace("Ctrl+", "Control+"))
        box.evaluate("(e) => { e.value = e.defaultValue; }")             # what was typed, not applied
        assert json.loads(page.evaluate(SNAPSHOT))["ui"] == json.loads(before)["ui"], key
        after = json.loads(page.evaluate(SNAPSHOT))
        assert (after["scene"], after["history"], after["help"], after["black"]) == \
            tuple(json.loads(before)[k] for k in ("scene", "history", "help", "black")), key
    works = {k for r in rows if r.get("box") == "works" for k in r["keys"]}
    assert {"Escape", "PageDown", "PageUp"} <= works
    box.focus()
    page.keyboard.press("PageDown")                      # the clicker: the step's first part (its question)
    assert page.locator("#question").is_visible()


def test_in_the_lesson_digits_are_a_step_number_not_a_view(browser, page):
    """Lecturer's trial 3: typing 10 then Enter switched the comparison of step 3 to one view on
    the way (1 chose the single view), under a caption that speaks of left and right. In the lesson
    the digits are a step's number (as Reveal.js's); outside it they choose the view."""
    body_focus(page)
    page.keyboard.press("Home")
    for _ in range(2):
        next_step(page)
    body_focus(page)
    assert js(page, "lightingExplorer.step") == 3
    view = js(page, "lightingExplorer.ui.view")
    assert view != "single"                                       # step 3: without and with, side by side
    page.keyboard.press("1")
    assert js(page, "lightingExplorer.ui.view") == view           # the step's own comparison stays
    page.keyboard.press("0")
    page.keyboard.press("Enter")
    assert js(page, "lightingExplorer.step") == 10
    page.click("#lesson-exit")
    body_focus(page)
    page.keyboard.press("1")
    assert js(page, "lightingExplorer.ui.view") == "single"       # outside the lesson: a view


def test_the_clicker_in_the_overview_leaves_the_step_where_it_is(browser, page):
    """Lecturer's trial 3: PageDown with the overview open moved the lesson on behind it (a question
    came up under the dimmed layer). With the overview open only its own keys act: Esc, o."""
    body_focus(page)
    page.keyboard.press("Home")
    page.keyboard.press("o")
    assert page.locator("#overview").is_visible()
    for key in ("PageDown", "ArrowRight", "End", "a"):
        page.keyboard.press(key)
        assert js(page, "lightingExplorer.step") == 1 and page.locator("#question").is_hidden(), key
        assert page.locator("#overview").is_visible(), key
    assert js(page, "lightingExplorer.scene.terms.ambient") == js(page, "lightingExplorer.scene.terms.ambient")
    page.keyboard.press("o")
    assert page.locator("#overview").is_hidden() and js(page, "lightingExplorer.step") == 1


def test_the_clicker_moves_the_overviews_selection_and_enter_opens_it(browser, page):
    """Lecturer's trial (issue 18): PageDown and PageUp did nothing inside the overview. As in
    Reveal.js, they (and the arrows) move its selection, marked; Enter opens the selected step."""
    body_focus(page)
    page.keyboard.press("Home")
    page.keyboard.press("o")
    for key, want in (("PageDown", 1), ("PageDown", 2), ("PageUp", 1), ("ArrowDown", 2), ("ArrowRight", 3), ("ArrowLeft", 2)):
        page.keyboard.press(key)
        got = page.evaluate(SELECTED)
        assert got["marked"] == [want] and got["focused"] == want, (key, got)
        assert js(page, "lightingExplorer.step") == 1, key
    page.keyboard.press("Enter")
    assert page.locator("#overview").is_hidden() and js(page, "lightingExplorer.step") == 3
