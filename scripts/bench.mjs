#!/usr/bin/env node
// `npm run bench [-- name…]`: runs every bench/*.bench.ts (or those whose name contains one of
// the arguments) one after another, each in its own Node process so that one benchmark's JIT
// state and heap do not colour the next. Each script prints its own table of ratios.
//
// Each script is first bundled by esbuild (the peers stay external) next to its source, so that
// its relative paths hold, and run as plain JavaScript. Not through tsx: tsx compiles with
// esbuild's keepNames, which wraps every named function expression in a `__name(fn, "name")`
// call, i.e. an Object.defineProperty each time such a closure is created (0.25–0.5 µs here;
// `node bench/repro/keep-names-cost.mjs`). No
// bundler does that to a user's build, and it made construction look 5–10× slower than it is
// (cubicBezier's chromium mode: ≈ 900 ns through tsx, ≈ 130 ns as built).
//
// BENCH_CPU=n pins each process to CPU n with taskset (where there is one): on this 2-vCPU VM
// one vCPU at times runs the same loops 1.4–1.9× slower than the other, and which one changes
// over time. It is not the default: pinned, V8's compiler and GC threads share the timed CPU.
// The benches interleave their contenders' rounds instead, so a slow spell falls on all alike.
import { spawnSync } from 'node:child_process';
import { readdirSync, rmSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';

const dir = fileURLToPath(new URL('../bench/', import.meta.url));
const filters = process.argv.slice(2);
const files = readdirSync(dir)
  .filter((f) => f.endsWith('.bench.ts'))
  .filter((f) => filters.length === 0 || filters.some((q) => f.includes(q)))
  .sort();
const cpu = process.env.BENCH_CPU;
const pinned =
  cpu !== undefined &&
  process.platform === 'linux' &&
  spawnSync('taskset', ['-c', cpu, 'true']).status === 0;
console.log(pinned ? `(pinned to CPU ${cpu})` : '(not pinned to a CPU)');
let failed = 0;
for (const file of files) {
  console.log(`\n=== bench/${file} ===`);
  const outfile = `${dir}${file.replace(/\.ts$/, '.bundle.mjs')}`;
  await build({
    entryPoints: [`${dir}${file}`],
    outfile,
    bundle: true,
    packages: 'external',
    platform: 'node',
    format: 'esm',
    target: 'node20',
    sourcemap: 'inline',
    logLevel: 'warning',
  });
  try {
    const command = [process.execPath, '--expose-gc', outfile];
    const run = pinned
      ? spawnSync('taskset', ['-c', cpu, ...command], {
          stdio: 'inherit',
          env: { ...process.env, BENCH_PINNED: cpu },
        })
      : spawnSync(command[0], command.slice(1), { stdio: 'inherit' });
    if (run.status !== 0) failed++;
  } finally {
    rmSync(outfile, { force: true });
  }
}
process.exit(failed === 0 ? 0 : 1);
