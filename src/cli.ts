/**
 * The `casteljau` command line. Commands live in one table (`commands`), so adding one is adding
 * an entry: a name, a one-line summary, its usage text and a `run(args, io)` that returns the
 * exit status. `main(argv, io)` dispatches; the bin (bin/casteljau.mjs) calls it with
 * `process.argv.slice(2)`. Bad input prints one line on stderr and exits with status 2.
 */
import { realpathSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { fitCommand, linearCommand, listCommand } from '../presets/cli';
import { parseEasing } from './easing/parse';
import { serializeEasing } from './easing/serialize';
import type { BeforeFlagEasingFunction } from './easing/types';

/** Where a command writes: one call per line, without the newline. */
export interface CliIO {
  out(line: string): void;
  err(line: string): void;
}

/** One CLI command. */
export interface CliCommand {
  readonly summary: string;
  readonly usage: string;
  run(args: readonly string[], io: CliIO): number;
}

/** A usage error: reported as one line on stderr, exit status 2. */
class UsageError extends Error {}

/** Splits `--name value` / `--name=value` options from positional arguments. */
function parseArgs(
  args: readonly string[],
  known: readonly string[],
): { positional: string[]; options: Map<string, string> } {
  const positional: string[] = [];
  const options = new Map<string, string>();
  for (let i = 0; i < args.length; i++) {
    const arg = args[i] as string;
    if (!arg.startsWith('--')) {
      positional.push(arg);
      continue;
    }
    const eq = arg.indexOf('=');
    const name = eq === -1 ? arg.slice(2) : arg.slice(2, eq);
    if (!known.includes(name)) throw new UsageError(`unknown option --${name}`);
    if (name === 'chromium') {
      options.set(name, 'true');
      continue;
    }
    const value = eq === -1 ? args[++i] : arg.slice(eq + 1);
    if (value === undefined) throw new UsageError(`--${name} needs a value`);
    options.set(name, value);
  }
  return { positional, options };
}

function intOption(
  options: Map<string, string>,
  name: string,
  fallback: number,
  min: number,
  max: number,
): number {
  const raw = options.get(name);
  if (raw === undefined) return fallback;
  const value = Number(raw);
  if (!Number.isInteger(value) || value < min || value > max) {
    throw new UsageError(
      `--${name} must be an integer in [${min}, ${max}], got ${JSON.stringify(raw)}`,
    );
  }
  return value;
}

/** The one easing argument, parsed (a SyntaxError becomes the one-line message). */
function easingArg(
  positional: readonly string[],
  options: Map<string, string>,
): BeforeFlagEasingFunction {
  if (positional.length === 0) throw new UsageError('missing <easing> (for example "ease-in-out")');
  if (positional.length > 1) {
    throw new UsageError(
      `expected one <easing>, got ${positional.length} arguments (quote the easing)`,
    );
  }
  const compat = options.has('chromium') ? 'chromium' : undefined;
  try {
    return parseEasing(positional[0] as string, { compat });
  } catch (error) {
    if (error instanceof SyntaxError) throw new UsageError(error.message);
    throw error;
  }
}

/** A number for display: at most 6 significant digits, no trailing zeros, -0 as 0. */
function short(v: number): string {
  if (v === 0) return '0';
  return String(Number(v.toPrecision(6)));
}

/** `sample`: an x/y table at n evenly spaced inputs from 0 to 1. */
const sample: CliCommand = {
  summary: 'print an x/y table of an easing',
  usage: 'casteljau sample <easing> [--n 11] [--chromium]',
  run(args, io) {
    const { positional, options } = parseArgs(args, ['n', 'chromium']);
    const n = intOption(options, 'n', 11, 2, 100000);
    const easing = easingArg(positional, options);
    const rows = Array.from({ length: n }, (_, i) => {
      const x = i / (n - 1);
      return [String(x), String(easing(x))] as const;
    });
    const width = rows.reduce((w, r) => Math.max(w, r[0].length), 1);
    io.out(`${'x'.padEnd(width)}  y`);
    for (const [x, y] of rows) io.out(`${x.padEnd(width)}  ${y}`);
    return 0;
  },
};

/** `plot`: the curve on a character grid with its axes and the 0 and 1 lines. */
const plot: CliCommand = {
  summary: 'draw an easing in the terminal (overshoot visible)',
  usage: 'casteljau plot <easing> [--width 64] [--height 20] [--chromium]',
  run(args, io) {
    const { positional, options } = parseArgs(args, ['width', 'height', 'chromium']);
    const width = intOption(options, 'width', 64, 8, 1000);
    const height = intOption(options, 'height', 20, 4, 500);
    const easing = easingArg(positional, options);
    // Several samples per column so that jumps and narrow peaks are drawn.
    const per = 8;
    const columns: { lo: number; hi: number }[] = [];
    for (let c = 0; c < width; c++) {
      let lo = Number.POSITIVE_INFINITY;
      let hi = Number.NEGATIVE_INFINITY;
      for (let k = 0; k <= per; k++) {
        const y = easing((c + k / per) / width);
        lo = Math.min(lo, y);
        hi = Math.max(hi, y);
      }
      columns.push({ lo, hi });
    }
    const finite = columns.flatMap((c) => [c.lo, c.hi]).filter(Number.isFinite);
    const ymin = Math.min(0, ...finite);
    const ymax = Math.max(1, ...finite);
    // Halves keep ymax − ymin finite for outputs near ±Number.MAX_VALUE.
    const row = (y: number) =>
      Math.round(((ymax / 2 - y / 2) / (ymax / 2 - ymin / 2)) * (height - 1));
    const grid = Array.from({ length: height }, () => Array.from({ length: width }, () => ' '));
    for (const level of [0, 1]) {
      const r = row(level);
      for (let c = 0; c < width; c++) (grid[r] as string[])[c] = '-';
    }
    // Every cell the curve passes through within its column (a jump draws a vertical run).
    columns.forEach((col, c) => {
      if (!Number.isFinite(col.lo) || !Number.isFinite(col.hi)) return;
      for (let r = row(col.hi); r <= row(col.lo); r++) (grid[r] as string[])[c] = '*';
    });
    const labels = new Map<number, string>([
      [row(ymax), short(ymax)],
      [row(ymin), short(ymin)],
      [row(1), '1'],
      [row(0), '0'],
    ]);
    const pad = Math.max(...[...labels.values()].map((l) => l.length));
    io.out(serializeEasing(easing));
    for (const [r, cells] of grid.entries()) {
      io.out(`${(labels.get(r) ?? '').padStart(pad)} |${cells.join('')}`);
    }
    io.out(`${' '.repeat(pad)} +${'-'.repeat(width)}`);
    io.out(
      `${' '.repeat(pad)}  0${'x'.padStart(Math.floor(width / 2))}${'1'.padStart(width - 1 - Math.floor(width / 2))}`,
    );
    return 0;
  },
};

/** `css`: the canonical CSS text (what Chromium's getTiming().easing returns). */
const css: CliCommand = {
  summary: 'print the canonical CSS of an easing',
  usage: 'casteljau css <easing>',
  run(args, io) {
    const { positional, options } = parseArgs(args, []);
    io.out(serializeEasing(easingArg(positional, options)));
    return 0;
  },
};

/** A presets command: its handler returns the text or throws an Error whose message is the one line to show. */
function presetCommand(
  summary: string,
  usage: string,
  handler: (args: readonly string[]) => string,
): CliCommand {
  return {
    summary,
    usage,
    run(args, io) {
      let text: string;
      try {
        text = handler(args);
      } catch (error) {
        io.err(error instanceof Error ? error.message : String(error));
        return 2;
      }
      for (const line of text.split('\n')) io.out(line);
      return 0;
    },
  };
}

const linearExport = presetCommand(
  'print the shortest CSS linear() within --accuracy of a preset or easing',
  'casteljau linear <preset or easing> [--accuracy 0.001]',
  linearCommand,
);
const fit = presetCommand(
  'print the best cubic-bezier() for a preset or easing, with its max error',
  'casteljau fit <preset or easing> [--accuracy 0.01]',
  fitCommand,
);
const list = presetCommand('list the presets with their formulas', 'casteljau list', () =>
  listCommand(),
);

/** The command table: add commands here. */
export const commands: Record<string, CliCommand> = {
  sample,
  plot,
  css,
  linear: linearExport,
  fit,
  list,
};

function help(io: CliIO): void {
  io.out('casteljau: exact CSS easing in the terminal');
  io.out('');
  io.out('usage:');
  const names = Object.keys(commands);
  const width = Math.max(...names.map((n) => n.length));
  for (const name of names)
    io.out(`  ${name.padEnd(width)}  ${(commands[name] as CliCommand).summary}`);
  io.out('');
  for (const name of names) io.out(`  ${(commands[name] as CliCommand).usage}`);
  io.out('');
  io.out(
    '<easing> is any CSS easing: ease-in-out, "cubic-bezier(.68,-.6,.32,1.6)", "steps(4, jump-both)",',
  );
  io.out('"linear(0, 0.25 75%, 1)". --chromium evaluates with Chromium\'s own arithmetic.');
}

/**
 * Runs the CLI on `argv` (the arguments after the program name) and returns the exit status:
 * 0 on success, 2 on bad input (one line on `io.err`).
 */
export function main(argv: readonly string[], io: CliIO = consoleIO): number {
  const [name, ...rest] = argv;
  if (name === undefined) {
    io.err('casteljau: missing command (see casteljau --help)');
    return 2;
  }
  if (name === '--help' || name === '-h' || name === 'help') {
    help(io);
    return 0;
  }
  const command = Object.hasOwn(commands, name) ? commands[name] : undefined;
  if (command === undefined) {
    io.err(`casteljau: unknown command ${JSON.stringify(name)} (see casteljau --help)`);
    return 2;
  }
  if (rest.includes('--help') || rest.includes('-h')) {
    io.out(`usage: ${command.usage}`);
    return 0;
  }
  try {
    return command.run(rest, io);
  } catch (error) {
    if (error instanceof UsageError) {
      io.err(`casteljau ${name}: ${error.message}`);
      return 2;
    }
    throw error;
  }
}

const consoleIO: CliIO = {
  out: (line) => process.stdout.write(`${line}\n`),
  err: (line) => process.stderr.write(`${line}\n`),
};

/**
 * Runs the CLI on the process's own streams: `main` plus the shell's pipe convention, so
 * `casteljau sample ease --n 1000 | head` stops quietly when the reader closes the pipe (EPIPE)
 * instead of printing a stack trace.
 */
export function run(argv: readonly string[]): number {
  process.stdout.on('error', (error: NodeJS.ErrnoException) => {
    if (error.code !== 'EPIPE') throw error;
    process.exit(process.exitCode ?? 0);
  });
  return main(argv);
}

/** True when this module is the program being run (`tsx src/cli.ts`, `node dist/cli.js`). */
function invokedDirectly(): boolean {
  const script = process.argv[1];
  const url: string | undefined = import.meta.url;
  if (script === undefined || url === undefined) return false;
  try {
    return pathToFileURL(realpathSync(script)).href === url;
  } catch {
    return false;
  }
}

if (invokedDirectly()) process.exitCode = run(process.argv.slice(2));
