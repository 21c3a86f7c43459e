import { pointOnSegment, STRIDE, tangentOnSegment } from '../spline/index.js';
import { checkMotionOptions, curveBounds, motionPlan, num } from './motionPlan.js';

/** Where an exported page loads lottie-web from: written at the top of the page, for the user to change. */
export const LOTTIE_URL = 'https://cdn.jsdelivr.net/npm/lottie-web@5.13.0/build/player/lottie.min.js';

/** The longest keyframe span, px: see shorten(). */
const SPAN = 40;
/** The most a keyed heading turns between keys, degrees: linear between them, within 1° of the path's. */
const HEADING_STEP = 2;

/**
 * The car's motion as a Lottie animation (bodymovin JSON, as lottie-web and After Effects read
 * it): a shape layer for the car, auto-oriented, whose position keyframes sit at the control
 * points and wherever the piecewise-linear progress bends, each span carrying the exact Bézier
 * of its stretch of the path as spatial tangents and a linear ease in time; and a shape layer
 * for the road. The frame rate is as near 60 as makes the pass a whole number of frames, so a
 * player's loop starts over exactly. Ping-pong is both passes in one animation (the car faces
 * its way back by itself, auto-orient following its travel); loop or once is the player's
 * setting, which the page sets.
 * @param {{ doc: import('../state/document.js').Doc }} work
 * @param {import('./exportCss.js').MotionOptions & { url?: string }} [options] page: a page
 *   that plays it with lottie-web (loaded from url); otherwise the JSON
 * @returns {{ filename: string, mime: string, text: string }}
 */
export function exportLottie({ doc }, options = {}) {
  const { size } = checkMotionOptions(options);
  const plan = motionPlan(doc, { loop: options.loop });
  // A player clips to the composition: it holds the whole curve and the car on it.
  const b = curveBounds(plan, size, doc.points);
  // The composition's origin: the world's, shifted in so that negative coordinates show.
  const off = { x: b.pad - Math.min(0, b.minX), y: b.pad - Math.min(0, b.minY) };
  const w = Math.ceil(off.x + Math.max(0, b.maxX) + b.pad);
  const h = Math.ceil(off.y + Math.max(0, b.maxY) + b.pad);
  const animation = lottieAnimation(plan, { off, w, h, size });
  if (!options.page) {
    return { filename: 'cardinal-path.lottie.json', mime: 'application/json', text: JSON.stringify(animation) };
  }
  return { filename: 'cardinal-path.lottie.html', mime: 'text/html', text: lottiePage(animation, plan, off, options) };
}

/**
 * @param {ReturnType<typeof motionPlan>} plan
 * @param {{ off: { x: number, y: number }, w: number, h: number, size: number }} frame
 */
function lottieAnimation(plan, { off, w, h, size }) {
  const passes = plan.loop === 'pingpong' ? 2 : 1;
  const T = plan.duration;
  // As near 60 fps as makes a pass whole frames (exactly 60 when it already is, to rounding).
  const frames = T > 0 ? Math.max(1, Math.ceil(T * 60 - 1e-9)) : 1;
  const fr = T > 0 ? frames / T : 60;
  // A player shows frames [ip, op) and, playing once, stops on op − 1: one more frame there holds
  // the end; looping, frame op is frame 0 of the next pass.
  const op = passes * frames + (plan.loop === 'once' ? 1 : 0);
  const motion = T > 0 && plan.length > 0 ? carKeys(plan, off, fr, passes) : still(plan, off);
  const layer = (/** @type {number} */ ind, /** @type {string} */ name, /** @type {object[]} */ shapes, ks = {}) => ({
    ddd: 0,
    ind,
    ty: 4,
    nm: name,
    ln: name,
    sr: 1,
    ks: { o: fixed(100), r: fixed(0), p: fixed([0, 0]), a: fixed([0, 0]), s: fixed([100, 100]), ...ks },
    ao: 0,
    shapes,
    ip: 0,
    op,
    st: 0,
    bm: 0,
  });
  const car = { ...layer(1, 'follower', carShapes(size), motion.ks), ao: motion.ao };
  const road = plan.path.spline.segments > 0 ? [layer(2, 'road', [roadShape(plan, off)])] : [];
  return { v: '5.12.0', nm: 'Cardinal Path Studio: motion', fr, ip: 0, op, w, h, ddd: 0, assets: [], layers: [car, ...road] };
}

/** A property that does not change. @param {unknown} k */
const fixed = (k) => ({ a: 0, k });

