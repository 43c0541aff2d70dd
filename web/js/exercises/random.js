// exercises/random.js: a seeded source of numbers (mulberry32), so that one link (?seed=) gives
// every student the same targets and the same pixels to compute. Not for anything secret.
// seed: an integer; returns next() in [0, 1), and helpers over it.
export function seeded(seed) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6D2B79F5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  return {
    next,
    between: (lo, hi) => lo + (hi - lo) * next(),          // a number in [lo, hi)
    integer: (lo, hi) => lo + Math.floor((hi - lo + 1) * next()),   // an integer in [lo, hi]
    pick: (list) => list[Math.floor(list.length * next())],
  };
}

// A seed for a student who came without one: drawn once, then written in the link.
export const drawSeed = () => 1 + Math.floor(Math.random() * 999998);
