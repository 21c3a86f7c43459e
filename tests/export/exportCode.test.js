// The code exports run against the real libraries (dev dependencies): where a snippet says it is
// exact, its curve is ours to 1e-6 px.
import { createRequire } from 'node:module';
import * as d3 from 'd3-shape';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { codeCardinalSplineJs, codeD3, codeThree } from '../../src/export/exportCode.js';
import { pointOnSegment } from '../../src/spline/evaluate.js';
import { buildSpline, coefficientsToBezier, sampleSpline } from '../../src/spline/index.js';
import { makeDoc } from '../../src/state/document.js';

const require = createRequire(import.meta.url);
const { getCurvePoints } = require('cardinal-spline-js');

/** Runs a snippet: its import line becomes the library given, its exports the result. */
function run(text, library) {
  const body = text
    .split('\n')
    .filter((l) => !l.startsWith('import '))
    .join('\n')
    .replace(/export const (\w+) =/g, 'const $1 = out.$1 =');
  const out = {};
  new Function('lib', 'out', `const { ${Object.keys(library).join(', ')} } = lib;\n${body}`)(library, out);
  return out;
}

const points = [
  { x: 40, y: 300 },
  { x: 180, y: 90 },
  { x: 330, y: 260 },
  { x: 500, y: 110 },
  { x: 640, y: 280 },
];
const maxGap = (a, b) => Math.max(...Array.from(a, (v, i) => Math.abs(v - b[i])));

describe('code for cardinal-spline-js', () => {
  it.each([
    [0.5, false],
    [0, false],
    [0.8, true],
  ])('τ = %f, closed %s: the same samples, exactly', (tension, closed) => {
    const doc = makeDoc(points, { tension, closed, grain: 12 });
    const code = codeCardinalSplineJs(doc);
    expect(code.exact).toBe(true);
    const { samples } = run(code.text, { getCurvePoints });
    const ours = sampleSpline(doc.points, doc);
    // cardinal-spline-js ends a closed curve back at its first point, as ours does
    expect(samples.length).toBe(ours.length);
    // Its output is a Float32Array: the same numbers, each to the float32 nearest (1 ulp: 2⁻²³ relative).
    expect(samples).toBeInstanceOf(Float32Array);
    for (let i = 0; i < ours.length; i++)
      expect(Math.abs(samples[i] - ours[i])).toBeLessThanOrEqual(Math.abs(ours[i]) * 2 ** -23 + 1e-9);
  });

  it('says what differs: reflected ends, α, a point’s own τ', () => {
    expect(codeCardinalSplineJs(makeDoc(points, { ends: 'reflect' })).why).toContain('doubles the end points');
    expect(codeCardinalSplineJs(makeDoc(points, { alpha: 0.5 })).text).toContain('NOT exactly');
    expect(codeCardinalSplineJs(makeDoc(points.map((p, i) => (i === 2 ? { ...p, tension: 0.9 } : p)))).exact).toBe(false);
  });
});

describe('code for three.js', () => {
  it.each([
    [0.5, false],
    [0.2, true],
  ])('τ = %f, closed %s (reflected ends): the same points along each segment, exactly', (tension, closed) => {
    const doc = makeDoc(points, { tension, closed, grain: 10, ends: 'reflect' });
    const code = codeThree(doc);
    expect(code.exact).toBe(true);
    const { curve } = run(code.text, THREE);
    const spline = buildSpline(doc.points, doc);
    let worst = 0;
    for (let k = 0; k < spline.segments; k++) {
      for (const u of [0, 0.25, 0.6, 1]) {
        const p = curve.getPoint((k + u) / spline.segments);
        const q = pointOnSegment(spline.coeffs, k, u);
        worst = Math.max(worst, Math.abs(p.x - q.x), Math.abs(p.y - q.y));
      }
    }
    expect(worst).toBeLessThan(1e-6);
  });

  it('is not exact with duplicated ends, and says so', () => {
    const code = codeThree(makeDoc(points));
    expect(code.exact).toBe(false);
    expect(code.text.split('\n')[0]).toContain('reflects the end points');
  });
});

/** A canvas context that records what d3 draws: every piece as a cubic's three points (a line's repeated). */
function recording() {
  const recorded = [];
  const ctx = {
    moveTo: (x, y) => recorded.push(x, y),
    lineTo: (x, y) => recorded.push(x, y, x, y, x, y),
    bezierCurveTo: (...v) => recorded.push(...v),
    closePath() {},
  };
  return { recorded, ctx };
}

