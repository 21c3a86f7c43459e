// The implementations the benchmark compares against, each producing the same samples
// (n − 1)·grain + 1 points of an open curve, as far as its API allows.
import { createRequire } from 'node:module';
import { curveCardinal, line } from 'd3-shape';
import { CatmullRomCurve3, Vector3 } from 'three';

const require = createRequire(import.meta.url);
const { getCurvePoints } = require('cardinal-spline-js');

/**
 * The practical ceiling: Horner's rule over coefficients computed beforehand, into a
 * preallocated buffer. Nothing a sampler can do per sample is cheaper than this.
 * @param {Float64Array} coeffs 8 per segment @param {number} segments @param {number} grain
 * @param {Float64Array} out
 */
export function hornerCeiling(coeffs, segments, grain, out) {
  const inv = 1 / grain;
  let w = 0;
  for (let k = 0; k < segments; k++) {
    const o = 8 * k;
    const ax = coeffs[o],
      bx = coeffs[o + 1],
      cx = coeffs[o + 2],
      dx = coeffs[o + 3];
    const ay = coeffs[o + 4],
      by = coeffs[o + 5],
      cy = coeffs[o + 6],
      dy = coeffs[o + 7];
    for (let j = 0; j < grain; j++) {
      const u = j * inv;
      out[w++] = ((ax * u + bx) * u + cx) * u + dx;
      out[w++] = ((ay * u + by) * u + cy) * u + dy;
    }
  }
  out[w++] = coeffs[8 * segments - 8] + coeffs[8 * segments - 7] + coeffs[8 * segments - 6] + coeffs[8 * segments - 5];
  out[w] = coeffs[8 * segments - 4] + coeffs[8 * segments - 3] + coeffs[8 * segments - 2] + coeffs[8 * segments - 1];
  return out;
}

/** cardinal-spline-js: its `tension` is our s = (1 − τ)/2. @param {number[]} flat */
export function cardinalSplineJs(flat, tension, grain) {
  return getCurvePoints(flat, (1 - tension) / 2, grain, false);
}

/**
 * d3-shape's curveCardinal emits Béziers; a context flattens each into `grain` samples.
 * @param {{x: number, y: number}[]} pts @param {number} tension @param {number} grain
 * @param {Float64Array} out
 */
export function d3Flattened(pts, tension, grain, out) {
  let w = 0;
  let x0 = 0,
    y0 = 0;
  const inv = 1 / grain;
  const ctx = {
    moveTo(x, y) {
      x0 = x;
      y0 = y;
    },
    lineTo(x, y) {
      x0 = x;
      y0 = y;
    },
    closePath() {},
    bezierCurveTo(x1, y1, x2, y2, x3, y3) {
      for (let j = 0; j < grain; j++) {
        const t = j * inv,
          s = 1 - t;
        const b0 = s * s * s,
          b1 = 3 * s * s * t,
          b2 = 3 * s * t * t,
          b3 = t * t * t;
        out[w++] = b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3;
        out[w++] = b0 * y0 + b1 * y1 + b2 * y2 + b3 * y3;
      }
      x0 = x3;
      y0 = y3;
    },
  };
  line()
    .x((p) => p.x)
    .y((p) => p.y)
    .curve(curveCardinal.tension(tension))
    .context(/** @type {any} */ (ctx))(pts);
  out[w++] = x0;
  out[w] = y0;
  return out;
}

/** three.js: CatmullRomCurve3 of type 'catmullrom', whose `tension` is our s. */
export function threeGetPoints(vectors, tension, grain) {
  const curve = new CatmullRomCurve3(vectors, false, 'catmullrom', (1 - tension) / 2);
  return curve.getPoints((vectors.length - 1) * grain);
}

/** @param {{x: number, y: number}[]} pts */
export const toVectors = (pts) => pts.map((p) => new Vector3(p.x, p.y, 0));

export { labSpline as labPort } from '../tests/spline/labPort.js';
