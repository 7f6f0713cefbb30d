/** Control values (x1, y1, x2, y2) of a cubic easing. */
export type Curve = readonly [number, number, number, number];

const KEYWORDS: Record<string, Curve> = {
  ease: [0.25, 0.1, 0.25, 1],
  'ease-in': [0.42, 0, 1, 1],
  'ease-out': [0, 0, 0.58, 1],
  'ease-in-out': [0.42, 0, 0.58, 1],
};

/**
 * The control values of a `cubic-bezier(…)` or cubic keyword text as the fixtures write them,
 * else undefined. `clamp` limits each value to ±`clamp` (Blink stores CSS numbers in float range).
 */
export function curveOf(text: string, clamp = Number.POSITIVE_INFINITY): Curve | undefined {
  const kw = KEYWORDS[text];
  if (kw) return kw;
  const m = /^cubic-bezier\(([^)]*)\)$/.exec(text);
  if (!m?.[1]) return undefined;
  const v = m[1].split(',').map((s) => Math.min(clamp, Math.max(-clamp, Number(s))));
  return [v[0] as number, v[1] as number, v[2] as number, v[3] as number];
}
