// panels/shader-source.js: the "shader" dialog, the GLSL source the view is drawn with as the GPU
// gets it (gl/shaders.js assemble: the includes expanded, the contract's #defines, the scene's
// specialized ones, ADD_EACH_LIGHT among them), with line numbers as the compiler counts them;
// one program per panel that draws with its own (a pitfall's half). Built as text, never as HTML.
import { assemble } from "../gl/shaders.js";
import { numbered } from "../gl/program.js";
import { panelDefines } from "../view/frame.js";
import { say } from "../ui/i18n.js";
import { setModal } from "../ui/modal.js";

// The two stages and their words.
const SOURCES = [["shade.vert", (lang) => say(lang, "shaderVertex")], ["shade.frag", (lang) => say(lang, "shaderFragment")]];

// dialog: the hidden box; files: where the programs go; button opens it, closeButton closes it.
export function createShaderSource({ store, frame, dialog, files, button, closeButton }) {
  let shown = "";        // what the dialog holds now: its language and each program's defines

  // The programs of the last frame, one per distinct list of defines, with the panel's label.
  function programs() {
    const seen = new Map();
    for (const p of frame.panels) {
      const defines = panelDefines(p);
      const key = defines.join("\n");
      if (!seen.has(key)) seen.set(key, { label: p.label, defines });
    }
    return [...seen.values()];
  }

  function fill() {
    const list = programs(), lang = store.ui.lang;
    const key = lang + "\n\n" + list.map((p) => p.defines.join("\n")).join("\n\n");
    if (key === shown) return;
    shown = key;
    files.replaceChildren(...list.map((program, i) => {
      const box = document.createElement("section");
      box.dataset.program = String(i);
      if (list.length > 1) {
        const title = document.createElement("h3");
        title.textContent = program.label;
        box.append(title);
      }
      for (const [file, stageWords] of SOURCES) {
        const name = document.createElement("h4");
        name.textContent = `${stageWords(lang)}: ${file}`;
        const code = document.createElement("pre");
        code.className = "shader-code";
        code.dataset.file = file;
        code.tabIndex = 0;                                    // a scrolled box the keyboard reaches
        code.setAttribute("aria-label", `${stageWords(lang)}: ${file}`);
        code.textContent = numbered(assemble(frame.renderer.files, file, program.defines));
        box.append(name, code);
      }
      return box;
    }));
  }

  function open() {
    frame.flush();                                            // the panels as the store is now
    fill();
    setModal(dialog, true);
    dialog.querySelector(".help-box").scrollTop = 0;          // opened at its title
    closeButton.focus({ preventScroll: true });               // the close button stays in sight (style.css)
  }

  function close() {
    if (dialog.hidden) return;
    setModal(dialog, false);
    button.focus();
  }

  button.addEventListener("click", open);
  closeButton.addEventListener("click", close);
  // Esc closes it (ui/keys.js: the table's first Escape row while it is open), not the drawer under it.
  // Open, it follows what is drawn (a key that toggles a term, a light added by a lesson step).
  frame.afterDraw(() => { if (!dialog.hidden) fill(); });
  store.subscribe(["lang"], () => { if (!dialog.hidden) fill(); });

  return { open, close, get shown() { return !dialog.hidden; } };
}
