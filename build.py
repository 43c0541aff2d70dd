#!/usr/bin/env python3
"""Lighting Explorer: one entry point for the maintainer and the class.

    python3 build.py serve [--port 8000] [--host 127.0.0.1]   the page, static, nothing installed
    python3 build.py render SCENE.json --engine reference|app|browser|truth --out OUT.png
    python3 build.py goldens [--check] [SCENE ...]            regenerate or check web/scenes/*.png
    python3 build.py bench [--quick] [--out DIR]              speed against accuracy: JSON and charts
    python3 build.py bench --peer [--quick] [--out DIR]       this page's renderer against three.js
    python3 build.py bench --motion [--quick] [--out DIR]     frames while something moves, adaptive resolution on and off
    python3 build.py test [PYTEST ARGS ...]                   set everything up, then run pytest
    python3 build.py bundle [--out output/lighting-explorer.html]   the page as one file, for file://
    python3 build.py lesson check LESSON.json [--lang en|it]  a lecturer's lesson: one line per mistake

Only the standard library is imported up here, so that `serve` works on a bare machine; the
other commands re-run themselves inside .venv/, which they create from requirements.txt.
"""
import argparse
import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
REQUIREMENTS = ROOT / "requirements.txt"
STAMP = VENV / ".requirements.sha256"
# Debian packages: Mesa's EGL and llvmpipe for headless GL (every drawing command), and the
# browser (the tests, the report, --engine browser).
GL_PACKAGES = ["libegl-mesa0", "libgl1-mesa-dri", "libegl1", "libgles2"]
BROWSER_PACKAGES = ["chromium"]
# Firefox ESR and WebKitGTK (Safari's engine) for tests/test_engines.py, under an X display of their
# own; geckodriver is built by cargo into ~/.cache/lighting-explorer/ (reference/tools/engines.py).
ENGINE_PACKAGES = ["firefox-esr", "webkit2gtk-driver", "xvfb"]
# three.js, for the peer benchmark alone (bench --peer): pinned, installed by npm into a folder
# git ignores, served only by the benchmark's own server; never part of the page.
THREE_PIN = "three@0.187.0"
PEER_CACHE = ROOT / ".cache" / "peer"
# axe-core, for the accessibility test alone (tests/test_accessibility.py): pinned, installed by
# npm into a folder git ignores, injected into the page by the test; never served to users.
AXE_PIN = "axe-core@4.14.1"
AXE_CACHE = ROOT / ".cache" / "axe"


def say(msg):
    print(f"build.py: {msg}", flush=True)


def fail(msg, status=2):
    print(f"build.py: error: {msg}", file=sys.stderr, flush=True)
    sys.exit(status)


# ---------------------------------------------------------------------------------------------
# Set-up: the virtual environment and the Debian packages

def venv_python():
    return VENV / "bin" / "python"


def inside_venv():
    return Path(sys.prefix).resolve() == VENV.resolve()


def requirements_hash():
    return hashlib.sha256(REQUIREMENTS.read_bytes()).hexdigest()


def run(cmd, **kw):
    say("$ " + " ".join(str(c) for c in cmd))
    return subprocess.run([str(c) for c in cmd], **kw).returncode


def is_root():
    return hasattr(os, "geteuid") and os.geteuid() == 0


def apt_install(packages):
    if not is_root():
        fail(f"missing Debian packages {', '.join(packages)}: install them (sudo apt-get install "
             f"{' '.join(packages)}) or run as root so that build.py can", 3)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    if run(["apt-get", "update", "-qq"], env=env) or \
            run(["apt-get", "install", "-y", "-qq", "--no-install-recommends", *packages], env=env):
        fail(f"apt-get could not install {', '.join(packages)}", 3)


def ensure_venv():
    """Create .venv/ and install the pinned packages when missing or when requirements.txt changed."""
    if venv_python().exists() and STAMP.exists() and STAMP.read_text().strip() == requirements_hash():
        return
    if not venv_python().exists():
        if run([sys.executable, "-m", "venv", VENV]) != 0:
            if is_root():
                apt_install(["python3-venv"])
            if run([sys.executable, "-m", "venv", VENV]) != 0:
                fail("cannot create the virtual environment .venv/ (python3 -m venv failed)", 3)
    if run([venv_python(), "-m", "pip", "install", "--disable-pip-version-check", "-q",
            "-r", REQUIREMENTS]) != 0:
        fail("pip could not install requirements.txt into .venv/", 3)
    STAMP.write_text(requirements_hash())
    say(f"wrote {STAMP}")


