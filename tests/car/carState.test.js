import { describe, expect, it } from 'vitest';
import { CAR_DEFAULTS, createCar, validateCarSettings } from '../../src/car/carState.js';

describe('car settings', () => {
  it('defaults to looping, by arc length, at the start with its time to be found', () => {
    expect(createCar()).toMatchObject({ ...CAR_DEFAULTS, fraction: 0, time: null, direction: 1, playing: false });
    expect(CAR_DEFAULTS).toEqual({ loop: 'loop', mode: 'arc', size: 48 });
  });
  it('has no speed of its own: the speed is the timing, part of the work', () => {
    expect(createCar({ speed: 350 })).not.toHaveProperty('speed');
  });
  it.each([
    [{ size: 5 }, 'size must be a number in [16, 160], got 5'],
    [{ size: '48' }, 'size must be a number in [16, 160], got "48"'],
    [{ loop: 'bounce' }, 'loop must be "once", "loop" or "pingpong", got "bounce"'],
    [{ mode: 'fast' }, 'mode must be "arc" or "lab", got "fast"'],
  ])('rejects %j', (settings, message) => {
    expect(() => validateCarSettings(settings)).toThrow(message);
  });
});
