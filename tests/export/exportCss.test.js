import { describe, expect, it } from 'vitest';
import { exportCss } from '../../src/export/exportCss.js';
import { motionPlan } from '../../src/export/motionPlan.js';
import { makeDoc } from '../../src/state/document.js';
import { DEFAULT_TIMING } from '../../src/state/timingSettings.js';

const points = [
  { x: 0, y: 0 },
  { x: 200, y: 100 },
  { x: 400, y: 0 },
];
const doc = (timing = {}, extra = {}) => makeDoc(points, { timing: { ...DEFAULT_TIMING, ...timing }, ...extra });

describe('exportCss', () => {
  it('writes the exact path, the car centred and facing its way, and a pass of the timing', () => {
    const { text, mime, filename } = exportCss(
      { doc: doc({ kind: 'eased', duration: 2.5, easing: 'EASE-OUT' }) },
      { selector: '.car' },
    );
    expect([mime, filename]).toEqual(['text/css', 'cardinal-path.css']);
    expect(text).toContain(`offset-path: path('${motionPlan(doc()).d}');`);
    expect(text).toContain('offset-anchor: 50% 50%;');
    expect(text).toContain('offset-rotate: auto;');
    expect(text).toContain('animation: cps-move 2.5s ease-out 0s infinite normal;');
    expect(text).toMatch(/@keyframes cps-move \{\n {2}from \{ offset-distance: 0%; \}\n {2}to \{ offset-distance: 100%; \}\n\}/);
  });

  it('maps the loop modes: once stays at the end, ping-pong alternates and turns the car round', () => {
    const once = exportCss({ doc: doc() }, { loop: 'once' }).text;
    expect(once).toMatch(/animation: cps-move [\d.]+s linear 0s 1 normal forwards;/);
    const pingpong = exportCss({ doc: doc() }, { loop: 'pingpong' }).text;
    const T = Number(/cps-move ([\d.]+)s/.exec(pingpong)?.[1]);
    expect(T).toBeCloseTo(motionPlan(doc()).length / 200, 6);
    expect(pingpong).toContain(
      `cps-move ${T}s linear 0s infinite alternate, cps-turn ${Number((2 * T).toPrecision(9))}s step-end 0s infinite`,
    );
    expect(pingpong).toContain('50%, 100% { offset-rotate: reverse; }');
    expect(once).not.toContain('cps-turn');
  });

  it('carries the speeds per point and the limits as linear() stops', () => {
    const keys = motionPlan(
      doc({ kind: 'keys', speed: 100 }, { points: points.map((p, i) => (i === 1 ? { ...p, speed: 600 } : p)) }),
    );
    expect(keys.easing).toMatch(/^linear\(0 0%, [^)]*, 1 100%\)$/);
    expect(keys.stops).toBeGreaterThan(3);
    const limits = motionPlan(doc({ kind: 'limits' }));
    expect(limits.easing.startsWith('linear(0 0%')).toBe(true);
    expect(exportCss({ doc: doc({ kind: 'limits' }) }).text).toContain(limits.easing);
  });

  it('moves nothing on a path of no length, and refuses a selector that could end the rule', () => {
    const still = exportCss({ doc: makeDoc([{ x: 5, y: 5 }]) }).text;
    expect(still).not.toContain('animation:');
    for (const bad of ['.car { color: red }', 'a;b', '', '</style>'])
      expect(() => exportCss({ doc: doc() }, { selector: bad })).toThrow('selector must be a CSS selector');
  });

  it('makes a page: the stage in world px, the path drawn, the car as #follower', () => {
    const { text, mime, filename } = exportCss({ doc: doc({}, { closed: true }) }, { page: true, size: 60 });
    expect([mime, filename]).toEqual(['text/html', 'cardinal-path.html']);
    expect(text.startsWith('<!doctype html>')).toBe(true);
    expect(text).toContain('#follower {');
    expect(text).toContain('width: 60px; height: 30px;');
    expect(text).toMatch(/<path d="M[^"]+Z" fill="none"/);
    expect(text).not.toContain('<script');
  });

  it('makes a responsive page: the world scaled to the width of its container by a few lines of script', () => {
    const { text } = exportCss({ doc: doc() }, { page: true, responsive: true });
    // The world: the points (x 0 to 400, y 0 to 100) with 80 px round them, its origin 80 px in.
    expect(text).toContain('<div id="fit"><div id="world" data-world-width="560">');
    expect(text).toContain('#world { width: 560px; height: 260px; transform-origin: 0 0; }');
    expect(text).toContain('const k = fit.clientWidth / 560;');
    expect(text).toContain('  new ResizeObserver(scale).observe(fit);');
  });
});

