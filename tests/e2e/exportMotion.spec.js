// The motion exports proven in the browser: each exported page is paused at many times across a
// pass (and across ping-pong's turn), and its follower must be where the app's own car is then
// (createTiming + pointAt), within 0.5 px, facing the same way within 1°.
import { writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { expect, test } from '@playwright/test';
import { openApp, test as appTest } from './fixtures.js';
import { exportCss } from '../../src/export/exportCss.js';
import { exportAnime } from '../../src/export/exportAnime.js';
import { exportGsap } from '../../src/export/exportGsap.js';
import { exportLottie } from '../../src/export/exportLottie.js';
import { exportSmil } from '../../src/export/exportSmil.js';
import { exportWaapi } from '../../src/export/exportWaapi.js';
import { createTiming } from '../../src/motion/createTiming.js';
import { createPath } from '../../src/spline/index.js';
import { makeDoc } from '../../src/state/document.js';
import { DEFAULT_TIMING, timingProfile } from '../../src/state/timingSettings.js';

const OPEN = [
  { x: 60, y: 300 },
  { x: 220, y: 110 },
  { x: 380, y: 320 },
  { x: 560, y: 120, speed: 420 },
  { x: 720, y: 300 },
];
const CLOSED = [
  { x: 120, y: 120 },
  { x: 520, y: 90, speed: 380 },
  { x: 640, y: 330 },
  { x: 300, y: 420 },
  { x: 90, y: 300 },
];
const TIMINGS = {
  constant: { ...DEFAULT_TIMING, kind: 'constant', speed: 260 },
  eased: { ...DEFAULT_TIMING, kind: 'eased', duration: 3, easing: 'ease-in-out' },
  keys: { ...DEFAULT_TIMING, kind: 'keys', speed: 150 },
  limits: { ...DEFAULT_TIMING, kind: 'limits' },
};

/**
 * Where the app's car is at time t (s) of the animation: the pass time under the loop mode, the
 * distance the timing gives there, and the heading (turned round on ping-pong's way back).
 */
function appCar(doc, loop, t) {
  const path = createPath(doc.points, doc);
  const timing = createTiming(path, timingProfile(doc.timing, doc.points));
  const T = timing.duration;
  const k = Math.floor(t / T);
  let tau = t - k * T;
  let back = false;
  if (loop === 'once') tau = Math.min(t, T);
  if (loop === 'pingpong' && k % 2 === 1) {
    tau = T - tau;
    back = true;
  }
  const d = Math.min(path.length, Math.max(0, timing.distanceAt(tau)));
  const p = path.pointAt(d);
  return { x: p.x, y: p.y, angle: p.angle + (back ? Math.PI : 0), T };
}

/** The follower's centre in world px and its heading, with the page's animations at `ms`. */
async function follower(page, ms) {
  return page.evaluate((time) => {
    const svg = document.querySelector('svg#motion');
    const timeline = /** @type {any} */ (window).cpsTimeline;
    const animations = /** @type {any} */ (window).cpsAnimations;
    const lottie = /** @type {any} */ (window).cpsLottie;
    if (lottie) {
      // The player's frame at that time: looping round its frames, or held on the last it shows.
      const f = (time / 1000) * lottie.frameRate;
      lottie.goToAndStop(lottie.loop ? f % lottie.totalFrames : Math.min(f, lottie.totalFrames - 1), true);
    } else if (timeline) timeline.seek(time / 1000);
    else if (animations) for (const a of animations) a.seek(time);
    else if (svg) /** @type {SVGSVGElement} */ (svg).setCurrentTime(time / 1000);
    else for (const a of document.getAnimations()) a.currentTime = time;
    // The world's origin on the page: a responsive page's mark, the stage's corner, or the SVG's
    // viewBox corner; and its scale: 1 but where a responsive page fits the world to its width.
    const origin = document.getElementById('origin') ?? document.getElementById('stage') ?? svg;
    const r0 = /** @type {Element} */ (origin).getBoundingClientRect();
    const vb = svg ? /** @type {SVGSVGElement} */ (svg).viewBox.baseVal : { x: 0, y: 0 };
    const scaled = /** @type {HTMLElement | null} */ (document.querySelector('[data-world-width]'));
    const k = scaled ? scaled.getBoundingClientRect().width / Number(scaled.dataset.worldWidth) : 1;
    const at = (/** @type {string} */ id) => {
      const r = /** @type {Element} */ (document.getElementById(id)).getBoundingClientRect();
      return { x: ((r.left + r.right) / 2 - r0.left) / k + vb.x, y: ((r.top + r.bottom) / 2 - r0.top) / k + vb.y };
    };
    const c = at(svg || lottie ? 'probe-centre' : 'follower');
    const front = at('probe-front');
    const back = at('probe-back');
    return { x: c.x, y: c.y, angle: Math.atan2(front.y - back.y, front.x - back.x), k };
  }, ms);
}

/** Opens an exported page, paused, with probes in the follower to read its centre and heading. */
async function open(page, html) {
  // GSAP from node_modules, never from the network: the page's library address is served locally.
  await page.route('https://cdn.jsdelivr.net/**', (route) => {
    const url = route.request().url();
    const file = url.includes('animejs')
      ? 'node_modules/animejs/dist/bundles/anime.umd.min.js'
      : url.includes('lottie-web')
        ? 'node_modules/lottie-web/build/player/lottie.min.js'
        : join('node_modules/gsap/dist', new URL(url).pathname.split('/').pop() ?? '');
    return route.fulfill({ path: join(process.cwd(), file) });
  });
  await page.setContent(html.startsWith('<svg') ? html.replace('<svg ', '<svg id="motion" ') : html);
  // The SMIL car's own group, which the turn rotates; the Lottie car's layer.
  if (html.startsWith('<svg')) await page.evaluate(pauseSvg, 'car');
  else if (html.includes('cpsLottie')) await page.evaluate(pauseSvg, 'follower');
  else await page.evaluate(pauseHtml);
}

/**
 * In the page: pauses an SVG's animations (SMIL) or the Lottie player, and puts probes in the
 * car's SVG group `id`: its centre, front and back (front towards +x).
 * @param {string} id
 */
function pauseSvg(id) {
  /** @type {SVGSVGElement | null} */ (document.querySelector('svg#motion'))?.pauseAnimations();
  /** @type {any} */ (window).cpsLottie?.pause();
  const car = /** @type {Element} */ (document.getElementById(id));
  for (const [probe, x] of /** @type {const} */ ([
    ['probe-centre', 0],
    ['probe-front', 10],
    ['probe-back', -10],
  ])) {
    const c = document.createElementNS('http://www.w3.org/2000/svg', 'circle');
    c.setAttribute('id', probe);
    c.setAttribute('cx', String(x));
    c.setAttribute('r', '0.5');
    car.append(c);
  }
}

/** In the page: pauses an HTML page's animations and puts the probes in its car. */
function pauseHtml() {
  /** @type {any} */ (window).cpsTimeline?.pause();
  for (const a of /** @type {any} */ (window).cpsAnimations ?? []) a.pause();
  for (const a of document.getAnimations()) a.pause();
  // In the car itself where it turns apart from the follower (anime.js), else the follower.
  const f = /** @type {HTMLElement} */ (document.getElementById('car') ?? document.getElementById('follower'));
  for (const [id, left] of [
    ['probe-front', '100%'],
    ['probe-back', '0%'],
  ]) {
    const probe = document.createElement('div');
    probe.id = id;
    probe.style.cssText = `position:absolute;width:0;height:0;left:${left};top:50%`;
    f.append(probe);
  }
}

const turn = (a) => Math.abs(Math.atan2(Math.sin(a), Math.cos(a)));

/**
 * Pauses the page at 24 times over two passes (the turn of a ping-pong, the start over of a loop),
 * off the pass's ends themselves, where a page and the app may each be at either end, and checks
 * the follower against the app's car there.
 */
async function proveFollower(page, doc, loop, label, tolerance = 0.5, heading = true) {
  const { T } = appCar(doc, loop, 0);
  let worst = { gap: 0, angle: 0 };
  for (let i = 0; i < 24; i++) {
    const t = ((i + 0.37) / 24) * 2 * T;
    const want = appCar(doc, loop, t);
    const got = await follower(page, t * 1000);
    // On the screen: world px, times the scale of a responsive page (1 otherwise).
    const gap = Math.hypot(got.x - want.x, got.y - want.y) * got.k;
    const angle = turn(got.angle - want.angle);
    worst = { gap: Math.max(worst.gap, gap), angle: Math.max(worst.angle, angle) };
    expect(gap, `t = ${t.toFixed(3)} s`).toBeLessThanOrEqual(tolerance);
    if (heading) expect(angle, `t = ${t.toFixed(3)} s`).toBeLessThanOrEqual(Math.PI / 180);
  }
  console.log(`${label}: worst ${worst.gap.toFixed(3)} px, ${((worst.angle * 180) / Math.PI).toFixed(3)}°`);
}

const EXPORTS = {
  css: exportCss,
  waapi: exportWaapi,
  smil: exportSmil,
  gsap: exportGsap,
  anime: exportAnime,
  lottie: exportLottie,
};
// lottie-web measures each keyframe span's Bézier with a polyline of its own: 1 px, as promised.
const TOLERANCE = { lottie: 1 };
for (const [format, exporter] of Object.entries(EXPORTS)) {
  for (const [shape, points] of [
    ['open', OPEN],
    ['closed', CLOSED],
  ]) {
    for (const [kind, timing] of Object.entries(TIMINGS)) {
      for (const loop of /** @type {const} */ (['once', 'loop', 'pingpong'])) {
        test(`${format}: ${kind} timing, ${shape} path, ${loop}: the follower is where the app's car is (0.5 px, 1°)`, async ({
          page,
        }) => {
          const doc = makeDoc(points, { closed: shape === 'closed', timing });
          await open(page, exporter({ doc }, { page: true, loop }).text);
          await proveFollower(page, doc, loop, `${format} ${kind} ${shape} ${loop}`, TOLERANCE[format]);
        });
      }
    }
  }
  // Past the end of a closed path a browser wraps round to its start, and the libraries run on;
  // the app's car waits at the end while the easing overshoots.
  test(`${format}: an easing that overshoots, on a closed path, waits at the end as the app's car does`, async ({ page }) => {
    const timing = { ...DEFAULT_TIMING, kind: 'eased', duration: 3, easing: 'cubic-bezier(0.5, -0.4, 0.4, 1.5)' };
    const doc = makeDoc(CLOSED, { closed: true, timing });
    await open(page, exporter({ doc }, { page: true, loop: 'loop' }).text);
    await proveFollower(page, doc, 'loop', `${format} overshoot closed loop`, TOLERANCE[format]);
  });
}

// What auto-orient cannot say (it faces the car from its last hundredth of a frame of motion):
// a car that waits between steps or at ping-pong's turn has its heading keyed; a path that
// doubles back along a line is split where it turns, or lottie-web would cut the corner.
const LOTTIE_CASES = [
  ['steps', OPEN, false, { ...DEFAULT_TIMING, kind: 'eased', duration: 3, easing: 'steps(4, jump-end)' }, 'loop', true],
  [
    'overshoot',
    CLOSED,
    true,
    { ...DEFAULT_TIMING, kind: 'eased', duration: 3, easing: 'cubic-bezier(0.3, 1.6, 0.6, 1)' },
    'pingpong',
    true,
  ],
  // The heading flips at the turn (a cusp): only the position is compared.
  [
    'doubling back',
    [
      { x: 100, y: 200 },
      { x: 900, y: 200 },
      { x: 500, y: 200 },
      { x: 1300, y: 200 },
    ],
    false,
    TIMINGS.constant,
    'loop',
    false,
  ],
];
for (const [name, points, closed, timing, loop, heading] of LOTTIE_CASES) {
  test(`lottie: ${name}: the follower is where the app's car is`, async ({ page }) => {
    const doc = makeDoc(points, { closed, timing });
    await open(page, exportLottie({ doc }, { page: true, loop }).text);
    await proveFollower(page, doc, loop, `lottie ${name} ${loop}`, 1, heading);
  });
}

// A responsive page fits the world to its container: in a window narrower than the world, the
// follower is where the app's car is, scaled, within the same tolerance on the screen.
for (const [format, exporter] of Object.entries(EXPORTS)) {
  test(`${format}: a responsive page scales the world to its width and moves as the app's car (keys, closed, ping-pong)`, async ({
    page,
  }) => {
    await page.setViewportSize({ width: 420, height: 700 });
    const doc = makeDoc(CLOSED, { closed: true, timing: TIMINGS.keys });
    await open(page, exporter({ doc }, { page: true, loop: 'pingpong', responsive: true }).text);
    const width = await page.evaluate(() => {
      const el = /** @type {HTMLElement} */ (document.querySelector('[data-world-width]'));
      return { shown: el.getBoundingClientRect().width, world: Number(el.dataset.worldWidth) };
    });
    // As wide as the window (less a page's margins), so narrower than the world.
    expect(width.shown).toBeGreaterThan(400);
    expect(width.shown).toBeLessThanOrEqual(420);
    expect(width.world).toBeGreaterThan(600);
    await proveFollower(page, doc, 'pingpong', `${format} responsive keys closed pingpong`, TOLERANCE[format]);
  });
}

// The snippets a user pastes into a project that imports the library as a module: each runs in
// a page whose import map points at node_modules, on markup made as its comment says.
const MODULES = {
  gsap: {
    gsap: '/gsap/index.js',
    'gsap/MotionPathPlugin': '/gsap/MotionPathPlugin.js',
    'gsap/CustomEase': '/gsap/CustomEase.js',
  },
  anime: { animejs: '/animejs/dist/modules/index.js' },
};
for (const [format, imports] of Object.entries(MODULES)) {
  test(`${format}: the snippet, imported as a module, moves .car along .car-path as the app's car (keys, closed, ping-pong)`, async ({
    page,
  }) => {
    const doc = makeDoc(CLOSED, { closed: true, timing: TIMINGS.keys });
    const code = EXPORTS[format]({ doc }, { page: false, loop: 'pingpong', selector: '.car' }).text;
    expect(code).toMatch(/^import /);
    const pathData = JSON.parse(/export const pathData = (".*");/.exec(code)[1]);
    const html = EXPORTS[format]({ doc }, { page: true, loop: 'pingpong' })
      .text.replace(/<script[\s\S]*?<\/script>\n?/g, '')
      .replace(/<path id="cps-road" d="[^"]*"/, `<path class="car-path" d="${pathData}"`)
      .replace('<div id="follower">', '<div id="follower" class="car">')
      .replace('</body>', '<script type="importmap">IMPORTS</script>\n<script type="module">CODE</script>\n</body>')
      .replace('IMPORTS', JSON.stringify({ imports }))
      .replace('CODE', () => code);
    await page.route('https://cps.test/**', (route) => {
      const url = new URL(route.request().url());
      if (url.pathname === '/') return route.fulfill({ body: html, contentType: 'text/html' });
      return route.fulfill({ path: join(process.cwd(), 'node_modules', url.pathname) });
    });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto('https://cps.test/');
    // A boolean: a GSAP timeline is a thenable, which the wait would await to its (endless) end.
    await page.waitForFunction(() =>
      Boolean(/** @type {any} */ (window).cpsTimeline ?? /** @type {any} */ (window).cpsAnimations),
    );
    expect(errors).toEqual([]);
    await page.evaluate(pauseHtml);
    await proveFollower(page, doc, 'pingpong', `${format} snippet keys closed pingpong`);
  });
}

appTest(
  'cardinal.exportAs("css") gives the work as a page that plays from file://, and a snippet for a selector',
  async ({ page }) => {
    await openApp(page);
    await page.evaluate(() =>
      /** @type {any} */ (window).cardinal.setState({ car: { loop: 'pingpong', timing: { kind: 'eased', duration: 2 } } }),
    );
    const file = await page.evaluate(() => /** @type {any} */ (window).cardinal.exportAs('css'));
    expect(file).toMatchObject({ filename: 'cardinal-path.html', mime: 'text/html' });
    expect(file.text).toContain('cps-turn 4s step-end 0s infinite');
    const snippet = await page.evaluate(() =>
      /** @type {any} */ (window).cardinal.exportAs('css', { page: false, selector: '#my-car' }),
    );
    expect(snippet.text).toContain('#my-car {');
    const refused = await page.evaluate(() =>
      /** @type {any} */ (window).cardinal.exportAs('gif').then(
        () => '',
        (e) => String(e.message),
      ),
    );
    expect(refused).toBe(
      'there is no export gif: use one of json, svg, png, css, waapi, svg-smil, gsap, anime, lottie, csv, json-frames, d3, three, cardinal-spline-js, share',
    );
    const where = join(tmpdir(), `cps-motion-${process.pid}.html`);
    writeFileSync(where, file.text);
    await page.goto(pathToFileURL(where).href);
    const moved = await page.evaluate(() => {
      const f = /** @type {HTMLElement} */ (document.getElementById('follower'));
      const at = (/** @type {number} */ ms) => {
        for (const a of document.getAnimations()) a.currentTime = ms;
        const r = f.getBoundingClientRect();
        return [r.left, r.top];
      };
      return { animations: document.getAnimations().length, a: at(0), b: at(1000) };
    });
    expect(moved.animations).toBe(2);
    expect(moved.a).not.toEqual(moved.b);
  },
);
