/** A seeded generator (sfc32 seeded through splitmix32). */
export interface Rng {
  /** Uniform in [0, 1) with 32 random bits. */
  next(): number;
  /** Uniform 32-bit unsigned integer. */
  u32(): number;
  /** Uniform integer in [lo, hi] (inclusive). */
  int(lo: number, hi: number): number;
  /** Uniform double in [lo, hi). */
  range(lo: number, hi: number): number;
  /** One element of a non-empty array. */
  pick<T>(items: readonly T[]): T;
  /** True with probability p. */
  chance(p: number): boolean;
  /** A uniform dyadic rational k / 2^bits in [0, 1). */
  dyadic(bits: number): number;
}
export function createRng(seed: number): Rng;
export function clockSeed(): number;
