"""The frame-time readout names its method in the page's language. Whether what it shows agrees
with an independent synchronised measurement (two timings compared) is build.py bench's question
(reference/tools/frametime.py; bench.json's frame_time_readout): beside two busy CPU loops the
comparison failed here, so it is no test; tests/test_bench.py checks the bench records it."""


def test_frame_time_readout_names_its_method_in_italian(browser):
    browser.page.set_viewport_size({"width": 1280, "height": 720})
    # fitted to the window, as a class sees it, as the bench measures it
    assert browser.open("several-lights.json#res=fit") is None
    browser.page.evaluate("""async () => {     // the page redraws a while, so that its timer samples
      const until = performance.now() + 1300;
      while (performance.now() < until) { window.lightingExplorer.draw(); await new Promise(requestAnimationFrame); }
    }""")
    browser.page.wait_for_function("document.querySelector('#frame-time').textContent.includes('fotogrammi/s')")
    method = browser.page.evaluate("document.querySelector('#frame-time').dataset.method")
    text = browser.page.locator("#frame-time").text_content()
    words = {"gpu": "misurato dalla GPU", "sync": "tempo reale sincronizzato"}      # the page opens in Italian
    assert words[method] in text and "fotogrammi/s" in text, text


def test_frame_time_readout_names_its_method_in_english(browser):
    browser.page.set_viewport_size({"width": 1280, "height": 720})
    browser.page.goto(browser.url + "index.html#lang=en")
    browser.page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    browser.page.wait_for_function("document.querySelector('#frame-time').textContent.includes('fps')")
    text = browser.page.locator("#frame-time").text_content()
    assert ("GPU timer" in text) or ("synchronised wall time" in text), text
