// view/animation.js: the light orbits the object, or the object turns, while "animate" plays (its
// button, the key p). The light turns about the vertical through the camera's target (a
// directional light its direction, a point or spot light its position and direction); the object
// turns about its vertical axis (transform.rotate[1]). One frame per animation frame, drawn in it;
// the whole run is one step of the history; a lesson step or a scene loaded stops it.
import { clone } from "../core/values.js";
import { rangeOf } from "../scene/settings.js";

export const MAX_STEP_S = 1;   // seconds: a frame after a long pause (a hidden tab) turns at most this much

// v turned by `angle` radians about the vertical (y) axis.
function turnY(v, angle) {
  const c = Math.cos(angle), s = Math.sin(angle);
  return [c * v[0] + s * v[2], v[1], -s * v[0] + c * v[2]];
}

// The scene's lights turned by `angle` about the vertical through `centre`.
export function turnLights(lights, angle, centre) {
  return lights.map((light) => {
    const L = clone(light);
    L.direction = turnY(light.direction, angle);
    if (light.type !== "directional") {
      const P = turnY(light.position.map((x, i) => x - centre[i]), angle);
      L.position = P.map((x, i) => x + centre[i]);
    }
    return L;
  });
}

// An angle in degrees within [-180, 180) (the scene's rotate is held within [-360, 360]).
const wrapDegrees = (a) => ((((a + 180) % 360) + 360) % 360) - 180;

// history: scene/history.js; frame: view/frame.js (the frame is drawn in the animation frame that changed it).
export function createAnimation({ store, history, frame }) {
  let last = null, started = false, request = 0;

  function step(seconds) {
    const angle = (store.ui.speed * seconds * Math.PI) / 180, s = store.scene;
    if (store.ui.turn === "object") {
      const rotate = s.transform.rotate.slice();
      rotate[1] = wrapDegrees(rotate[1] + (angle * 180) / Math.PI);
      store.editScene(["transform", "rotate"], rotate);
    } else {
      store.editScene(["lights"], turnLights(s.lights, angle, s.camera.target));
    }
  }

  function tick(time) {
    request = 0;
    if (!store.ui.playing) return;
    if (last !== null) {
      if (!started) { history.checkpoint(); started = true; }   // the scene before the run: one step
      history.quietly(() => step(Math.min((time - last) / 1000, MAX_STEP_S)));
      frame.flush();
    }
    last = time;
    request = requestAnimationFrame(tick);
  }

  function follow() {
    if (store.ui.playing && !request) { last = null; started = false; request = requestAnimationFrame(tick); }
    if (!store.ui.playing && request) { cancelAnimationFrame(request); request = 0; }
  }

  store.subscribe(["playing"], follow);
  store.subscribe(["scene:new", "step"], () => store.set({ playing: false }));   // a new scene stands still
  follow();
  return { toggle: () => store.set({ playing: !store.ui.playing }) };
}

// The drawer's animation controls: play / pause, what turns, how fast (degrees per second).
export function setupAnimationControls(store, { play, turn, speed, speedValue }) {
  play.addEventListener("click", () => store.set({ playing: !store.ui.playing }));
  rangeOf(speed, "speed");               // the slider's range: the settings table's
  turn.addEventListener("change", () => store.set({ turn: turn.value }));
  speed.addEventListener("input", () => store.set({ speed: Number(speed.value) }));
  const show = () => {
    play.setAttribute("aria-pressed", String(store.ui.playing));
    turn.value = store.ui.turn;
    speed.value = String(store.ui.speed);
    speedValue.textContent = `${store.ui.speed} °/s`;
  };
  store.subscribe(["playing", "turn", "speed"], show);
  show();
}
