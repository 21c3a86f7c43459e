import { describe, expect, it } from 'vitest';
import { splineToBezier, splineToSvgPath } from '../../src/spline/index.js';

describe('splineToSvgPath', () => {
  const pts = [
    [0, 0],
    [30, 0],
    [60, 30],
    [90, 30],
  ];

  it('starts with M, has one C per segment, and carries the Bézier control points', () => {
    const d = splineToSvgPath(pts, { tension: 0.5 });
    expect(d.startsWith('M0,0C')).toBe(true);
    expect(d.match(/C/g)?.length).toBe(3);
    const numbers = d.replace(/[MC]/g, ' ').trim().split(/[ ,]+/).map(Number);
    const b = splineToBezier(pts, { tension: 0.5 });
    const expected = [b[0], b[1]];
    for (let i = 0; i < b.length; i += 8) expected.push(...b.subarray(i + 2, i + 8));
    expect(numbers).toEqual(expected);
  });

  it('ends in Z when closed', () => {
    const d = splineToSvgPath(pts, { closed: true });
    expect(d.endsWith('Z')).toBe(true);
    expect(d.match(/C/g)?.length).toBe(4);
  });

  it('rounds to the digits asked and handles 0 and 1 points', () => {
    expect(
      splineToSvgPath(
        [
          [1 / 3, 2 / 3],
          [1, 1],
        ],
        {},
        2,
      ),
    ).toMatch(/^M0\.33,0\.67C/);
    expect(splineToSvgPath([])).toBe('');
    expect(splineToSvgPath([[5, 6]])).toBe('M5,6');
  });
});
