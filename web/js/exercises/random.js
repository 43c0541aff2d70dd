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

// The seed of one kind's own sequence drawn from the lecturer's seed: its try n of that seed
// (FNV-1a of the kind's name, mixed with the seed and n), so that one kind's new try never takes
// another's seed, nor its targets. seed, n: integers; kind: a name -> an integer for seeded().
export function streamSeed(seed, kind, n = 0) {
  let h = 0x811C9DC5;
  for (const c of kind) h = Math.imul(h ^ c.charCodeAt(0), 0x01000193);
  return (Math.imul(seed >>> 0, 0x9E3779B1) ^ h ^ Math.imul((n >>> 0) + 1, 0x85EBCA77)) >>> 0;
}

// A seed for a student who came without one: drawn once, then written in the link.
export const drawSeed = () => 1 + Math.floor(Math.random() * 999998);