def debian_installed(pkg):
    if shutil.which("dpkg-query") is None:
        return True          # not a Debian system: nothing to check with, nothing to install with
    r = subprocess.run(["dpkg-query", "-W", "-f=${Status}", pkg], capture_output=True, text=True)
    return r.returncode == 0 and "install ok installed" in r.stdout


def ensure_debian(browser=True):
    missing = [pkg for pkg in GL_PACKAGES + (BROWSER_PACKAGES if browser else []) if not debian_installed(pkg)]
    if "chromium" in missing and shutil.which("chromium"):
        missing.remove("chromium")   # a chromium from elsewhere will do
    if missing:
        apt_install(missing)


def ensure_engines():
    """Firefox ESR, WebKitGTK and Xvfb (apt), and geckodriver (built once, cached outside the clone)."""
    missing = [pkg for pkg in ENGINE_PACKAGES if not debian_installed(pkg)]
    if missing:
        apt_install(missing)
    sys.path.insert(0, str(ROOT))
    from reference.tools.engines import GECKODRIVER, ensure_geckodriver
    if not GECKODRIVER.exists():
        if shutil.which("cargo") is None and is_root():
            apt_install(["cargo"])
        say("building geckodriver once for this machine (8-18 minutes)")
        if shutil.which("cargo") is None or not ensure_geckodriver(run):
            fail(f"cannot build geckodriver into {GECKODRIVER.parent}: install Rust (https://rustup.rs), "
                 "then run build.py test again", 3)


def three_build():
    """Install the pinned three.js into .cache/peer/ unless it is there; returns (its build/ folder,
    its version)."""
    return npm_install(THREE_PIN, PEER_CACHE) / "build", THREE_PIN.split("@")[1]


def npm_install(pin, cache):
    """Install the pinned npm package `pin` (name@version) into cache/ unless it is there; returns
    its folder."""
    name, version = pin.split("@")
    package = cache / "node_modules" / name
    manifest = package / "package.json"
    if not (manifest.exists() and f'"version": "{version}"' in manifest.read_text()):
        if shutil.which("npm") is None:
            if is_root():
                apt_install(["npm"])
            else:
                fail(f"installing {pin} needs npm: sudo apt-get install npm", 3)
        cache.mkdir(parents=True, exist_ok=True)
        if run(["npm", "install", "--prefix", cache, "--no-save", "--no-audit", "--no-fund",
                "--loglevel=error", pin]) != 0 or not manifest.exists():
            fail(f"npm could not install {pin} into {cache}", 3)
        say(f"wrote {package}")
    return package


def axe_core():
    """The path of axe-core's axe.min.js (installed into .cache/axe/ when missing)."""
    return npm_install(AXE_PIN, AXE_CACHE) / "axe.min.js"


def reexec_in_venv():
    """Run this same command again with .venv's Python (a no-op when already there)."""
    if inside_venv():
        return
    ensure_venv()
    env = dict(os.environ, PYOPENGL_PLATFORM="egl", EGL_PLATFORM="surfaceless")
    os.execve(str(venv_python()), [str(venv_python()), str(Path(__file__).resolve()), *sys.argv[1:]], env)


# ---------------------------------------------------------------------------------------------
# Commands

def cmd_serve(args):
    sys.path.insert(0, str(ROOT))
    from reference.tools.server import make_server
    try:
        server = make_server(args.host, args.port)
    except OSError as e:
        fail(f"cannot serve on {args.host}:{args.port} ({e.strerror}); allowed: a free port, e.g. --port 8001")
    host, port = server.server_address[:2]
    say(f"serving web/ at http://{host}:{port}/  (golden scenes: "
        f"http://{host}:{port}/index.html?scene=scenes/all-terms.json); Ctrl-C stops")
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        say("stopped")


def cmd_bundle(args):
    from reference.tools.bundle import bundle_command, write_file_note
    if write_file_note():
        say(f"wrote {ROOT / 'web' / 'index.html'} (its file note, from web/i18n/*.json)")
    say(f"wrote {bundle_command(args.out)} (one file: open it by double-click, offline)")


def cmd_render(args):
    from reference.tools.commands import render_command
    ensure_debian(browser=args.engine == "browser")
    render_command(args.scene, args.engine, args.out)


def cmd_goldens(args):
    from reference.tools.commands import goldens_command
    ensure_debian(browser=not args.check)     # the report draws every scene in the browser too
    return goldens_command(args.scenes, args.check)


def cmd_bench(args):
    if args.peer:
        return cmd_bench_peer(args)
    from reference.tools.commands import bench_command, motion_command
    ensure_debian()           # the browser too: the frame-time readout is measured in the page
    if args.motion:
        return motion_command(args.quick, args.out)
    bench_command(args.quick, args.out)


