#!/usr/bin/env node
// `npm run size`: bundles each budgeted import from the built `dist/` with esbuild (minified,
// tree-shaken, as a user's bundler would), gzips it, and prints it beside two figures:
// - target: the size the issues ask for;
// - ceiling: what CI enforces (exit 1 above it). Where the target is met, the ceiling is the
//   target. Where it is not met yet (the row says MISSED), the ceiling is the size measured when
//   the row was last reviewed plus 5 %, so the gap cannot grow unnoticed while it is worked on.
// Run `npm run build` first. Sizes are min+gzip bytes.
import { existsSync, readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';

const root = new URL('../', import.meta.url).pathname;
const { exports } = JSON.parse(readFileSync(`${root}package.json`, 'utf8'));

// Resolves `casteljau/<sub>` through the package's own exports map, as a user's bundler does.
const selfReference = {
  name: 'casteljau-exports',
  setup(b) {
    b.onResolve({ filter: /^casteljau(\/|$)/ }, (args) => {
      const entry = exports[`.${args.path.slice('casteljau'.length)}`];
      if (!entry) return { errors: [{ text: `no export for ${args.path}` }] };
      return { path: `${root}${entry.import.default.slice(2)}` };
    });
  },
};

/** [label, import statement, target bytes (null: report only), ceiling bytes when the target is missed]. */
const budgets = [
  [
    'cubicBezier alone',
    "import { cubicBezier } from 'casteljau/easing'; export { cubicBezier };",
    1000,
    // 2914 B until 13 Dec; +189 B for the flat-end solve that takes ease-in and ease-out from
    // 120–160 ns to about 45 ns a call in the tenth of [0, 1] next to their flat end.
    3260,
  ],
  ['casteljau/easing (all)', "export * from 'casteljau/easing';", 3500, 10010],
  [
    'one preset (cubicOut)',
    "import { cubicOut } from 'casteljau/presets'; export { cubicOut };",
    300,
  ],
  ['casteljau/presets (all)', "export * from 'casteljau/presets';", 3000, 10100],
  [
    'one preset (elasticOut)',
    "import { elasticOut } from 'casteljau/presets'; export { elasticOut };",
    300,
  ],
  [
    'one preset (elasticOutIn)',
    "import { elasticOutIn } from 'casteljau/presets'; export { elasticOutIn };",
    300,
  ],
  // A cubic-bezier stand-in is a preset too, and it brings the cubic-bezier engine with it (the
  // engine's own budget is the first row), so it misses the per-preset target by that much.
  [
    'one stand-in (easeInSine)',
    "import { easeInSine } from 'casteljau/presets'; export { easeInSine };",
    300,
    3280,
  ],
  ['spring', "import { spring } from 'casteljau/presets'; export { spring };", null],
  ['toLinear', "import { toLinear } from 'casteljau/presets'; export { toLinear };", null],
  ['casteljau/bezier (all)', "export * from 'casteljau/bezier';", null],
  ['casteljau/timing (all)', "export * from 'casteljau/timing';", null],
  ['casteljau/tween (all)', "export * from 'casteljau/tween';", null],
  ['casteljau/dom (all)', "export * from 'casteljau/dom';", null],
];

if (!existsSync(`${root}dist/index.js`)) {
  console.error('size: dist/ is missing; run `npm run build` first');
  process.exit(2);
}

let over = 0;
const cell = (n) => (n === null || n === undefined ? '      -' : `${String(n).padStart(6)} B`);
console.log('entry                        min+gzip     target    ceiling');
for (const [label, contents, target, missedCeiling] of budgets) {
  const result = await build({
    stdin: { contents, resolveDir: root, loader: 'js' },
    bundle: true,
    minify: true,
    format: 'esm',
    write: false,
    treeShaking: true,
    platform: 'neutral',
    logLevel: 'silent',
    plugins: [selfReference],
  });
  if (result.warnings.length > 0) {
    console.error(`size: ${label}: ${result.warnings.map((w) => w.text).join('; ')}`);
    over++;
    continue;
  }
  const bytes = gzipSync(result.outputFiles[0].contents, { level: 9 }).length;
  const ceiling = target === null ? null : bytes <= target ? target : missedCeiling;
  const verdict =
    target === null
      ? ''
      : bytes <= target
        ? 'ok'
        : ceiling !== undefined && bytes <= ceiling
          ? 'MISSED (target not met; under the ceiling)'
          : 'OVER CEILING';
  if (verdict === 'OVER CEILING') over++;
  console.log(`${label.padEnd(28)} ${cell(bytes)}  ${cell(target)}  ${cell(ceiling)}  ${verdict}`);
}
process.exit(over === 0 ? 0 : 1);
