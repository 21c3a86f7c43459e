// Tests added after mutation testing (npm run mutate): each refusal of validateDoc and
// deserialize by its code and parameters (what the interface translates, see errorText.js),
// and every limit at its edge: the last accepted value and the first refused one.
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_VIEW,
  deserialize,
  FORMAT,
  makeDoc,
  READS_VERSIONS,
  serialize,
  validateDoc,
  validateView,
  VERSION,
} from '../../src/state/document.js';
import { LIMITS } from '../../src/state/limits.js';
import { valueOf } from '../../src/state/userError.js';

/** The UserError `fn` throws. @param {() => unknown} fn */
function thrown(fn) {
  try {
    fn();
  } catch (e) {
    return /** @type {import('../../src/state/userError.js').UserError} */ (e);
  }
  throw new Error('did not throw');
}
/** @param {() => unknown} fn */
const refusal = (fn) => {
  const e = thrown(fn);
  return { name: e.name, code: e.code, params: { ...e.params } };
};
/** n points along a line. @param {number} n */
const line = (n) => Array.from({ length: n }, (_, i) => ({ x: i % 1000, y: Math.floor(i / 1000) }));

describe('validateDoc refuses, with a code and its parameters', () => {
  it('a document that is not a plain object', () => {
    for (const value of [null, [], 'doc', 3]) {
      expect(refusal(() => validateDoc(value))).toEqual({
        name: 'UserError',
        code: 'doc.notObject',
        params: { got: valueOf(value) },
      });
    }
  });

  it('points that are not an array', () => {
    expect(refusal(() => validateDoc({ points: { 0: { x: 1, y: 2 } } })).code).toBe('points.notArray');
  });

  it('a point that is neither {x, y} nor a pair, naming its index', () => {
    for (const p of [[1, 2, 3], [1], 'p', null, 4]) {
      expect(refusal(() => validateDoc({ points: [{ x: 0, y: 0 }, p] }))).toEqual({
        name: 'UserError',
        code: 'point.notPoint',
        params: { index: 1, got: valueOf(p) },
      });
    }
  });

  it('a coordinate that is not a finite number, naming it', () => {
    expect(refusal(() => validateDoc({ points: [{ x: '5', y: 0 }] }))).toEqual({
      name: 'UserError',
      code: 'coord.notFinite',
      params: { where: 'points[0].x', got: valueOf('5') },
    });
    expect(refusal(() => validateDoc({ points: [[0, Infinity]] })).params).toEqual({
      where: 'points[0].y',
      got: valueOf(Infinity),
    });
  });

  it('a coordinate beyond ±maxCoordinate, and not one on it', () => {
    const max = LIMITS.maxCoordinate;
    expect(validateDoc({ points: [{ x: max, y: -max }] }).points[0]).toEqual({ x: max, y: -max });
    expect(refusal(() => validateDoc({ points: [{ x: 0, y: -(max + 0.5) }] }))).toEqual({
      name: 'UserError',
      code: 'coord.outOfRange',
      params: { where: 'points[0].y', value: -(max + 0.5), limit: max },
    });
  });

  it('more than maxPoints points, and not maxPoints', () => {
    expect(validateDoc({ points: line(LIMITS.maxPoints) }).points).toHaveLength(LIMITS.maxPoints);
    expect(refusal(() => validateDoc({ points: line(LIMITS.maxPoints + 1) }))).toEqual({
      name: 'UserError',
      code: 'points.tooMany',
      params: { count: LIMITS.maxPoints + 1, limit: LIMITS.maxPoints },
    });
  });
});

describe('validateDoc, the sample limit', () => {
  // samples = segments · grain + 1, where an open curve of n points has n − 1 segments and a
  // closed one (n ≥ 3) has n. 999 999 = 10 101 · 99: exactly the limit of 1 000 000 samples.
  it('accepts exactly maxSamples samples', () => {
    expect(LIMITS.maxSamples).toBe(1_000_000);
    expect(validateDoc({ points: line(10102), grain: 99 }).points).toHaveLength(10102);
    expect(validateDoc({ points: line(10101), grain: 99, closed: true }).closed).toBe(true);
  });

  it('refuses one more, counting a closed curve’s closing segment', () => {
    expect(refusal(() => validateDoc({ points: line(10001), grain: 100 }))).toEqual({
      name: 'UserError',
      code: 'samples.tooMany',
      params: { points: 10001, grain: 100, samples: 1_000_001, limit: 1_000_000 },
    });
    // 10 000 points: 999 901 samples open, 1 000 001 closed
    expect(validateDoc({ points: line(10000), grain: 100 }).points).toHaveLength(10000);
    expect(refusal(() => validateDoc({ points: line(10000), grain: 100, closed: true })).params.samples).toBe(1_000_001);
  });
});

