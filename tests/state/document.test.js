import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, deserialize, makeDoc, sameDoc, serialize, validateDoc } from '../../src/state/document.js';
import { LIMITS } from '../../src/state/limits.js';

describe('document', () => {
  const doc = makeDoc(
    [
      { x: 1, y: 2 },
      { x: 3, y: 4 },
    ],
    { tension: 0.3, closed: true },
  );

  it('round-trips through the saved form', () => {
    const saved = JSON.parse(JSON.stringify(serialize(doc, DEFAULT_VIEW)));
    expect(saved.format).toBe('cardinal-path-studio');
    expect(saved.version).toBe(4);
    const back = deserialize(saved);
    expect(back.doc).toEqual(doc);
    expect(back.view).toEqual(DEFAULT_VIEW);
  });

  it('still opens version 1 files, with the view fields that came later at their defaults', () => {
    const v1 = { format: 'cardinal-path-studio', version: 1, points: [{ x: 1, y: 2 }], view: { showSamples: true } };
    const { view } = deserialize(v1);
    expect(view).toEqual({ ...DEFAULT_VIEW, showSamples: true, showNumbers: false });
  });

  it.each([
    [null, 'expected a JSON object'],
    [[1, 2], 'expected a JSON object'],
    [{ format: 'other', version: 1 }, '"format" is "other"'],
    [{ format: 'cardinal-path-studio', version: 5, points: [] }, 'unsupported version 5: this app reads versions 1, 2, 3 and 4'],
    [{ format: 'cardinal-path-studio', version: 1 }, 'points must be an array, got nothing'],
    [
      { format: 'cardinal-path-studio', version: 1, points: [{ x: 1, y: 'abc' }] },
      'points[0].y is not a finite number (got "abc")',
    ],
    [{ format: 'cardinal-path-studio', version: 1, points: [{ x: 1e308, y: 0 }] }, 'points[0].x is 1e+308, outside ±1000000'],
    [{ format: 'cardinal-path-studio', version: 1, points: [5] }, 'points[0] must be {x, y}, got 5'],
    [{ format: 'cardinal-path-studio', version: 1, points: [], grain: 2.5 }, 'grain must be a whole number'],
    [{ format: 'cardinal-path-studio', version: 1, points: [], ends: 'x' }, 'ends must be "duplicate" or "reflect"'],
    [
      { format: 'cardinal-path-studio', version: 1, points: [], alpha: 0.3 },
      'alpha must be 0 (uniform), 0.5 (centripetal) or 1 (chordal), got 0.3',
    ],
    [{ format: 'cardinal-path-studio', version: 1, points: [], closed: 'yes' }, 'closed must be true or false'],
  ])('rejects %j with a message saying what is wrong', (value, message) => {
    expect(() => deserialize(value)).toThrow(message);
  });

  it('tells two documents apart by a point’s own τ alone', () => {
    const a = makeDoc([
      { x: 1, y: 2 },
      { x: 3, y: 4 },
    ]);
    const b = makeDoc([
      { x: 1, y: 2 },
      { x: 3, y: 4, tension: 0.2 },
    ]);
    expect(sameDoc(a, b)).toBe(false);
    expect(
      sameDoc(
        b,
        makeDoc([
          { x: 1, y: 2 },
          { x: 3, y: 4, tension: 0.2 },
        ]),
      ),
    ).toBe(true);
    expect(sameDoc(a, makeDoc(a.points, { curve: 'cardinal' }))).toBe(true);
  });

  it('enforces the point and sample limits', () => {
    const many = Array.from({ length: LIMITS.maxPoints + 1 }, (_, i) => ({ x: i, y: 0 }));
    expect(() => validateDoc({ points: many })).toThrow(
      `too many points: ${LIMITS.maxPoints + 1}, the limit is ${LIMITS.maxPoints}`,
    );
    const dense = Array.from({ length: 15000 }, (_, i) => ({ x: i, y: 0 }));
    expect(() => validateDoc({ points: dense, grain: 100 })).toThrow('the limit is 1000000');
  });

  it('accepts [x, y] pairs and fills missing settings with the defaults', () => {
    expect(validateDoc({ points: [[1, 2]] })).toEqual(makeDoc([{ x: 1, y: 2 }]));
  });
});
