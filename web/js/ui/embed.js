// ui/embed.js: ?embed, the page inside a lecturer's slides (an iframe of Reveal.js, Google Slides, a
// Moodle page): the view and the step's controls only, on one bar under it (layout.css, html.embed),
// the view filling the frame at any size (view/frame.js). The step's own sliders ("In questo passo")
// open over the view from the bar's button. The page never takes the focus of its own: an iframe's
// page gets the keys only once clicked, so the deck keeps its PageDown until then.

// Whether the page opened with ?embed (with the lesson's #step=N or any link's hash after it).
export const embedded = () => new URLSearchParams(location.search).has("embed");

// The embedded look, before the first frame is laid out; toggle: the bar's button that opens and
// closes the step's own controls over the view.
export function setupEmbed({ toggle }) {
  if (!embedded()) return;
  const root = document.documentElement;
  root.classList.add("embed");
  toggle.addEventListener("click", () => {
    const open = root.classList.toggle("embed-controls");
    toggle.setAttribute("aria-expanded", String(open));
  });
}