/** Keyframe values to 1e-4 px (or degree): far below what shows, and a file a fraction of the size. @param {number} v */
const round = (v) => Math.round(v * 1e4) / 1e4;

/**
 * The car's keyframes: position at the progress stops, split again where they cross a control
 * point or a turning point of x or y, so that each span lies on one segment, carries its exact
 * Bézier and runs one way in x and in y (lottie-web straightens a span whose handles lie along
 * its chord). The car faces its way by auto-orient; where auto-orient would turn it wrong (it
 * faces the car from how it moved in the last hundredth of a frame: +x while it waits, along the
 * chord of a jump, backwards where the progress turns back) the heading is keyed instead.
 * @param {ReturnType<typeof motionPlan>} plan @param {{ x: number, y: number }} off
 * @param {number} fr frames a second @param {number} passes 2 for ping-pong (the way back mirrored)
 * @returns {{ ao: 0 | 1, ks: Record<string, unknown> }}
 */
function carKeys(plan, off, fr, passes) {
  const { path, duration: T } = plan;
  const marks = splitMarks(plan);
  // Ping-pong's turn is between its passes, so it keeps its waits (see trimWaits).
  let out = shorten(passes === 2 ? marks : trimWaits(marks), path, 0);
  const keyed = needsHeading(out, T, fr);
  if (keyed) out = shorten(out, path, HEADING_STEP);
  if (passes === 2) {
    for (let i = out.length - 2; i >= 0; i--) out.push({ t: 2 * T - out[i].t, d: out[i].d });
  }
  const p = { a: 1, k: out.map((m, i) => positionKey(path, out, i, off, fr)) };
  if (!keyed) return { ao: 1, ks: { p } };
  return { ao: 0, ks: { p, r: { a: 1, k: headingKeys(path, out, fr, T) } } };
}

/**
 * The progress stops as marks (time s, distance px), with a mark wherever a stop's stretch
 * crosses a control point or a turning point of x or y (where it crosses, linearly in time: the
 * progress is linear between stops).
 * @param {ReturnType<typeof motionPlan>} plan
 */
function splitMarks(plan) {
  const { path, duration: T } = plan;
  const L = path.length;
  const { t, d } = plan.progress();
  const breaks = breakDistances(path);
  /** @type {{ t: number, d: number }[]} */
  const marks = [{ t: 0, d: d[0] * L }];
  for (let i = 1; i < t.length; i++) {
    const [d0, d1] = [d[i - 1] * L, d[i] * L];
    const [lo, hi] = [Math.min(d0, d1) + 1e-9, Math.max(d0, d1) - 1e-9];
    // The breaks are sorted: those inside the stretch from a binary search, not a scan.
    const crossed = [];
    for (let k = lowerBound(breaks, lo); k < breaks.length && breaks[k] < hi; k++) crossed.push(breaks[k]);
    if (d1 < d0) crossed.reverse();
    for (const k of crossed) marks.push({ t: (t[i - 1] + ((t[i] - t[i - 1]) * (k - d0)) / (d1 - d0)) * T, d: k });
    marks.push({ t: t[i] * T, d: d1 });
  }
  return marks;
}

/**
 * Where spans must end: the control points and, inside each segment, where x′(u) or y′(u) is 0.
 * @param {import('../spline/createPath.js').Path} path
 * @returns {number[]} distances, px, ascending
 */
function breakDistances(path) {
  const { coeffs, segments } = path.spline;
  const out = [];
  for (let k = 0; k < segments; k++) {
    out.push(path.distanceAt(k, 0));
    for (const axis of [0, 1]) {
      const o = STRIDE * k + 4 * axis;
      // P′(u) = 3a u² + 2b u + c for this axis's a u³ + b u² + c u + d.
      for (const u of quadraticRoots(3 * coeffs[o], 2 * coeffs[o + 1], coeffs[o + 2])) out.push(path.distanceAt(k, u));
    }
  }
  out.push(path.length);
  return out.sort((a, b) => a - b);
}

/** The roots of a u² + b u + c strictly inside (0, 1). @param {number} a @param {number} b @param {number} c */
function quadraticRoots(a, b, c) {
  const scale = Math.abs(a) + Math.abs(b) + Math.abs(c);
  if (!(scale > 0)) return [];
  let roots;
  if (Math.abs(a) < 1e-12 * scale) roots = Math.abs(b) < 1e-12 * scale ? [] : [-c / b];
  else {
    const disc = b * b - 4 * a * c;
    roots = disc < 0 ? [] : [(-b - Math.sqrt(disc)) / (2 * a), (-b + Math.sqrt(disc)) / (2 * a)];
  }
  return roots.filter((u) => u > 1e-9 && u < 1 - 1e-9);
}

