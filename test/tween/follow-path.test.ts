import { describe, expect, it } from 'vitest';
import type { BezierPath, Cubic, Point2, Point3 } from '../../src/bezier/types';
import { manualClock } from '../../src/tween/clock';
import { followPath, type PathSample } from '../../src/tween/follow-path';
import { projectileArc } from '../../src/tween/projectile';
import { Scheduler } from '../../src/tween/scheduler';

type P = Point2 | Point3;

/** A Catmull-Rom spline through the points, as cubic Bézier segments (ends duplicated). */
function catmullRom<Q extends P>(points: readonly Q[]): BezierPath<Q> {
  const at = (i: number): Q => points[Math.max(0, Math.min(points.length - 1, i))] as Q;
  const segments: Cubic<Q>[] = [];
  const combine = (a: Q, b: Q, c: Q, k: number): Q => {
    const z =
      a.z === undefined ? undefined : (a.z as number) + k * ((b.z as number) - (c.z as number));
    return (
      z === undefined
        ? { x: a.x + k * (b.x - c.x), y: a.y + k * (b.y - c.y) }
        : { x: a.x + k * (b.x - c.x), y: a.y + k * (b.y - c.y), z }
    ) as Q;
  };
  for (let i = 0; i + 1 < points.length; i++) {
    const p0 = at(i);
    const p1 = at(i + 1);
    segments.push([
      p0,
      combine(p0, at(i + 1), at(i - 1), 1 / 6),
      combine(p1, at(i), at(i + 2), 1 / 6),
      p1,
    ]);
  }
  return { segments, closed: false, modes: points.map(() => 'free' as const) };
}

/** A deterministic winding road of 50 points with uneven spacing. */
function road(): BezierPath<Point2> {
  const pts: Point2[] = [];
  let x = 0;
  let y = 0;
  let heading = 0;
  for (let i = 0; i < 50; i++) {
    pts.push({ x, y });
    const step = 40 + 120 * (0.5 + 0.5 * Math.sin(i * 1.7));
    heading += 0.6 * Math.sin(i * 0.9);
    x += step * Math.cos(heading);
    y += step * Math.sin(heading);
  }
  return catmullRom(pts);
}

function run(
  effect: Parameters<Scheduler['play']>[0],
  duration: number,
  step: number,
  each: (t: number) => void,
) {
  const clock = manualClock(0);
  const scheduler = new Scheduler({ clock });
  scheduler.play(effect);
  clock.set(0);
  for (let t = 0; t <= duration; t += step) {
    clock.set(t);
    each(t);
  }
}

