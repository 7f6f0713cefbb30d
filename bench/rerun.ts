/**
 * A bench that needs V8 flags (`--expose-gc`, a fixed semi-space for allocation figures) calls
 * this first: unless this process already has them, it re-runs the same script in a child Node
 * that has them and exits with the child's status. CPU pinning (`BENCH_CPU=n`) is
 * `scripts/bench.mjs`'s: the child inherits the parent's affinity.
 */
import { spawnSync } from 'node:child_process';

export function rerunWithFlags(flags: readonly string[]): void {
  if (flags.every((flag) => process.execArgv.includes(flag))) return;
  const inherited = process.execArgv.filter((a) => !flags.includes(a));
  const run = spawnSync(process.execPath, [...inherited, ...flags, ...process.argv.slice(1)], {
    stdio: 'inherit',
  });
  process.exit(run.status ?? 1);
}
