import type { Rng } from './prng.mjs';

export const PROBE_DURATION_MS: number;
export const TIME_UNIT_MS: number;
export const GRID_UNITS: number;
export function nextDouble(x: number, steps?: number): number;
export function cubicText(x1: number, y1: number, x2: number, y2: number): string;
export function randomCubic(rng: Rng): string;
export function randomEdgeCubic(rng: Rng): string;
export function randomExtremeCubic(rng: Rng): string;
export function randomCalc(rng: Rng, depth?: number): string;
export function randomCalcEasing(rng: Rng): string;
export const DEGENERATE_CUBICS: readonly string[];
export const KEYWORDS: readonly string[];
export function smoothInputs(rng: Rng, randomCount: number, nearEndCount: number): number[];
export function denseInputs(rng: Rng): number[];
export function outsideInputs(rng: Rng, count: number): number[];
export function farOutsideInputs(rng: Rng, count: number): number[];
export const STEP_COUNTS: readonly number[];
export const STEP_POSITIONS: readonly (string | undefined)[];
export function stepsText(count: number, position?: string): string;
export function allStepsTexts(): string[];
export function stepInputs(rng: Rng, count: number): number[];
export function stepOutsideInputs(count: number): number[];
export function randomLinear(rng: Rng): string;
export function linearInputs(rng: Rng, text: string): number[];
export function parseStrings(rng: Rng, randomCount: number): string[];

/** A timing dictionary exactly as given to el.animate (every field present). */
export interface TimingCaseTiming {
  readonly delay: number;
  readonly endDelay: number;
  readonly duration: number | 'auto';
  readonly iterations: number;
  readonly iterationStart: number;
  readonly direction: 'normal' | 'reverse' | 'alternate' | 'alternate-reverse';
  readonly fill: 'none' | 'forwards' | 'backwards' | 'both' | 'auto';
  readonly easing: string;
}
export interface TimingCase {
  readonly timing: TimingCaseTiming;
  readonly playbackRate: number;
  /** Local times in ms; a final null means "no current time". */
  readonly times: (number | null)[];
}
export function randomTimingCase(rng: Rng): TimingCase;
/** A timing dictionary with suspect field values (NaN, strings, bad keywords). */
export function randomSuspectTiming(rng: Rng): Record<string, unknown>;
export function encodeInfinities(value: unknown): unknown;
