/**
 * Reproduction for bench/easing.md: one timed loop over one cubic-bezier easing, which settles
 * at ≈ 10 ns or ≈ 15 ns a call from one process to the next. Session 3 read it as compile
 * timing (PRECALL=1 calls the easing from another loop first); session 4 found the same machine
 * code in both cases and the speed following the vCPU (`taskset -c 0` against `-c 1`, which of
 * the two is slow changing over time), so it now reproduces the machine's spells, not a
 * property of the code.
 *
 *   npx esbuild bench/repro/easing-compile-timing.ts --bundle --platform=node --format=esm \
 *     --outfile=/tmp/repro.mjs && taskset -c 0 node /tmp/repro.mjs && taskset -c 1 node /tmp/repro.mjs
 */
import { cubicBezier } from '../../src/easing/cubic-bezier';

const now = (): number => {
  const c = process.cpuUsage();
  return (c.user + c.system) / 1000;
};
const N = 1e6;
let seed = 11;
const random = (): number => {
  seed = (seed * 16807) % 2147483647;
  return seed / 2147483647;
};
const xs = Float64Array.from({ length: N }, () => random() || 0.5);
const f = cubicBezier(0.25, 0.1, 0.25, 1);
if (process.env.PRECALL) {
  let z = 0;
  for (let i = 0; i < 20_000; i++) z += f(xs[i] as number);
  if (z === 42) console.log(z);
}
const loop = new Function(
  'f',
  'xs',
  'let s = 0; for (let i = 0; i < xs.length; i++) s += f(xs[i]); return s;',
) as (f: (x: number) => number, xs: Float64Array) => number;
for (let k = 0; k < 40; k++) loop(f, xs.subarray(0, 5000));
const rounds: string[] = [];
for (let k = 0; k < 7; k++) {
  const t0 = now();
  loop(f, xs);
  rounds.push((((now() - t0) * 1e6) / N).toFixed(1));
}
console.log(process.env.PRECALL ? 'called before' : 'not called before', rounds.join(' '), 'ns');
