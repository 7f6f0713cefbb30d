import { describe, expect, it } from 'vitest';
import { composeTransform } from '../../src/dom/transform';

type M = [number, number, number, number, number, number]; // a b c d e f, as matrix(a, b, c, d, e, f)
const mul = (m: M, n: M): M => [
  m[0] * n[0] + m[2] * n[1],
  m[1] * n[0] + m[3] * n[1],
  m[0] * n[2] + m[2] * n[3],
  m[1] * n[2] + m[3] * n[3],
  m[0] * n[4] + m[2] * n[5] + m[4],
  m[1] * n[4] + m[3] * n[5] + m[5],
];
const rad = (deg: number): number => (deg * Math.PI) / 180;

/** Evaluates the 2D function list produced by composeTransform, per CSS Transforms 1 §13. */
function evaluate(text: string): M {
  let m: M = [1, 0, 0, 1, 0, 0];
  for (const [, name, args] of text.matchAll(/(\w+)\(([^)]*)\)/g)) {
    const v = (args as string).split(',').map((s) => Number.parseFloat(s));
    const [p = 0, q] = v;
    let n: M;
    if (name === 'translate') n = [1, 0, 0, 1, p, q ?? 0];
    else if (name === 'rotate')
      n = [Math.cos(rad(p)), Math.sin(rad(p)), -Math.sin(rad(p)), Math.cos(rad(p)), 0, 0];
    else if (name === 'skewX') n = [1, 0, Math.tan(rad(p)), 1, 0, 0];
    else if (name === 'skewY') n = [1, Math.tan(rad(p)), 0, 1, 0, 0];
    else if (name === 'scale') n = [p, 0, 0, q ?? p, 0, 0];
    else throw new Error(`unexpected ${name}`);
    m = mul(m, n);
  }
  return m;
}

describe('composeTransform', () => {
  it('writes only the channels given, in the documented order', () => {
    expect(composeTransform({})).toBe('none');
    expect(composeTransform({ x: 10 })).toBe('translate(10px, 0px)');
    expect(composeTransform({ scale: 2, rotate: 45, x: 10 })).toBe(
      'translate(10px, 0px) rotate(45deg) scale(2)',
    );
    expect(composeTransform({ z: 5, y: '50%' })).toBe('translate3d(0px, 50%, 5px)');
    expect(composeTransform({ skewY: '0.1rad', skewX: 10 })).toBe('skewX(10deg) skewY(0.1rad)');
    expect(composeTransform({ scale: 2, scaleX: 1.5 })).toBe('scale(3, 2)');
    expect(composeTransform({ scaleY: 0.5 })).toBe('scale(1, 0.5)');
  });

  it('translates in the parent axes whatever the rotation, skew and scale', () => {
    const m = evaluate(
      composeTransform({ x: 30, y: -20, rotate: 37, skewX: 12, skewY: -5, scaleX: 2, scaleY: 0.5 }),
    );
    // The element's origin lands at (x, y).
    expect(m[4]).toBeCloseTo(30, 12);
    expect(m[5]).toBeCloseTo(-20, 12);
    // The local x axis is scaled by 2, sheared by skewY then skewX, then rotated by 37°.
    const ex = [2 + Math.tan(rad(12)) * 2 * Math.tan(rad(-5)), 2 * Math.tan(rad(-5))];
    const c = Math.cos(rad(37));
    const s = Math.sin(rad(37));
    expect(m[0]).toBeCloseTo(c * (ex[0] as number) - s * (ex[1] as number), 12);
    expect(m[1]).toBeCloseTo(s * (ex[0] as number) + c * (ex[1] as number), 12);
  });

  it('rejects unknown channels and scales with units', () => {
    expect(() => composeTransform({ w: 1 } as unknown as { x: number })).toThrow(
      /composeTransform: values has an unknown channel "w"/,
    );
    expect(() => composeTransform({ scale: '2px' })).toThrow(
      /values.scale must be a unitless number/,
    );
    expect(() => composeTransform({ x: '1 0' })).toThrow(SyntaxError);
  });
});
