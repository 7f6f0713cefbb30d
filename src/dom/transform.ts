/**
 * Independent transform channels composed into one CSS `transform` string. Pure: no DOM
 * global is touched.
 *
 * Order (fixed, documented): `translate(x, y)` (or `translate3d(x, y, z)` once `z` is used),
 * `rotate(rotate)`, `skewX(skewX)`, `skewY(skewY)`, `scale(scale·scaleX, scale·scaleY)`. CSS
 * applies the list right to left to the element, so the element is scaled first, then skewed,
 * rotated, and finally translated: `x`/`y` move it in its parent's axes whatever the rotation.
 * Only the functions of channels that were set appear in the string.
 */
import { type CssUnit, formatDimension, parseDimension } from './units';

/** The independent transform channels. */
export type TransformChannel =
  | 'x'
  | 'y'
  | 'z'
  | 'scale'
  | 'scaleX'
  | 'scaleY'
  | 'rotate'
  | 'skewX'
  | 'skewY';

/** Every channel, in composition order. */
export const TRANSFORM_CHANNELS: readonly TransformChannel[] = [
  'x',
  'y',
  'z',
  'rotate',
  'skewX',
  'skewY',
  'scale',
  'scaleX',
  'scaleY',
];

/** The unit a bare number takes in each channel: `px` for translations, `deg` for angles. */
export const CHANNEL_UNIT: Readonly<Record<TransformChannel, CssUnit>> = {
  x: 'px',
  y: 'px',
  z: 'px',
  rotate: 'deg',
  skewX: 'deg',
  skewY: 'deg',
  scale: '',
  scaleX: '',
  scaleY: '',
};

/** True when `name` is one of the nine transform channels. */
export function isTransformChannel(name: string): name is TransformChannel {
  return Object.hasOwn(CHANNEL_UNIT, name);
}

/**
 * The current text of every channel of one element, as the runtime keeps it: translations and
 * angles as CSS text (with units, possibly a `calc()`), scales as numbers. `used` has bit i set
 * when channel `TRANSFORM_CHANNELS[i]` appears in the string.
 */
export interface TransformParts {
  x: string;
  y: string;
  z: string;
  rotate: string;
  skewX: string;
  skewY: string;
  scale: number;
  scaleX: number;
  scaleY: number;
  used: number;
}

/** Bit of each channel in `TransformParts.used`. */
export const CHANNEL_BIT: Readonly<Record<TransformChannel, number>> = {
  x: 1,
  y: 2,
  z: 4,
  rotate: 8,
  skewX: 16,
  skewY: 32,
  scale: 64,
  scaleX: 128,
  scaleY: 256,
};

/** Fresh parts at the identity with no channel used. */
export function identityParts(): TransformParts {
  return {
    x: '0px',
    y: '0px',
    z: '0px',
    rotate: '0deg',
    skewX: '0deg',
    skewY: '0deg',
    scale: 1,
    scaleX: 1,
    scaleY: 1,
    used: 0,
  };
}

/** Composes the parts into one `transform` value (`none` when no channel is used). */
export function composeParts(parts: TransformParts): string {
  const used = parts.used;
  if (used === 0) return 'none';
  let out = '';
  if (used & 4) out = `translate3d(${parts.x}, ${parts.y}, ${parts.z})`;
  else if (used & 3) out = `translate(${parts.x}, ${parts.y})`;
  if (used & 8) out += `${out ? ' ' : ''}rotate(${parts.rotate})`;
  if (used & 16) out += `${out ? ' ' : ''}skewX(${parts.skewX})`;
  if (used & 32) out += `${out ? ' ' : ''}skewY(${parts.skewY})`;
  if (used & 448) {
    const sx = parts.scale * parts.scaleX;
    const sy = parts.scale * parts.scaleY;
    out += `${out ? ' ' : ''}${sx === sy ? `scale(${sx})` : `scale(${sx}, ${sy})`}`;
  }
  return out;
}

/**
 * Composes channel values into one CSS `transform` string, in the order documented above.
 * Numbers take the channel's default unit (`px` for x, y, z; `deg` for rotate, skewX, skewY);
 * strings are parsed as dimensions. Channels left out are not written.
 *
 * @example composeTransform({ x: 10, rotate: 45, scale: 2 })
 *   // "translate(10px, 0px) rotate(45deg) scale(2)"
 * @throws SyntaxError for a string that is not a number with a unit; RangeError for an
 *   unknown channel or a scale with a unit.
 */
export function composeTransform(
  values: Readonly<Partial<Record<TransformChannel, number | string>>>,
): string {
  const parts = identityParts();
  for (const name of Object.keys(values)) {
    if (!isTransformChannel(name)) {
      throw new RangeError(
        `composeTransform: values has an unknown channel ${JSON.stringify(name)}`,
      );
    }
    const raw = values[name];
    if (raw === undefined) continue;
    const d = parseDimension(raw);
    parts.used |= CHANNEL_BIT[name];
    if (name === 'scale' || name === 'scaleX' || name === 'scaleY') {
      if (d.unit !== '') {
        throw new RangeError(
          `composeTransform: values.${name} must be a unitless number, got ${JSON.stringify(raw)}`,
        );
      }
      parts[name] = d.value;
    } else {
      parts[name] = formatDimension(d.value, d.unit === '' ? CHANNEL_UNIT[name] : d.unit);
    }
  }
  return composeParts(parts);
}
