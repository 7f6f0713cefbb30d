/**
 * Seeded case generators shared by the fixture generator (scripts/fixtures-chromium.mjs) and
 * the live browser tests (test/browser/*-live.test.ts). Every generator takes an rng from
 * ./prng.mjs and returns plain data: CSS easing text with the inputs to sample, easing strings
 * to parse, and EffectTiming dictionaries with the local times to sample.
 */

/** Iteration duration of every easing probe: 2^30 s, so `x * D` ms lands on progress x exactly. */
export const PROBE_DURATION_MS = 1000 * 2 ** 30;

/** Time unit of the timing cases: 1000 / 2^20 ms (dyadic seconds, so exact in Chromium). */
export const TIME_UNIT_MS = 1000 / 2 ** 20;
/** The coarse timing grid, 1000/512 ms, in TIME_UNIT_MS units. */
export const GRID_UNITS = 2 ** 11;

const f64 = new Float64Array(1);
const u64 = new BigUint64Array(f64.buffer);

/** The adjacent double `steps` ulps away (positive steps go up), for finite x. */
export function nextDouble(x, steps = 1) {
  if (steps === 0) return x;
  if (x === 0) {
    f64[0] = 0;
    u64[0] = BigInt(Math.abs(steps));
    return steps > 0 ? f64[0] : -f64[0];
  }
  f64[0] = x;
  const up = steps > 0 === x > 0;
  u64[0] = up ? u64[0] + BigInt(Math.abs(steps)) : u64[0] - BigInt(Math.abs(steps));
  return f64[0];
}

/** Shortest text JS gives for a number (what a user would type after copying it). */
const num = (v) => String(Object.is(v, -0) ? 0 : v);

/** A random control value in [lo, hi] in one of several spellings: short decimal, full double or dyadic. */
function controlValue(rng, lo, hi) {
  const style = rng.int(0, 9);
  if (style < 4) return Number(rng.range(lo, hi).toFixed(rng.int(1, 4)));
  if (style < 8) return rng.range(lo, hi);
  const bits = rng.int(2, 12);
  return lo + Math.floor(rng.next() * (hi - lo) * 2 ** bits) / 2 ** bits;
}

const clamp01 = (v) => Math.min(1, Math.max(0, v));

/** `cubic-bezier(x1, y1, x2, y2)` text from four numbers. */
export function cubicText(x1, y1, x2, y2) {
  return `cubic-bezier(${num(x1)}, ${num(y1)}, ${num(x2)}, ${num(y2)})`;
}

/** A random cubic-bezier with x1, x2 in [0, 1] and y1, y2 in [-2, 3]. */
export function randomCubic(rng) {
  return cubicText(
    clamp01(controlValue(rng, 0, 1)),
    controlValue(rng, -2, 3),
    clamp01(controlValue(rng, 0, 1)),
    controlValue(rng, -2, 3),
  );
}

/** A random cubic-bezier with x1 or x2 (or both) exactly 0 or 1. */
export function randomEdgeCubic(rng) {
  let x1 = clamp01(controlValue(rng, 0, 1));
  let x2 = clamp01(controlValue(rng, 0, 1));
  const which = rng.int(0, 2);
  if (which !== 1) x1 = rng.pick([0, 1]);
  if (which !== 0) x2 = rng.pick([0, 1]);
  const y = () => (rng.chance(0.2) ? rng.pick([0, 1]) : controlValue(rng, -2, 3));
  return cubicText(x1, y(), x2, y());
}

/**
 * A random cubic-bezier with extreme but valid control values: x within 1e-12 of 0 or 1 or
 * subnormal, |y| up to 1e12 or tiny, and nearly coincident control points.
 */
export function randomExtremeCubic(rng) {
  const x = () =>
    rng.pick([
      () => rng.next() * 1e-9,
      () => 1 - rng.next() * 1e-9,
      () => rng.pick([5e-324, 1e-300, 1e-15, 1 - 2 ** -52, 2 ** -30]),
      () => rng.next(),
    ])();
  const y = () =>
    rng.pick([
      () => (rng.next() - 0.5) * 10 ** rng.int(1, 12),
      () => (rng.next() - 0.5) * 10 ** -rng.int(1, 300),
      () => rng.pick([0, 1, -1, 2, 1 + 1e-12, -1e-12]),
      () => rng.range(-2, 3),
    ])();
  if (rng.chance(0.2)) {
    const a = x();
    const b = y();
    return cubicText(a, b, Math.min(1, a + rng.next() * 1e-6), b);
  }
  return cubicText(x(), y(), x(), y());
}

