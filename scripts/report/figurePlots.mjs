// The report's figures that plot something (scripts/figures.mjs): the blending functions and
// |P′(u)| as the page's own panels show them, κ(s) at three tensions and the car's measured
// speed on shared axes (drawn with the page's own plot axes), and the car itself: a strip of
// frames, two speeds, and its heading against the lab's.

/**
 * The blending functions at three tensions, κ(s) on shared axes, and |P′(u)| with its ticks.
 * @param {import('./figurePage.mjs').FigurePage} fig
 */
export async function plotFigures(fig) {
  const basis = [];
  for (const tension of [0, 0.5, 1]) {
    await fig.show({ tension });
    await fig.page.mouse.move(1, 1);
    await fig.page.clock.runFor(50);
    basis.push(await fig.elementShot('[data-matrix=basis]', null));
  }
  await fig.compose('blending.png', basis, {
    columns: 1,
    width: 600,
    captions: [0, 0.5, 1].map((v) => fig.word('blending', { v })),
  });
  await curvatureFigure(fig);
  // The last segment, close up: its |P′| runs from about 80 to 370 px per unit u.
  const ends = await fig.page.evaluate(() => /** @type {any} */ (window).cardinal.getState().points.slice(5));
  const middle = { x: (ends[0].x + ends[1].x) / 2, y: (ends[0].y + ends[1].y) / 2 };
  await fig.show({ view: { showParam: true }, camera: { ...middle, zoom: 2.2 } });
  await fig.stamp([fig.word('ticks')]);
  const canvas = await fig.page.locator('#stage').screenshot({ scale: 'css' });
  const plot = await fig.elementShot('[data-plot=param-speed]', null);
  await fig.compose('param-speed.png', [canvas, plot], { columns: 1, width: 900 });
}

/**
 * κ(s) of the road at τ = 0, 0.5 and 1 on one pair of axes (the page's plot axes), so that the
 * three can be compared.
 * @param {import('./figurePage.mjs').FigurePage} fig
 */
async function curvatureFigure(fig) {
  await fig.show();
  const text = { title: fig.word('kappaTitle'), x: fig.word('distanceAxis'), y: fig.word('kappaAxis'), jumps: fig.word('jumps') };
  const data = await fig.page.evaluate(async (text) => {
    const { createPath, curvatureComb } = await import('/src/spline/index.js');
    const { figurePlot } = await import('/scripts/report/figurePlot.js');
    const { THEME } = await import('/src/render/theme.js');
    const s = /** @type {any} */ (window).cardinal.getState();
    const lines = [0, 0.5, 1].map((tension) => ({
      tension,
      comb: curvatureComb(createPath(s.points, { tension, grain: 20, closed: false, ends: s.ends, alpha: s.alpha }), 200),
    }));
    let lo = 0;
    let hi = 0;
    let length = 0;
    for (const { comb } of lines) {
      for (const k of comb.kappa) [lo, hi] = [Math.min(lo, k), Math.max(hi, k)];
      length = Math.max(length, comb.s[comb.s.length - 1]);
    }
    const { canvas: c, ctx, scale } = figurePlot([0, length], [lo, hi], text);
    const colours = ['#2563eb', '#16a34a', '#ea580c'];
    lines.forEach(({ tension, comb }, i) => {
      ctx.strokeStyle = colours[i];
      ctx.lineWidth = 1.6;
      ctx.beginPath();
      const per = comb.perSegment + 1;
      for (let j = 0; j < comb.kappa.length; j++) {
        const [x, y] = [scale.x(comb.s[j]), scale.y(comb.kappa[j])];
        if (j % per === 0) ctx.moveTo(x, y);
        else ctx.lineTo(x, y);
      }
      ctx.stroke();
      ctx.fillStyle = colours[i];
      ctx.textBaseline = 'middle';
      ctx.fillRect(scale.box.right - 190, scale.box.top + 12 + i * 20, 16, 3);
      ctx.fillText(`τ = ${tension}`, scale.box.right - 168, scale.box.top + 13 + i * 20);
    });
    // Where the heading jumps at τ = 1: its κ is 0 on the segments, the turn is at the joints.
    const straight = lines[2].comb;
    const per = straight.perSegment + 1;
    ctx.strokeStyle = THEME.comb.joint;
    ctx.setLineDash([4, 4]);
    ctx.beginPath();
    for (let j = per; j < straight.s.length; j += per) {
      ctx.moveTo(scale.x(straight.s[j]), scale.box.top);
      ctx.lineTo(scale.x(straight.s[j]), scale.box.bottom);
    }
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = THEME.comb.joint;
    ctx.fillText(text.jumps, scale.box.right - 168, scale.box.top + 13 + 3 * 20);
    ctx.fillRect(scale.box.right - 190, scale.box.top + 12 + 3 * 20, 16, 3);
    return c.toDataURL('image/png');
  }, text);
  await fig.compose('curvature.png', [Buffer.from(data.split(',')[1], 'base64')], { columns: 1, width: 1400 });
}

