// ui/text-box.js: whether a key press lands in a box that takes typed text.

// A box that takes typed text: there a letter is a letter, not a shortcut. A slider, a menu, a
// check box or a button is not one (a shortcut still works after using one).
const TEXT_TYPES = new Set(["text", "number", "search", "email", "url", "tel", "password"]);

export function isTextBox(target) {
  if (!target || !target.closest) return false;
  if (target.isContentEditable || target.closest("textarea")) return true;
  const input = target.closest("input");
  return Boolean(input && TEXT_TYPES.has(input.type));
}
