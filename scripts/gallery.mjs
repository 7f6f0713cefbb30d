#!/usr/bin/env node
// Generates docs/gallery/<preset>.svg (a small plot of every preset in presets/catalog.ts) and
// the gallery table in docs/presets.md (between the gallery markers): plot, name, formula and
// CSS export (the best cubic-bezier() within 0.01 when there is one, and the linear() within
// 0.001 with its point count against uniform sampling at the same accuracy).
// Run: node --import tsx scripts/gallery.mjs        (deterministic; the output is committed)
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { presetCatalog } from '../presets/catalog.ts';
import { fitCubicBezier } from '../presets/fit-cubic-bezier.ts';
import { toLinear } from '../presets/to-linear.ts';

const root = new URL('../', import.meta.url).pathname;
const SIZE = 96;
const PAD = 4;
/** Output range shown: every preset stays within it (elastic reaches ±0.37 beyond [0, 1]). */
const Y_MIN = -0.45;
const Y_MAX = 1.45;

const px = (x) => PAD + x * (SIZE - 2 * PAD);
const py = (y) => PAD + ((Y_MAX - y) / (Y_MAX - Y_MIN)) * (SIZE - 2 * PAD);
const path = (f) => {
  const n = 160;
  const parts = [];
  for (let i = 0; i <= n; i++) {
    const x = i / n;
    parts.push(`${i === 0 ? 'M' : 'L'}${px(x).toFixed(1)} ${py(f(x)).toFixed(1)}`);
  }
  return parts.join('');
};

function svg(entry, formula) {
  const unit = `M${px(0)} ${py(0).toFixed(1)}H${px(1)}M${px(0)} ${py(1).toFixed(1)}H${px(1)}`;
  const ghost = formula
    ? `<path d="${path(formula)}" fill="none" stroke="#999" stroke-width="1" stroke-dasharray="2 2"/>`
    : '';
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${SIZE}" height="${SIZE}" viewBox="0 0 ${SIZE} ${SIZE}" role="img" aria-label="${entry.name}">
<rect x="0.5" y="0.5" width="${SIZE - 1}" height="${SIZE - 1}" fill="#fff" stroke="#ddd"/>
<path d="${unit}" stroke="#ccc" stroke-width="1"/>
${ghost}<path d="${path(entry.easing)}" fill="none" stroke="#c03" stroke-width="1.6" stroke-linejoin="round"/>
</svg>
`;
}

/** max |a − b| at 20 001 points. */
const deviation = (a, b) => {
  let worst = 0;
  for (let i = 0; i <= 20000; i++) worst = Math.max(worst, Math.abs(a(i / 20000) - b(i / 20000)));
  return worst;
};

/** The fewest evenly spaced points (on the curve) within accuracy, for comparison. */
function uniformCount(f, accuracy) {
  const fits = (n) => {
    const ys = Array.from({ length: n + 1 }, (_, i) => f(i / n));
    const poly = (x) => {
      const i = Math.min(n - 1, Math.floor(x * n));
      const u = x * n - i;
      return ys[i] * (1 - u) + ys[i + 1] * u;
    };
    return deviation(poly, f) <= accuracy;
  };
  let hi = 1;
  while (!fits(hi)) hi *= 2;
  let lo = hi / 2;
  while (hi - lo > 1) {
    const mid = Math.floor((lo + hi) / 2);
    if (fits(mid)) hi = mid;
    else lo = mid;
  }
  return hi + 1;
}

mkdirSync(`${root}docs/gallery`, { recursive: true });
const byName = new Map(presetCatalog.map((e) => [e.name, e]));
const rows = ['| plot | preset | formula | CSS export |', '| --- | --- | --- | --- |'];
let linearTotal = 0;
let uniformTotal = 0;
const ratios = [];
for (const entry of presetCatalog) {
  const formula = entry.standsFor ? byName.get(entry.standsFor)?.easing : undefined;
  writeFileSync(`${root}docs/gallery/${entry.name}.svg`, svg(entry, formula));
  const linear = toLinear(entry.easing, { accuracy: 0.001 });
  const points = linear ? linear.split(',').length : 0;
  const uniform = uniformCount(entry.easing, 0.001);
  linearTotal += points;
  uniformTotal += uniform;
  ratios.push([points / uniform, entry.name]);
  const fit =
    entry.kind === 'cubic-bezier' ? undefined : fitCubicBezier(entry.easing, { accuracy: 0.01 });
  const css = [];
  if (entry.kind === 'cubic-bezier') {
    css.push(
      `\`${entry.formula}\`, max error ${entry.maxError} against \`${entry.standsFor}\` (dashed)`,
    );
  } else if (fit) {
    css.push(`\`${fit.text}\` (max error ${fit.maxError.toPrecision(2)})`);
  } else css.push('no cubic-bezier() within 0.01');
  css.push(
    `<details><summary>linear(), ${points} points (uniform: ${uniform})</summary><code>${linear}</code></details>`,
  );
  const formulaText =
    entry.kind === 'cubic-bezier' ? `stands in for \`${entry.standsFor}\`` : entry.formula;
  rows.push(
    `| <img src="gallery/${entry.name}.svg" width="${SIZE}" height="${SIZE}" alt="${entry.name}"> | \`${entry.name}\` | ${formulaText.replaceAll('|', '\\|')} | ${css.join('<br>')} |`,
  );
}
ratios.sort((a, b) => a[0] - b[0]);
const median = ratios[Math.floor(ratios.length / 2)];
rows.push(
  '',
  `Over the ${presetCatalog.length} presets, \`toLinear\` at accuracy 0.001 needs ${linearTotal} points in all; uniform sampling at the same accuracy needs ${uniformTotal} (the circ family's vertical tangents alone need thousands). Per preset, the ratio \`toLinear\`/uniform has median ${median[0].toFixed(2)} and ranges from ${ratios[0][0].toFixed(3)} (\`${ratios[0][1]}\`) to ${ratios[ratios.length - 1][0].toFixed(2)} (\`${ratios[ratios.length - 1][1]}\`).`,
);

const doc = `${root}docs/presets.md`;
const text = readFileSync(doc, 'utf8');
const start = '<!-- gallery:start (generated by scripts/gallery.mjs) -->';
const end = '<!-- gallery:end -->';
const a = text.indexOf(start);
const b = text.indexOf(end);
if (a < 0 || b < a) throw new Error(`gallery: markers missing in ${doc}`);
writeFileSync(doc, `${text.slice(0, a + start.length)}\n${rows.join('\n')}\n${text.slice(b)}`);
console.log(`gallery: ${presetCatalog.length} plots in docs/gallery/, table in docs/presets.md`);
