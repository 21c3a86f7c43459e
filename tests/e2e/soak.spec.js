import { expect, openApp, test } from './fixtures.js';

// Ten minutes of simulated driving on the racetrack, with an edit (and its undo) every minute.
// The car's speed must not drift (laps between edits take the same time, ±0.5 %), the heap
// must not grow, and nothing may log an error (the fixture checks that).
test('10 minutes of driving with edits: no drift, no growth, no error', async ({ page }) => {
  // About 4 min of wall time alone on this machine (2400 readings); more beside the other workers.
  test.setTimeout(420000);
  await openApp(page);
  const cdp = await page.context().newCDPSession(page);
  const heap = async () => {
    await cdp.send('HeapProfiler.collectGarbage');
    return /** @type {{ usedSize: number }} */ (await cdp.send('Runtime.getHeapUsage')).usedSize;
  };
  await page.evaluate(() => {
    const c = /** @type {any} */ (window).cardinal;
    c.loadExample('racetrack');
    c.setState({ car: { speed: 400, loop: 'loop', mode: 'arc', fraction: 0 } });
    c.play();
  });
  await page.clock.runFor(2000); // warm up before the first heap reading
  const heapBefore = await heap();

  const STEP = 250; // ms of simulated time between readings
  const laps = [];
  let t = 0;
  let last = await page.evaluate(() => /** @type {any} */ (window).cardinal.getState().car);
  let lastEditAt = -Infinity;
  let lapStart = null;
  for (; t < 600000; t += STEP) {
    if (t % 60000 === 30000) {
      await page.evaluate(() => {
        const c = /** @type {any} */ (window).cardinal;
        const s = c.getState();
        c.setState({ points: s.points.map((p, i) => (i === 2 ? { x: p.x + 60, y: p.y - 40 } : p)) });
      });
      lastEditAt = t;
    }
    if (t % 60000 === 35000) {
      await page.evaluate(() => /** @type {any} */ (window).cardinal.undo());
      lastEditAt = t;
    }
    await page.clock.runFor(STEP);
    const car = await page.evaluate(() => /** @type {any} */ (window).cardinal.getState().car);
    if (car.fraction < last.fraction) {
      // wrapped: interpolate the moment it crossed the start at its constant speed
      const crossed = t + (STEP * (1 - last.fraction)) / (1 - last.fraction + car.fraction);
      if (lapStart !== null && lapStart > lastEditAt + 1000 && crossed - lapStart > 0) laps.push(crossed - lapStart);
      lapStart = crossed;
    }
    last = car;
  }
  const heapAfter = await heap();
  expect(laps.length).toBeGreaterThan(30);
  const mean = laps.reduce((a, b) => a + b, 0) / laps.length;
  for (const lap of laps) expect(Math.abs(lap - mean) / mean).toBeLessThanOrEqual(0.005);
  expect(mean).toBeCloseTo((last.length / 400) * 1000, -2);
  // the heap may breathe, but ten minutes must not leave it growing
  expect(heapAfter).toBeLessThan(heapBefore * 1.25 + 2e6);
  console.log(
    `soak: ${laps.length} clean laps, mean ${mean.toFixed(1)} ms, heap ${(heapBefore / 1e6).toFixed(2)} → ${(heapAfter / 1e6).toFixed(2)} MB`,
  );
});
