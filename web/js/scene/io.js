// scene/io.js: the state in and out of the page. The URL holds the whole state in its hash (a link
// reproduces the view); ?scene=FILE opens a scene file at its own size; scene files are imported
// and exported in the format of web/scenes/; the picture is saved as PNG. What comes in is
// validated (scene/url-state.js, scene/scene.js): the valid rest is kept, and what was wrong is said.
import { decodeHash, encodeHash, sceneToFile } from "./url-state.js";
import { validate } from "./scene.js";
import { parseText } from "./scene-text.js";
import { formatError } from "../ui/scene-wording.js";
import { preferredLanguage, say } from "../ui/i18n.js";
import { SETTING, SETTINGS, keysWhere, readSetting, writeSettings } from "./settings.js";
import { notify, textOf } from "../ui/messages.js";
import { stepSettings } from "../lesson/lesson.js";
import { isMeshName, readMesh, fetchMesh } from "../mesh/open.js";
import { slide, slideArea, snapshot } from "../view/snapshot.js";
import { pixelOf } from "../view/views.js";
import { download } from "../ui/download.js";
import { clone } from "../core/values.js";

// The one call to the validator, on a scene's JSON text (its size and nesting checked first): always
// a valid scene (the default wherever the text was wrong), `unreadable` when nothing of the text
// could be used, and a message per structured error, worded in whatever language the page is in.
export function validated(text, ctx, name) {
  const read = parseText(text);
  const { scene, errors } = validate(read.errors.length ? {} : read.raw, ctx);
  const problems = [...read.errors, ...errors].map((e) => (lang) => `${name}: ${formatError(e, lang)}`);
  return { scene, problems, errors: [...read.errors, ...errors], unreadable: read.errors.length > 0 };
}

// A hash read: {scene (null where it holds none), ui (the settings it gives), probe, problems}; each
// setting read as the settings table says (scene/settings.js).
// lesson: {steps} (lesson/lesson.js): step=N opens step N's scene and settings, unless the hash holds a
// scene of its own (a link made in the lesson: the step's caption over the scene as it was).
export function readHash(hash, ctx, scene, lesson = { steps: [] }) {
  const { sceneText, ui: given } = decodeHash(hash);
  const problems = [];
  let found = null, ui = {};
  const read = (s, where) => {
    const r = readSetting(s, given[s.url], where);
    if (r.problem) problems.push(r.problem);
    return r;
  };
  if (given[SETTING.step.url] !== undefined) {
    const r = read(SETTING.step, { steps: lesson.steps.length });
    if (!r.problem) {
      ui = stepSettings(lesson, r.value);
      if (sceneText === null) found = clone(lesson.steps[r.value - 1].scene);
    }
  }
  if (sceneText !== null) {
    const r = validated(sceneText, ctx, "URL");
    found = r.scene;
    problems.push(...r.problems);
  }
  // the probe is taken once the page has drawn (main.js), not set: a pixel is probed anew
  for (const s of SETTINGS) {
    if (!s.url || s === SETTING.step || given[s.url] === undefined) continue;
    const r = read(s, { lights: (found || scene).lights.length });
    if (!r.problem && s.format !== "pixel") ui[s.key] = r.value;
  }
  // bareStep: a step and no scene nor probe of its own: the step opens as the clicker arrives at it, its pixel probed
  const bareStep = given[SETTING.step.url] !== undefined && sceneText === null && given[SETTING.probe.url] === undefined;
  return { scene: found, ui, probe: given[SETTING.probe.url], meshUrl: given.mesh, bareStep, problems };
}

// A mesh problem at start-up, said once with what the page does about it.
const withDefault = (problem) => (lang) => `${textOf(problem, lang)}; ${say(lang, "meshDefault")}`;

