// Tests added after mutation testing (npm run mutate), where examples.js had no test at all:
// how an example is fitted to the canvas, that every one is a valid document, and the refusal
// of an unknown name.
import { describe, expect, it } from 'vitest';
import { validateDoc } from '../../src/state/document.js';
import { EXAMPLES, examplePoints } from '../../src/state/examples.js';
import { valueOf } from '../../src/state/userError.js';

const names = Object.keys(EXAMPLES);
const tenth = (v) => Math.round(v * 10) / 10;

describe('examplePoints', () => {
  it.each(names)('%s: maps the unit box into the area inside a margin of min(40, 5 % of a side), to 0.1 px', (name) => {
    for (const [width, height] of [
      [1000, 600],
      [2000, 2000],
      [300, 900],
    ]) {
      const margin = Math.min(40, width * 0.05, height * 0.05);
      const { points, closed } = examplePoints(name, width, height);
      expect(closed).toBe(EXAMPLES[name].closed);
      expect(points).toEqual(
        EXAMPLES[name].points.map(([u, v]) => ({
          x: tenth(margin + u * (width - 2 * margin)),
          y: tenth(margin + v * (height - 2 * margin)),
        })),
      );
      for (const p of points) {
        expect(p.x).toBeGreaterThanOrEqual(margin - 0.05);
        expect(p.x).toBeLessThanOrEqual(width - margin + 0.05);
        expect(p.y).toBeGreaterThanOrEqual(margin - 0.05);
        expect(p.y).toBeLessThanOrEqual(height - margin + 0.05);
      }
    }
  });

  it.each(names)('%s: is a valid document of at least 4 points, its coordinates inside the unit box', (name) => {
    const { points, closed } = examplePoints(name, 800, 500);
    expect(validateDoc({ points, closed }).points).toHaveLength(EXAMPLES[name].points.length);
    expect(points.length).toBeGreaterThanOrEqual(4);
    for (const [u, v] of EXAMPLES[name].points) {
      expect(u >= 0 && u <= 1 && v >= 0 && v <= 1).toBe(true);
    }
  });

  it('keeps at least a 1 px area on a canvas smaller than its margins', () => {
    const { points } = examplePoints(names[0], 1, 1);
    for (const p of points) {
      expect(p.x).toBeGreaterThanOrEqual(0);
      expect(p.x).toBeLessThanOrEqual(1.1);
    }
    // width 1: margin 0.05, and the area is max(1, 0.9) = 1 px wide
    const [u] = EXAMPLES[names[0]].points[0];
    expect(points[0].x).toBe(tenth(0.05 + u));
  });

  it('refuses an unknown name, listing the names', () => {
    let error;
    try {
      examplePoints('spiral', 100, 100);
    } catch (e) {
      error = e;
    }
    expect(error).toMatchObject({ code: 'example.unknown', params: { name: valueOf('spiral'), names: names.join(', ') } });
  });

  it('has closed examples and open ones', () => {
    const kinds = new Set(names.map((n) => EXAMPLES[n].closed));
    expect(kinds).toEqual(new Set([true, false]));
  });
});