/** A random CSS math expression that resolves to a number (or, sometimes, not: units, bad args). */
export function randomCalc(rng, depth = 0) {
  const literal = () =>
    rng.pick([
      () => num(Number(rng.range(-2, 3).toFixed(rng.int(0, 3)))),
      () => `.${rng.int(0, 99)}`,
      () => `${rng.int(1, 9)}e-${rng.int(1, 2)}`,
      () => `+${rng.int(0, 3)}`,
      () => rng.pick(['pi', 'e', 'infinity', '-infinity', 'NaN', '1px', '50%', '0']),
    ])();
  if (depth > 2 || rng.chance(0.35)) return depth === 0 ? `calc(${literal()})` : literal();
  const a = () => randomCalc(rng, depth + 1);
  const op = rng.pick([' + ', ' - ', ' * ', ' / ', '+', ' *', '/ ']);
  const forms = [
    () => `calc(${a()}${op}${a()})`,
    () => `calc((${a()}${op}${a()}) * ${a()})`,
    () => `min(${a()}, ${a()})`,
    () => `max(${a()}, ${a()}, ${a()})`,
    () => `clamp(${a()}, ${a()}, ${a()})`,
    () => `round(${rng.pick(['', 'up, ', 'down, ', 'nearest, ', 'to-zero, '])}${a()}, ${a()})`,
    () => `abs(${a()})`,
    () => `sign(${a()})`,
    () => `mod(${a()}, ${a()})`,
    () => `rem(${a()}, ${a()})`,
    () => `calc(${a()})`,
  ];
  return rng.pick(forms)();
}

/** A random easing string with math functions in its numbers (valid or not; Chromium decides). */
export function randomCalcEasing(rng) {
  const c = () => (rng.chance(0.6) ? randomCalc(rng) : num(Number(rng.range(0, 1).toFixed(2))));
  const kind = rng.int(0, 2);
  if (kind === 0) return `cubic-bezier(${c()}, ${c()}, ${c()}, ${c()})`;
  if (kind === 1) {
    const pos = rng.pick(['', ', start', ', end', ', jump-none', ', jump-both', ', jump-start']);
    return `steps(${randomCalc(rng)}${pos})`;
  }
  const stops = [];
  for (let i = rng.int(2, 4); i > 0; i--) {
    const pct = rng.chance(0.5)
      ? ` calc(${rng.int(0, 100)}% ${rng.pick(['+', '-', '*', '/'])} ${rng.pick(['10%', '2', '0.5', '1px'])})`
      : '';
    stops.push(`${c()}${pct}`);
  }
  return `linear(${stops.join(', ')})`;
}

/** Degenerate curves named by the issue (quadratic or linear x polynomial, zero-slope inflection, ...). */
export const DEGENERATE_CUBICS = [
  'cubic-bezier(0, 0, 1, 1)',
  'cubic-bezier(0, 0, 0.3333333333333333, 1)',
  'cubic-bezier(0.6666666666666666, 0, 1, 1)',
  'cubic-bezier(1, 0, 0, 1)',
  'cubic-bezier(0, 1, 0, 1)',
  'cubic-bezier(1, 0, 1, 0)',
  'cubic-bezier(0, 1, 1, 0)',
  'cubic-bezier(0.999999, 0, 0.000001, 1)',
  'cubic-bezier(0, 0, 0, 1)',
  'cubic-bezier(1, 0, 1, 1)',
  'cubic-bezier(0, 0, 0, 0)',
  'cubic-bezier(1, 1, 1, 1)',
  'cubic-bezier(0.5, 1, 0.5, 1)',
  'cubic-bezier(0.25, 0, 0.75, 1)',
  'cubic-bezier(0.5, -2, 0.5, 3)',
  'cubic-bezier(0, 3, 1, -2)',
  'cubic-bezier(0.68, -0.6, 0.32, 1.6)',
  'cubic-bezier(1e-7, 1, 0.9999999, 0)',
  'cubic-bezier(0.3333333333333333, 0, 0.6666666666666666, 1)',
  'cubic-bezier(0, 1e300, 1, -1e300)',
  'cubic-bezier(0.5, 5e-324, 0.5, 1)',
];

/** The CSS easing keywords. */
export const KEYWORDS = [
  'linear',
  'ease',
  'ease-in',
  'ease-out',
  'ease-in-out',
  'step-start',
  'step-end',
];

