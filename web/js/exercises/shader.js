// exercises/shader.js: PLACEHOLDER, to be written (issue 19). create(rooms) -> {open(), close()}.
export function createShaderExercise({ box }) {
  return { open() { box.textContent = ""; }, close() {} };
}
