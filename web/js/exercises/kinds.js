// exercises/kinds.js: the exercises a student practises with outside the lesson, in the order the
// panel offers them (the lesson's own questions, "predict then see", live in lesson/). Each kind's
// module is exercises/<kind>.js; its words are "exercise.<kind>" (the tab) and its own keys.
export const EXERCISES = ["match", "compute", "shader"];