/** Inputs for a smooth easing: the ends, random dyadics, and dyadics near 0 and 1. */
export function smoothInputs(rng, randomCount, nearEndCount) {
  const xs = [0, 1];
  for (let i = 0; i < randomCount; i++) xs.push(rng.dyadic(30));
  for (let i = 0; i < nearEndCount; i++) {
    const k = rng.int(8, 45);
    xs.push(2 ** -k, 1 - 2 ** -k);
    xs.push(2 ** -k * (1 + rng.int(1, 255) / 256), 1 - 2 ** -k * (1 + rng.int(1, 255) / 256));
  }
  return xs;
}

/** Dense inputs for edge curves: every 2^-k near both ends plus a uniform grid. */
export function denseInputs(rng) {
  const xs = [0, 1];
  for (let k = 1; k <= 45; k += 2) xs.push(2 ** -k, 1 - 2 ** -k);
  for (let i = 1; i < 32; i++) xs.push(i / 32);
  for (let i = 0; i < 16; i++) xs.push(rng.dyadic(40));
  return xs;
}

/** Inputs outside [0, 1] reachable through the custom-property probe (span 8: [-3.5, 4.5]; span 128: [-63.5, 64.5]). */
export function outsideInputs(rng, count) {
  const small = [-(2 ** -20), -(2 ** -8), 1 + 2 ** -20, 1 + 2 ** -8, -0.5, -1, 1.5, 2];
  const xs = [...small];
  for (let i = 0; i < count; i++) {
    const v = rng.dyadic(20) * 3.5;
    xs.push(rng.chance(0.5) ? -v : 1 + v);
  }
  return xs;
}

/** Inputs far outside [0, 1] (span 128 probe). */
export function farOutsideInputs(rng, count) {
  const xs = [-63.5, -10, -4, 5, 10, 64.5];
  for (let i = 0; i < count; i++) {
    const v = rng.dyadic(16) * 60 + 3.5;
    xs.push(rng.chance(0.5) ? -v : 1 + v);
  }
  return xs;
}

/** Step counts: small ones, and huge ones (jump-both at INT_MAX is guarded in Chromium). */
export const STEP_COUNTS = [1, 2, 3, 4, 5, 7, 10, 16, 100, 1000000, 2147483647];
/** The step positions, with `undefined` for the default. */
export const STEP_POSITIONS = [
  undefined,
  'start',
  'end',
  'jump-start',
  'jump-end',
  'jump-none',
  'jump-both',
];

/** `steps(n[, position])` text. */
export function stepsText(count, position) {
  return position === undefined ? `steps(${count})` : `steps(${count}, ${position})`;
}

/** Every valid steps() text of STEP_COUNTS × STEP_POSITIONS. */
export function allStepsTexts() {
  const out = [];
  for (const n of STEP_COUNTS) {
    for (const p of STEP_POSITIONS) if (!(p === 'jump-none' && n === 1)) out.push(stepsText(n, p));
  }
  return out;
}

/** Inputs at and around the step boundaries k/n (the double nearest k/n, its neighbours, ±2^-30) and inside the steps. */
export function stepInputs(rng, count) {
  const xs = [0, 1, 2 ** -40, 1 - 2 ** -40];
  const ks = [];
  if (count <= 16) for (let k = 0; k <= count; k++) ks.push(k);
  else for (let i = 0; i < 6; i++) ks.push(rng.int(0, count));
  ks.push(1, count - 1);
  for (const k of ks) {
    const b = k / count;
    for (const v of [b, nextDouble(b, 1), nextDouble(b, -1), b + 2 ** -30, b - 2 ** -30]) {
      if (v >= 0 && v <= 1) xs.push(v);
    }
  }
  for (let i = 0; i < 4; i++) xs.push(rng.dyadic(30));
  return [...new Set(xs)];
}

/** Step inputs outside [0, 1]: boundaries k/n for k < 0 and k > n, and around them. */
export function stepOutsideInputs(count) {
  const xs = [];
  for (const k of [-3, -2, -1, count + 1, count + 2]) {
    const b = k / count;
    if (b < -3.5 || b > 4.5) continue;
    xs.push(b, b + 2 ** -20, b - 2 ** -20);
  }
  xs.push(-0.5, -(2 ** -20), 1 + 2 ** -20, 1.5);
  return [...new Set(xs)];
}

