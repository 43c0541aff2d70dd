"""The peer benchmark (build.py bench --peer): this page's renderer against three.js
MeshPhongMaterial on the same scenes in the same headless Chromium. three.js is the benchmark's
alone: build.py installs it into .cache/peer/ (ignored by git), and only this tool's own server
serves it, beside web/, from 127.0.0.1. Never part of the page.

    scenes.py  the points (shape, detail, lights, size) as scene files
    server.py  the local server: web/ at /, pages/ at /peer/, the cached three.js at /three/
    run.py     drives Chromium: the points interleaved page by page, first frame, control latency
    chart.py   the chart (frame time against triangles)
    pages/     the benchmark pages (common.js, here.js: this page's side, threeside.js, variants.js)
"""
