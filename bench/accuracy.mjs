// Accuracy per cost: a point at a given distance along the path, from our createPath's pointAt
// and from three.js's getPointAt (its arc-length table: 200 divisions of the whole curve by
// default), each against a dense reference, with the queries per second of each.
import { CatmullRomCurve3, Vector3 } from 'three';
import { buildSpline, createPath, xAt, yAt } from '../src/spline/index.js';
import { time } from './time.mjs';

const TENSION = 0.5;
/** 5-point Gauss–Legendre nodes on [−1, 1] and their weights. */
const NODES = [0, -0.5384693101056831, 0.5384693101056831, -0.906179845938664, 0.906179845938664];
const WEIGHTS = [0.5688888888888889, 0.47862867049936647, 0.47862867049936647, 0.23692688505618908, 0.23692688505618908];
/** Subintervals of the reference's composite rule: its error is far below the errors printed. */
const PARTS = 64;

/**
 * The reference, independent of createPath's quadrature: lengths by a composite 5-point
 * Gauss–Legendre rule of PARTS pieces, and the u at a distance by Newton's method on it.
 * @param {{ x: number, y: number }[]} points
 */
function reference(points) {
  const { coeffs, segments } = buildSpline(points, { tension: TENSION, ends: 'reflect' });
  const speed = (/** @type {number} */ o, /** @type {number} */ u) => {
    const dx = (3 * coeffs[o] * u + 2 * coeffs[o + 1]) * u + coeffs[o + 2];
    const dy = (3 * coeffs[o + 4] * u + 2 * coeffs[o + 5]) * u + coeffs[o + 6];
    return Math.hypot(dx, dy);
  };
  const lengthOf = (/** @type {number} */ o, /** @type {number} */ a, /** @type {number} */ b) => {
    let sum = 0;
    const h = (b - a) / PARTS;
    for (let p = 0; p < PARTS; p++) {
      const mid = a + (p + 0.5) * h;
      for (let q = 0; q < 5; q++) sum += WEIGHTS[q] * speed(o, mid + (NODES[q] * h) / 2);
    }
    return (sum * h) / 2;
  };
  const starts = new Float64Array(segments + 1);
  for (let k = 0; k < segments; k++) starts[k + 1] = starts[k] + lengthOf(8 * k, 0, 1);
  return {
    length: starts[segments],
    /** @param {number} d @returns {[number, number]} */
    at(d) {
      let k = 0;
      while (k < segments - 1 && starts[k + 1] <= d) k++;
      const o = 8 * k;
      const r = d - starts[k];
      let u = r / (starts[k + 1] - starts[k]);
      for (let i = 0; i < 30; i++) {
        const step = (lengthOf(o, 0, u) - r) / speed(o, u);
        u = Math.min(1, Math.max(0, u - step));
        if (Math.abs(step) < 1e-15) break;
      }
      return [xAt(coeffs, o, u), yAt(coeffs, o, u)];
    },
  };
}

/**
 * Prints, for paths of several sizes, each method's largest position error over evenly spread
 * distances and its queries per second.
 * @param {(n: number) => { x: number, y: number }[]} makePath
 */
export function benchAccuracy(makePath) {
  console.log('\nA point at a distance: error against a dense reference (px), and M queries/s (random distances)');
  for (const n of [10, 100, 1000]) {
    const points = makePath(n);
    const ref = reference(points);
    const ours = createPath(points, { tension: TENSION, ends: 'reflect' });
    const three = new CatmullRomCurve3(
      points.map((p) => new Vector3(p.x, p.y, 0)),
      false,
      'catmullrom',
      (1 - TENSION) / 2,
    );
    const fine = new CatmullRomCurve3(three.points, false, 'catmullrom', (1 - TENSION) / 2);
    fine.arcLengthDivisions = 200 * n;
    const probes = 500;
    const ds = Float64Array.from({ length: probes }, (_, i) => ((i + 0.5) / probes) * ref.length);
    const probe = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
    const v = new Vector3();
    const errors = { ours: 0, three: 0, fine: 0 };
    for (const d of ds) {
      const [x, y] = ref.at(d);
      ours.pointAt(d, probe);
      errors.ours = Math.max(errors.ours, Math.hypot(probe.x - x, probe.y - y));
      three.getPointAt(d / ref.length, v);
      errors.three = Math.max(errors.three, Math.hypot(v.x - x, v.y - y));
      fine.getPointAt(d / ref.length, v);
      errors.fine = Math.max(errors.fine, Math.hypot(v.x - x, v.y - y));
    }
    const queries = 20000;
    const random = Float64Array.from({ length: queries }, (_, i) => (((i * 7919) % queries) / queries) * ref.length);
    const rate = (/** @type {(d: number) => void} */ fn) => {
      const sec = time(() => {
        for (let i = 0; i < queries; i++) fn(random[i]);
      });
      return queries / sec / 1e6;
    };
    const ourRate = rate((d) => ours.pointAt(d, probe));
    const threeRate = rate((d) => three.getPointAt(d / ref.length, v));
    const fineRate = rate((d) => fine.getPointAt(d / ref.length, v));
    console.log(
      `N=${n} (${ref.length.toFixed(0)} px): pointAt ${errors.ours.toExponential(1)} px, ${ourRate.toFixed(2)} M/s | ` +
        `three.js getPointAt (200 divisions) ${errors.three.toExponential(1)} px, ${threeRate.toFixed(2)} M/s | ` +
        `three.js, ${200 * n} divisions ${errors.fine.toExponential(1)} px, ${fineRate.toFixed(2)} M/s`,
    );
  }
}