// What the page opens with: {scene, ui, probe ("x,y" or undefined), bareStep (a lesson step as the clicker opens it), problems}. With neither a
// scene file nor a hash, the lesson's first step (a class starts there; lesson/lesson.js). A scene that
// names a mesh file has it fetched (relative to the scene file's URL, or from the hash's mesh=
// setting) into `meshes`; where it cannot be, one message says why and the page opens the default.
export async function readStart(ctx, meshes, lesson = { steps: [] }) {
  const problems = [], ui = {};
  const fallback = validate({}, ctx).scene;
  let scene = fallback;
  const lang = () => readSetting(SETTING.lang, decodeHash(location.hash).ui[SETTING.lang.url]).value ?? preferredLanguage() ?? SETTING.lang.default;
  const file = new URLSearchParams(location.search).get("scene");
  const preferred = preferredLanguage();            // a link's lang= wins over it
  if (preferred) ui.lang = preferred;
  // a lecturer's lesson (?lesson=) opens at its first step too, with a link's settings (lang=) that name no step nor scene
  const given = decodeHash(location.hash);
  const ownStart = lesson.own && given.sceneText === null && given.ui[SETTING.step.url] === undefined;
  if (!file && (!location.hash || ownStart) && lesson.steps.length) {
    const hash = location.hash ? readHash(location.hash, ctx, scene, lesson) : { ui: {}, problems: [] };
    problems.push(...hash.problems);
    return { scene: clone(lesson.steps[0].scene), ui: { ...stepSettings(lesson, 1), ...ui, ...hash.ui }, bareStep: true, problems };
  }
  if (file) {
    ui.res = "scene";     // a scene file is drawn at its own size, as its golden image
    const response = await fetch(file);
    if (response.ok) {
      const r = validated(await response.text(), ctx, file);
      scene = r.scene;
      problems.push(...r.problems);
      const named = scene.mesh.file;
      if (named) {
        const got = await fetchMesh(meshes, new URL(named, new URL(file, location.href)), named, lang);
        if (got.problem) { problems.push(withDefault(got.problem)); scene = fallback; }
        else scene.mesh.hash = got.hash;
      }
    } else {
      problems.push({ key: "sceneHttp", args: { name: file, status: response.status } });
    }
  }
  if (!location.hash) return { scene, ui, problems };
  const hash = readHash(location.hash, ctx, scene, lesson);
  problems.push(...hash.problems);
  let found = hash.scene;
  const named = found && found.mesh.file;
  if (named && !meshes.file(named)) {
    if (!hash.meshUrl) {
      problems.push({ key: "meshNotLoaded", args: { name: "URL", file: named } });
      found = fallback;
    } else {
      const got = await fetchMesh(meshes, new URL(hash.meshUrl, location.href), named, lang);
      if (got.problem) { problems.push(withDefault(got.problem)); found = fallback; }
    }
  }
  return { scene: found || scene, ui: { ...ui, ...hash.ui }, probe: hash.probe, bareStep: hash.bareStep && !file, problems };
}

