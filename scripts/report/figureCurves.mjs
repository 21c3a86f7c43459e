// The report's figures of the curve itself (scripts/figures.mjs): tension, the corner at τ = 1,
// curvature, grain, end conditions, open and closed, parametrization, local control, the other
// families, Kochanek–Bartels and an irregular shape. Each is the canvas of the real page, its
// settings printed in the image.
import { subscript } from '../../src/render/drawGuides.js';

/** A wave of 12 points for the local-control figures: long enough that four segments are few. */
const WAVE = Array.from({ length: 12 }, (_, i) => ({ x: 80 + i * 71, y: 360 + (i % 2 === 0 ? -110 : 110) }));

/** An irregular closed outline (a fish), for the shapes the assignment asks for. */
const FISH = [
  [150, 380],
  [250, 270],
  [400, 215],
  [560, 235],
  [690, 310],
  [790, 220],
  [850, 240],
  [800, 380],
  [860, 530],
  [790, 540],
  [690, 440],
  [560, 520],
  [400, 540],
  [260, 490],
].map(([x, y]) => ({ x, y }));

/**
 * The curve's figures: tension, the corner at τ = 1, the comb, grain, ends, open and closed,
 * parametrization and the irregular shape.
 * @param {import('./figurePage.mjs').FigurePage} fig
 */
export async function curveFigures(fig) {
  for (const tension of [0, 0.5, 1]) {
    await fig.show({ tension });
    await fig.stamp([tension === 0 ? fig.word('catmullRom') : fig.word('tension', { v: tension })]);
    await fig.canvasShot(`tension-${tension}.png`);
  }
  await fig.show({ tension: 0.4, view: { compare: true } });
  await fig.stamp([fig.word('compare')]);
  // The ghosts' legend is the page's small print: this one is kept at the device's scale.
  await fig.canvasShot('compare.png', 'device');
  await cornerFigure(fig);
  await fig.show({ view: { showComb: true } });
  await fig.stamp([fig.word('comb')]);
  await fig.canvasShot('comb.png');
  // Grain: the top of the road (p₂) seen close, as the samples' polyline; p₂ near the top edge,
  // so that the two segments below it fill the picture.
  for (const grain of [3, 6, 20]) {
    const top = await worldPoint(fig, 2);
    await fig.show({
      grain,
      view: { showSamples: true, drawMode: 'polyline', showPolygon: false },
      camera: { x: top.x, y: top.y + 100, zoom: 2.5 },
    });
    await fig.stamp([fig.word('grain', { v: grain })], 'top');
    await fig.canvasShot(`grain-${grain}.png`);
  }
  // The ends, seen close enough that the reflected phantom (2p₀ − p₁) is on the canvas.
  for (const ends of ['duplicate', 'reflect']) {
    const start = await worldPoint(fig, 0);
    await fig.show({ ends, view: { showPhantoms: true, showTangents: true }, camera: { ...start, zoom: 1.4 } });
    await fig.stamp([fig.word(/** @type {'duplicate' | 'reflect'} */ (ends)), fig.word('tension', { v: 0.5 })], 'top');
    await fig.canvasShot(`ends-${ends}.png`);
  }
  for (const closed of [false, true]) {
    await fig.show({ closed }, 'racetrack');
    await fig.stamp([fig.word(closed ? 'closed' : 'open')]);
    await fig.canvasShot(`racetrack-${closed ? 'closed' : 'open'}.png`);
  }
  for (const [name, alpha] of /** @type {const} */ ([
    ['uniform', 0],
    ['centripetal', 0.5],
  ])) {
    await fig.show({ tension: 0, alpha }, 'zigzag');
    await fig.stamp([fig.word(name)]);
    await fig.canvasShot(`zigzag-${name}.png`);
  }
  await fig.show({ points: FISH, closed: true, tension: 0.3 });
  await fig.stamp([fig.word('shape')]);
  await fig.canvasShot('shape.png');
}

/**
 * The corner at τ = 1: the joint whose heading turns most, close up, with the heading arriving
 * and leaving drawn as arrows and printed.
 * @param {import('./figurePage.mjs').FigurePage} fig
 */
