import { describe, expect, it } from 'vitest';
import { CAR_DEFAULTS, createCar, validateCarSettings } from '../../src/car/carState.js';

describe('car settings', () => {
  it('defaults to 200 px/s, looping, by arc length', () => {
    expect(createCar()).toMatchObject({ ...CAR_DEFAULTS, fraction: 0, direction: 1, playing: false });
  });
  it.each([
    [{ speed: 5 }, 'speed must be a number in [10, 1000], got 5'],
    [{ speed: '200' }, 'speed must be a number in [10, 1000], got "200"'],
    [{ loop: 'bounce' }, 'loop must be "once", "loop" or "pingpong", got "bounce"'],
    [{ mode: 'fast' }, 'mode must be "arc" or "lab", got "fast"'],
  ])('rejects %j', (settings, message) => {
    expect(() => validateCarSettings(settings)).toThrow(message);
  });
});
