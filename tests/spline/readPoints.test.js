import { describe, expect, it } from 'vitest';
import { readPoints } from '../../src/spline/index.js';

describe('readPoints', () => {
  it('accepts {x, y} objects and [x, y] pairs, mixed', () => {
    expect(Array.from(readPoints([{ x: 1, y: 2 }, [3, 4]]))).toEqual([1, 2, 3, 4]);
  });

  it('never mutates its input', () => {
    const pts = Object.freeze([Object.freeze({ x: 1, y: 2 }), Object.freeze([3, 4])]);
    expect(() => readPoints(pts)).not.toThrow();
  });

  it('reuses a scratch buffer that is large enough', () => {
    const scratch = new Float64Array(10);
    const xy = readPoints([[1, 2]], scratch);
    expect(xy.buffer).toBe(scratch.buffer);
    expect(xy.length).toBe(2);
  });

  it.each([
    [
      [
        { x: 0, y: 0 },
        { x: 1, y: 1 },
        { x: 2, y: 2 },
        { x: 3, y: NaN },
      ],
      'points[3].y is NaN',
    ],
    [[{ x: Infinity, y: 0 }], 'points[0].x is Infinity'],
    [
      [
        [0, 0],
        [1, '2'],
      ],
      'points[1][1] must be a finite number, got "2"',
    ],
    [[{ x: 1 }], 'points[0].y must be a finite number, got nothing'],
    [[null], 'points[0] must be {x, y} or [x, y], got null'],
    [[5], 'points[0] must be {x, y} or [x, y], got 5'],
  ])('names the offending place: %j', (pts, message) => {
    expect(() => readPoints(pts)).toThrow(TypeError);
    expect(() => readPoints(pts)).toThrow(message);
  });

  it('rejects a non-array', () => {
    expect(() => readPoints(/** @type {any} */ ('abc'))).toThrow('points must be an array');
    expect(() => readPoints(/** @type {any} */ (null))).toThrow('got null');
  });
});