/**
 * The car: a strip of frames, two speeds at the same moments, the measured speed by arc length
 * against the lab's stepping, and the heading against the lab's slope × 20°.
 * @param {import('./figurePage.mjs').FigurePage} fig
 */
export async function carFigures(fig) {
  const strip = await carFrames(fig, 300, [0, 0.8, 1.6, 2.4]);
  await fig.compose('car-strip.png', strip, {
    columns: 2,
    width: 1200,
    captions: [0, 0.8, 1.6, 2.4].map((v) => fig.word('at', { v })),
  });
  const moments = [1, 2, 3];
  const slow = await carFrames(fig, 150, moments);
  const fast = await carFrames(fig, 300, moments);
  await fig.compose('car-speeds.png', [...slow, ...fast], {
    columns: 3,
    width: 1500,
    captions: [150, 300].flatMap((speed) =>
      moments.map((t) => `${fig.word('atSpeed', { v: speed })}, ${fig.word('at', { v: t })}`),
    ),
  });
  await speedFigure(fig);
  await headingFigure(fig);
}

/**
 * The canvas at the given moments of the car's drive along the road (no control polygon).
 * @param {import('./figurePage.mjs').FigurePage} fig @param {number} speed px/s @param {number[]} times s, increasing
 * @returns {Promise<Buffer[]>}
 */
async function carFrames(fig, speed, times) {
  await fig.show({ view: { showCar: true, showPolygon: false } });
  await fig.page.evaluate(
    (speed) =>
      /** @type {any} */ (window).cardinal.setState({ car: { fraction: 0, speed, loop: 'once', mode: 'arc', size: 56 } }),
    speed,
  );
  await fig.page.clock.runFor(50);
  await fig.page.evaluate(() => /** @type {any} */ (window).cardinal.play());
  const frames = [];
  let now = 0;
  for (const t of times) {
    await fig.page.clock.runFor(Math.round((t - now) * 1000));
    now = t;
    frames.push(await fig.page.locator('#stage').screenshot({ scale: 'css' }));
  }
  await fig.page.evaluate(() => /** @type {any} */ (window).cardinal.pause());
  return frames;
}

/**
 * The car's speed measured on screen (distance between its positions in successive frames,
 * over the frame time) against its distance along the road, by arc length and by the lab's
 * stepping, at the same set speed and grain, on one pair of axes.
 * @param {import('./figurePage.mjs').FigurePage} fig
 */
