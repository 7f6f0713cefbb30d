/**
 * Command handlers for `casteljau linear`, `casteljau fit` and `casteljau list`. Each returns the
 * text to print (ready-to-paste CSS) and throws an Error whose message is the one to show on a
 * bad argument; `src/cli.ts` wires them in.
 */
import type { EasingFunction } from '../src/easing/index';
import { parseEasing } from '../src/easing/index';
import { findPreset, presetCatalog } from './catalog';
import { fitCubicBezier } from './fit-cubic-bezier';
import { toLinear } from './to-linear';

/** `<preset or easing> [--accuracy a]` → the easing, its label and the accuracy given (or undefined). */
function parseArgs(
  command: string,
  args: readonly string[],
): [EasingFunction, string, number | undefined] {
  let accuracy: number | undefined;
  const rest: string[] = [];
  for (let i = 0; i < args.length; i++) {
    const arg = args[i] ?? '';
    const inline = arg.startsWith('--accuracy=') ? arg.slice('--accuracy='.length) : undefined;
    if (arg === '--accuracy' || inline !== undefined) {
      const text = inline ?? args[++i];
      const value = Number(text);
      if (text === undefined || text.trim() === '' || !(value > 0 && Number.isFinite(value))) {
        throw new RangeError(
          `casteljau ${command}: --accuracy must be a number > 0, got ${JSON.stringify(text ?? '')}`,
        );
      }
      accuracy = value;
    } else rest.push(arg);
  }
  const label = rest.join(' ').trim();
  if (label === '') {
    throw new TypeError(
      `casteljau ${command}: expected a preset name or a CSS easing, e.g. \`casteljau ${command} bounceOut\``,
    );
  }
  const preset = findPreset(label);
  if (preset) return [preset.easing, label, accuracy];
  try {
    return [parseEasing(label), label, accuracy];
  } catch (error) {
    const reason = error instanceof Error ? error.message : String(error);
    throw new SyntaxError(
      `casteljau ${command}: ${JSON.stringify(label)} is neither a preset (see \`casteljau list\`) nor a CSS easing (${reason})`,
    );
  }
}

/** `casteljau linear <preset or easing> [--accuracy 0.001]`: the CSS `linear()` text. */
export function linearCommand(args: readonly string[]): string {
  const [easing, label, accuracy = 0.001] = parseArgs('linear', args);
  const text = toLinear(easing, { accuracy });
  if (text === undefined) {
    throw new RangeError(
      `casteljau linear: ${label} cannot be certified within ${accuracy} (is it continuous?)`,
    );
  }
  return text;
}

/** `casteljau fit <preset or easing> [--accuracy 0.01]`: the best `cubic-bezier()` and its error. */
export function fitCommand(args: readonly string[]): string {
  const [easing, label, accuracy = 0.01] = parseArgs('fit', args);
  const best = fitCubicBezier(easing, { accuracy: Number.MAX_VALUE });
  if (best === undefined)
    throw new RangeError(`casteljau fit: ${label} has no finite cubic-bezier() fit`);
  if (!(best.maxError <= accuracy)) {
    throw new RangeError(
      `casteljau fit: no cubic-bezier() within ${accuracy} of ${label} (the best, ${best.text}, is off by ${best.maxError.toPrecision(3)}); try \`casteljau linear ${label}\``,
    );
  }
  return `${best.text} /* max error ${best.maxError.toPrecision(3)} */`;
}

/** `casteljau list`: every preset, its kind and its formula, one per line. */
export function listCommand(): string {
  const width = Math.max(...presetCatalog.map((entry) => entry.name.length));
  return presetCatalog
    .map((entry) => {
      const note =
        entry.standsFor !== undefined
          ? `  ≈ ${entry.standsFor}, max error ${entry.maxError}`
          : entry.duration !== undefined
            ? `  (${Math.round(entry.duration)} ms)`
            : '';
      return `${entry.name.padEnd(width)}  ${entry.kind.padEnd(12)}  ${entry.formula}${note}`;
    })
    .join('\n');
}
