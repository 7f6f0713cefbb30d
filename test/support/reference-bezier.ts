/**
 * A correctly rounded reference for cubic-bezier easing, written independently of the solver
 * under test.
 *
 * `referenceCubicBezier(x1, y1, x2, y2)(x)` returns y(t*) rounded to double, where t* solves
 * x(t*) = x exactly for the exact curve with control values x1, y1, x2, y2 (the doubles taken as
 * exact rationals). Method: a double bisection (geometric while the bracket spans orders of
 * magnitude) brackets t* to the double resolution, then Newton steps in
 * double-double (about 106 bits) refine it, and the result is *certified*: the sign of
 * x(t) − x, evaluated in double-double from the exact power-basis coefficients, must change
 * across [t − δ, t + δ] with δ ≈ 1e-28·max(t, 1e-300); if it does not, a full double-double
 * bisection (120 steps) is used instead. y(t) is evaluated in double-double in Bernstein form.
 *
 * Relative accuracy holds for x down to ~1e-290; for subnormal x the double-double products
 * underflow and only the absolute error (~1e-300) is guaranteed.
 *
 * `exactCubicBezier` is a slow exact-rational (BigInt) bisection used to validate this reference.
 */

type DD = readonly [number, number];

const SPLIT = 134217729; // 2^27 + 1

function twoSum(a: number, b: number): DD {
  const s = a + b;
  const bb = s - a;
  return [s, a - (s - bb) + (b - bb)];
}

function twoProd(a: number, b: number): DD {
  const p = a * b;
  let c = SPLIT * a;
  const ah = c - (c - a);
  const al = a - ah;
  c = SPLIT * b;
  const bh = c - (c - b);
  const bl = b - bh;
  return [p, ah * bh - p + ah * bl + al * bh + al * bl];
}

function add(a: DD, b: DD): DD {
  const [s, e0] = twoSum(a[0], b[0]);
  const e = e0 + a[1] + b[1];
  const s2 = s + e;
  return [s2, e - (s2 - s)];
}

function mul(a: DD, b: DD): DD {
  const [p, e0] = twoProd(a[0], b[0]);
  const e = e0 + a[0] * b[1] + a[1] * b[0];
  const p2 = p + e;
  return [p2, e - (p2 - p)];
}

const neg = (a: DD): DD => [-a[0], -a[1]];
const sub = (a: DD, b: DD): DD => add(a, neg(b));
const dd = (x: number): DD => [x, 0];
const sign = (a: DD): number => (a[0] !== 0 ? Math.sign(a[0]) : Math.sign(a[1]));

/** Exact power-basis coefficients (c = 3p1, b = 3(p2 − p1) − c, a = 1 − c − b) in dd. */
function coefficients(p1: number, p2: number): { a: DD; b: DD; c: DD } {
  const c = twoProd(3, p1);
  const b = sub(mul(dd(3), twoSum(p2, -p1)), c);
  const a = sub(sub(dd(1), c), b);
  return { a, b, c };
}

/** y in dd at t (dd) in Bernstein form, scaling y1, y2 so huge values cannot overflow. */
function bernsteinDD(y1: number, y2: number, t: DD): number {
  const s = sub(dd(1), t);
  const b1 = mul(mul(dd(3), t), mul(s, s));
  const b2 = mul(mul(dd(3), mul(t, t)), s);
  const b3 = mul(mul(t, t), t);
  const m = Math.max(Math.abs(y1), Math.abs(y2));
  const k = m > 2 ** 900 ? 2 ** 200 : 1;
  const part = add(mul(b1, dd(y1 / k)), mul(b2, dd(y2 / k)));
  if (k === 1) {
    const y = add(part, b3);
    return y[0] + y[1];
  }
  return (part[0] + part[1]) * k + (b3[0] + b3[1]);
}

