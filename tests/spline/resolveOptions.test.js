import { describe, expect, it } from 'vitest';
import { DEFAULTS, resolveOptions } from '../../src/spline/index.js';

describe('resolveOptions', () => {
  it('has its defaults in one frozen object', () => {
    expect(DEFAULTS).toEqual({
      curve: 'cardinal',
      tension: 0.5,
      continuity: 0,
      bias: 0,
      grain: 20,
      closed: false,
      ends: 'duplicate',
      alpha: 0,
    });
    expect(Object.isFrozen(DEFAULTS)).toBe(true);
    expect(resolveOptions(undefined)).toBe(DEFAULTS);
    expect(resolveOptions({})).toEqual(DEFAULTS);
  });

  it('merges given values over the defaults and ignores unknown keys', () => {
    expect(resolveOptions({ tension: 0, grain: 5, speed: 3 })).toEqual({ ...DEFAULTS, tension: 0, grain: 5 });
  });

  it.each([
    [{ grain: 0.5 }, RangeError, 'grain must be an integer >= 1, got 0.5'],
    [{ grain: 0 }, RangeError, 'grain must be an integer >= 1, got 0'],
    [{ grain: '20' }, RangeError, 'grain must be an integer >= 1, got "20"'],
    [{ tension: Infinity }, TypeError, 'tension must be a finite number, got Infinity'],
    [{ tension: NaN }, TypeError, 'tension must be a finite number, got NaN'],
    [{ ends: 'mirror' }, RangeError, 'ends must be "duplicate" or "reflect", got "mirror"'],
    [{ alpha: 2 }, RangeError, 'alpha must be a number in [0, 1]'],
    [{ alpha: 'centripetal' }, RangeError, 'got "centripetal"'],
    [{ closed: 1 }, TypeError, 'closed must be a boolean, got 1'],
  ])('rejects %o', (options, type, message) => {
    expect(() => resolveOptions(options)).toThrow(type);
    expect(() => resolveOptions(options)).toThrow(message);
  });

  it('allows tension outside [0, 1]', () => {
    expect(resolveOptions({ tension: -1 }).tension).toBe(-1);
    expect(resolveOptions({ tension: 2 }).tension).toBe(2);
  });
});