/** A random `linear()` text: 2 to 8 stops, with none, one or two positions, equal and decreasing positions, outputs beyond [0, 1]. */
export function randomLinear(rng) {
  const n = rng.int(2, 8);
  const stops = [];
  let pos = 0;
  for (let i = 0; i < n; i++) {
    const out = rng.chance(0.3)
      ? Number(rng.range(-1, 2).toFixed(rng.int(1, 3)))
      : Number(rng.range(0, 1).toFixed(rng.int(1, 3)));
    const kind = rng.int(0, 9);
    let text = num(out);
    if (kind >= 5) {
      const style = rng.int(0, 5);
      // style 0 keeps the previous position (equal positions); 1 goes back (clamped up by the
      // fill-in); 2 jumps to an edge or outside [0%, 100%]; otherwise it moves forward.
      if (style === 1) pos -= rng.int(1, 20);
      else if (style === 2) pos = rng.pick([-10, 0, 100, 110, 150]);
      else if (style > 2) pos += rng.pick([5, 10, 12.5, 20, 25, 33.3, 50]);
      text += ` ${num(pos)}%`;
      if (kind >= 8) {
        pos += rng.pick([0, 5, 12.5, 25]);
        text += ` ${num(pos)}%`;
      }
    }
    stops.push(text);
  }
  return `linear(${stops.join(', ')})`;
}

/** Inputs for a linear() function: the ends, random dyadics, and the stop positions and their neighbours. */
export function linearInputs(rng, text) {
  const xs = [0, 1];
  for (let i = 0; i < 6; i++) xs.push(rng.dyadic(30));
  for (const m of text.matchAll(/(-?[\d.]+)%/g)) {
    const b = Number(m[1]) / 100;
    if (b >= 0 && b <= 1) xs.push(b, nextDouble(b, 1), nextDouble(b, -1));
  }
  return [...new Set(xs.filter((v) => v >= 0 && v <= 1))];
}

/**
 * Easing strings for the parse/serialize fixture: hand-written valid and invalid forms, plus
 * `randomCount` seeded random mutations of valid ones.
 */