/** The reference easing on [0, 1] (inputs outside [0, 1] are not its business). */
export function referenceCubicBezier(
  x1: number,
  y1: number,
  x2: number,
  y2: number,
): (x: number) => number {
  const k = coefficients(x1, x2);
  const xa = k.a[0] + k.a[1];
  const xb = k.b[0] + k.b[1];
  const xc = k.c[0] + k.c[1];
  const residual = (t: DD, x: number): DD =>
    sub(mul(add(mul(add(mul(k.a, t), k.b), t), k.c), t), dd(x));
  return (x: number): number => {
    if (x <= 0) return 0;
    if (x >= 1) return 1;
    // 1. Double bisection: brackets t* to the double resolution (the residual is noisy near
    //    a flat spot, which step 2 repairs).
    //    Geometric midpoints while the bracket spans orders of magnitude, so that roots down to
    //    the subnormals are reached in ~80 steps instead of ~1100.
    //    (Only for tiny x: otherwise plain halving, which lands exactly on dyadic roots such as
    //    t = 1/2 of cubic-bezier(1, 0, 0, 1) at x = 1/2, where a triple root would leave the
    //    double-double residual's sign to noise within ~cbrt(1e-32) of it.)
    const tiny = x < 1e-20;
    let lo = tiny ? Number.MIN_VALUE : 0;
    let hi = 1;
    for (let i = 0; i < 200; i++) {
      const m = tiny && hi > 4 * lo ? Math.sqrt(lo) * Math.sqrt(hi) : 0.5 * (lo + hi);
      if (m <= lo || m >= hi) break;
      if (((xa * m + xb) * m + xc) * m < x) lo = m;
      else hi = m;
    }
    // 2. Newton in double-double (derivative in double is enough: each step gains ~50 bits).
    let t: DD = dd(0.5 * (lo + hi));
    for (let i = 0; i < 12; i++) {
      const f = residual(t, x);
      const d = (3 * xa * t[0] + 2 * xb) * t[0] + xc;
      if (!(d > 0)) break;
      const step = (f[0] + f[1]) / d;
      t = sub(t, dd(step));
      if (Math.abs(step) <= 1e-32 * Math.max(Math.abs(t[0]), 1e-300)) break;
    }
    // 3. Certify the bracket [t − δ, t + δ]; otherwise bisect in double-double.
    const delta = 1e-28 * Math.max(Math.abs(t[0]), 1e-300);
    const ok =
      t[0] > 0 &&
      t[0] < 1 &&
      sign(residual(sub(t, dd(delta)), x)) <= 0 &&
      sign(residual(add(t, dd(delta)), x)) >= 0;
    if (!ok) {
      let l: DD = dd(tiny ? Number.MIN_VALUE : 0);
      let h: DD = dd(1);
      for (let i = 0; i < 400; i++) {
        const m =
          tiny && h[0] > 4 * l[0]
            ? dd(Math.sqrt(l[0]) * Math.sqrt(h[0]))
            : add(l, mul(sub(h, l), dd(0.5)));
        if (sign(residual(m, x)) < 0) l = m;
        else h = m;
        if (sub(h, l)[0] < 1e-33 * Math.max(l[0], 1e-300)) break;
      }
      t = add(l, mul(sub(h, l), dd(0.5)));
    }
    return bernsteinDD(y1, y2, t);
  };
}

// ------------------------------------------------------------------ exact rational check

/** A double as n · 2^e exactly. */
function dyadic(v: number): { n: bigint; e: number } {
  if (v === 0) return { n: 0n, e: 0 };
  let e = 0;
  let m = v;
  while (!Number.isInteger(m)) {
    m *= 2;
    e--;
  }
  return { n: BigInt(m), e };
}

/** n / 2^bits rounded to the nearest double (n may be huge). */
function toDouble(n: bigint, bits: number): number {
  const negative = n < 0n;
  let m = negative ? -n : n;
  let shift = bits;
  // Keep 64 significant bits, then let Number() round (the sticky bit avoids double rounding).
  const len = m.toString(2).length;
  if (len > 64) {
    const drop = len - 64;
    const sticky = m & ((1n << BigInt(drop)) - 1n) ? 1n : 0n;
    m = (m >> BigInt(drop)) | sticky;
    shift -= drop;
  }
  const v = Number(m) * 2 ** -shift;
  return negative ? -v : v;
}

/**
 * Exact-rational bisection (BigInt): t* to `bits` bits, then y(t*) rounded to double. Slow;
 * for validating `referenceCubicBezier` on a few thousand samples.
 */
export function exactCubicBezier(
  x1: number,
  y1: number,
  x2: number,
  y2: number,
  bits = 150,
): (x: number) => number {
  const E = 1100; // every double here is an integer multiple of 2^-E
  const scaled = (v: number): bigint => {
    const d = dyadic(v);
    return d.n << BigInt(E + d.e);
  };
  const X1 = scaled(x1);
  const X2 = scaled(x2);
  const Y1 = scaled(y1);
  const Y2 = scaled(y2);
  const K = BigInt(bits);
  const one = 1n << K;
  // x(t)·2^(3K+E) for t = m / 2^K: 3x1·m(1−m)² + 3x2·m²(1−m) + m³ with 1 = 2^K.
  const poly = (m: bigint, p1: bigint, p2: bigint): bigint => {
    const s = one - m;
    return 3n * p1 * m * s * s + 3n * p2 * m * m * s + ((m * m * m) << BigInt(E));
  };
  return (x: number): number => {
    if (x <= 0) return 0;
    if (x >= 1) return 1;
    const target = scaled(x) << (3n * K);
    let lo = 0n;
    let hi = one;
    while (hi - lo > 1n) {
      const mid = (lo + hi) >> 1n;
      if (poly(mid, X1, X2) < target) lo = mid;
      else hi = mid;
    }
    return toDouble(poly(hi, Y1, Y2), 3 * bits + E);
  };
}
