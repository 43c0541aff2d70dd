// ui/modal.js: a dialog over the page holds the keyboard while it is open: everything else on the
// page is inert (neither focused by Tab nor clicked), as aria-modal="true" tells a screen reader.
// The black screen (ui/blackout.js) stays above any dialog: a click still takes it away.

export function setModal(dialog, open) {
  dialog.hidden = !open;
  for (const e of document.body.children) if (e !== dialog && e.id !== "blackout" && e.tagName !== "SCRIPT") e.inert = open;
}
