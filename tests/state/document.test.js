import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, deserialize, makeDoc, sameDoc, serialize, validateDoc } from '../../src/state/document.js';
import { LIMITS } from '../../src/state/limits.js';
import { DEFAULT_TIMING } from '../../src/state/timingSettings.js';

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
    expect(saved.version).toBe(6);
    const back = deserialize(saved);
    expect(back.doc).toEqual(doc);
    expect(back.view).toEqual(DEFAULT_VIEW);
  });

  it('saves the timing and the points’ own speeds (version 5), and reads them back', () => {
    const timed = makeDoc(
      [
        { x: 1, y: 2, speed: 120 },
        { x: 3, y: 4 },
        { x: 9, y: 4, tension: 0.2, speed: 640 },
      ],
      { timing: { ...DEFAULT_TIMING, kind: 'keys', speed: 300, easing: 'steps(4, jump-none)' } },
    );
    const saved = JSON.parse(JSON.stringify(serialize(timed, DEFAULT_VIEW)));
    expect(saved.timing).toEqual({ ...DEFAULT_TIMING, kind: 'keys', speed: 300, easing: 'steps(4, jump-none)' });
    expect(saved.points[2]).toEqual({ x: 9, y: 4, tension: 0.2, speed: 640 });
    expect(deserialize(saved).doc).toEqual(timed);
    // A file without timing opens at the defaults: the very object, so the opening can tell.
    const { timing: _gone, ...before } = saved;
    expect(deserialize({ ...before, version: 4 }).doc.timing).toBe(DEFAULT_TIMING);
  });

  it.each([
    [{ kind: 'warp' }, 'timing.kind must be one of constant, eased, keys, limits, got "warp"'],
    [{ speed: 0 }, 'timing.speed must be in [10, 1000], got 0'],
    [{ duration: '4' }, 'timing.duration must be a number, got "4"'],
    [{ easing: 'cubic-bezier(2, 0, 1, 1)' }, 'easing: cubic-bezier x1 must be in [0, 1], got 2'],
    [{ maxLateral: -1 }, 'timing.maxLateral must be in [10, 100000], got -1'],
    [{ top: 3 }, 'unknown setting timing.top'],
    ['fast', 'timing must be an object, got "fast"'],
  ])('refuses the timing %j, saying which field and why', (timing, message) => {
    expect(() => validateDoc({ points: [], timing })).toThrow(message);
  });

  it('refuses a point’s own speed out of range, naming the point', () => {
    expect(() => validateDoc({ points: [{ x: 0, y: 0, speed: 5 }] })).toThrow('points[0].speed must be in [10, 1000], got 5');
  });

  it('tells two documents apart by their timing alone', () => {
    const other = makeDoc(doc.points, { ...doc, timing: { ...DEFAULT_TIMING, duration: 5 } });
    expect(sameDoc(doc, other)).toBe(false);
    expect(sameDoc(doc, makeDoc(doc.points, { ...doc, timing: { ...DEFAULT_TIMING } }))).toBe(true);
    const fast = makeDoc([{ ...doc.points[0], speed: 500 }, doc.points[1]], { tension: doc.tension, closed: doc.closed });
    expect(sameDoc(doc, fast)).toBe(false);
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
    [
      { format: 'cardinal-path-studio', version: 7, points: [] },
      'unsupported version 7: this app reads versions 1, 2, 3, 4, 5 and 6',
    ],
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
