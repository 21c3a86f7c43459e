// Tests added after mutation testing (npm run mutate): what readPoints refuses, how its messages
// name the coordinate, and its scratch-buffer contract.
import { describe, expect, it } from 'vitest';
import { readPoints } from '../../src/spline/index.js';

describe('readPoints', () => {
  it('refuses an object that is not a list of points', () => {
    expect(() => readPoints(/** @type {any} */ ({}))).toThrow(TypeError);
    expect(() => readPoints(/** @type {any} */ ({ x: 1, y: 2 }))).toThrow('points must be an array');
    expect(() => readPoints(/** @type {any} */ ({ length: '2' }))).toThrow('points must be an array');
  });

  it('refuses a non-finite x as well as a non-finite y, naming the coordinate', () => {
    expect(() =>
      readPoints([
        { x: 0, y: 0 },
        { x: NaN, y: 1 },
      ]),
    ).toThrow('points[1].x is NaN');
    expect(() => readPoints([{ x: Infinity, y: 1 }])).toThrow('points[0].x is Infinity');
    expect(() => readPoints([{ x: 1, y: -Infinity }])).toThrow('points[0].y is -Infinity');
  });

  it('names a pair’s coordinates by index', () => {
    expect(() =>
      readPoints([
        [0, 0],
        [NaN, 1],
      ]),
    ).toThrow('points[1][0] is NaN');
    expect(() =>
      readPoints([
        [0, 0],
        [1, Infinity],
      ]),
    ).toThrow('points[1][1] is Infinity');
  });

  it('reads an object with x and y as {x, y}, even when it also has a length', () => {
    const p = { x: 3, y: 4, length: 2 };
    expect([...readPoints([p])]).toEqual([3, 4]);
  });

  it('returns the scratch itself when it fits exactly, a view of it when larger, a new array when shorter', () => {
    const points = [
      { x: 1, y: 2 },
      { x: 3, y: 4 },
    ];
    const exact = new Float64Array(4);
    expect(readPoints(points, exact)).toBe(exact);
    expect([...exact]).toEqual([1, 2, 3, 4]);

    const larger = new Float64Array(10).fill(-1);
    const view = readPoints(points, larger);
    expect(view).not.toBe(larger);
    expect(view.buffer).toBe(larger.buffer);
    expect([...view]).toEqual([1, 2, 3, 4]);
    expect([...larger.subarray(4)]).toEqual([-1, -1, -1, -1, -1, -1]);

    const shorter = new Float64Array(2).fill(-1);
    const fresh = readPoints(points, shorter);
    expect(fresh.buffer).not.toBe(shorter.buffer);
    expect([...fresh]).toEqual([1, 2, 3, 4]);
    expect([...shorter]).toEqual([-1, -1]);
  });
});
