#!/usr/bin/env node
// `node scripts/size-presets.mjs`: min+gzip cost of the presets, bundled straight from the
// TypeScript sources with esbuild (minified, tree-shaken, as a user's bundler would), so it needs
// no build. Fails when a budget is exceeded; the rows without a budget are reported only.
// The easing engine a preset pulls in (cubicBezier for the stand-ins and fitCubicBezier) counts.
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';

const root = new URL('../', import.meta.url).pathname;
const from = `${root}presets/index.ts`;

/** [label, import statement, budget in bytes (min+gzip), or null to report only]. */
const budgets = [
  ['cubicOut alone', `export { cubicOut } from '${from}';`, 300],
  ['quadIn alone', `export { quadIn } from '${from}';`, 300],
  ['backOut alone', `export { backOut } from '${from}';`, 300],
  ['elasticOut alone', `export { elasticOut } from '${from}';`, 300],
  ['bounceOut alone', `export { bounceOut } from '${from}';`, 300],
  ['power (factory)', `export { power } from '${from}';`, 600],
  ['elastic (factory)', `export { elastic } from '${from}';`, 800],
  [
    'every formula preset',
    `export * from '${root}presets/penner.ts'; export * from '${root}presets/back.ts'; export * from '${root}presets/elastic.ts'; export * from '${root}presets/bounce.ts';`,
    2000,
  ],
  ['spring', `export { spring } from '${from}';`, 1500],
  // toLinear's own code is ~1.5 kB; easingDerivative (which it uses) now pulls in cubicBezier.
  ['toLinear (+ easingDerivative)', `export { toLinear } from '${from}';`, null],
  ['fitCubicBezier (+ cubicBezier)', `export { fitCubicBezier } from '${from}';`, null],
  ['easeInSine (+ cubicBezier)', `export { easeInSine } from '${from}';`, null],
  ['presetCatalog (everything)', `export { presetCatalog } from '${from}';`, null],
  ['casteljau/presets (all)', `export * from '${from}';`, null],
];

let over = 0;
console.log('entry                              min+gzip   budget');
for (const [label, contents, budget] of budgets) {
  const result = await build({
    stdin: { contents, resolveDir: root, loader: 'ts' },
    bundle: true,
    minify: true,
    format: 'esm',
    write: false,
    treeShaking: true,
    platform: 'neutral',
    logLevel: 'silent',
  });
  const bytes = gzipSync(result.outputFiles[0].contents, { level: 9 }).length;
  const verdict = budget === null ? '' : bytes <= budget ? 'ok' : 'OVER';
  if (verdict === 'OVER') over++;
  console.log(
    `${label.padEnd(34)} ${String(bytes).padStart(6)} B  ${budget === null ? '     -' : `${String(budget).padStart(6)} B`}  ${verdict}`,
  );
}
process.exit(over === 0 ? 0 : 1);
