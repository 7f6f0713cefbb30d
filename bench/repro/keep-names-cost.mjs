// Reproduction for scripts/bench.mjs and bench/README.md: what tsx's esbuild `keepNames` adds
// each time a named closure is created (its `__name` helper, copied from esbuild's output).
//   node bench/repro/keep-names-cost.mjs
const defineProperty = Object.defineProperty;
const __name = (target, value) => defineProperty(target, 'name', { value, configurable: true });
const now = () => {
  const c = process.cpuUsage();
  return (c.user + c.system) / 1000;
};
const plain = (a) => (x) => x + a;
const named = (a) => __name((x) => x + a, 'f');
const out = new Array(1000);
for (const [label, make] of [
  ['closure', plain],
  ['closure + __name', named],
]) {
  let best = Number.POSITIVE_INFINITY;
  for (let r = 0; r < 5; r++) {
    const t0 = now();
    for (let j = 0; j < 200; j++) for (let i = 0; i < 1000; i++) out[i] = make(i);
    best = Math.min(best, ((now() - t0) * 1e6) / 2e5);
  }
  console.log(`${label}: ${best.toFixed(0)} ns per creation`);
}
