// Tests added after mutation testing (npm run mutate): each check of moveSplinePoint and
// setKnotValue on its own, and that a refused edit leaves the spline as it was.
import { describe, expect, it } from 'vitest';
import { buildSpline, moveSplinePoint, setKnotValue } from '../../src/spline/index.js';

const points = () => [
  { x: 0, y: 0 },
  { x: 40, y: 30 },
  { x: 90, y: -10 },
  { x: 140, y: 20 },
];
/** The numbers a spline is made of, to compare before and after. @param {any} s */
const snapshot = (s) => ({ xy: [...s.xy], coeffs: [...s.coeffs], tension: s.knots.tension && [...s.knots.tension] });

describe('moveSplinePoint refuses', () => {
  it.each([
    [-1, 'index must be an integer in [0, 3], got -1'],
    [4, 'index must be an integer in [0, 3], got 4'],
    [1.5, 'index must be an integer in [0, 3], got 1.5'],
    [NaN, 'index must be an integer in [0, 3], got NaN'],
  ])('index %s', (index, message) => {
    const spline = buildSpline(points());
    const before = snapshot(spline);
    expect(() => moveSplinePoint(spline, index, 10, 10)).toThrow(RangeError);
    expect(() => moveSplinePoint(spline, index, 10, 10)).toThrow(message);
    expect(snapshot(spline)).toEqual(before);
  });

  it.each([
    [Infinity, 0, 'x is Infinity'],
    ['5', 0, 'x is 5'],
    [0, NaN, 'y is NaN'],
    [0, -Infinity, 'y is -Infinity'],
    [0, '5', 'y is 5'],
    [0, undefined, 'y is undefined'],
  ])('x = %s, y = %s', (x, y, message) => {
    const spline = buildSpline(points());
    const before = snapshot(spline);
    expect(() => moveSplinePoint(spline, 1, /** @type {any} */ (x), /** @type {any} */ (y))).toThrow(TypeError);
    expect(() => moveSplinePoint(spline, 1, /** @type {any} */ (x), /** @type {any} */ (y))).toThrow(message);
    expect(snapshot(spline)).toEqual(before);
  });

  it('accepts the first and the last index', () => {
    const spline = buildSpline(points());
    expect(moveSplinePoint(spline, 0, 1, 2)).toEqual([0, 1]);
    expect(moveSplinePoint(spline, 3, 150, 25)).toEqual([1, 2]);
    expect([...spline.xy.subarray(0, 2)]).toEqual([1, 2]);
    expect([...spline.xy.subarray(6)]).toEqual([150, 25]);
  });
});

describe('setKnotValue refuses', () => {
  it.each([-1, 4, 0.5])('index %s', (index) => {
    const spline = buildSpline(points());
    expect(() => setKnotValue(spline, index, 'tension', 0.5)).toThrow(`index must be an integer in [0, 3], got ${index}`);
  });

  it.each([
    [-0.01, RangeError],
    [1.01, RangeError],
    [NaN, RangeError],
    ['0.5', RangeError],
  ])('tension %s', (value, type) => {
    const spline = buildSpline(points());
    const before = snapshot(spline);
    expect(() => setKnotValue(spline, 1, 'tension', /** @type {any} */ (value))).toThrow(type);
    expect(() => setKnotValue(spline, 1, 'tension', /** @type {any} */ (value))).toThrow('tension must be a number in [0, 1]');
    expect(snapshot(spline)).toEqual(before);
  });

  it('accepts both ends of [0, 1], and clearing a value nobody set changes nothing', () => {
    const spline = buildSpline(points());
    expect(setKnotValue(spline, 2, 'tension', undefined)).toEqual([]);
    expect(spline.knots.tension).toBeNull();
    // a knot's τ shapes its tangent, which only the two segments meeting there use
    expect(setKnotValue(spline, 1, 'tension', 0)).toEqual([0, 1]);
    expect(setKnotValue(spline, 2, 'tension', 1)).toEqual([1, 2]);
    expect([...(spline.knots.tension ?? [])]).toEqual([NaN, 0, 1, NaN]);
  });
});