describe('followPath', () => {
  it('keeps constant speed along a 50-point road within 0.01 %', () => {
    const target = { x: 0, y: 0 };
    const path = road();
    const effect = followPath(target, path, { duration: 10_000, fill: 'forwards' });
    const L = effect.frames.length;
    const positions: Point2[] = [];
    run(effect, 10_000, 1, () => positions.push({ x: target.x, y: target.y }));
    expect(positions.length).toBe(10_001);
    const ds = L / 10_000;
    let worst = 0;
    let travelled = 0;
    for (let i = 1; i < positions.length; i++) {
      const a = positions[i - 1] as Point2;
      const b = positions[i] as Point2;
      const chord = Math.hypot(b.x - a.x, b.y - a.y);
      travelled += chord;
      worst = Math.max(worst, Math.abs(chord / ds - 1));
    }
    expect(worst, `worst relative speed error ${worst}, tolerance 1e-4`).toBeLessThan(1e-4);
    expect(Math.abs(travelled / L - 1), `chord sum ${travelled} vs length ${L}`).toBeLessThan(1e-5);
    const last = path.segments[path.segments.length - 1]?.[3] as Point2;
    expect(target.x).toBe(last.x);
    expect(target.y).toBe(last.y);
  });

  it('applies the easing to the distance, not to t', () => {
    const target = { x: 0, y: 0 };
    const ease = (x: number): number => x * x * (3 - 2 * x);
    const effect = followPath(target, road(), { duration: 1000, easing: ease, fill: 'forwards' });
    const L = effect.frames.length;
    let prev = { x: 0, y: 0 };
    let travelled = 0;
    let worst = 0;
    run(effect, 1000, 0.25, (t) => {
      if (t > 0) travelled += Math.hypot(target.x - prev.x, target.y - prev.y);
      prev = { x: target.x, y: target.y };
      worst = Math.max(worst, Math.abs(travelled - ease(t / 1000) * L) / L);
    });
    expect(worst, `distance error ${worst} of the length, tolerance 1e-4`).toBeLessThan(1e-4);
  });

  it("rotate: 'auto' turns a 2D target with the tangent, plus the angle offset", () => {
    const target: { x: number; y: number; rotate?: number } = { x: 0, y: 0 };
    const quarter: Cubic<Point2> = [
      { x: 100, y: 0 },
      { x: 100, y: 55 },
      { x: 55, y: 100 },
      { x: 0, y: 100 },
    ];
    const effect = followPath(target, [...quarter], 1000, { rotate: 'auto', angleOffset: 90 });
    const samples: { x: number; y: number; rotate: number }[] = [];
    run(effect, 1001, 1, () =>
      samples.push({ x: target.x, y: target.y, rotate: target.rotate ?? Number.NaN }),
    );
    for (let i = 1; i < 990; i += 7) {
      const a = samples[i - 1] as { x: number; y: number };
      const b = samples[i + 1] as { x: number; y: number };
      const want = (Math.atan2(b.y - a.y, b.x - a.x) * 180) / Math.PI + 90;
      const got = (samples[i] as { rotate: number }).rotate;
      expect(Math.abs(got - want), `angle ${got} vs ${want}, tolerance 1e-3°`).toBeLessThan(1e-3);
    }
    // The effect ended (fill none): the target has its values back and no rotate.
    expect(target).toEqual({ x: 0, y: 0 });
  });

  it('gives a 3D camera a frame that never flips on a loop with a vertical section', () => {
    // In along +x, straight up, over the top (upside down), down, out along +x, drifting in z.
    const pts: Point3[] = [
      { x: -200, y: 0, z: 0 },
      { x: -100, y: 0, z: 0 },
      { x: 0, y: 0, z: 0 },
      { x: 50, y: 20, z: 2 },
      { x: 60, y: 80, z: 5 },
      { x: 60, y: 140, z: 8 }, // vertical
      { x: 60, y: 200, z: 11 },
      { x: 0, y: 260, z: 14 },
      { x: -60, y: 200, z: 17 },
      { x: -60, y: 120, z: 20 },
      { x: -30, y: 30, z: 23 },
      { x: 40, y: 0, z: 26 },
      { x: 150, y: 0, z: 26 },
    ];
    const samples: PathSample[] = [];
    const copy = (v: { x: number; y: number; z: number }) => ({ x: v.x, y: v.y, z: v.z });
    const effect = followPath(
      (f: PathSample) =>
        samples.push({
          ...f,
          point: copy(f.point),
          tangent: copy(f.tangent),
          normal: copy(f.normal),
          binormal: copy(f.binormal),
        }),
      catmullRom(pts),
      { duration: 4000, fill: 'forwards' },
      { up: { x: 0, y: 1, z: 0 }, offset: { y: 2 } },
    );
    run(effect, 4000, 2, () => {});
    const dot = (a: { x: number; y: number; z: number }, b: { x: number; y: number; z: number }) =>
      a.x * b.x + a.y * b.y + a.z * b.z;
    let vertical = 0;
    let minTurn = 1;
    let upsideDown = false;
    for (let i = 0; i < samples.length; i++) {
      const f = samples[i] as PathSample;
      expect(Math.abs(dot(f.tangent, f.normal)), 'tangent ⟂ normal').toBeLessThan(1e-9);
      expect(Math.abs(dot(f.normal, f.normal) - 1), '|normal| = 1').toBeLessThan(1e-9);
      expect(Math.abs(dot(f.binormal, f.tangent)), 'binormal ⟂ tangent').toBeLessThan(1e-9);
      if (Math.abs(f.tangent.y) > 0.999) vertical++;
      if (f.normal.y < -0.9) upsideDown = true;
      if (i > 0) minTurn = Math.min(minTurn, dot(f.normal, (samples[i - 1] as PathSample).normal));
    }
    expect(vertical, 'the loop has vertical parts').toBeGreaterThan(0);
    // Consecutive normals (2 ms apart) stay within ~8°: no flip anywhere.
    expect(minTurn, `smallest normal·previous normal ${minTurn}`).toBeGreaterThan(0.99);
    // Over the top the camera is upside down, as on a real loop (a lookAt(up) camera would flip).
    expect(upsideDown).toBe(true);
    // The offset puts the camera 2 units along the frame's normal.
    const f = samples[100] as PathSample;
    const rail = effect.frames.arc.pointAt(f.s);
    expect(Math.abs(f.point.x - (rail.x + 2 * f.normal.x))).toBeLessThan(1e-12);
    expect(Math.abs(f.point.y - (rail.y + 2 * f.normal.y))).toBeLessThan(1e-12);
  });

  it("follows a projectile by t with by: 'parameter' (physical timing)", () => {
    const g = 9.81;
    const arc = projectileArc({ x: 0, y: 0 }, { x: 30, y: 0 }, { apex: 10, gravity: g });
    if (!arc?.duration || !arc.velocity) throw new Error('no arc');
    const T = arc.duration;
    const v = arc.velocity;
    const grenade = { x: 0, y: 0 };
    const effect = followPath(
      grenade,
      [...arc.curve],
      { duration: T, fill: 'forwards' },
      { by: 'parameter' },
    );
    let worst = 0;
    run(effect, Math.floor(T), 5, (t) => {
      const tau = t / 1000;
      worst = Math.max(
        worst,
        Math.abs(grenade.x - v.x * tau),
        Math.abs(grenade.y - (v.y * tau - 0.5 * g * tau * tau)),
      );
    });
    expect(worst, `distance from the physical position ${worst}, tolerance 1e-6`).toBeLessThan(
      1e-6,
    );
  });

  it('rejects bad input', () => {
    const line: Point2[] = [
      { x: 0, y: 0 },
      { x: 1, y: 0 },
    ];
    expect(() => followPath(null as unknown as { x: number; y: number }, line, 100)).toThrow(
      /followPath: target/,
    );
    expect(() => followPath({ x: 0 } as { x: number; y: number }, line, 100)).toThrow(
      /followPath: target.y must be a number/,
    );
    expect(() => followPath({ x: 0, y: 0 }, line, 100, { rotate: 'yes' as 'auto' })).toThrow(
      /options.rotate/,
    );
    expect(() => followPath({ x: 0, y: 0 }, line, 100, { offset: { x: Number.NaN } })).toThrow(
      /options.offset.x/,
    );
    expect(() => followPath({ x: 0, y: 0 }, line, -1)).toThrow(TypeError);
  });
});

