// The page's layout as a test measures it: every visible element whose content is wider than
// its box (scrollWidth > clientWidth), the rows the top bar's controls take, the view's box and
// its share of the window, and whether the equation is in sight. Run by page.evaluate.
() => {
  const visible = (e) => { const r = e.getBoundingClientRect(); return r.width > 0 && r.height > 0 && getComputedStyle(e).visibility !== "hidden" && !e.closest("[inert]"); };
  const name = (e) => e.tagName.toLowerCase() + (e.id ? "#" + e.id : "") + (typeof e.className === "string" && e.className ? "." + e.className.split(" ").join(".") : "");
  const overflowing = [];
  for (const e of document.querySelectorAll("body *")) {
    if (!visible(e) || e.closest("svg, math") || e.tagName === "OPTION" || getComputedStyle(e).clipPath !== "none") continue;
    if (e.scrollWidth > e.clientWidth + 1 && e.clientWidth > 0) overflowing.push(`${name(e)} ${e.scrollWidth}>${e.clientWidth}`);
  }
  const bar = document.querySelector("header.top");
  const tops = new Set([...bar.querySelectorAll("button, select, h1, label")].filter(visible).map((e) => Math.round(e.getBoundingClientRect().top + e.getBoundingClientRect().height / 2)));
  const centres = [...tops].sort((a, b) => a - b);
  const rows = centres.filter((c, i) => i === 0 || c - centres[i - 1] > 8).length;
  const v = document.querySelector("#view").getBoundingClientRect();
  // the share: the view's with the figure a step shows beside it (step 8's table: the stage split in two)
  const beside = [...document.querySelectorAll(".stage > .material-slide")].map((e) => e.getBoundingClientRect()).filter((r) => r.width > 0);
  const [l, t, r, b] = beside.reduce(([l, t, r, b], e) => [Math.min(l, e.left), Math.min(t, e.top), Math.max(r, e.right), Math.max(b, e.bottom)], [v.left, v.top, v.right, v.bottom]);
  const eq = document.querySelector("#equation").getBoundingClientRect();
  return { overflowing, rows, view: [v.left, v.top, v.right, v.bottom], share: ((r - l) * (b - t)) / (innerWidth * innerHeight),
    inside: v.left >= 0 && v.top >= 0 && v.right <= innerWidth && v.bottom <= innerHeight,
    equationInSight: eq.height > 0 && eq.bottom <= innerHeight && eq.top >= 0,
    docScroll: [document.documentElement.scrollWidth, document.documentElement.scrollHeight] };
}
