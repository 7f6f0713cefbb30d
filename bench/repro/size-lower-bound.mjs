// Reproduction for docs/easing-cubic-bezier.md ("Size"): the smallest `cubicBezier` that keeps
// what the issue requires besides the exact solver (Chromium mode, bit for bit, and argument
// errors naming the function, the parameter and the value), with bezier-easing 3.2.0's whole
// solver standing in for the exact one (it is smaller than any solver that meets the exactness
// and speed contract: its errors reach 3.9e-10 on degenerate curves). Bundled and gzipped the way
// `npm run size` measures.
//   node bench/repro/size-lower-bound.mjs
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';

const root = new URL('../../', import.meta.url).pathname;
const candidate = `
import BezierEasing from 'bezier-easing';
import { chromiumCubicBezier } from './src/easing/cubic-bezier-chromium';
import { assertFinite, assertInRange, rangeError, typeError } from './src/internal/assert';
export function cubicBezier(x1, y1, x2, y2, options) {
  assertInRange('cubicBezier', 'x1', x1, 0, 1);
  assertFinite('cubicBezier', 'y1', y1);
  assertInRange('cubicBezier', 'x2', x2, 0, 1);
  assertFinite('cubicBezier', 'y2', y2);
  if (options !== undefined && (typeof options !== 'object' || options === null)) {
    typeError('cubicBezier', 'options', 'an object or undefined', options);
  }
  const compat = options?.compat;
  if (compat !== undefined && compat !== 'chromium') {
    rangeError('cubicBezier', 'options.compat', '"chromium" or undefined', compat);
  }
  return compat ? chromiumCubicBezier(x1, y1, x2, y2).solve : BezierEasing(x1, y1, x2, y2);
}`;
const measure = async (label, contents) => {
  const result = await build({
    stdin: { contents, resolveDir: root, loader: 'ts' },
    bundle: true,
    minify: true,
    format: 'esm',
    platform: 'neutral',
    write: false,
    logLevel: 'silent',
  });
  const code = result.outputFiles[0].text;
  console.log(`${label}: ${code.length} B min, ${gzipSync(code).length} B min+gzip`);
};
await measure('bezier-easing 3.2.0 alone', "export { default } from 'bezier-easing';");
await measure(
  "Chromium's solver alone",
  "export { chromiumCubicBezier } from './src/easing/cubic-bezier-chromium';",
);
await measure('Chromium mode + named errors + bezier-easing', candidate);
await measure('casteljau cubicBezier', "export { cubicBezier } from './src/easing/index';");