/** The first index whose value is ≥ x, in an ascending list. @param {number[]} list @param {number} x */
function lowerBound(list, x) {
  let lo = 0;
  let hi = list.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (list[mid] < x) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/**
 * Whether auto-orient would turn the car wrong: a wait between keys (it faces +x), a jump (it
 * faces along the chord of what it crossed within a hundredth of a frame), or a pass whose
 * progress turns back (it faces the way the car moves; the app's car faces along the path).
 * @param {{ t: number, d: number }[]} marks one pass @param {number} T s @param {number} fr
 */
function needsHeading(marks, T, fr) {
  let way = 0;
  for (let i = 1; i < marks.length; i++) {
    const dd = marks[i].d - marks[i - 1].d;
    const dt = marks[i].t - marks[i - 1].t;
    // A wait; or a jump: more than half a pixel in less than a tenth of a frame.
    if (Math.abs(dd) < 1e-9 ? dt > 1e-9 * T : dt * fr < 0.1 && Math.abs(dd) > 0.5) return true;
    const sign = Math.sign(dd);
    if (sign !== 0 && way !== 0 && sign !== way) return true;
    if (sign !== 0) way = sign;
  }
  return false;
}

/**
 * A position keyframe: the point, and the handles of the span to the next key (none for the
 * last; a hold where the car waits).
 * @param {import('../spline/createPath.js').Path} path @param {{ t: number, d: number }[]} out
 * @param {number} i @param {{ x: number, y: number }} off @param {number} fr
 */
function positionKey(path, out, i, off, fr) {
  const m = out[i];
  const at = place(path, m.d, off);
  const t = m.t * fr;
  if (i === out.length - 1) return { t, s: at };
  const next = out[i + 1];
  if (Math.abs(next.d - m.d) < 1e-9) return { t, s: at, h: 1 };
  const [c1, c2] = span(path, m.d, next.d);
  return { t, s: at, o: { x: 0, y: 0 }, i: { x: 1, y: 1 }, to: [round(c1.x), round(c1.y)], ti: [round(c2.x), round(c2.y)] };
}

/**
 * The heading as rotation keys, degrees clockwise, unwrapped so that it never spins the long way:
 * the path's own heading at each mark, turned round on ping-pong's way back (after T).
 * @param {import('../spline/createPath.js').Path} path @param {{ t: number, d: number }[]} out
 * @param {number} fr @param {number} T s
 */
function headingKeys(path, out, fr, T) {
  let last = NaN;
  const key = (/** @type {number} */ t, /** @type {number} */ raw, hold = false) => {
    last = Number.isNaN(last) ? raw : last + ((((raw - last) % 360) + 540) % 360) - 180;
    const k = { t: t * fr, s: [round(last)], o: { x: [0], y: [0] }, i: { x: [1], y: [1] } };
    return hold ? { ...k, h: 1 } : k;
  };
  return out.flatMap((m, i) => {
    const raw = (path.pointAt(m.d).angle * 180) / Math.PI;
    // Ping-pong's turn: the car turns round at once, not over the wait that follows.
    if (Math.abs(m.t - T) < 1e-9 && i < out.length - 1) return [key(m.t, raw, true), key(m.t, raw + 180)];
    return [key(m.t, raw + (m.t > T + 1e-9 ? 180 : 0))];
  });
}

/** The turn from heading x to heading y, radians in [0, π]. @param {number} x @param {number} y */
const turn = (x, y) => Math.abs(Math.atan2(Math.sin(y - x), Math.cos(y - x)));

/**
 * Spans no longer than SPAN and, when the heading is keyed, turning no more than `step` degrees:
 * a player walks each span's Bézier as a polyline of a fixed number of pieces (150 in
 * lottie-web) and auto-orient faces along the piece it is on, so a long span would turn the car
 * in steps; a keyed heading goes linearly between keys. Between marks the progress is linear,
 * so the marks between are exact.
 * @param {{ t: number, d: number }[]} marks
 * @param {import('../spline/createPath.js').Path} path
 * @param {number} step degrees, 0 for no limit
 */
function shorten(marks, path, step) {
  const out = [marks[0]];
  const heading = (/** @type {number} */ d) => path.pointAt(d).angle;
  const limit = (step * Math.PI) / 180;
  /** Halves a stretch until its heading turns no more than the step (a tight turn is not even). */
  const bisect = (/** @type {{ t: number, d: number }} */ a, /** @type {{ t: number, d: number }} */ b, depth = 0) => {
    const m = { t: (a.t + b.t) / 2, d: (a.d + b.d) / 2 };
    const [ha, hm, hb] = [heading(a.d), heading(m.d), heading(b.d)];
    if (depth < 16 && Math.max(turn(ha, hb), turn(ha, hm) + turn(hm, hb)) > limit) {
      bisect(a, m, depth + 1);
      bisect(m, b, depth + 1);
    } else out.push(b);
  };
  for (let i = 1; i < marks.length; i++) {
    const [a, b] = [marks[i - 1], marks[i]];
    const n = Math.ceil(Math.abs(b.d - a.d) / SPAN);
    let from = a;
    for (let j = 1; j <= n; j++) {
      const to = j === n ? b : { t: a.t + ((b.t - a.t) * j) / n, d: a.d + ((b.d - a.d) * j) / n };
      if (step > 0 && to.d !== from.d) bisect(from, to);
      else out.push(to);
      from = to;
    }
    if (n === 0) out.push(b);
  }
  return out;
}

/**
 * A wait at the start or the end of a single pass (an easing that overshoots) is left to the
 * player: before its first keyframe and after its last it holds the car there, facing along the
 * first or last span, as the app's car faces along the path. (A wait between keyframes has its
 * heading keyed: see needsHeading.)
 * @param {{ t: number, d: number }[]} marks
 */
function trimWaits(marks) {
  // A wait is one span, from its first mark to its last: the marks between say nothing more.
  const out = marks.filter((m, i) => i === 0 || i === marks.length - 1 || !(m.d === marks[i - 1].d && m.d === marks[i + 1].d));
  if (out.length > 2 && out[0].d === out[1].d) out.shift();
  if (out.length > 2 && out[out.length - 1].d === out[out.length - 2].d) out.pop();
  return out;
}

/**
 * A path that does not move: the car where it stands, facing along the path (a player does not
 * play a property of one keyframe, so none is keyed).
 * @param {ReturnType<typeof motionPlan>} plan @param {{ x: number, y: number }} off
 * @returns {{ ao: 0 | 1, ks: Record<string, unknown> }}
 */
function still(plan, off) {
  const p = plan.path.pointAt(0);
  const at = Number.isFinite(p.x) ? place(plan.path, 0, off) : [off.x, off.y];
  return { ao: 0, ks: { p: fixed(at), r: fixed(round(((p.angle || 0) * 180) / Math.PI)) } };
}

/**
 * A distance along the path as a point in the composition.
 * @param {import('../spline/createPath.js').Path} path @param {number} distance px @param {{ x: number, y: number }} off
 */
function place(path, distance, off) {
  const p = path.pointAt(distance);
  return [round(p.x + off.x), round(p.y + off.y)];
}

/**
 * The Bézier handles of the stretch of path from distance a to b (either way), relative to its
 * ends as Lottie's `to` and `ti` are: the sub-curve of its segment on [u(a), u(b)], whose handles
 * are the end tangents times (u(b) − u(a))/3.
 * @param {import('../spline/createPath.js').Path} path @param {number} a @param {number} b px
 * @returns {[{ x: number, y: number }, { x: number, y: number }]}
 */
function span(path, a, b) {
  const k = path.pointAt((a + b) / 2).segment;
  const u = (/** @type {number} */ d) => {
    const p = path.pointAt(d);
    return p.segment === k ? p.u : p.segment < k ? 0 : 1;
  };
  const [u0, u1] = [u(a), u(b)];
  const { coeffs } = path.spline;
  const t0 = tangentOnSegment(coeffs, k, u0);
  const t1 = tangentOnSegment(coeffs, k, u1);
  const f = (u1 - u0) / 3;
  return [
    { x: t0.x * f, y: t0.y * f },
    { x: -t1.x * f, y: -t1.y * f },
  ];
}

/**
 * The road as a Lottie path: the control points as vertices, the exact Bézier handles as their
 * in and out tangents, closed when the curve is, with the app's blue stroke.
 * @param {ReturnType<typeof motionPlan>} plan @param {{ x: number, y: number }} off
 */
function roadShape(plan, off) {
  const { spline } = plan.path;
  const { coeffs, segments, closed } = spline;
  const count = closed ? segments : segments + 1;
  /** @type {number[][]} */
  const v = [];
  const ins = Array.from({ length: count }, () => [0, 0]);
  const outs = Array.from({ length: count }, () => [0, 0]);
  for (let k = 0; k < count; k++) {
    const p = k < segments ? pointOnSegment(coeffs, k, 0) : pointOnSegment(coeffs, segments - 1, 1);
    v.push([p.x + off.x, p.y + off.y]);
  }
  for (let k = 0; k < segments; k++) {
    const m0 = tangentOnSegment(coeffs, k, 0);
    const m1 = tangentOnSegment(coeffs, k, 1);
    outs[k] = [m0.x / 3, m0.y / 3];
    ins[(k + 1) % count] = [-m1.x / 3, -m1.y / 3];
  }
  const path = { ty: 'sh', ks: fixed({ c: closed, v, i: ins, o: outs }) };
  const stroke = { ty: 'st', c: fixed([0.114, 0.306, 0.847, 1]), o: fixed(100), w: fixed(3), lc: 2, lj: 2 };
  return group([path, stroke]);
}

/**
 * The car as Lottie shapes, front towards +x and its centre at the layer's origin, drawn as the
 * app's car is: a body, a windscreen, four wheels.
 * @param {number} length px (the height is half)
 */
function carShapes(length) {
  const k = length / 96;
  /** @param {number} x @param {number} y @param {number} w @param {number} h @param {number} r @param {number[]} rgb */
  const rect = (x, y, w, h, r, rgb, stroke = false) =>
    group([
      { ty: 'rc', d: 1, p: fixed([x * k, y * k]), s: fixed([w * k, h * k]), r: fixed(r * k) },
      ...(stroke ? [{ ty: 'st', c: fixed([0.498, 0.114, 0.114, 1]), o: fixed(100), w: fixed(2 * k), lc: 2, lj: 2 }] : []),
      { ty: 'fl', c: fixed([...rgb, 1]), o: fixed(100), r: 1 },
    ]);
  const tyre = [0.067, 0.094, 0.153];
  // First drawn on top: the windscreen over the body over the wheels.
  return [
    rect(19, 0, 14, 24, 5, [0.749, 0.859, 0.996]),
    rect(1.5, 0, 87, 34, 8, [0.882, 0.114, 0.282], true),
    ...[
      [-30, -17.5],
      [24, -17.5],
      [-30, 17.5],
      [24, 17.5],
    ].map(([x, y]) => rect(x, y, 16, 7, 2, tyre)),
  ];
}

/** A shape group with its transform (Lottie requires one, last). @param {object[]} items */
function group(items) {
  const tr = { ty: 'tr', p: fixed([0, 0]), a: fixed([0, 0]), s: fixed([100, 100]), r: fixed(0), o: fixed(100) };
  return { ty: 'gr', it: [...items, tr] };
}

/**
 * A page that plays the animation with lottie-web from `file://`: the stage's CSS px are world
 * units, the player's container the composition, shifted so the world's origin is the stage's
 * corner. The player is `window.cpsLottie`, so a script can seek it.
 * @param {object} animation @param {ReturnType<typeof motionPlan>} plan
 * @param {{ x: number, y: number }} off @param {{ url?: string, responsive?: boolean }} options
 *   responsive: the player's container as wide as the page, the world's origin marked by #origin
 */
function lottiePage(animation, plan, off, options) {
  const { w, h } = /** @type {{ w: number, h: number }} */ (animation);
  // In a <script>, "</" could end it: the JSON's text has none but a name could; escaped anyway.
  const data = JSON.stringify(animation).replace(/</g, '\\u003c');
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<!-- lottie-web: change this address to load it from elsewhere -->
<script src="${options.url ?? LOTTIE_URL}"></script>
<title>Cardinal Path Studio: motion (Lottie)</title>
<style>
body { margin: 0; background: #fbfaf7; }
${
  options.responsive
    ? `#lottie { position: relative; width: 100%; aspect-ratio: ${w} / ${h}; }
#origin { position: absolute; left: ${num((100 * off.x) / w)}%; top: ${num((100 * off.y) / h)}%; }`
    : `#stage { position: relative; left: ${num(off.x)}px; top: ${num(off.y)}px; }
#lottie { position: absolute; left: ${num(-off.x)}px; top: ${num(-off.y)}px; width: ${w}px; height: ${h}px; }`
}
</style>
</head>
<body>
${
  options.responsive
    ? `<div id="lottie" data-world-width="${w}"><div id="origin"></div></div>`
    : '<div id="stage"><div id="lottie"></div></div>'
}
<script>
// Cardinal Path Studio: the car's motion as Lottie, one pass in ${num(plan.duration)} s, ${plan.loop}.
window.cpsLottie = lottie.loadAnimation({
  container: document.getElementById('lottie'),
  renderer: 'svg',
  loop: ${plan.loop !== 'once'},
  autoplay: true,
  animationData: ${data},
});
</script>
</body>
</html>
`;
}