async function cornerFigure(fig) {
  await fig.show({ tension: 1 });
  const joint = await fig.page.evaluate(async () => {
    const { buildSpline, headingAt, jointBreaks } = await import('/src/spline/index.js');
    const s = /** @type {any} */ (window).cardinal.getState();
    const spline = buildSpline(s.points, s);
    const worst = jointBreaks(spline).reduce((a, b) => (b.angle > a.angle ? b : a));
    const deg = (/** @type {number} */ r) => (r * 180) / Math.PI;
    const k = worst.joint;
    const arriving = deg(headingAt(spline.coeffs, spline.segments, false, k - 1, 1));
    const leaving = deg(headingAt(spline.coeffs, spline.segments, false, k, 0));
    return { k, x: worst.x, y: worst.y, angle: worst.angle, arriving, leaving };
  });
  await fig.show({ tension: 1, view: { showComb: true }, camera: { x: joint.x, y: joint.y, zoom: 2.5 } });
  const degrees = (/** @type {number} */ v) => v.toFixed(1).replace('-', '−');
  const labels = [fig.word('arriving', { v: degrees(joint.arriving) }), fig.word('leaving', { v: degrees(joint.leaving) })];
  await fig.page.evaluate(
    ({ joint, labels }) => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
      const ctx = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d'));
      const dpr = c.width / c.clientWidth;
      const at = /** @type {any} */ (window).cardinal.toScreen(joint);
      ctx.save();
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.font = '600 18px system-ui, "Noto Sans CJK SC", sans-serif';
      [joint.arriving, joint.leaving].forEach((deg, i) => {
        const colour = i === 0 ? '#b45309' : '#047857';
        const a = (deg * Math.PI) / 180;
        // arriving: the arrow ends at the joint; leaving: it starts there
        const from = i === 0 ? { x: at.x - 150 * Math.cos(a), y: at.y - 150 * Math.sin(a) } : at;
        const to = { x: from.x + 150 * Math.cos(a), y: from.y + 150 * Math.sin(a) };
        ctx.strokeStyle = colour;
        ctx.fillStyle = colour;
        ctx.lineWidth = 4;
        ctx.beginPath();
        ctx.moveTo(from.x, from.y);
        ctx.lineTo(to.x - 14 * Math.cos(a), to.y - 14 * Math.sin(a));
        ctx.stroke();
        ctx.beginPath();
        ctx.moveTo(to.x, to.y);
        ctx.lineTo(to.x - 18 * Math.cos(a) + 8 * Math.sin(a), to.y - 18 * Math.sin(a) - 8 * Math.cos(a));
        ctx.lineTo(to.x - 18 * Math.cos(a) - 8 * Math.sin(a), to.y - 18 * Math.sin(a) + 8 * Math.cos(a));
        ctx.fill();
        // arriving: over the arrow's tail; leaving: right of its head
        if (i === 0) ctx.fillText(labels[i], from.x - 20, from.y - 16);
        else ctx.fillText(labels[i], to.x + 16, to.y + 6);
      });
      ctx.restore();
    },
    { joint, labels },
  );
  await fig.stamp([fig.word('g1', { k: subscript(joint.k), v: joint.angle.toFixed(1) }), fig.word('screenAngles')]);
  await fig.canvasShot('g1-joint.png');
}

/**
 * Local control during a drag (Cardinal, natural), the families on the same points, and
 * Kochanek–Bartels on one knot.
 * @param {import('./figurePage.mjs').FigurePage} fig
 */
export async function familyFigures(fig) {
  for (const curve of ['cardinal', 'natural']) {
    await fig.show({ points: WAVE, curve, tension: 0.5, view: { compareFamilies: true } });
    const p = await fig.page.evaluate(() => {
      const c = /** @type {any} */ (window).cardinal;
      return c.toScreen(c.getState().points[5]);
    });
    const box = /** @type {{ x: number, y: number }} */ (await fig.page.locator('#stage').boundingBox());
    await fig.page.mouse.move(box.x + p.x, box.y + p.y);
    await fig.page.mouse.down();
    for (let i = 1; i <= 5; i++) {
      await fig.page.mouse.move(box.x + p.x + 6 * i, box.y + p.y + 24 * i);
      await fig.page.clock.runFor(20);
    }
    const family = curve === 'cardinal' ? 'Cardinal' : fig.lang === 'zh' ? '自然样条' : 'natural spline';
    await fig.stamp([fig.word('local', { family, k: subscript(5) })]);
    await fig.canvasShot(`local-${curve}.png`);
    await fig.page.mouse.up();
    await fig.page.clock.runFor(20);
  }
  await fig.show({ view: { compareFamilies: true } });
  await fig.stamp([fig.word('families')]);
  await fig.canvasShot('families.png', 'device');
  const kb = { continuity: -0.5, bias: 0.5 };
  const points = await fig.page.evaluate(() => /** @type {any} */ (window).cardinal.getState().points);
  const own = points.map((/** @type {object} */ p, /** @type {number} */ i) => (i === 2 ? { ...p, ...kb } : p));
  await fig.show({
    curve: 'kochanek-bartels',
    points: own,
    view: { compareFamilies: true },
    camera: { x: points[2].x, y: points[2].y + 60, zoom: 2 },
  });
  const minus = (/** @type {number} */ v) => String(v).replace('-', '−');
  await fig.stamp([fig.word('kb', { c: minus(kb.continuity), b: minus(kb.bias) }), fig.word('kbGhost')]);
  await fig.canvasShot('kb.png', 'device');
}

/**
 * Control point k of the road example, world units.
 * @param {import('./figurePage.mjs').FigurePage} fig @param {number} k
 * @returns {Promise<{ x: number, y: number }>}
 */
async function worldPoint(fig, k) {
  await fig.show();
  return fig.page.evaluate((k) => {
    const { x, y } = /** @type {any} */ (window).cardinal.getState().points[k];
    return { x, y };
  }, k);
}
