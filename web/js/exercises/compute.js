// exercises/compute.js: PLACEHOLDER, to be written (issue 19). create(rooms) -> {open(), close()}.
export function createCompute({ box }) {
  return { open() { box.textContent = ""; }, close() {} };
}
