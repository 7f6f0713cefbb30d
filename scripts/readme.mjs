#!/usr/bin/env node
// `npm run readme`: writes README.md from docs/README.head.md followed by the reference of
// every part (docs/<part>.md), each heading moved one level down and relative links rebased
// onto docs/; and bench/README.md from the latest table of each benchmark (bench/<name>.md).
// `node scripts/readme.mjs --check` exits 1 when either is out of date (a unit test runs it),
// so neither can drift from what it is made of.
import { readFileSync, writeFileSync } from 'node:fs';

const root = new URL('../', import.meta.url);
const parts = [
  'easing-cubic-bezier',
  'easing',
  'bezier',
  'timing',
  'tween',
  'dom',
  'presets',
  'playground',
  'fixtures',
];

const benches = ['easing', 'bezier', 'timing', 'tween', 'presets', 'dom'];

const read = (path) => readFileSync(new URL(path, root), 'utf8');

/** Moves every heading outside code fences one level down and rebases relative links onto `base`. */
function nest(markdown, base = 'docs/') {
  let fenced = false;
  return markdown
    .split('\n')
    .map((line) => {
      if (/^\s*```/.test(line)) fenced = !fenced;
      if (fenced) return line;
      const rebased = line.replace(
        /(!?\[[^\]]*\]\()(?!https?:|#|\/|mailto:)([^)\s]+)/g,
        (_, open, target) =>
          `${open}${target.startsWith('../') ? target.slice(3) : `${base}${target}`}`,
      );
      const html = rebased.replace(
        /(<img [^>]*src=")(?!https?:|\/)([^"]+)/g,
        (_, open, target) => `${open}${base}${target}`,
      );
      return /^#{1,5} /.test(html) ? `#${html}` : html;
    })
    .join('\n');
}

const readme = `${[
  read('docs/README.head.md').trimEnd(),
  ...parts.map((part) => nest(read(`docs/${part}.md`)).trimEnd()),
].join('\n\n')}\n`;

const benchReadme = `${[
  `# Benchmarks

\`npm run bench\` runs every \`bench/*.bench.ts\` in its own Node process (\`npm run bench -- easing\`
runs one), bundled by esbuild and run as plain JavaScript, as a user's bundler would ship it (not
through tsx, whose keepNames wraps every named closure in a \`__name\` call that costs 0.25–0.5 µs
each time one is created, \`bench/repro/keep-names-cost.mjs\`). Each puts casteljau beside its peers in one process, on the same pre-generated inputs,
checks every contender's values before timing it, and prints ns per call and ratios. The tables
below are the latest runs, each with the command that produced it; they were taken on a shared
2-core machine, so compare ratios within one table, not absolute times across tables.`,
  ...benches.map((name) => nest(read(`bench/${name}.md`), '').trimEnd()),
].join('\n\n')}\n`;

const outputs = [
  ['README.md', readme],
  ['bench/README.md', benchReadme],
];
if (process.argv.includes('--check')) {
  const stale = outputs.filter(([path, text]) => {
    try {
      return read(path) !== text;
    } catch {
      return true;
    }
  });
  for (const [path] of stale) console.error(`${path} is out of date: run \`npm run readme\``);
  process.exit(stale.length === 0 ? 0 : 1);
}
for (const [path, text] of outputs) writeFileSync(new URL(path, root), text);
