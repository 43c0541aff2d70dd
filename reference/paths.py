"""Where the project's shared data lives. The page (web/) and the reference read the same files."""
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WEB = ROOT / "web"
DATA = WEB / "data"
SHADERS = WEB / "shaders"
PARAMS_FILE = DATA / "params.json"
WORDS_DIR = WEB / "i18n"   # the words, one file per language (web/js/ui/i18n.js reads the same files)
MATERIALS_FILE = DATA / "materials.tsv"
TEAPOT_FILE = DATA / "utah-teapot.txt"
SCENES = WEB / "scenes"   # the golden scenes: under web/, so that any static copy of the page has them
LESSON = WEB / "lesson"   # the lesson: lesson.json lists its steps, each a scene file beside it
LESSON_FILE = LESSON / "lesson.json"
OUTPUT = ROOT / "output"  # ignored: reports, failed-test images, benchmark results
