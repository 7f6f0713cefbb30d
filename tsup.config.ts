import { defineConfig } from 'tsup';

export default defineConfig({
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
  format: ['esm', 'cjs'],
  dts: true,
  clean: true,
  sourcemap: false,
  target: 'es2022',
  treeshake: true,
  // One shared chunk per module in both formats, so the easing registry (a WeakMap) exists once
  // even when a CJS user requires several entry points.
  splitting: true,
});