describe('validateDoc, the settings', () => {
  it('accepts τ and grain at both ends of their ranges', () => {
    for (const tension of [0, 1]) expect(validateDoc({ points: [], tension }).tension).toBe(tension);
    for (const grain of [1, 100]) expect(validateDoc({ points: [], grain }).grain).toBe(grain);
  });

  it.each([
    [{ tension: -0.01 }, 'number.outOfRange', { name: 'tension', label: 'tension.label', min: 0, max: 1, value: -0.01 }],
    [{ tension: 1.01 }, 'number.outOfRange', { name: 'tension', label: 'tension.label', min: 0, max: 1, value: 1.01 }],
    [{ grain: 0 }, 'number.outOfRange', { name: 'grain', label: 'grain.label', min: 1, max: 100, value: 0 }],
    [{ grain: 101 }, 'number.outOfRange', { name: 'grain', label: 'grain.label', min: 1, max: 100, value: 101 }],
    [{ tension: Infinity }, 'number.notNumber', { name: 'tension', label: 'tension.label', got: valueOf(Infinity) }],
    [{ tension: NaN }, 'number.notNumber', { name: 'tension', label: 'tension.label', got: valueOf(NaN) }],
    [{ tension: '0.5' }, 'number.notNumber', { name: 'tension', label: 'tension.label', got: valueOf('0.5') }],
    [{ grain: '20' }, 'number.notNumber', { name: 'grain', label: 'grain.label', got: valueOf('20') }],
  ])('refuses %j as %s', (settings, code, params) => {
    expect(refusal(() => validateDoc({ points: [], ...settings }))).toEqual({ name: 'UserError', code, params });
  });
});

describe('deserialize refuses, with a code and its parameters', () => {
  const file = (extra) => ({ format: FORMAT, version: VERSION, points: [], ...extra });

  it('what is not an object, or not ours', () => {
    expect(refusal(() => deserialize([]))).toEqual({ name: 'UserError', code: 'file.notObject', params: { got: valueOf([]) } });
    expect(refusal(() => deserialize(file({ format: 'svg' })))).toEqual({
      name: 'UserError',
      code: 'file.wrongFormat',
      params: { got: valueOf('svg'), expected: FORMAT },
    });
    // No "format" at all is said as missing, not as "format is nothing".
    expect(refusal(() => deserialize({ version: VERSION, points: [] }))).toEqual({
      name: 'UserError',
      code: 'file.noFormat',
      params: { expected: FORMAT },
    });
  });

  it('a newer version as newer, anything else unreadable as a bad version', () => {
    const reads = READS_VERSIONS.join(', ');
    expect(refusal(() => deserialize(file({ version: VERSION + 1 })))).toEqual({
      name: 'UserError',
      code: 'file.newerVersion',
      params: { version: valueOf(VERSION + 1), reads },
    });
    expect(refusal(() => deserialize(file({ version: VERSION + 0.5 }))).code).toBe('file.newerVersion');
    for (const version of [0, -1, '9', null, undefined]) {
      const e = thrown(() => deserialize(file({ version })));
      expect(e.code).toBe('file.badVersion');
      expect(e.params).toEqual({ version: valueOf(version), reads });
      expect(e.message).not.toContain('newer');
    }
    expect(thrown(() => deserialize(file({ version: VERSION + 1 }))).message).toMatch(/^made by a newer version of the app: /);
  });
});

describe('the view', () => {
  it('keeps every valid display setting through serialize and deserialize', () => {
    const view = Object.fromEntries(
      Object.entries(DEFAULT_VIEW).map(([k, v]) => [k, typeof v === 'boolean' ? !v : v === 'exact' ? 'polyline' : v]),
    );
    const doc = makeDoc([
      { x: 1, y: 2 },
      { x: 3, y: 4 },
    ]);
    expect(serialize(doc, /** @type {any} */ (view)).view).toEqual(view);
    expect(deserialize(JSON.parse(JSON.stringify(serialize(doc, /** @type {any} */ (view))))).view).toEqual(view);
  });

  it('takes drawMode "exact" or "polyline", and the default for anything else', () => {
    expect(validateView({ drawMode: 'polyline' }).drawMode).toBe('polyline');
    expect(validateView({ ...DEFAULT_VIEW, drawMode: 'polyline' }).drawMode).toBe('polyline');
    expect(validateView({ drawMode: 'exact' }).drawMode).toBe('exact');
    expect(validateView({ drawMode: 'fast' }).drawMode).toBe(DEFAULT_VIEW.drawMode);
    expect(validateView({ showCar: 'no', showSamples: 1 })).toEqual(DEFAULT_VIEW);
  });
});
