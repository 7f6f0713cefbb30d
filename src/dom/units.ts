/**
 * CSS dimensions: a number with a unit (`px`, `%`, `em`, `rem`, `vw`, `vh`, angles, or none),
 * parsed once and interpolated per frame as CSS does (same unit: linear; different units: a
 * `calc()` of both). Pure: no DOM global is touched.
 */

/** The length units casteljau interpolates; `''` is a unitless number. */
export type LengthUnit = '' | 'px' | '%' | 'em' | 'rem' | 'vw' | 'vh';

/** The angle units of `rotate`, `skewX`, `skewY` and `hsl()` hues. */
export type AngleUnit = 'deg' | 'rad' | 'grad' | 'turn';

/** A unit casteljau understands. */
export type CssUnit = LengthUnit | AngleUnit;

/** A parsed CSS number with its unit, e.g. `{ value: 12.5, unit: 'px' }` for `"12.5px"`. */
export interface Dimension {
  readonly value: number;
  readonly unit: CssUnit;
}

const UNITS: ReadonlySet<string> = new Set([
  '',
  'px',
  '%',
  'em',
  'rem',
  'vw',
  'vh',
  'deg',
  'rad',
  'grad',
  'turn',
]);

const DIMENSION = /^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)([a-zA-Z]*|%)\s*$/;

/**
 * Parses `"<number><unit>"`. A number given as a JS number is unitless.
 *
 * @throws SyntaxError quoting the text and the position when the text is not one number with
 *   one of the units above; TypeError for other types.
 */
export function parseDimension(text: string | number): Dimension {
  if (typeof text === 'number') {
    if (!Number.isFinite(text)) {
      throw new RangeError(`parseDimension: text must be a finite number, got ${text}`);
    }
    return { value: text, unit: '' };
  }
  if (typeof text !== 'string') {
    throw new TypeError(`parseDimension: text must be a string or a number, got ${typeof text}`);
  }
  const match = DIMENSION.exec(text);
  if (!match) {
    const lead = text.length - text.trimStart().length;
    throw new SyntaxError(
      `parseDimension: expected a number with a unit at position ${lead} in "${text}"`,
    );
  }
  const unit = (match[2] as string).toLowerCase();
  if (!UNITS.has(unit)) {
    const at = text.indexOf(
      match[2] as string,
      text.indexOf(match[1] as string) + (match[1] as string).length,
    );
    throw new SyntaxError(
      `parseDimension: unknown unit "${match[2]}" at position ${at} in "${text}" (expected px, %, em, rem, vw, vh, deg, rad, grad, turn or none)`,
    );
  }
  return { value: Number(match[1]), unit: unit as CssUnit };
}

/** Formats a dimension as CSS text: the number as JS prints it (`-0` as `0`), then the unit. */
export function formatDimension(value: number, unit: CssUnit): string {
  return `${value}${unit}`;
}

/**
 * A compiled dimension interpolator for progress p (any real: an overshooting easing
 * extrapolates). Same units: `a·(1−p) + b·p` in that unit, exact at p = 0 and p = 1. A unitless
 * zero takes the other end's unit (`0` → `10px`). Different units: `calc(a·(1−p)ua + b·p ub)` (a zero term dropped),
 * which is how CSS interpolates mixed lengths (CSS Values 4 §10.1). When neither end has a unit,
 * `fallbackUnit` is appended (`px` for lengths, `deg` for angles, `''` for plain numbers).
 */
export function dimensionInterpolator(
  from: Dimension,
  to: Dimension,
  fallbackUnit: CssUnit = '',
): (p: number) => string {
  let ua = from.unit;
  let ub = to.unit;
  if (ua === '' && from.value === 0) ua = ub;
  if (ub === '' && to.value === 0) ub = ua;
  if (ua === '') ua = fallbackUnit;
  if (ub === '') ub = fallbackUnit;
  const a = from.value;
  const b = to.value;
  if (ua === ub) {
    const unit = ua;
    return (p) => formatDimension(a * (1 - p) + b * p, unit);
  }
  return (p) => {
    if (p === 0) return formatDimension(a, ua);
    if (p === 1) return formatDimension(b, ub);
    const va = a * (1 - p);
    const vb = b * p;
    if (va === 0) return formatDimension(vb, ub);
    if (vb === 0) return formatDimension(va, ua);
    return `calc(${formatDimension(va, ua)} + ${formatDimension(vb, ub)})`;
  };
}