describe('docs/dom.md examples', () => {
  it('a camera rail: the camera rides 1.5 units above a looping track, easing in and out', () => {
    const clock = manualClock();
    const scheduler = new Scheduler({ clock });
    const seen: { position: Point3; up: Point3; look: Point3 }[] = [];
    const camera = {
      set(position: Point3, up: Point3, look: Point3) {
        seen.push({ position, up, look });
      },
    };

    // --- example ---
    const track: BezierPath<Point3> = {
      segments: [
        [
          { x: 0, y: 0, z: 0 },
          { x: 40, y: 0, z: 0 },
          { x: 60, y: 0, z: 20 },
          { x: 60, y: 30, z: 40 },
        ],
        [
          { x: 60, y: 30, z: 40 },
          { x: 60, y: 60, z: 60 },
          { x: 0, y: 60, z: 60 },
          { x: -20, y: 20, z: 30 },
        ],
      ],
      closed: false,
      modes: ['free', 'aligned', 'free'],
    };
    const rail = followPath(
      (f) =>
        camera.set(
          { ...f.point },
          { ...f.normal },
          { x: f.point.x + f.tangent.x, y: f.point.y + f.tangent.y, z: f.point.z + f.tangent.z },
        ),
      track,
      { duration: 8000, easing: 'ease-in-out', fill: 'forwards' },
      { up: { x: 0, y: 1, z: 0 }, offset: { y: 1.5 } },
    );
    scheduler.play(rail);
    // --- end ---

    for (let t = 0; t <= 8000; t += 100) clock.set(t);
    expect(seen.length).toBe(81);
    const end = seen[80] as { position: Point3 };
    const last = { x: -20, y: 20, z: 30 };
    const dist = Math.hypot(
      end.position.x - last.x,
      end.position.y - last.y,
      end.position.z - last.z,
    );
    expect(Math.abs(dist - 1.5), `end offset ${dist}`).toBeLessThan(1e-9);
    // ease-in-out: slow at the ends, fast in the middle.
    const step = (i: number) => {
      const a = (seen[i] as { position: Point3 }).position;
      const b = (seen[i + 1] as { position: Point3 }).position;
      return Math.hypot(b.x - a.x, b.y - a.y, b.z - a.z);
    };
    expect(step(40)).toBeGreaterThan(5 * step(0));
  });

  it('a grenade arc: lobbed at 14 m/s, followed in physical time, exploding on landing', () => {
    const clock = manualClock();
    const scheduler = new Scheduler({ clock });
    const grenade = { x: 0, y: 1.6, z: 0 };
    let exploded: Point3 | undefined;

    // --- example ---
    const hand = { x: 0, y: 1.6, z: 0 };
    const target = { x: 12, y: 0, z: -4 };
    const arc = projectileArc(hand, target, { velocity: 14, gravity: 9.81 }); // the high lob
    if (arc?.duration !== undefined) {
      scheduler.play(
        followPath(
          grenade,
          [...arc.curve],
          { duration: arc.duration, fill: 'forwards' },
          { by: 'parameter' },
        ),
        {
          onComplete: () => {
            exploded = { ...grenade };
          },
        },
      );
    }
    // --- end ---

    if (!arc?.duration) throw new Error('out of reach');
    for (let t = 0; t < arc.duration + 50; t += 16) clock.set(t);
    expect(exploded).toEqual(target);
    expect(arc.apex.y).toBeGreaterThan(5);
  });
});