describe('exportWaapi', () => {
  it('writes element.animate on offset-distance with the same easing, iterations and turn', async () => {
    const { exportWaapi } = await import('../../src/export/exportWaapi.js');
    const { text, mime, filename } = exportWaapi(
      { doc: doc({ kind: 'eased', duration: 2, easing: 'ease-in' }) },
      { loop: 'pingpong', selector: '#car' },
    );
    expect([mime, filename]).toEqual(['text/javascript', 'cardinal-path.js']);
    expect(text).toContain('const car = document.querySelector("#car");');
    expect(text).toContain(`car.style.offsetPath = "path('${motionPlan(doc()).d}')";`);
    expect(text).toContain(
      `car.animate([{ offsetDistance: '0%' }, { offsetDistance: '100%' }], { duration: 2000, easing: "ease-in", iterations: Infinity, direction: 'alternate', fill: 'none' });`,
    );
    expect(text).toContain("{ offsetRotate: 'reverse', offset: 0.5 }");
    const once = exportWaapi({ doc: doc() }, { loop: 'once' }).text;
    expect(once).toMatch(/iterations: 1, direction: 'normal', fill: 'forwards'/);
    expect(() => exportWaapi({ doc: doc() }, { selector: '<b>' })).toThrow('selector must be a CSS selector');
    const page = exportWaapi({ doc: doc() }, { page: true }).text;
    expect(page).toMatch(/<script type="module">\nconst|<script type="module">\n\/\//);
  });
});

describe('exportSmil', () => {
  it('plays by keyTimes: the easing as a keySpline, reversed for ping-pong’s way back, with the turn', async () => {
    const { exportSmil } = await import('../../src/export/exportSmil.js');
    const eased = exportSmil({ doc: doc({ kind: 'eased', duration: 2, easing: 'ease-in' }) }, { loop: 'pingpong' }).text;
    expect(eased).toContain(
      'dur="4s" begin="0s" repeatCount="indefinite" rotate="auto" calcMode="spline" keyTimes="0;0.5;1" keyPoints="0;1;0" keySplines="0.42 0 1 1;0 0 0.58 1"',
    );
    expect(eased).toContain('type="rotate" values="0;180" keyTimes="0;0.5" calcMode="discrete"');
    expect(eased).toContain('<mpath href="#cps-road"/>');
    expect(eased).not.toContain('paced');
    // An overshoot cannot be a keySpline (its values must be in [0, 1]): linear stops instead.
    const over = exportSmil({ doc: doc({ kind: 'eased', easing: 'cubic-bezier(0.3, 1.6, 0.6, 1)' }) }, { loop: 'once' }).text;
    expect(over).toMatch(/fill="freeze" rotate="auto" calcMode="linear" keyTimes="0;[^"]+;1" keyPoints="0;[^"]+;1"/);
    const keys = exportSmil({ doc: doc({ kind: 'keys' }) }, { loop: 'pingpong' }).text;
    const times = /<animateMotion[^>]*keyTimes="([^"]+)"/.exec(keys)?.[1].split(';').map(Number) ?? [];
    const points = /<animateMotion[^>]*keyPoints="([^"]+)"/.exec(keys)?.[1].split(';').map(Number) ?? [];
    expect(times.length).toBe(points.length);
    expect([times[0], times.at(-1), points[0], points.at(-1)]).toEqual([0, 1, 0, 0]);
    expect(Math.max(...points)).toBe(1);
  });
});

describe('what the motion exports are given beyond the work', () => {
  it.each([
    ['css', { loop: '</style><script>alert(1)</script>' }, 'loop must be "once", "loop" or "pingpong"'],
    ['smil', { size: '48"/><script>' }, 'size must be a number in [4, 1000]'],
    ['gsap', { page: true, url: 'x"></script><script>alert(1)</script>' }, 'url must be an http(s) or relative address'],
    ['anime', { page: true, url: 'javascript:alert(1)' }, 'url must be an http(s) or relative address'],
    ['waapi', { selector: "a'); alert(1); ('" }, 'selector must be a CSS selector'],
    ['gsap', { selector: '.car\nalert(1)' }, 'selector must be a CSS selector'],
  ])('%s refuses %j, naming it, before writing anything', async (format, options, message) => {
    const modules = {
      css: () => import('../../src/export/exportCss.js').then((m) => m.exportCss),
      smil: () => import('../../src/export/exportSmil.js').then((m) => m.exportSmil),
      gsap: () => import('../../src/export/exportGsap.js').then((m) => m.exportGsap),
      anime: () => import('../../src/export/exportAnime.js').then((m) => m.exportAnime),
      waapi: () => import('../../src/export/exportWaapi.js').then((m) => m.exportWaapi),
    };
    const exporter = await modules[format]();
    expect(() => exporter({ doc: doc() }, options)).toThrow(message);
  });

  it('takes a library address that is http(s) or relative', async () => {
    const { exportGsap } = await import('../../src/export/exportGsap.js');
    expect(exportGsap({ doc: doc() }, { page: true, url: './vendor/gsap' }).text).toContain(
      '<script src="./vendor/gsap/gsap.min.js">',
    );
  });
});

describe('the motion page’s stage', () => {
  it('holds the whole curve, where it swings past its points (a closed natural spline)', () => {
    const square = makeDoc(
      [
        { x: 0, y: 0 },
        { x: 1000, y: 0 },
        { x: 1000, y: 1000 },
        { x: 0, y: 1000 },
      ],
      { closed: true, curve: 'natural' },
    );
    const text = exportCss({ doc: square }, { page: true }).text;
    const [, left, top] = /#stage \{ position: relative; left: ([\d.]+)px; top: ([\d.]+)px;/.exec(text) ?? [];
    // The curve reaches x, y = −188 (the points only 0): the stage's origin is that far in, and more.
    expect(Number(left)).toBeGreaterThan(188);
    expect(Number(top)).toBeGreaterThan(188);
  });
});