def cmd_bench_peer(args):
    from reference.tools.peer.run import peer_command
    ensure_debian(browser=True)
    build, version = three_build()
    # --quick (the test suite's) never overwrites the committed chart: output/ unless --out says
    out = args.out or str(ROOT / ("output/peer-quick" if args.quick else "web/bench"))
    peer_command(args.quick, out, build, f"three.js {version}")


def cmd_lesson(args):
    """A lesson file checked (reference/lesson.py): one line per mistake, in English or Italian."""
    from reference.lesson import lesson_check_lines
    lines, fine = lesson_check_lines(args.file, args.lang)
    for line in lines:
        print(f"build.py: error: {line}", file=sys.stderr, flush=True)
    if not lines:
        say(fine)
    return 1 if lines else 0


def cmd_test(args):
    ensure_debian()     # axe-core (npm) is installed by the accessibility test itself, where it runs
    ensure_engines()
    # The whole suite, unless the arguments name tests of their own (a file, a folder, file::test).
    names_tests = any(not a.startswith("-") and (ROOT / a.split("::")[0]).exists() for a in args.pytest_args)
    where = [] if names_tests else [str(ROOT / "tests")]
    status = subprocess.run([sys.executable, "-m", "pytest", *where, *args.pytest_args], cwd=ROOT).returncode
    return status


def parser():
    p = argparse.ArgumentParser(prog="build.py", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("serve", help="serve web/ statically (nothing to install)")
    s.add_argument("--port", type=int, default=8000)
    s.add_argument("--host", default="127.0.0.1")
    s.set_defaults(func=cmd_serve, needs_venv=False)
    u = sub.add_parser("bundle", help="write the page as one self-contained HTML file that works from file://")
    u.add_argument("--out", default=str(ROOT / "output" / "lighting-explorer.html"))
    u.set_defaults(func=cmd_bundle, needs_venv=False)
    r = sub.add_parser("render", help="draw one scene with one engine")
    r.add_argument("scene")
    r.add_argument("--engine", choices=["reference", "app", "browser", "truth"], default="reference",
                   help="truth: the exact surface of a built-in shape, shaded per pixel (reference/truth.py)")
    r.add_argument("--out", required=True)
    r.set_defaults(func=cmd_render, needs_venv=True)
    g = sub.add_parser("goldens", help="regenerate the golden images of web/scenes/ (and a report)")
    g.add_argument("--check", action="store_true", help="write nothing; exit 1 where a golden is stale")
    g.add_argument("scenes", nargs="*")
    g.set_defaults(func=cmd_goldens, needs_venv=True)
    b = sub.add_parser("bench", help="measure speed against accuracy; write bench.json and the charts")
    b.add_argument("--quick", action="store_true", help="a small, fast run (the test suite's)")
    b.add_argument("--peer", action="store_true", help="this page's renderer against three.js in headless Chromium: "
                   "peer.json and peer.png (installs the pinned three.js into .cache/peer/)")
    b.add_argument("--motion", action="store_true", help="only the frames while something moves (bench.json's "
                   "\"motion\", which a whole run measures too): motion.json")
    b.add_argument("--out", help="folder for the JSON and the charts (default web/bench/, the committed results; "
                                 "with --quick output/bench/ or output/peer-quick/, so that a quick run never replaces them)")
    b.set_defaults(func=cmd_bench, needs_venv=True)
    les = sub.add_parser("lesson", help="check a lesson file (docs/lesson-format.md): one line per mistake")
    les.add_argument("action", choices=["check"])
    les.add_argument("file")
    les.add_argument("--lang", choices=["en", "it"], default="en", help="the language of the lines (default en)")
    les.set_defaults(func=cmd_lesson, needs_venv=True)
    t = sub.add_parser("test", help="set up everything, then run the test suite (more arguments go to pytest)")
    t.set_defaults(func=cmd_test, needs_venv=True)
    return p


def main(argv=None):
    """Run the command argv (default sys.argv[1:]); returns its exit status or exits with it.
    The tests call it in their own process, inside .venv, where nothing is re-executed."""
    p = parser()
    args, extra = p.parse_known_args(argv)
    if extra and args.command != "test":
        p.error(f"unrecognized arguments: {' '.join(extra)}")
    args.pytest_args = extra
    if args.needs_venv:
        reexec_in_venv()
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    if not args.needs_venv:
        return args.func(args)
    from reference.scene import SceneError
    try:
        return args.func(args)
    except SceneError as e:
        fail(str(e))
    except OSError as e:
        fail(f"{e.filename or ''}: {e.strerror or e}".lstrip(": "))


if __name__ == "__main__":
    sys.exit(main() or 0)
