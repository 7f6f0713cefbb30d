import { existsSync, readdirSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import type { Plugin } from 'esbuild';
import { defineConfig } from 'tsup';

/**
 * The package ships one output file per source module, in both formats, instead of bundles with
 * shared chunks. A chunk keeps every top-level statement that esbuild cannot prove pure, so a
 * user importing one preset from a chunked build paid for its neighbours' module constants;
 * separate modules tree-shake exactly as the sources do. It also keeps module state single: the
 * easing registry (a WeakMap and two symbols in `src/easing/registry.ts`) is one module, loaded
 * once however many entry points an ESM or CJS user imports.
 *
 * Layout: `src/<path>.ts` → `dist/<path>.{js,cjs}`, `presets/<path>.ts` → `dist/presets/<path>…`.
 */
const root = dirname(new URL(import.meta.url).pathname);

/** The output name (no extension) of a source file: `src/easing/index.ts` → `easing/index`. */
function outputName(source: string): string {
  const path = relative(root, source).replace(/\.ts$/, '');
  return path.startsWith('src/') ? path.slice('src/'.length) : path;
}

/** Every module of `src/` and `presets/`, keyed by its output name. */
function modules(): Record<string, string> {
  const entries: Record<string, string> = {};
  for (const dir of ['src', 'presets']) {
    for (const file of readdirSync(join(root, dir), { recursive: true, encoding: 'utf8' })) {
      if (file.endsWith('.ts') && !file.endsWith('.d.ts')) {
        const source = join(root, dir, file);
        entries[outputName(source)] = source;
      }
    }
  }
  return entries;
}

/**
 * Keeps every relative import external and rewrites it to the imported module's output file,
 * with the extension Node needs (`./steps` → `./steps.js` in ESM, `./steps.cjs` in CJS;
 * `../src/easing/index` from `presets/` → `../easing/index.js`).
 */
const separateModules: Plugin = {
  name: 'casteljau-separate-modules',
  setup(build) {
    const extension = build.initialOptions.outExtension?.['.js'] ?? '.js';
    build.onResolve({ filter: /^\.\.?\// }, (args) => {
      if (args.kind === 'entry-point') return undefined;
      const base = resolve(args.resolveDir, args.path);
      const target = [`${base}.ts`, join(base, 'index.ts')].find((file) => existsSync(file));
      if (target === undefined) {
        return { errors: [{ text: `cannot resolve ${args.path} from ${args.importer}` }] };
      }
      const from = dirname(outputName(args.importer));
      const path = relative(from, outputName(target));
      return { path: `${path.startsWith('.') ? '' : './'}${path}${extension}`, external: true };
    });
  },
};

export default defineConfig({
  entry: modules(),
  format: ['esm', 'cjs'],
  // Types for the public entry points only (each `.d.ts` bundles what its entry exposes).
  dts: {
    entry: {
      index: 'src/index.ts',
      'easing/index': 'src/easing/index.ts',
      'bezier/index': 'src/bezier/index.ts',
      'timing/index': 'src/timing/index.ts',
      'tween/index': 'src/tween/index.ts',
      'dom/index': 'src/dom/index.ts',
      'presets/index': 'presets/index.ts',
      cli: 'src/cli.ts',
    },
  },
  clean: true,
  sourcemap: false,
  target: 'es2022',
  // Nothing to split or shake: every module is its own file, and the user's bundler shakes.
  splitting: false,
  treeshake: false,
  esbuildPlugins: [separateModules],
  esbuildOptions(options, { format }) {
    // CommonJS has no import.meta; src/cli.ts reads `import.meta.url` to know whether it is the
    // program being run and treats undefined as "no" (the bin runs the ESM build).
    if (format === 'cjs') options.define = { ...options.define, 'import.meta.url': 'undefined' };
  },
});
