import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const here = fileURLToPath(new URL('.', import.meta.url));
const src = fileURLToPath(new URL('../src/', import.meta.url));
const presets = fileURLToPath(new URL('../presets/index.ts', import.meta.url));

// The playground imports `casteljau/<entry>` exactly as a user does; in development the
// specifiers resolve to the sources, so edits to the library show up live.
export default defineConfig({
  root: here,
  base: './',
  resolve: {
    alias: [
      { find: /^casteljau\/presets$/, replacement: presets },
      { find: /^casteljau\/(easing|bezier|timing|tween|dom)$/, replacement: `${src}$1/index.ts` },
      { find: /^casteljau$/, replacement: `${src}index.ts` },
    ],
  },
  server: { host: '127.0.0.1', port: 5173, strictPort: false },
  preview: { host: '127.0.0.1' },
  build: { outDir: 'dist', emptyOutDir: true, target: 'es2022' },
});
