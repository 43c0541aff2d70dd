// exercises/match.js: PLACEHOLDER, to be written (issue 19). create(rooms) -> {open(), close()}.
export function createMatch({ box }) {
  return { open() { box.textContent = ""; }, close() {} };
}