async function speedFigure(fig) {
  const series = [];
  for (const mode of ['arc', 'lab']) {
    await fig.show({ grain: 10, view: { showCar: true } });
    await fig.page.evaluate(
      (mode) =>
        /** @type {any} */ (window).cardinal.setState({ car: { fraction: 0, speed: 100, loop: 'once', mode, playing: true } }),
      mode,
    );
    const points = [];
    let last = null;
    // The page's clock runs a frame every 16 ms: one step, one frame.
    const FRAME = 16;
    for (let i = 0; i < 1000; i++) {
      await fig.page.clock.runFor(FRAME);
      const car = await fig.page.evaluate(() => /** @type {any} */ (window).cardinal.getState().car);
      if (last && car.playing && car.distance > last.distance)
        points.push([car.distance, (Math.hypot(car.x - last.x, car.y - last.y) * 1000) / FRAME]);
      if (!car.playing) break;
      last = car;
    }
    await fig.page.evaluate(() => /** @type {any} */ (window).cardinal.pause());
    series.push({ label: fig.word(mode === 'arc' ? 'byArc' : 'lab'), points });
  }
  const text = { title: fig.word('speedTitle'), x: fig.word('distanceAxis'), y: fig.word('speedAxis') };
  const data = await fig.page.evaluate(
    async ({ series, text }) => {
      const { figurePlot } = await import('/scripts/report/figurePlot.js');
      const all = series.flatMap((s) => s.points);
      const length = Math.max(...all.map((p) => p[0]));
      const top = Math.max(...all.map((p) => p[1]));
      const { canvas: c, ctx, scale } = figurePlot([0, length], [0, top], text);
      const colours = ['#16a34a', '#dc2626'];
      series.forEach(({ label, points }, i) => {
        ctx.fillStyle = colours[i];
        for (const [s, v] of points) ctx.fillRect(scale.x(s) - 1.5, scale.y(v) - 1.5, 3, 3);
        ctx.fillRect(scale.box.left + 12, scale.box.top + 8 + i * 18, 16, 4);
        ctx.fillText(label, scale.box.left + 34, scale.box.top + 10 + i * 18);
      });
      return c.toDataURL('image/png');
    },
    { series, text },
  );
  await fig.compose('speed.png', [Buffer.from(data.split(',')[1], 'base64')], { columns: 1, width: 1400 });
}

/**
 * The heading on the loop example, which runs leftwards for part of the way: atan2 of the
 * analytic tangent (green) against the lab's slope × 20° (red), at twelve places.
 * @param {import('./figurePage.mjs').FigurePage} fig
 */
async function headingFigure(fig) {
  await fig.show({ view: { showPolygon: false } }, 'loop');
  await fig.page.evaluate(
    async (labels) => {
      const { createPath } = await import('/src/spline/index.js');
      const s = /** @type {any} */ (window).cardinal.getState();
      const path = createPath(s.points, s);
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
      const ctx = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d'));
      const dpr = c.width / c.clientWidth;
      ctx.save();
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      const arrow = (/** @type {{x: number, y: number}} */ at, /** @type {number} */ angle, /** @type {string} */ colour) => {
        const screen = /** @type {any} */ (window).cardinal.toScreen(at);
        ctx.save();
        ctx.translate(screen.x, screen.y);
        ctx.rotate(angle);
        ctx.strokeStyle = colour;
        ctx.fillStyle = colour;
        ctx.lineWidth = 3;
        ctx.beginPath();
        ctx.moveTo(0, 0);
        ctx.lineTo(38, 0);
        ctx.stroke();
        ctx.beginPath();
        ctx.moveTo(46, 0);
        ctx.lineTo(34, -7);
        ctx.lineTo(34, 7);
        ctx.fill();
        ctx.restore();
      };
      for (let i = 1; i < 16; i++) {
        const p = path.pointAt((path.length * i) / 16);
        const ahead = path.pointAt((path.length * i) / 16 + 2);
        const slope = (ahead.y - p.y) / (ahead.x - p.x);
        arrow(p, (slope * 20 * Math.PI) / 180, '#dc2626');
        arrow(p, p.angle, '#16a34a');
      }
      ctx.font = '600 18px system-ui, "Noto Sans CJK SC", sans-serif';
      ctx.fillStyle = 'rgba(255, 255, 255, 0.92)';
      ctx.fillRect(8, 8, 330, 64);
      ctx.fillStyle = '#16a34a';
      ctx.fillText(labels[0], 18, 32);
      ctx.fillStyle = '#dc2626';
      ctx.fillText(labels[1], 18, 60);
      ctx.restore();
    },
    [fig.word('heading'), fig.word('labHeading')],
  );
  await fig.canvasShot('heading.png');
}
