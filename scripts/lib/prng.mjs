/**
 * A small seeded PRNG (sfc32, seeded through splitmix32) so fixture runs are reproducible:
 * the same seed gives the same cases on every machine. Not for cryptography.
 */

/** splitmix32 step: a well-mixed 32-bit integer from a 32-bit state. */
function splitmix32(state) {
  let z = (state + 0x9e3779b9) | 0;
  z = Math.imul(z ^ (z >>> 16), 0x85ebca6b);
  z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35);
  return (z ^ (z >>> 16)) >>> 0;
}

/**
 * Creates a generator from an integer seed. `next()` is uniform in [0, 1) with 32 random bits;
 * the helpers build on it.
 */
export function createRng(seed) {
  let s = seed >>> 0;
  const words = [];
  for (let i = 0; i < 4; i++) {
    s = splitmix32(s + i * 0x632be5ab);
    words.push(s);
  }
  let [a, b, c, d] = words;
  const u32 = () => {
    const t = (((a + b) | 0) + d) | 0;
    d = (d + 1) | 0;
    a = b ^ (b >>> 9);
    b = (c + (c << 3)) | 0;
    c = (c << 21) | (c >>> 11);
    c = (c + t) | 0;
    return t >>> 0;
  };
  for (let i = 0; i < 12; i++) u32();
  const next = () => u32() / 4294967296;
  const rng = {
    next,
    u32,
    /** Uniform integer in [lo, hi] (inclusive). */
    int: (lo, hi) => lo + Math.floor(next() * (hi - lo + 1)),
    /** Uniform double in [lo, hi). */
    range: (lo, hi) => lo + (hi - lo) * next(),
    /** One element of a non-empty array. */
    pick: (items) => items[Math.floor(next() * items.length)],
    /** True with probability p. */
    chance: (p) => next() < p,
    /** A uniform dyadic rational k / 2^bits in [0, 1), exactly representable. */
    dyadic: (bits) => {
      const hi = bits > 26 ? u32() % 2 ** (bits - 26) : 0;
      const lo = u32() % 2 ** Math.min(bits, 26);
      return (hi * 2 ** 26 + lo) / 2 ** bits;
    },
  };
  return rng;
}

/** A seed derived from the clock, for live tests (printed so a failure can be replayed). */
export function clockSeed() {
  return (Date.now() ^ (process.hrtime()[1] << 8)) >>> 0;
}
