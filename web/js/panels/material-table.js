// panels/material-table.js: the lecture's slide "Materiali..." as a table, the figure of the lesson's
// materials step: the rows of the material table (data/materials.tsv) the slide lists, in its order
// (params.json contract.material_table.slide); for each, k_a, k_d, k_s with R, G, B one under the
// other as the slide has them, and n; then a line on where the slide's copy differs from the table.
import { CONTRACT, PARAMS } from "../scene/contract.js";
import { valueWords, wordsIn } from "../ui/i18n.js";

const COLOURS = ["ambient", "diffuse", "specular"];     // k_a, k_d, k_s: the slide's columns, then n

// A cell of the table: tag "td" or "th", its children (strings or elements).
function cell(tag, ...children) {
  const e = document.createElement(tag);
  e.append(...children);
  return e;
}

// The equation's symbol ("k_a", "n"; params.json) as k with a subscript a.
function symbol(text) {
  const [base, sub] = text.split("_");
  return sub ? cell("span", base, cell("sub", sub)) : cell("span", base);
}

// box: the figure's element (table and note made inside it); store: its materials and language.
export function createMaterialTable({ store, box }) {
  const fields = PARAMS.scene.fields.find((f) => f.key === "material").fields;
  const symbolOf = (key) => fields.find((f) => f.key === key).symbol;

  function show() {
    const words = wordsIn(store.ui.lang);
    const table = document.createElement("table");
    table.className = "material-table";
    table.append(cell("caption", words("materialTableTitle")));
    const head = cell("tr", cell("th", words("materialTableName")), ...[...COLOURS, "shininess"].map((k) => cell("th", symbol(symbolOf(k)))));
    const body = document.createElement("tbody");
    for (const name of CONTRACT.material_table.slide) {
      const m = store.ctx.materials[name];
      // R, G, B one under the other, as the slide stacks them
      const stacked = (rgb) => cell("td", ...rgb.flatMap((v, i) => (i ? [document.createElement("br"), String(v)] : [String(v)])));
      const row = cell("tr", cell("th", valueWords(store.ui.lang, "preset", name)), ...COLOURS.map((k) => stacked(m[k])), cell("td", String(m.shininess)));
      row.dataset.material = name;
      row.firstChild.scope = "row";
      body.append(row);
    }
    table.append(cell("thead", head), body);
    const note = cell("p", words("materialTableNote"));
    note.className = "note material-slide-note";
    box.replaceChildren(table, note);
    fit();
    mark();
  }

  // The row of the material in use marked, and scrolled into the table's sight (its own scroll only);
  // a step opened (anew) shows it from its title, not as the last visit left it scrolled.
  let opened = true;
  function mark() {
    for (const row of box.querySelectorAll("tbody tr")) {
      row.setAttribute("aria-current", String(row.dataset.material === store.scene.material.preset));
    }
    requestAnimationFrame(() => {
      if (opened && box.clientHeight) { opened = false; box.scrollTop = 0; }
      const row = box.querySelector("tr[aria-current=true]");
      if (!row || !box.clientHeight) return;
      const b = box.getBoundingClientRect(), r = row.getBoundingClientRect(), head = box.querySelector("thead").getBoundingClientRect().height;
      if (r.top < b.top + head) box.scrollTop -= b.top + head - r.top;
      else if (r.bottom > b.top + box.clientHeight) box.scrollTop += r.bottom - b.top - box.clientHeight;
    });
  }

  // Its five columns where they fit across; else each material's name heads its row, over its
  // numbers (class "stacked", style.css), so nothing is cut (large text, a 1024-px projector).
  function fit() {
    box.classList.remove("stacked");
    if (box.clientWidth) box.classList.toggle("stacked", box.scrollWidth > box.clientWidth + 1);
  }
  let fitting = 0;
  new ResizeObserver(() => { fitting = fitting || requestAnimationFrame(() => { fitting = 0; fit(); }); }).observe(box);

  store.subscribe(["lang"], show);
  // (set as the step changes, while the table is still laid out: a table hidden keeps its scroll)
  store.subscribe(["step"], () => { opened = true; box.scrollTop = 0; });
  store.subscribe(["scene", "step"], mark);
  show();
}
