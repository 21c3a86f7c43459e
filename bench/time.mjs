/**
 * Median seconds per call of fn. Warm-up: calls for ≥ 0.1 s so the JIT has settled; then
 * calls are batched so that one timed run lasts ≥ 5 ms (the clock's resolution and the call
 * overhead then do not matter), and runs repeat until ≥ 0.5 s in all: at least 5 and at most
 * 25 (at least 3 for calls over a second).
 * @param {() => unknown} fn
 */
export function time(fn) {
  const start = performance.now();
  let calls = 0;
  while (performance.now() - start < 100 || calls < 2) {
    fn();
    calls++;
  }
  const perCall = (performance.now() - start) / calls;
  const batch = Math.max(1, Math.ceil(5 / perCall));
  const runs = [];
  let total = 0;
  for (;;) {
    const t = performance.now();
    for (let i = 0; i < batch; i++) fn();
    const dt = (performance.now() - t) / 1000;
    runs.push(dt / batch);
    total += dt;
    const min = runs[0] > 1 ? 3 : 5;
    if (runs.length >= 25 || (runs.length >= min && total >= 0.5)) break;
  }
  runs.sort((a, b) => a - b);
  if (process.env.BENCH_DEBUG) console.log(batch, runs.map((r) => (r * 1e9).toFixed(0)).join(' '));
  return runs[runs.length >> 1];
}
