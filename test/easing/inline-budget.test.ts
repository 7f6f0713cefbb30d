/**
 * The default cubic-bezier closure must stay small enough for V8 to inline it into a caller's
 * loop: TurboFan inlines a function only when its bytecode is at most
 * `--max-inlined-bytecode-size` = 460 bytes (V8's default since 2017, Node 20 and Chrome
 * alike). Past that, every call pays a real call and boxes its double result, about 1.5× the
 * time of the inlined closure in `bench/easing.bench.ts` (a); nothing else would notice.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build } from 'esbuild';
import { describe, expect, it } from 'vitest';

const V8_MAX_INLINED_BYTECODE_SIZE = 460;

describe('cubicBezier hot closure', () => {
  it('fits V8’s inlining budget', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'casteljau-inline-'));
    try {
      const entry = join(dir, 'entry.ts');
      writeFileSync(
        entry,
        `import { cubicBezier } from ${JSON.stringify(join(process.cwd(), 'src/easing/cubic-bezier'))};
const f = cubicBezier(0.25, 0.1, 0.25, 1);
let s = 0;
for (let i = 1; i < 1000; i++) s += f(i / 1000);
console.log(s);`,
      );
      const out = join(dir, 'entry.mjs');
      await build({
        entryPoints: [entry],
        bundle: true,
        format: 'esm',
        outfile: out,
        logLevel: 'silent',
      });
      const text = execFileSync(
        process.execPath,
        ['--print-bytecode', '--print-bytecode-filter=cubicBezierEasing', out],
        { encoding: 'utf8', maxBuffer: 1 << 24 },
      );
      const lengths = [...text.matchAll(/Bytecode length: (\d+)/g)].map((m) => Number(m[1]));
      // One compiled function, the closure itself (its name comes from the source).
      expect(lengths).toHaveLength(1);
      expect(lengths[0]).toBeGreaterThan(100);
      expect(lengths[0]).toBeLessThanOrEqual(V8_MAX_INLINED_BYTECODE_SIZE);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
