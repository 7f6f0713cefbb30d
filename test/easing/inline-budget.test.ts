/**
 * The default cubic-bezier closure must stay small enough for V8 to inline it into a caller's
 * loop: TurboFan inlines a function only when its bytecode is at most
 * `--max-inlined-bytecode-size` = 460 bytes (V8's default, Node 20 and Chrome alike). Past
 * that, every call is a real call that boxes its double result, about 1.5× the time of the
 * inlined closure in `bench/easing.bench.ts` (a), and nothing else would notice. This test
 * optimizes a loop over one easing and reads V8's inlining trace.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build } from 'esbuild';
import { describe, expect, it } from 'vitest';

// V8 natives syntax (%…) is appended after bundling: esbuild does not parse it. First a burst of
// inputs that all take the slow path (0 and 1, as a tween's first and last frames give), so that
// its call is the hottest call the closure has seen; then a loop over inputs inside (0, 1).
const DRIVER = `const { cubicBezier } = casteljau;
function endsLoop(f, xs) {
  let s = 0;
  for (let i = 0; i < xs.length; i++) s += f(xs[i]);
  return s;
}
function hotLoop(f, xs) {
  let s = 0;
  for (let i = 0; i < xs.length; i++) s += f(xs[i]);
  return s;
}
const f = cubicBezier(0.25, 0.1, 0.25, 1);
const ends = Float64Array.from({ length: 1000 }, (_, i) => i & 1);
const xs = Float64Array.from({ length: 1000 }, (_, i) => (i + 0.5) / 1000);
%PrepareFunctionForOptimization(endsLoop);
endsLoop(f, xs);
for (let i = 0; i < 100; i++) endsLoop(f, ends);
%OptimizeFunctionOnNextCall(endsLoop);
endsLoop(f, ends);
%PrepareFunctionForOptimization(hotLoop);
hotLoop(f, xs);
hotLoop(f, xs);
%OptimizeFunctionOnNextCall(hotLoop);
console.log(hotLoop(f, xs));
`;

describe('cubicBezier hot closure', () => {
  it('is inlined by V8 into a loop that calls it, with its helpers, after a burst of slow inputs', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'casteljau-inline-'));
    try {
      const bundle = await build({
        entryPoints: [join(process.cwd(), 'src/easing/cubic-bezier.ts')],
        bundle: true,
        format: 'iife',
        globalName: 'casteljau',
        write: false,
        logLevel: 'silent',
      });
      const out = join(dir, 'inline.js');
      writeFileSync(out, `${bundle.outputFiles[0]?.text}\n${DRIVER}`);
      const trace = execFileSync(
        process.execPath,
        ['--allow-natives-syntax', '--trace-turbo-inlining', out],
        { encoding: 'utf8', maxBuffer: 1 << 26 },
      );
      // Into hotLoop: the anonymous easing closure and the four helpers it calls.
      const into = trace
        .split('\n')
        .filter((line) => /^Inlining .* into .*<SharedFunctionInfo hotLoop>/.test(line))
        .map((line) => /\{0x[0-9a-f]+ <SharedFunctionInfo ?([^>]*)>\} into/.exec(line)?.[1]);
      expect(into).toContain('');
      for (const helper of ['guess', 'halleyStep', 'accepted', 'bernstein'])
        expect(into).toContain(helper);
      // The slow path stays a call: it is over the 460-byte limit, so it cannot take the
      // cumulative budget that the helpers above need.
      expect(into).not.toContain('rest');
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
