// main.js: the Lighting Explorer, started. Load what the page needs; read the state it opens
// with (a link, a scene file); make the one store of it (store.js); build the rooms that show
// and change it, each of which follows the store on its own; draw the first frame.
import { loadContext } from "./scene/scene.js";
import { parseTeapot } from "./mesh/shapes.js";
import { loadShaderFiles } from "./gl/shaders.js";
import { Controls, keepSlidersFromSwipes } from "./ui/controls.js";
import { say } from "./ui/i18n.js";
import { WebGLUnavailable } from "./core/errors.js";
import { createStore } from "./store.js";
import { createMeshes } from "./mesh/meshes.js";
import { createFrame } from "./view/frame.js";
import { createOverlays } from "./view/overlays.js";
import { setupOrbit } from "./view/orbit.js";
import { createProbePanel } from "./panels/probe.js";
import { createProbeDiagram } from "./panels/probe-diagram.js";
import { createPlotsPanel } from "./panels/plots.js";
import { createMaterialTable } from "./panels/material-table.js";
import { createSpeedPanel } from "./panels/speed.js";
import { createShaderSource } from "./panels/shader-source.js";
import { setupToolbar } from "./ui/toolbar.js";
import { setupShortcuts } from "./ui/shortcuts.js";
import { createIo, readStart, validated } from "./scene/io.js";
import { setupMeshOpen } from "./mesh/open.js";
import { loadLesson, setupLesson, taughtAt } from "./lesson/lesson.js";
import { setupPresenter } from "./lesson/presenter.js";
import { setupLessonMaker } from "./lesson/lesson-maker.js";
import { statusText } from "./ui/status-line.js";
import { setupBlackout } from "./ui/blackout.js";
import { fail, notify, reportProblems, setError, setMessageLanguage, setStatus } from "./ui/messages.js";
import { exposeHook } from "./testhook.js";
import { setupDrawer } from "./ui/drawer.js";
import { boundingSphere } from "./math/bounds.js";
import { createHistory } from "./scene/history.js";
import { createAnimation, setupAnimationControls } from "./view/animation.js";
import { createPitfalls } from "./lesson/pitfalls.js";
import { clone } from "./core/values.js";
import { setupExercises } from "./exercises/exercises.js";
import { setupEmbed } from "./ui/embed.js";

const $ = (sel) => document.querySelector(sel);
const canvas = $("#view");

// The control panel (ui/controls.js), built from data/params.json: built anew for a new scene or
// language, its values read again after any change of the scene.
function setupControls(store) {
  const controls = new Controls($("#controls"), store.ctx, (path, value) => store.editScene(path, value));
  keepSlidersFromSwipes();   // a swipe over a slider scrolls and leaves its value (ui/controls.js)
  controls.onClamp = (text) => notify(text);
  const sizeLine = $("#drawing-size");   // kept: a rebuild of the panel would drop it with the old controls
  const build = () => {
    controls.build(store.scene, store.ui.lang);
    const summary = $("#controls .group-view > summary");   // "view and camera" tells the drawing's real size
    if (summary && sizeLine) summary.after(sizeLine);
  };
  store.subscribe(["scene:new", "lang"], build);
  let fromFile = Boolean(store.scene.mesh.file);   // a mesh file has other controls than a shape
  store.subscribe(["scene"], () => {
    if (Boolean(store.scene.mesh.file) !== fromFile) { fromFile = !fromFile; build(); } else controls.sync();
  }, { paced: true });   // the controls follow a drag of the view's handles ten times a second (store.js)
  build();
}

// "first-frame" in the page's performance timeline once the first frame is really drawn (reading
// a pixel back waits for the GPU; gl.finish() returns early in Chromium): the benchmark's time to
// first frame. Marked on the way, for its phases: "modules-run" (main.js starts), "files-read"
// (the data, shaders and lesson in), "context-made" (the WebGL2 context and renderer).
function markFirstFrame(gl) {
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  performance.mark("first-frame");
}

function showNoWebGL(lang, e) {
  document.body.classList.add("no-webgl");
  $("#fatal").textContent = say(lang, "noWebGL2");
  $("#fatal").hidden = false;
  setError(e.message);
}

