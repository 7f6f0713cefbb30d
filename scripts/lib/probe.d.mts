import type { Browser, Page } from 'playwright-core';

/** Inputs Chromium really used (read through an identity easing) and its outputs. */
export interface ProbeResult {
  readonly inputs: number[];
  readonly outputs: number[];
}
/** One getComputedTiming() reading. */
export interface TimingReading {
  readonly time: number | null;
  readonly activeDuration: number;
  readonly endTime: number;
  readonly localTime: number | null;
  readonly progress: number | null;
  readonly currentIteration: number | null;
}
export type ProbeCall =
  | readonly [
      'progress' | 'before' | 'beforeAfterPhase' | 'afterPhaseNegativeRate',
      string,
      readonly number[],
    ]
  | readonly ['custom', string, readonly number[], number]
  | readonly ['parse', string]
  | readonly ['validate', Record<string, unknown>]
  | readonly ['exactness', readonly number[], number]
  | readonly ['timing', Record<string, unknown>, number, readonly (number | null)[]];

export function installProbe(durationMs: number): void;
export function openProbePage(browser: Browser, durationMs: number): Promise<Page>;
/** Runs the calls in the page in one round trip; results in order (ProbeResult | null, string | null, { samples } | { error }). */
export function probeBatch(page: Page, calls: readonly ProbeCall[]): Promise<unknown[]>;
