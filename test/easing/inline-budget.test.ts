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

// V8 natives syntax (%…) is appended after bundling: esbuild does not parse it.
const DRIVER = `const { cubicBezier } = casteljau;
function hotLoop(f, xs) {
  let s = 0;
  for (let i = 0; i < xs.length; i++) s += f(xs[i]);
  return s;
}
const f = cubicBezier(0.25, 0.1, 0.25, 1);
const xs = Float64Array.from({ length: 1000 }, (_, i) => (i + 0.5) / 1000);
%PrepareFunctionForOptimization(hotLoop);
hotLoop(f, xs);
hotLoop(f, xs);
%OptimizeFunctionOnNextCall(hotLoop);
console.log(hotLoop(f, xs));
`;

describe('cubicBezier hot closure', () => {
  it('is inlined by V8 into a loop that calls it', async () => {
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
      expect(trace).not.toMatch(/Cannot consider .* for inlining \(reason: 5\)/);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
