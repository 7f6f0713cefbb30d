/**
 * The built package as a user installs it: `npm pack` of the repository (the `files` field
 * applies), unpacked into a fresh `node_modules/casteljau`, then every subpath of the exports map
 * imported from a separate Node process in ESM and required in CJS, typechecked as `.mts` and
 * `.cts` under `node16` resolution, and the bin run. Needs `dist/`: `npm ci` builds it through
 * `prepare`; locally the test builds it when it is missing or older than the sources.
 */
import { execFileSync } from 'node:child_process';
import {
  existsSync,
  mkdirSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  rmSync,
  statSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

const root = fileURLToPath(new URL('..', import.meta.url));
const node = process.execPath;

interface Target {
  readonly types: string;
  readonly default: string;
}
const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as {
  exports: Record<string, string | { import: Target; require: Target }>;
  bin: Record<string, string>;
};

/** Each public subpath, the specifier a user writes, and the source module it is built from. */
const entries = [
  ['.', 'casteljau', '../src/index'],
  ['./easing', 'casteljau/easing', '../src/easing/index'],
  ['./bezier', 'casteljau/bezier', '../src/bezier/index'],
  ['./timing', 'casteljau/timing', '../src/timing/index'],
  ['./tween', 'casteljau/tween', '../src/tween/index'],
  ['./dom', 'casteljau/dom', '../src/dom/index'],
  ['./presets', 'casteljau/presets', '../presets/index'],
] as const;

/** The runtime export names of each entry, from the sources. */
const expected: Record<string, string[]> = {};
let consumer = '';

/** Runs a script in the consumer directory; returns its stdout. */
function run(args: readonly string[]): string {
  return execFileSync(node, args, { cwd: consumer, encoding: 'utf8' });
}

/** The checks run in both formats: `load(specifier)` is `import()` or `require()`. */
const probe = `
const names = {};
for (const spec of ${JSON.stringify(entries.map((e) => e[1]))}) names[spec] = Object.keys(await load(spec)).sort();
const root = await load('casteljau');
const easing = await load('casteljau/easing');
const presets = await load('casteljau/presets');
const tween = await load('casteljau/tween');
const mine = (x) => x * x;
easing.withDerivative(mine, (x) => 2 * x);
const checks = {
  // One easing registry behind every entry point: a derivative registered by the presets module
  // (cubicOut′(x) = 3(1 − x)²) or through one entry is seen through another, and so is the
  // description that serializeEasing reads.
  presetDerivative: easing.easingDerivative(presets.cubicOut)(0.5),
  foreignDerivative: root.easingDerivative(mine)(0.25),
  description: easing.serializeEasing(root.cubicBezier(0.1, 0.2, 0.3, 0.4)),
  sameKeyword: presets.ease === easing.ease && root.ease === easing.ease,
  sameFactory: root.cubicBezier === easing.cubicBezier && tween.Tween === root.Tween,
  cubicOut: presets.cubicOut(0.5),
};
console.log(JSON.stringify({ names, checks }));
`;

/** The newest modification time of the library's sources, in ms. */
function newestSource(): number {
  let newest = 0;
  for (const dir of ['src', 'presets']) {
    for (const file of readdirSync(join(root, dir), { recursive: true, encoding: 'utf8' })) {
      newest = Math.max(newest, statSync(join(root, dir, file)).mtimeMs);
    }
  }
  return newest;
}

beforeAll(async () => {
  // CI builds in `npm ci` (prepare); a missing or stale local dist/ is rebuilt once.
  const built = join(root, 'dist/index.js');
  if (!existsSync(built) || statSync(built).mtimeMs < newestSource()) {
    execFileSync(node, [join(root, 'node_modules/tsup/dist/cli-default.js')], { cwd: root });
  }
  for (const [, spec, source] of entries) {
    const module = (await import(/* @vite-ignore */ source)) as Record<string, unknown>;
    expected[spec] = Object.keys(module).sort();
  }
  consumer = mkdtempSync(join(tmpdir(), 'casteljau-package-'));
  const packed = JSON.parse(
    execFileSync('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', consumer], {
      cwd: root,
      encoding: 'utf8',
    }),
  ) as { filename: string }[];
  const installed = join(consumer, 'node_modules/casteljau');
  mkdirSync(installed, { recursive: true });
  const tarball = join(consumer, packed[0]?.filename ?? 'missing.tgz');
  execFileSync('tar', ['xzf', tarball, '-C', installed, '--strip-components', '1']);
  writeFileSync(join(consumer, 'package.json'), '{ "private": true }\n');
}, 300_000);

