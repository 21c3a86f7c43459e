import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cubicBezier } from '../../src/motion/cubicBezier.js';
import { NAMED_EASINGS, parseEasing } from '../../src/motion/easing.js';

/**
 * The spec's definition, evaluated independently: bisection (200 halvings) for the parameter s
 * with X(s) = x on the Bernstein form, then Y(s).
 */
function reference(x1, y1, x2, y2, x) {
  const X = (s) => 3 * (1 - s) ** 2 * s * x1 + 3 * (1 - s) * s * s * x2 + s ** 3;
  const Y = (s) => 3 * (1 - s) ** 2 * s * y1 + 3 * (1 - s) * s * s * y2 + s ** 3;
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < 200; i++) {
    const m = (lo + hi) / 2;
    if (X(m) < x) lo = m;
    else hi = m;
  }
  return Y((lo + hi) / 2);
}

describe('CSS easing functions (CSS Easing Level 2)', () => {
  // Values checked, from the definition (reference() above), to 10 decimals:
  //   ease        0.1 → 0.0947963057   0.25 → 0.4085105914   0.5 → 0.8024033876   0.9 → 0.9943164775
  //   ease-in     0.25 → 0.0934646507  0.5 → 0.3153568126
  //   ease-out    0.25 → 0.3781381308  0.5 → 0.6846431874
  //   ease-in-out 0.25 → 0.1291619310  0.5 → 0.5 exactly
  it.each([
    ['ease', 0.1, 0.0947963057],
    ['ease', 0.25, 0.4085105914],
    ['ease', 0.5, 0.8024033876],
    ['ease', 0.9, 0.9943164775],
    ['ease-in', 0.25, 0.0934646507],
    ['ease-in', 0.5, 0.3153568126],
    ['ease-out', 0.25, 0.3781381308],
    ['ease-out', 0.5, 0.6846431874],
    ['ease-in-out', 0.25, 0.129161931],
    ['ease-in-out', 0.5, 0.5],
    ['linear', 0.37, 0.37],
  ])('%s(%d) = %d', (name, x, y) => {
    expect(parseEasing(name).at(x)).toBeCloseTo(y, 7);
  });

  it('the named easings are the cubic-béziers the spec gives them, and keep their own names', () => {
    expect(NAMED_EASINGS.ease).toBe('cubic-bezier(0.25, 0.1, 0.25, 1)');
    expect(parseEasing(' ease-in-out ').text).toBe('ease-in-out');
    // The text is canonical ASCII: files, links (base64 of Latin-1) and CSS exports carry it.
    expect(parseEasing('EASE-IN').text).toBe('ease-in');
    expect(parseEasing(' cubic-bezier(0.25,\u20090.1, .25, 1e0) ').text).toBe('cubic-bezier(0.25, 0.1, 0.25, 1)');
    expect(parseEasing('steps(4,JUMP-none)').text).toBe('steps(4, jump-none)');
    expect(parseEasing('linear(0,\u00a00.25  50%, 1)').text).toBe('linear(0, 0.25 50%, 1)');
    for (const x of [0.1, 0.3, 0.6, 0.95]) {
      expect(parseEasing('ease').at(x)).toBe(parseEasing('cubic-bezier(0.25, 0.1, 0.25, 1)').at(x));
      // ease-in and ease-out mirror each other through (0.5, 0.5).
      expect(parseEasing('ease-in').at(x) + parseEasing('ease-out').at(1 - x)).toBeCloseTo(1, 7);
    }
  });

  it('solves any cubic-bezier to 1e-7 in x, overshoot included, and ends at 0 and 1', () => {
    const unit = fc.double({ min: 0, max: 1, noNaN: true });
    const any = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(
      fc.property(unit, any, unit, any, fc.double({ min: 0.001, max: 0.999, noNaN: true }), (x1, y1, x2, y2, x) => {
        const e = cubicBezier(x1, y1, x2, y2);
        // |dY/dX| can be large where X′ is small: compare at the x the result corresponds to.
        expect(Math.abs(e.at(x) - reference(x1, y1, x2, y2, x))).toBeLessThan(1e-6 * (1 + Math.abs(e.slope(x))));
        expect(e.at(0)).toBe(0);
        expect(e.at(1)).toBe(1);
      }),
    );
  });

  it('is exact near a vertical tangent, where a small error in x is a large one in y', () => {
    const e = cubicBezier(0, 0.9, 0, 1);
    for (const x of [1e-8, 2e-8, 1e-6, 1e-3]) expect(e.at(x)).toBeCloseTo(reference(0, 0.9, 0, 1, x), 9);
    // And monotone there.
    expect(e.at(2e-8)).toBeGreaterThan(e.at(1e-8));
  });

  it('step-start and step-end are steps(1, jump-start) and steps(1, jump-end)', () => {
    expect([0, 0.5, 1].map((x) => parseEasing('step-start').at(x))).toEqual([1, 1, 1]);
    expect([0, 0.5, 1].map((x) => parseEasing('step-end').at(x))).toEqual([0, 0, 1]);
  });

  it('its slope is the derivative, and the curve extends along its end tangents outside [0, 1]', () => {
    const e = cubicBezier(0.3, 1.6, 0.7, -0.5);
    for (const x of [0.2, 0.5, 0.8]) {
      const h = 1e-6;
      expect(e.slope(x)).toBeCloseTo((e.at(x + h) - e.at(x - h)) / (2 * h), 4);
    }
    expect(e.at(-0.5)).toBeCloseTo(-0.5 * (1.6 / 0.3), 12);
    expect(e.at(1.5)).toBeCloseTo(1 + 0.5 * ((-0.5 - 1) / (0.7 - 1)), 12);
  });

  // The spec's steps() examples: steps(4) jumps at 0.25, 0.5, 0.75; jump-start at 0 too;
  // jump-none holds 0 and 1 for a quarter each (3 jumps); jump-both makes 5 levels.
  it.each([
    ['steps(4)', [0, 0.24, 0.25, 0.5, 0.99, 1], [0, 0, 0.25, 0.5, 0.75, 1]],
    ['steps(4, end)', [0.26], [0.25]],
    ['steps(4, jump-start)', [0, 0.24, 0.25, 0.99, 1], [0.25, 0.25, 0.5, 1, 1]],
    ['steps(4, start)', [0], [0.25]],
    ['steps(4, jump-none)', [0, 0.24, 0.25, 0.5, 0.75, 1], [0, 0, 1 / 3, 2 / 3, 1, 1]],
    ['steps(4, jump-both)', [0, 0.25, 0.5, 0.99, 1], [0.2, 0.4, 0.6, 0.8, 1]],
    ['steps(1, jump-end)', [0, 0.5, 1], [0, 0, 1]],
  ])('%s', (text, xs, ys) => {
    const e = parseEasing(text);
    expect(xs.map((x) => e.at(x))).toEqual(ys);
    expect(e.slope(0.3)).toBe(0);
  });

  // linear(): inputs spread like gradient stops; "0.5 25% 75%" is two stops; an input below an
  // earlier one is raised to it; outside the first and last stops the end pieces extend.
  it.each([
    ['linear(0, 0.25, 1)', [0.25, 0.5, 0.75], [0.125, 0.25, 0.625]],
    ['linear(0, 0.5 25% 75%, 1)', [0.125, 0.5, 0.875], [0.25, 0.5, 0.75]],
    ['linear(0, 1 50%, 0.5)', [0.25, 0.5, 0.75, 1], [0.5, 1, 0.75, 0.5]],
    ['linear(0 0%, 1 50%, 0 30%, 1)', [0.5, 0.75], [0, 0.5]],
    ['linear(0.2 10%, 0.8 90%)', [0, 0.5, 1], [0.125, 0.5, 0.875]],
  ])('%s', (text, xs, ys) => {
    const e = parseEasing(text);
    xs.forEach((x, i) => expect(e.at(x)).toBeCloseTo(ys[i], 12));
  });

  it.each([
    ['cubic-bezier(2, 0, 0.5, 1)', RangeError, 'easing: cubic-bezier x1 must be in [0, 1], got 2'],
    ['cubic-bezier(0.2, 0, -0.1, 1)', RangeError, 'easing: cubic-bezier x2 must be in [0, 1], got -0.1'],
    ['cubic-bezier(0.2, 0, 0.5)', TypeError, 'easing: cubic-bezier takes 4 numbers, got 3'],
    ['cubic-bezier(0.2, a, 0.5, 1)', TypeError, 'easing: cubic-bezier y1 must be a finite number, got a'],
    ['steps(0)', RangeError, 'easing: steps count must be a whole number ≥ 1, got 0'],
    ['steps(2.5)', RangeError, 'got 2.5'],
    ['steps(1, jump-none)', RangeError, 'easing: steps count must be a whole number ≥ 2 with jump-none, got 1'],
    ['steps(3, sideways)', TypeError, 'easing: steps position must be one of'],
    ['linear(0.5)', RangeError, 'easing: linear() needs at least 2 stops, got 1'],
    ['linear(0.5 0% 100%)', RangeError, 'easing: linear() needs at least 2 stops, got 1'],
    ['steps(0x4)', TypeError, 'easing: steps count must be a finite number, got 0x4'],
    ['cubic-bezier(0x0, 0, 1, 1)', TypeError, 'easing: cubic-bezier x1 must be a finite number, got 0x0'],
    ['linear(0, x, 1)', TypeError, 'easing: linear() stop 2 must be a finite number, got x'],
    ['bounce(1)', TypeError, 'easing: unknown function bounce()'],
    ['fast', TypeError, 'easing: not an easing function: "fast"'],
    [42, TypeError, 'easing must be a CSS easing function, got 42'],
  ])('refuses %j, saying what is wrong', (text, kind, message) => {
    expect(() => parseEasing(text)).toThrow(kind);
    expect(() => parseEasing(text)).toThrow(message);
  });
});
