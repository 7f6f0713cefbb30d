/** Test curves shared by the geometry tests (the research report's set, §2). */
import type { Point2, Point3 } from '../../src/bezier/types';

const p2 = (x: number, y: number): Point2 => ({ x, y });
const p3 = (x: number, y: number, z: number): Point3 => ({ x, y, z });

export const gentleS = [p2(0, 0), p2(100, 200), p2(300, -100), p2(400, 100)] as const;
export const hairpin = [p2(0, 0), p2(500, 400), p2(-200, 300), p2(300, -20)] as const;
export const cusp = [p2(0, 0), p2(100, 100), p2(0, 100), p2(100, 0)] as const;
export const collapsed = [p2(0, 0), p2(0, 0), p2(100, 100), p2(400, 100)] as const;
export const quarter = [
  p2(100, 0),
  p2(100, 55.22847498),
  p2(55.22847498, 100),
  p2(0, 100),
] as const;
export const turn3d = [p3(0, 0, 0), p3(100, 0, 50), p3(100, 100, 100), p3(0, 100, 150)] as const;

export const single2d = { gentleS, hairpin, cusp, collapsed, quarter };

/** A deterministic pseudo-random generator (Park–Miller), for reproducible fixtures. */
export function rng(seed: number): () => number {
  let s = seed;
  return () => {
    s = (s * 16807) % 2147483647;
    return s / 2147483647;
  };
}

/** The research report's 50-point road: a random walk in heading, y jitter up to 5. */
export function road(): Point3[] {
  const rnd = rng(7);
  const pts: Point3[] = [];
  let x = 0;
  let z = 0;
  let hd = 0;
  for (let i = 0; i < 50; i++) {
    hd += (rnd() - 0.5) * 1.6;
    const step = 20 + rnd() * 80;
    x += Math.cos(hd) * step;
    z += Math.sin(hd) * step;
    pts.push(p3(x, rnd() * 5, z));
  }
  return pts;
}