export function parseStrings(rng, randomCount) {
  const fixed = [
    // keywords, case, whitespace, comments, escapes
    'linear',
    'ease',
    'ease-in',
    'ease-out',
    'ease-in-out',
    'step-start',
    'step-end',
    'LINEAR',
    'Ease',
    'EASE-IN-OUT',
    'eAsE-oUt',
    'Step-Start',
    'STEP-END',
    ' ease',
    'ease ',
    '  ease-in  ',
    '\tease\n',
    'ease /**/',
    '/**/ease',
    '/* x */ linear /* y */',
    'ease\\2d in',
    'Ease\\2d in-out',
    'e\\61 se',
    '\\65 ase',
    'ease\\-in',
    'ease-in\\',
    'ease-',
    'eas',
    'easein',
    'ease_in',
    'ease in',
    'ease-in-',
    'linear linear',
    'linear()',
    'initial',
    'inherit',
    'unset',
    'revert',
    'revert-layer',
    'default',
    'none',
    'auto',
    'jump-start',
    'start',
    'end',
    'steps',
    'cubic-bezier',
    // cubic-bezier numbers
    'cubic-bezier(0.25, 0.1, 0.25, 1)',
    'cubic-bezier(.25,.1,.25,1)',
    'cubic-bezier( 0.42 , 0 , 1 , 1 )',
    'cubic-bezier(0.42, 0, 0.58, 1)',
    'cubic-bezier(0, 0, 0.58, 1)',
    'cubic-bezier(0.42, 0, 1, 1)',
    'cubic-bezier(0, 0, 1, 1)',
    'CUBIC-BEZIER(0.1, 0.2, 0.3, 0.4)',
    'Cubic-Bezier(0.1,0.2,0.3,0.4)',
    'cubic-bezier(.5, -.5, .5, 1.5)',
    'cubic-bezier(1e-1, 2E-1, 3e-1, 4e+0)',
    'cubic-bezier(+0.1, +0.2, +0.3, +0.4)',
    'cubic-bezier(0.1, -0, 0.3, -0.0)',
    'cubic-bezier(1e0, 1e1, 1e-2, 1e2)',
    'cubic-bezier(0.1, 1e300, 0.3, -1e300)',
    'cubic-bezier(0.1, 1e400, 0.3, 0.4)',
    'cubic-bezier(0.1, 0.2, 0.3, 0.4',
    'cubic-bezier(0.1, 0.2, 0.3,',
    'cubic-bezier(0.1, 0.2, 0.3)',
    'cubic-bezier(0.1 0.2 0.3 0.4)',
    'cubic-bezier(0.1, 0.2, 0.3, 0.4,)',
    'cubic-bezier(,0.1, 0.2, 0.3, 0.4)',
    'cubic-bezier(0.1,, 0.2, 0.3, 0.4)',
    'cubic-bezier (0.1, 0.2, 0.3, 0.4)',
    'cubic-bezier(0.1, 0.2, 0.3, 0.4) ',
    'cubic-bezier(0.1, 0.2, 0.3, 0.4) ease',
    'cubic-bezier(1.0000001, 0, 1, 1)',
    'cubic-bezier(-0.0000001, 0, 1, 1)',
    'cubic-bezier(1, 0, 1.01, 1)',
    'cubic-bezier(0.1, 0.2, 0.3, NaN)',
    'cubic-bezier(0.1, 0.2, 0.3, infinity)',
    'cubic-bezier(0.1, 0.2, 0.3, calc(infinity))',
    'cubic-bezier(0.1, 0.2, 0.3, calc(-infinity))',
    'cubic-bezier(0.1, 0.2, 0.3, calc(NaN))',
    'cubic-bezier(10%, 0.2, 0.3, 0.4)',
    'cubic-bezier(0.1px, 0.2, 0.3, 0.4)',
    'cubic-bezier(0.1, 0.2, 0.3, 0.4e)',
    'cubic-bezier(0.1, 0.2, 0.3, .4.5)',
    'cubic-bezier(0.1, 0.2, 0.3, 0x4)',
    'cubic-bezier(0.1, 0.2, 0.3, 4.)',
    'cubic-bezier(0.1,/**/0.2,0.3,0.4)',
    'cubic-bezier(0.3333333333333333, 0.1234567890123456789, 0.5, 1)',
    'cubic-bezier(0.1, 0.2, 0.3, 0.40000000000000002)',
    'cubic-bezier(5e-324, 0, 1, 1)',
    'cubic-bezier(0.1, 2.5e-308, 0.3, 0.4)',
    // calc() and math functions
    'cubic-bezier(calc(0.1), calc(0.2), calc(0.3), calc(0.4))',
    'cubic-bezier(calc(0.1 + 0.2), 0, 1, 1)',
    'cubic-bezier(calc(1 / 3), 0, calc(2 / 3), 1)',
    'cubic-bezier(calc(-2), calc(0.7 / 2), calc(1.5), calc(0))',
    'cubic-bezier(calc(calc(0.5) * 2), 0, 0, 1)',
    'cubic-bezier(calc((0.1 + 0.2) * 2), 0, 1, 1)',
    'cubic-bezier(min(0.2, 0.5), max(-1, 2), clamp(0, 0.7, 1), round(1.6))',
    'cubic-bezier(abs(-0.5), sign(-3), 0.5, 1)',
    'cubic-bezier(calc(0.5 * sign(2)), 0, 1, 1)',
    'cubic-bezier(round(up, 0.21, 0.1), 0, 1, 1)',
    'cubic-bezier(round(down, 0.29, 0.1), 0, 1, 1)',
    'cubic-bezier(calc(0.1+0.2), 0, 1, 1)',
    'cubic-bezier(calc(0.1 +0.2), 0, 1, 1)',
    'cubic-bezier(calc(10% / 100%), 0, 1, 1)',
    'cubic-bezier(calc(1px / 1px), 0, 1, 1)',
    'cubic-bezier(calc(0.5), 0, 1, 1',
    'cubic-bezier(calc(0.5, 0, 1, 1)',
    'cubic-bezier(pi, 0, 1, 1)',
    'cubic-bezier(calc(pi / 4), 0, 1, 1)',
    'cubic-bezier(calc(e / 3), 0, 1, 1)',
    'cubic-bezier(calc(infinity), 0, 1, 1)',
    'cubic-bezier(sin(0.5), cos(0.5), tan(0.5), exp(0.5))',
    'cubic-bezier(pow(0.5, 2), sqrt(0.25), hypot(0.3, 0.4), log(2))',
    'cubic-bezier(mod(7, 3), rem(-7, 3), 0.5, 1)',
    'cubic-bezier(var(--x), 0, 1, 1)',
    'cubic-bezier(attr(x), 0, 1, 1)',
    // steps
    'steps(1)',
    'steps(2)',
    'steps(3, start)',
    'steps(3, end)',
    'steps(3, jump-start)',
    'steps(3, jump-end)',
    'steps(3, jump-none)',
    'steps(3, jump-both)',
    'steps(1, jump-none)',
    'steps(2, jump-none)',
    'steps(0)',
    'steps(-1)',
    'steps(1.5)',
    'steps(1.0)',
    'steps(2.0, start)',
    'steps(1e1)',
    'steps(+3)',
    'steps(3,start)',
    'steps( 3 , end )',
    'STEPS(3, START)',
    'Steps(3, Jump-Both)',
    'steps(3, )',
    'steps(3 start)',
    'steps(start, 3)',
    'steps(3, middle)',
    'steps(3, jump-middle)',
    'steps()',
    'steps(3',
    'steps(3, start',
    'steps(2147483647)',
    'steps(2147483648)',
    'steps(2147483647, jump-both)',
    'steps(99999999999)',
    'steps(1e10)',
    'steps(calc(5 / 2), start)',
    'steps(calc(-10), start)',
    'steps(calc(1), jump-none)',
    'steps(calc(2.5))',
    'steps(calc(3.5), jump-none)',
    'steps(calc(0.4))',
    'steps(calc(2 * 3), end)',
    'steps(round(2.6))',
    'steps(min(4, 2))',
    'steps(calc(infinity))',
    'steps(calc(-infinity))',
    'steps(calc(NaN))',
    'steps(calc(1 + sign(3)))',
    'steps(3, start, end)',
    'steps(3, jump-start jump-end)',
    'steps(3px)',
    'steps(300%)',
    // linear()
    'linear(0, 1)',
    'linear(0 0%, 1 100%)',
    'linear(0, 0.5, 1)',
    'linear(0, 0.25, 1)',
    'linear(0, 1.5, 1)',
    'linear(1, -0.5, 0)',
    'linear(0, 0.5 25% 75%, 1)',
    'linear(0 0% 50%, 1 50% 100%)',
    'linear(0, 0.1 -10%, 1)',
    'linear(0, 0.9 110%, 1)',
    'linear(0 20%, 1 10%)',
    'linear(0 50%, 1 50%)',
    'linear(0.5)',
    'linear(0)',
    'linear(0%)',
    'linear(0 0%)',
    'linear(0, 1, )',
    'linear(,0, 1)',
    'linear(0 1)',
    'linear(0 10% 20% 30%, 1)',
    'linear(10% 0, 1)',
    'linear(0, 10% 20%, 1)',
    'linear(0, 1',
    'linear(0, 1 100%',
    'LINEAR(0, 1)',
    'Linear(0, 0.5, 1)',
    'linear( 0 , 1 )',
    'linear(0,1)',
    'linear(0, 1e0)',
    'linear(0, .5, 1)',
    'linear(0 .5e2%, 1)',
    'linear(calc(0.5), 1)',
    'linear(0 calc(50%), 1)',
    'linear(0 calc(25% + 25%), 1)',
    'linear(0, 1 calc(100% * 2))',
    'linear(0, min(1, 0.5), 1)',
    'linear(0 50px, 1)',
    'linear(0, 1) ease',
    'linear(0, 0, 0)',
    'linear(1, 1)',
    'linear(-1, 2)',
    'linear(0, 0.3333333333333333, 1)',
    'linear(0, 0.5 33.333333%, 1)',
    'linear(0, 0.5 12.3456789%, 1)',
    'linear(0, 1e300, 1)',
    'linear(0, 0.5 1e3%, 1)',
    'linear(0 -1e3%, 1)',
    // typed arithmetic: ratios of percentages and lengths (Chromium 156 even takes calc(53% / 1px) as a number)
    'linear(0.9, calc(50%) calc(53% / 1px))',
    'linear(0 calc(50% / 1px), 1)',
    'linear(0 calc(10% * 1px), 1)',
    'linear(0 calc(50% / 2%), 1)',
    'linear(calc(50% / 1%), 1)',
    'steps(calc(3px / 1px))',
    'steps(calc(300% / 100%))',
    'cubic-bezier(calc(50% / 100%), 0, 1, 1)',
    'cubic-bezier(calc(0.5px / 1px), 0, 1, 1)',
    'cubic-bezier(calc(50% / 1px), 0, 1, 1)',
    'linear(0 calc(1px / 1px), 1)',
    'linear(0 calc(50% * 1px / 1px), 1)',
    'linear(0 calc(50% / 1em), 1)',
    'linear(0, calc(1s / 1ms), 1)',
    'linear(0, calc(2deg / 1turn), 1)',
    // garbage, lists, empty
    '',
    ' ',
    '/**/',
    ',',
    'ease,',
    'ease, ease',
    'linear, ease, linear',
    'ease-in ease-out',
    'var(--x)',
    'var(--x, ease)',
    'env(x)',
    'inherit, ease',
    '7',
    '0.5',
    '-',
    '()',
    'ease()',
    'linear(',
    'cubic-bezier(',
    'steps(',
    ')',
    'ease)',
    'frames(3)',
    'spring(1, 100, 10, 0)',
    'function (a){return a}',
    '\u00e9ase',
    'ease\u0000',
    'ea/**/se',
    '"ease"',
    "'ease'",
    'url(ease)',
    '#ease',
    '!important',
    'ease !important',
    'ease;',
    'ease; linear',
    '{ease}',
    'ease\\',
    '\\',
    'linear(0,1)/**/',
  ];
  const out = [...fixed];
  const seeds = fixed.filter((s) => /\(/.test(s));
  const alphabet = [
    '(',
    ')',
    ',',
    ' ',
    '.',
    '-',
    '+',
    'e',
    '%',
    '0',
    '1',
    '5',
    '/**/',
    'calc(',
    'start',
    'jump-none',
  ];
  for (let i = 0; i < randomCount; i++) {
    const r = rng.int(0, 5);
    if (r === 0) out.push(rng.chance(0.5) ? randomCubic(rng) : randomCalcEasing(rng));
    else if (r === 1) out.push(randomLinear(rng));
    else if (r === 2) out.push(stepsText(rng.pick(STEP_COUNTS), rng.pick(STEP_POSITIONS)));
    else {
      // mutate a valid string: delete, insert or replace one character or token
      const s = rng.pick(seeds);
      const at = rng.int(0, s.length);
      const op = rng.int(0, 2);
      const tok = rng.pick(alphabet);
      if (op === 0) out.push(s.slice(0, at) + s.slice(at + 1));
      else if (op === 1) out.push(s.slice(0, at) + tok + s.slice(at));
      else out.push(s.slice(0, at) + tok + s.slice(at + 1));
    }
  }
  return [...new Set(out)];
}

/** Easings used in the timing cases (step easings dominate so the before flag shows). */
const TIMING_EASINGS = [
  'linear',
  'steps(1, start)',
  'steps(1, end)',
  'steps(2, jump-both)',
  'steps(3, jump-none)',
  'steps(4, jump-start)',
  'steps(5)',
  'step-start',
  'step-end',
  'steps(2, jump-end)',
  'ease',
  'ease-in-out',
  'cubic-bezier(0.1, 0.7, 0.3, 0.9)',
  'cubic-bezier(0.5, -1, 0.5, 2)',
  'linear(0, 0.25 75%, 1)',
  'linear(0, 1.5, 1)',
];

/**
 * A random EffectTiming (every field present) and playback rate, with the sample times at,
 * just before and just after every phase and iteration boundary. Times are integer multiples
 * of TIME_UNIT_MS (dyadic seconds); most are on the 1000/512 ms grid, and some sit 1 or 2
 * units (0.95 µs, 1.9 µs) from a boundary, inside and outside Chromium's 1 µs tolerance.
 * One case in twenty ends with a `null` time: the animation is cancelled, so it has no current time.
 */
export function randomTimingCase(rng) {
  const g = GRID_UNITS;
  const r = rng.next();
  let delayU = r < 0.3 ? 0 : r < 0.7 ? rng.int(1, 1024) * g : -rng.int(1, 1024) * g;
  const r2 = rng.next();
  const endDelayU = r2 < 0.4 ? 0 : r2 < 0.7 ? rng.int(1, 1024) * g : -rng.int(1, 2048) * g;
  const r3 = rng.next();
  let durationU = r3 < 0.1 ? 'auto' : r3 < 0.2 ? 0 : r3 < 0.25 ? Infinity : rng.int(1, 1024) * g;
  let iterations = rng.pick([
    1,
    1,
    1,
    1,
    0,
    2,
    3,
    0.5,
    0.25,
    1.5,
    2.75,
    rng.int(1, 40) / 8,
    Infinity,
    Infinity,
  ]);
  let iterationStart = rng.chance(0.5)
    ? 0
    : rng.pick([0.5, 0.25, 1, 1.5, 2.75, rng.int(1, 31) / 8]);
  // One case in eight is extreme: an iteration duration of 1 or 2 units (0.95 µs, inside
  // Chromium's 1 µs "treat as zero" rule, or 1.9 µs, outside it), a very long delay or
  // duration, a million iterations, or a large iterationStart.
  if (rng.chance(0.125)) {
    const which = rng.int(0, 4);
    if (which === 0) durationU = rng.pick([1, 2]);
    else if (which === 1) delayU = (rng.chance(0.5) ? 1 : -1) * rng.int(1, 2 ** 20) * g * 64;
    else if (which === 2) durationU = rng.int(1, 2 ** 20) * g * 64;
    else if (which === 3) iterations = rng.pick([1e6, 999999.5, 2 ** 20]);
    else iterationStart = rng.pick([1000.5, 2 ** 20 + 0.25, 12345.875]);
  }
  const direction = rng.pick(['normal', 'reverse', 'alternate', 'alternate-reverse']);
  const fill = rng.pick(['none', 'forwards', 'backwards', 'both', 'auto']);
  const easing = rng.chance(0.4) ? 'linear' : rng.pick(TIMING_EASINGS);
  const playbackRate = rng.pick([1, -1, 2, -0.5, 0]);

  const dur = durationU === 'auto' ? 0 : durationU;
  const ad = dur === 0 || iterations === 0 ? 0 : dur * iterations;
  const et = Math.max(delayU + ad + endDelayU, 0);
  const before = Math.max(Math.min(delayU, et), 0);
  const after = Math.max(Math.min(delayU + ad, et), 0);
  const bounds = new Set([0, delayU, before, after, et, delayU + ad]);
  if (dur > 0 && Number.isFinite(dur)) {
    const n = Number.isFinite(iterations) ? Math.ceil(iterations) : 4;
    for (let i = 1; i <= Math.min(n, 3); i++) bounds.add(delayU + i * dur);
    if (Number.isFinite(iterations) && n > 3) bounds.add(delayU + (n - 1) * dur);
  }
  const units = new Set();
  let lo = Infinity;
  let hi = -Infinity;
  for (const b of bounds) {
    if (!Number.isFinite(b)) continue;
    lo = Math.min(lo, b);
    hi = Math.max(hi, b);
    for (const d of [0, g, -g]) units.add(b + d);
    if (rng.chance(0.25)) for (const d of [1, -1, 2, -2]) units.add(b + d);
  }
  units.add(lo - rng.int(2, 2048) * g);
  units.add(hi + rng.int(2, 2048) * g);
  for (let i = 0; i < 2; i++) units.add(lo + Math.round(rng.next() * (hi - lo + 4 * g)));
  const ms = (u) => u * TIME_UNIT_MS;
  const times = [...units].sort((a, b) => a - b).map(ms);
  // Now and then a last sample with no current time (the animation cancelled): localTime null.
  if (rng.chance(0.05)) times.push(null);

  return {
    timing: {
      delay: ms(delayU),
      endDelay: ms(endDelayU),
      duration: durationU === 'auto' ? 'auto' : durationU === Infinity ? Infinity : ms(durationU),
      iterations,
      iterationStart,
      direction,
      fill,
      easing,
    },
    playbackRate,
    times,
  };
}

/** Field values that Web IDL or Web Animations may reject (Chromium decides which). */
const SUSPECT_VALUES = {
  delay: [Infinity, -Infinity, Number.NaN, -0, 1e300, '100', null],
  endDelay: [Infinity, -Infinity, Number.NaN, -0, '-5'],
  duration: [
    -1,
    -Infinity,
    Infinity,
    Number.NaN,
    -0,
    'auto',
    'Auto',
    'auto ',
    '',
    'abc',
    '100',
    null,
  ],
  iterations: [-1, -Infinity, Infinity, Number.NaN, -0, 0, 1e308, '2'],
  iterationStart: [-0.5, -0, Number.NaN, Infinity, -Infinity, 1e308, '1'],
  direction: ['forwards', 'Normal', '', 'reverse ', 'alternate'],
  fill: ['Both', 'none ', '', 'auto', 'forward'],
  easing: ['bogus', '', 'steps(0)', 'ease-in ease-out', 'linear(0)', 'EASE'],
};

/**
 * A timing dictionary with one to three fields replaced by values Chromium may reject:
 * non-finite or negative numbers, numeric strings, misspelled keywords, bad easings. Returns
 * the dictionary as given to el.animate (NaN included, so not always JSON-encodable).
 */
export function randomSuspectTiming(rng) {
  const base = { ...randomTimingCase(rng).timing };
  const keys = Object.keys(SUSPECT_VALUES);
  for (let i = rng.int(1, 3); i > 0; i--) {
    const key = rng.pick(keys);
    base[key] = rng.pick(SUSPECT_VALUES[key]);
  }
  return base;
}

/** Replaces ±Infinity by the strings "Infinity" / "-Infinity" (the fixture encoding), recursively. */
export function encodeInfinities(value) {
  if (typeof value === 'number') {
    if (value === Infinity) return 'Infinity';
    if (value === -Infinity) return '-Infinity';
    return value;
  }
  if (Array.isArray(value)) return value.map(encodeInfinities);
  if (value && typeof value === 'object') {
    const out = {};
    for (const [k, v] of Object.entries(value)) out[k] = encodeInfinities(v);
    return out;
  }
  return value;
}
