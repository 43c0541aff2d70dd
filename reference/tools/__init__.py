"""The harnesses and tools around the float64 reference (reference/): the page's shaders headless
through EGL (egl_app) and in Chromium (browser, server), PNG files (images), the golden comparison
(compare), HTML reports (report), speed against accuracy (bench, charts), where methods fail
(stability) and what build.py's commands do (commands). Nothing in reference/ imports from here."""