// marks(): what the overlays placed over the view (view/overlays.js), for an image that includes them.
export function createIo({ store, frame, canvas, meshes, lesson, marks = () => null }) {
  let written = null, exported, timer = null;

  // The probe a link names: its pixel in the view a fresh page opens (the drawer closed: open, on a
  // wide page, it narrows the view), where the probed point of the object is drawn there.
  function linkProbe() {
    const probe = store.probe, view = store.ui.probe && probe && frame.linkView();
    const pixel = view && pixelOf(probe.values.P, view.panels, probe.panel);
    return pixel ? pixel.join(",") : store.ui.probe;
  }

  function writeUrl() {
    clearTimeout(timer);
    const settings = { ...writeSettings({ ...store.ui, probe: linkProbe() }),
      mesh: (store.scene.mesh.file && meshes && (meshes.file(store.scene.mesh.file) || {}).url) || null };
    history.replaceState(null, "", `${location.pathname}${location.search}${encodeHash(store.scene, settings, store.ctx)}`);
    written = location.href;
  }
  // While the animation plays the URL waits: it is written once, when it pauses (view/animation.js);
  // while something is dragged, once it has stood still a while (on a loaded machine a write of the
  // address, a call to the browser's own process, costs a frame's time or more).
  const writeUrlSoon = () => { clearTimeout(timer); if (!store.ui.playing) timer = setTimeout(writeUrl, frame.moving ? 400 : 50); };

  // A hash typed or pasted into the address bar (not the one this page wrote).
  // The hash is read from the event, not from the address bar: a write of this page's own, due
  // just then, may already have put the state back over what was typed.
  window.addEventListener("hashchange", (e) => {
    if (e.newURL === written) return;
    const hash = new URL(e.newURL).hash;
    const typed = decodeHash(hash);
    if (typed.sceneText === null && typed.ui[SETTING.step.url] === undefined) return;
    const read = readHash(hash, store.ctx, store.scene, lesson);
    const named = read.scene && read.scene.mesh.file;
    if (named && !(meshes && meshes.file(named))) {      // a mesh the page does not hold: the scene stays
      notify({ key: "meshMissing", args: { name: "URL", file: named } }, "error");
      return;
    }
    if (read.scene) store.loadScene(read.scene);
    // a scene link without a step leaves the lesson: no step's card over another scene
    store.set(typed.sceneText !== null && typed.ui[SETTING.step.url] === undefined ? { ...read.ui, step: null } : read.ui);
    for (const p of read.problems) notify(p, "error");
  });
  store.subscribe(["scene", ...keysWhere((s) => s.url), "playing"], writeUrlSoon);
  writeUrlSoon();

  return {
    get url() { return written; },            // the URL last written
    get exported() { return exported; },      // the text of the scene file last exported
    copyLink() {
      writeUrl();
      const copied = navigator.clipboard ? navigator.clipboard.writeText(location.href) : Promise.reject();
      copied.then(() => notify({ key: "linkCopied" }), () => notify(location.href));
    },
    exportScene() {
      exported = JSON.stringify(sceneToFile(store.scene, store.ctx), null, 2) + "\n";
      download("scene.json", new Blob([exported], { type: "application/json" }));
    },
    // files: the scene file, and the mesh file it names where it names one (chosen together).
    async importScene(files) {
      files = [files].flat();
      const file = files.find((f) => !isMeshName(f.name)) || files[0];
      const r = validated(await file.text(), store.ctx, file.name);
      for (const p of r.problems) notify(p, "error");
      if (r.unreadable) return;                       // nothing imported, the state kept
      const named = r.scene.mesh.file;
      if (named) {
        const mesh = files.find((f) => f.name === named.split("/").pop());
        const held = meshes && meshes.file(named);
        if (!mesh && !held) { notify({ key: "meshMissing", args: { name: file.name, file: named } }, "error"); return; }
        if (mesh) {
          const hash = await readMesh(store, meshes, await mesh.arrayBuffer(), named);
          if (hash === null) return;                  // said why; the scene as it was
          r.scene.mesh.hash = hash;
        }
      }
      store.loadScene(r.scene);
      store.set({ step: null });                      // the lesson left: no step's card over the file's scene
    },
    // The picture as an opaque PNG; with `overlays`, the arrows, the labels and the lesson's words too.
    // With `slide`: a 16:9 slide, 1920x1080, the view filling its height, the step's title and caption beside it.
    saveImage({ overlays = false, slide: asSlide = false } = {}) {
      if (asSlide) {
        const inLesson = store.ui.step && !document.querySelector("#lesson").hidden;
        const lesson = inLesson ? { title: document.querySelector("#lesson-title").textContent,
          caption: document.querySelector("#lesson-caption").textContent } : null;
        frame.drawAt(...slideArea(lesson));
        slide({ canvas, background: store.scene.image.background, lesson }).toBlob((b) => download("lighting-explorer-slide.png", b), "image/png");
        return;
      }
      frame.drawNow();
      const inLesson = overlays && store.ui.step && !document.querySelector("#lesson").hidden;
      const image = snapshot({ canvas, background: store.scene.image.background, marks: overlays ? marks() : null,
        fontPx: parseFloat(getComputedStyle(document.querySelector("#overlay")).fontSize), large: store.ui.large,
        lesson: inLesson ? { title: document.querySelector("#lesson-title").textContent,
          caption: document.querySelector("#lesson-caption").textContent } : null });
      image.toBlob((b) => download("lighting-explorer.png", b), "image/png");
    },
  };
}