describe('code for d3-shape', () => {
  /** The Bézier control points d3 draws, through a recording context. */
  function drawn(doc) {
    const code = codeD3(doc);
    const { recorded, ctx } = recording();
    const curve = /curve(?:Cardinal|CardinalClosed)\.tension\(([^)]+)\)/.exec(code.text);
    const make = code.text.includes('curveCardinalClosed') ? d3.curveCardinalClosed : d3.curveCardinal;
    d3
      .line()
      .context(ctx)
      .curve(make.tension(Number(curve?.[1])))(doc.points.map((p) => [p.x, p.y]));
    expect(Object.keys(run(code.text, d3))).toEqual(['pathData']);
    return { code, recorded };
  }

  it('closed: the same Bézier segments, exactly', () => {
    const doc = makeDoc(points, { tension: 0.3, closed: true });
    const { code, recorded } = drawn(doc);
    expect(code.exact).toBe(true);
    const bezier = coefficientsToBezier(buildSpline(doc.points, doc));
    // d3 starts its closed curve at the second point: match each of our segments to one of its
    const ours = [];
    for (let i = 0; i < bezier.length; i += 8) ours.push(Array.from(bezier.slice(i + 2, i + 8)));
    const theirs = [];
    for (let i = 2; i + 6 <= recorded.length; i += 6) theirs.push(recorded.slice(i, i + 6));
    for (const seg of ours) expect(Math.min(...theirs.map((t) => maxGap(seg, t)))).toBeLessThan(1e-6);
  });

  it('open: the segments between the first and the last are the same; the comment says the ends differ', () => {
    const doc = makeDoc(points, { tension: 0.5 });
    const { code, recorded } = drawn(doc);
    expect(code.exact).toBe(false);
    expect(code.why).toContain('zero tangent');
    const bezier = coefficientsToBezier(buildSpline(doc.points, doc));
    for (let k = 1; k < points.length - 2; k++) {
      expect(maxGap(bezier.slice(8 * k + 2, 8 * k + 8), recorded.slice(2 + 6 * k, 8 + 6 * k))).toBeLessThan(1e-6);
    }
  });
});

describe('code for d3-shape, the other families', () => {
  /** The Bézier segments d3 draws with the curve the code names, as [x1, y1, x2, y2, x3, y3] each. */
  function drawnSegments(code, doc) {
    const name = /curve(Natural|BasisClosed|Basis)\b/.exec(code.text)?.[0];
    const { recorded, ctx } = recording();
    d3.line().context(ctx).curve(d3[name])(doc.points.map((p) => [p.x, p.y]));
    expect(Object.keys(run(code.text, d3))).toEqual(['pathData']);
    const out = [];
    for (let i = 2; i + 6 <= recorded.length; i += 6) out.push(recorded.slice(i, i + 6));
    return out;
  }
  const ourSegments = (doc) => {
    const bezier = coefficientsToBezier(buildSpline(doc.points, doc));
    const out = [];
    for (let i = 0; i < bezier.length; i += 8) out.push(Array.from(bezier.slice(i + 2, i + 8)));
    return out;
  };

  it('the open natural spline is d3’s curveNatural, segment for segment', () => {
    const doc = makeDoc(points, { curve: 'natural' });
    const code = codeD3(doc);
    expect(code.exact).toBe(true);
    expect(code.text).toContain('curveNatural');
    const theirs = drawnSegments(code, doc);
    ourSegments(doc).forEach((seg, k) => expect(maxGap(seg, theirs[k])).toBeLessThan(1e-9));
  });

  it('the closed B-spline is d3’s curveBasisClosed: the same segments, begun one joint later', () => {
    const doc = makeDoc(points, { curve: 'b-spline', closed: true });
    const code = codeD3(doc);
    expect(code.exact).toBe(true);
    const theirs = drawnSegments(code, doc);
    for (const seg of ourSegments(doc)) expect(Math.min(...theirs.map((t) => maxGap(seg, t)))).toBeLessThan(1e-9);
  });

  it('says what differs where d3 has no such curve: a closed natural spline, an open B-spline', () => {
    expect(codeD3(makeDoc(points, { curve: 'natural', closed: true })).reasons).toEqual(['libraries.why.d3NoClosedNatural']);
    expect(codeD3(makeDoc(points, { curve: 'b-spline' })).reasons).toEqual(['libraries.why.d3BasisEnds']);
    expect(codeThree(makeDoc(points, { curve: 'natural' })).reasons).toContain('libraries.why.family');
  });
});

describe('code for a Kochanek–Bartels curve', () => {
  it('with c = b = 0 everywhere it is the Cardinal: each library draws it exactly (α ignored as the family ignores it)', () => {
    const doc = makeDoc(points, { curve: 'kochanek-bartels', tension: 0.3, closed: true, alpha: 0.5 });
    const code = codeCardinalSplineJs({ ...doc, grain: 12 });
    expect(code.exact).toBe(true);
    const { samples } = run(code.text, { getCurvePoints });
    const ours = sampleSpline(doc.points, { ...doc, grain: 12 });
    for (let i = 0; i < ours.length; i++) expect(Math.abs(samples[i] - ours[i])).toBeLessThan(1e-3);
    expect(codeD3(doc).exact).toBe(true);
    expect(codeD3(doc).text).toContain('curveCardinalClosed');
  });

  it('with any continuity or bias, no library has it: each says so, and d3 does not offer another family', () => {
    const corner = makeDoc(
      points.map((p, i) => (i === 2 ? { ...p, continuity: -1 } : p)),
      { curve: 'kochanek-bartels' },
    );
    for (const make of [codeD3, codeThree, codeCardinalSplineJs]) {
      expect(make(corner).exact).toBe(false);
      expect(make(corner).reasons).toContain('libraries.why.family');
      expect(make(makeDoc(points, { curve: 'kochanek-bartels', bias: 0.2 })).reasons).toContain('libraries.why.family');
    }
    expect(codeD3(corner).text).not.toContain('curveBasis');
  });
});