async function start() {
  performance.mark("modules-run");
  // Everything the page reads, downloading at once (index.html preloads it). (Asking for the WebGL2
  // context meanwhile, to overlap its making with the downloads, measured slower: issue 9's notes.)
  const context = loadContext();
  const [ctx, files, teapotText, lesson] = await Promise.all([context, loadShaderFiles(),
    fetch("data/utah-teapot.txt").then((r) => r.text()),
    loadLesson(context.then((c) => (text, name) => validated(text, c, name)))]);
  performance.mark("files-read");
  const meshes = createMeshes(parseTeapot(teapotText));
  setupEmbed({ toggle: $("#lesson-controls-toggle") });     // ?embed: inside a deck's iframe, before the first layout
  const opening = await readStart(ctx, meshes, lesson);
  const store = createStore(ctx, opening.scene, opening.ui, fail);
  const history = createHistory(store, { undo: $("#undo"), redo: $("#redo") });
  let frame;
  try {
    frame = createFrame({ canvas, files, store, meshes, onError: fail,
      onLost: () => notify({ key: "contextLost" }), onRestored: () => notify({ key: "contextRestored" }),
      onBusy: (busy) => (busy ? setStatus(say(store.ui.lang, "meshBuilding")) : showStatus()) });
  } catch (e) {
    if (!(e instanceof WebGLUnavailable)) throw e;
    showNoWebGL(store.ui.lang, e);
    return null;
  }
  performance.mark("context-made");
  setMessageLanguage(store.ui.lang);
  store.subscribe(["lang"], () => setMessageLanguage(store.ui.lang));
  let overlays = null;
  const io = createIo({ store, frame, canvas, meshes, lesson, marks: () => overlays && overlays.marks });
  setupMeshOpen({ store, meshes, input: $("#open-mesh"), dropTarget: canvas });
  setupToolbar({ store, io });      // before the overlays: the page's words and text size settle first
  setupControls(store);
  const probe = createProbePanel({ store, frame, meshes, valuesBox: $("#probe-values"), equationBox: $("#equation"),
    taught: () => taughtAt(lesson, store.ui.step) });
  createProbeDiagram({ store, box: $("#probe-diagram") });
  overlays = createOverlays({ store, frame, canvas, overlay: $("#overlay"), divider: $("#divider"), onClick: probe.probeAt });
  let sphere = { key: "", value: null };     // the object's bounding sphere, for the scene as it is
  const objectSphere = () => {
    const key = meshes.keyOf(store.scene) + JSON.stringify(store.scene.transform);
    if (key !== sphere.key) {
      meshes.ensure(frame.renderer, store.scene);
      sphere = { key, value: boundingSphere(meshes.get(meshes.keyOf(store.scene)).positions, store.scene.transform) };
    }
    return sphere.value;
  };
  setupOrbit({ canvas, store, onClick: probe.probeAt, sphere: objectSphere, size: () => frame.size });
  const plots = createPlotsPanel({ store, lightSelect: $("#plot-light"), figures: $("#plots-figures"),
    tennisBox: $("#tennis-figure"), raysInput: $("#tennis-n"), tiltInput: $("#tennis-tilt"),
    objectMesh: () => { if (meshes.large(store.scene)) return null; meshes.ensure(frame.renderer, store.scene); return meshes.get(meshes.keyOf(store.scene)); } });
  frame.afterDraw(plots.meshDrawn);
  const speed = createSpeedPanel({ store, frame, meshes, boxes: { table: $("#speed-table"), result: $("#speed-result"),
    machine: $("#bench-machine"), charts: $("#bench-charts"), frameTime: $("#frame-time"),
    measureButton: $("#measure"), autoButton: $("#auto"),
    busy: $("#measure-busy"), progress: $("#measure-progress"), step: $("#measure-step"), cancelButton: $("#measure-cancel") } });
  frame.afterDraw(speed.showFrameTime);
  createMaterialTable({ store, box: $("#material-slide") });
  createPitfalls({ store, frame, meshes, select: $("#pitfall"), line: $("#pitfall-line") });
  const shaderSource = createShaderSource({ store, frame, dialog: $("#shader-source"), files: $("#shader-files"), button: $("#shader-button"), closeButton: $("#shader-close") });
  const size = $("#drawing-size");
  let drawn = null;
  const showSize = (stats) => {
    drawn = stats || drawn;
    if (!drawn) return;
    const { width: sw, height: sh } = store.scene.image;
    const how = store.ui.res === "scene" ? say(store.ui.lang, "sceneSize") : say(store.ui.lang, "fit");
    size.textContent = say(store.ui.lang, "drawingSize", { w: drawn.w, h: drawn.h, how, sw, sh });
  };
  frame.afterDraw(showSize);
  store.subscribe(["lang"], () => showSize());
  // the open drawer takes a column of its own (layout.css): the view and its overlays, resized to
  // the room left, as for a window resized
  const drawer = setupDrawer({ drawer: $("#drawer"), button: $("#drawer-button"), closeButton: $("#drawer-close"),
    onChange: () => window.dispatchEvent(new Event("resize")) });
  // so too where the page itself resizes the stage: on a narrow screen the lesson's card, a bottom
  // sheet, narrows it (layout.css); the panels' labels and handles were left where they were; and
  // step 8's table of materials, shown beside the view, takes its room (view/frame.js)
  const resized = new ResizeObserver(() => requestAnimationFrame(() => window.dispatchEvent(new Event("resize"))));
  resized.observe($(".stage"));
  resized.observe($("#material-slide"));
  const animation = createAnimation({ store, history, frame });
  setupAnimationControls(store, { play: $("#play"), turn: $("#turn"), speed: $("#turn-speed"), speedValue: $("#turn-speed-value") });
  $("#reset-scene").addEventListener("click", () => store.restoreScene(clone(store.opened)));
  const blackout = setupBlackout();
  const lessonBar = setupLesson({ store, lesson, probeAt: probe.probeAt, probeShare: probe.probeShare, canvas, renderer: () => frame.renderer, history });
  setupLessonMaker({ store, lesson: lessonBar, box: $("#lesson-maker") });
  const exercises = setupExercises({ store, frame, meshes, probe, history, canvas });
  const presenter = setupPresenter({ store, lesson: lessonBar, button: $("#presenter-open"), blackout });
  // The key table's actions and places that are not the store's own (ui/keys.js).
  setupShortcuts(store, {
    actions: { closeShaderSource: () => shaderSource.close(), drawer: () => drawer.toggle(), closeDrawer: () => drawer.toggle(false), escape: () => { drawer.toggle(false); speed.cancel(); },
      animate: animation.toggle, blackout: blackout.show, unblack: blackout.hide, undo: history.undo, redo: history.redo,
      nextPart: lessonBar.nextPart, previousPart: lessonBar.previousPart,
      closeSummary: lessonBar.questions.closeSummary, firstStep: lessonBar.first, lastStep: lessonBar.last,
      jumpToStep: lessonBar.jumpTo, presenter: presenter.open, overview: lessonBar.overview, closeOverview: lessonBar.closeOverview,
      overviewNext: lessonBar.overviewNext, overviewPrevious: lessonBar.overviewPrevious, overviewOpen: lessonBar.overviewOpen },
    states: { black: () => blackout.shown, shaderSource: () => shaderSource.shown, drawer: (e) => drawer.holds(e.target), lesson: () => lessonBar.shown, overview: () => lessonBar.overviewShown,
      summary: () => lessonBar.questions.summaryShown,
      lessonHere: () => lessonBar.steps.length > 0, outsideLesson: () => !lessonBar.shown },
  });
  const showStatus = () => setStatus(statusText(store.scene, store.ui.lang, store.ui, store.ctx.materials));
  store.subscribe(["scene", "lang", "view", "compare"], showStatus, { paced: true });

  reportProblems([...lesson.problems, ...opening.problems]);
  frame.drawNow();
  if (/^\d+,\d+$/.test(opening.probe || "")) {
    const [x, y] = opening.probe.split(",").map(Number);
    if (x < frame.size[0] && y < frame.size[1]) probe.probeAt(x, y);
  } else if (opening.bareStep) lessonBar.probeStep();     // #step=7 as PageDown arrives there: its pixel probed
  showStatus();
  markFirstFrame(frame.renderer.gl);
  if (!frame.renderer.fragmentHighp) notify({ key: "highpMissing" }, "error");
  return { store, frame, meshes, probe, plots, speed, io, lesson: lessonBar, history, exercises };
}

exposeHook();
start().then((rooms) => exposeHook(rooms, true), (e) => { fail(e); exposeHook(null, true); });
