// ui/drawer.js: the controls in a drawer that slides over the column beside the view. The bar's
// button or the key c opens and closes it; opened, the focus moves into it; Esc (anywhere in it)
// closes it and gives the focus back to the button (both keys: ui/keys.js). Closed, it is inert:
// not reached by Tab nor by a screen reader.
export function setupDrawer({ drawer, button, closeButton, onChange = () => {} }) {
  const isOpen = () => drawer.classList.contains("open");

  function toggle(open = !isOpen()) {
    if (open === isOpen()) return;
    drawer.classList.toggle("open", open);
    drawer.inert = !open;
    button.setAttribute("aria-expanded", String(open));
    if (open) {
      const first = drawer.querySelector("button, select, input, [tabindex]:not([tabindex='-1']), summary");
      (first || drawer).focus({ preventScroll: true });
    } else if (drawer.contains(document.activeElement) || document.activeElement === document.body) {
      button.focus({ preventScroll: true });
    }
    onChange(open);
  }

  button.addEventListener("click", () => toggle());
  closeButton.addEventListener("click", () => toggle(false));
  drawer.inert = true;
  return { toggle, get open() { return isOpen(); }, holds: (target) => drawer.contains(target) };
}
