// Tests added after mutation testing (npm run mutate): resolveOptions' cache of the last result
// (never stale, never a way around validation), the ends of every range, and orList's wording.
import { describe, expect, it } from 'vitest';
import { DEFAULTS, resolveOptions } from '../../src/spline/index.js';
import { orList } from '../../src/spline/resolveOptions.js';

describe('resolveOptions, the last result again', () => {
  it('for equal options, and a fresh one as soon as any option differs', () => {
    const a = resolveOptions({ tension: 0.2, grain: 7 });
    expect(resolveOptions({ tension: 0.2, grain: 7, speed: 1 })).toBe(a);
    const b = resolveOptions({ tension: 0.3, grain: 7 });
    expect(b).toEqual({ ...DEFAULTS, tension: 0.3, grain: 7 });
    expect(resolveOptions({ tension: 0.3, grain: 8 }).grain).toBe(8);
    expect(resolveOptions({ tension: 0.3, grain: 8, alpha: 1 }).alpha).toBe(1);
    expect(resolveOptions({ tension: 0.3, grain: 8, alpha: 1, ends: 'reflect' }).ends).toBe('reflect');
    expect(resolveOptions({ tension: 0.3, grain: 8, alpha: 1, ends: 'reflect', closed: true }).closed).toBe(true);
  });

  it('but never for something that is not an object, whatever came before', () => {
    expect(resolveOptions({})).toBe(DEFAULTS);
    expect(() => resolveOptions(/** @type {any} */ ('fast'))).toThrow('options must be an object, got "fast"');
    expect(() => resolveOptions(/** @type {any} */ (5))).toThrow(TypeError);
  });

  it('is DEFAULTS itself when every given value is the default, a frozen copy otherwise', () => {
    expect(resolveOptions({ tension: DEFAULTS.tension, grain: DEFAULTS.grain, closed: false })).toBe(DEFAULTS);
    const other = resolveOptions({ closed: true });
    expect(other).not.toBe(DEFAULTS);
    expect(Object.isFrozen(other)).toBe(true);
  });
});

describe('resolveOptions, the ends of the ranges', () => {
  it('takes grain 1 and α 0 and 1, and refuses just beyond', () => {
    expect(resolveOptions({ grain: 1 }).grain).toBe(1);
    expect(resolveOptions({ alpha: 0, tension: 0.1 }).alpha).toBe(0);
    expect(resolveOptions({ alpha: 1 }).alpha).toBe(1);
    expect(() => resolveOptions({ grain: -Infinity })).toThrow('grain must be an integer >= 1, got -Infinity');
    expect(() => resolveOptions({ grain: 0 })).toThrow('grain must be an integer >= 1, got 0');
    expect(() => resolveOptions({ grain: -2 })).toThrow(RangeError);
    expect(() => resolveOptions({ alpha: -0.01 })).toThrow(
      'alpha must be a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got -0.01',
    );
    expect(() => resolveOptions({ alpha: 1.01 })).toThrow(RangeError);
  });

  it('refuses a tension that is not a number, and a curve family that does not exist', () => {
    expect(() => resolveOptions({ tension: /** @type {any} */ ('0.5') })).toThrow('tension must be a finite number, got "0.5"');
    expect(() => resolveOptions({ curve: /** @type {any} */ ('bezier') })).toThrow(
      'curve must be "cardinal", "kochanek-bartels", "b-spline" or "natural", got "bezier"',
    );
  });
});

describe('orList', () => {
  it('joins with commas and a last "or"', () => {
    expect(orList([])).toBe('');
    expect(orList(['a'])).toBe('a');
    expect(orList(['a', 'b'])).toBe('a or b');
    expect(orList(['a', 'b', 'c'])).toBe('a, b or c');
  });
});