afterAll(() => {
  if (consumer !== '') rmSync(consumer, { recursive: true, force: true });
});

describe('the built package', () => {
  it('ships every file its exports map and bin name', () => {
    const targets = Object.values(pkg.exports).flatMap((v) =>
      typeof v === 'string'
        ? [v]
        : [v.import.types, v.import.default, v.require.types, v.require.default],
    );
    for (const target of [...targets, ...Object.values(pkg.bin)]) {
      expect(existsSync(join(consumer, 'node_modules/casteljau', target)), target).toBe(true);
    }
    expect(Object.keys(pkg.exports).sort()).toEqual(
      [...entries.map((e) => e[0]), './package.json'].sort(),
    );
  });

  it.each([
    ['ESM', 'probe.mjs', 'const load = (spec) => import(spec);'],
    ['CJS', 'probe.cjs', 'const load = async (spec) => require(spec);'],
  ])(
    '%s: every entry point loads with the exports of its source, over one registry',
    (_, file, load) => {
      const body = file.endsWith('.cjs') ? `(async () => {${probe}})();` : probe;
      writeFileSync(join(consumer, file), `${load}\n${body}`);
      const { names, checks } = JSON.parse(run([file])) as {
        names: Record<string, string[]>;
        checks: Record<string, unknown>;
      };
      for (const [, spec] of entries) expect(names[spec], spec).toEqual(expected[spec]);
      expect(checks).toEqual({
        presetDerivative: 0.75,
        foreignDerivative: 0.5,
        description: 'cubic-bezier(0.1, 0.2, 0.3, 0.4)',
        sameKeyword: true,
        sameFactory: true,
        cubicOut: 0.875,
      });
    },
  );

  it('types every runtime export (not any) for ESM and CJS consumers under node16 resolution', () => {
    const lines = ['type IsAny<T> = 0 extends 1 & T ? true : false;'];
    entries.forEach(([, spec], i) => {
      lines.push(`import * as m${i} from '${spec}';`);
      const names = expected[spec] ?? [];
      expect(names.length, spec).toBeGreaterThan(0);
      lines.push(
        `export const c${i}: [${names.map((n) => `IsAny<typeof m${i}.${n}>`).join(', ')}] = [${names.map(() => 'false').join(', ')}];`,
      );
    });
    writeFileSync(join(consumer, 'consumer.mts'), `${lines.join('\n')}\n`);
    writeFileSync(join(consumer, 'consumer.cts'), `${lines.join('\n')}\n`);
    const compilerOptions = {
      strict: true,
      module: 'node16',
      moduleResolution: 'node16',
      target: 'es2022',
      lib: ['es2022', 'dom'],
      types: [],
      noEmit: true,
    };
    writeFileSync(
      join(consumer, 'tsconfig.json'),
      JSON.stringify({ compilerOptions, files: ['consumer.mts', 'consumer.cts'] }),
    );
    const tsc = join(root, 'node_modules/typescript/bin/tsc');
    const result = (() => {
      try {
        return run([tsc, '-p', '.']);
      } catch (error) {
        return String((error as { stdout?: string }).stdout ?? error);
      }
    })();
    expect(result).toBe('');
  });

  it('runs its bin: `casteljau css` and `casteljau list`', () => {
    const bin = join(consumer, 'node_modules/casteljau', pkg.bin.casteljau ?? 'missing');
    expect(run([bin, 'css', 'steps(2, end)'])).toBe('steps(2)\n');
    const list = run([bin, 'list']).trimEnd().split('\n');
    expect(list).toContain('quadIn          formula       x²');
    expect(list.some((line) => line.startsWith('bounceOut '))).toBe(true);
    expect(run([bin, 'linear', 'quadIn', '--accuracy', '0.1'])).toMatch(/^linear\(0, .*, 1\)\n$/);
  });
});
