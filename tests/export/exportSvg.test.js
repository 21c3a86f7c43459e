import { describe, expect, it } from 'vitest';
import { exportSvg } from '../../src/export/exportSvg.js';
import { THEME } from '../../src/render/theme.js';
import { makeDoc } from '../../src/state/document.js';

const points = [
  { x: 10, y: 10 },
  { x: 100, y: 80 },
  { x: 200, y: 20 },
  { x: 300, y: 90 },
  { x: 380, y: 150 },
];

/** The `d` of every <path> in an SVG document. @param {string} svg */
const paths = (svg) => [...svg.matchAll(/<path d="([^"]+)"/g)].map((m) => m[1]);

describe('exportSvg', () => {
  it('names an SVG file the size of the canvas', () => {
    const file = exportSvg({ doc: makeDoc(points), width: 640, height: 480 });
    expect(file.filename).toBe('cardinal-path.svg');
    expect(file.mime).toBe('image/svg+xml');
    expect(file.text).toMatch(/^<svg xmlns="http:\/\/www\.w3\.org\/2000\/svg" width="640" height="480" viewBox="0 0 640 480">/);
    expect(file.text.endsWith('</svg>')).toBe(true);
  });

  it.each([
    [false, points.length - 1],
    [true, points.length],
  ])('closed %s: one path, one C per segment (%i), starting on the first point', (closed, segments) => {
    const { text } = exportSvg({ doc: makeDoc(points, { closed }), width: 400, height: 300 });
    const found = paths(text);
    expect(found).toHaveLength(1);
    expect(found[0].match(/C/g)).toHaveLength(segments);
    expect(found[0]).toMatch(/^M10,10C/);
    expect(found[0].endsWith('Z')).toBe(closed);
  });

  it('draws the curve the points’ own τ make, and says so in its title', () => {
    const own = points.map((p, i) => (i === 2 ? { ...p, tension: 1 } : p));
    const { text } = exportSvg({ doc: makeDoc(own), width: 400, height: 300 });
    const plain = exportSvg({ doc: makeDoc(points), width: 400, height: 300 }).text;
    expect(paths(text)[0]).not.toBe(paths(plain)[0]);
    expect(text).toContain('<title>Cardinal spline, tension 0.5, 1 point with its own tension</title>');
  });

  it('draws every control point once, and never NaN', () => {
    const { text } = exportSvg({ doc: makeDoc(points, { tension: 1 }), width: 400, height: 300 });
    expect(text.match(/<circle /g)).toHaveLength(points.length);
    expect(text).toContain('<circle cx="100" cy="80"');
    expect(text).not.toMatch(/NaN|Infinity|undefined/);
  });

  it('rounds numbers to 0.01 px', () => {
    const { text } = exportSvg({ doc: makeDoc([{ x: 1.23456, y: 2.005 }]), width: 100.004, height: 50 });
    expect(text).toContain('width="100"');
    expect(text).toContain('cx="1.23"');
  });

  it('has no segment for fewer than two points: no path for none, a bare M for one', () => {
    const none = exportSvg({ doc: makeDoc([]), width: 100, height: 100 }).text;
    expect(paths(none)).toEqual([]);
    expect(none).not.toContain('<circle');
    const one = exportSvg({ doc: makeDoc([{ x: 5, y: 5 }]), width: 100, height: 100 }).text;
    expect(paths(one)).toEqual(['M5,5']);
    expect(one.match(/<circle /g)).toHaveLength(1);
  });
});

describe('exportSvg and the camera', () => {
  it('shows what the canvas shows: the viewBox is the world on screen, line and points keep their size', () => {
    const far = [
      { x: -2000, y: 100 },
      { x: 3000, y: 900 },
    ];
    const camera = { x: 500, y: 500, zoom: 0.1 };
    const { text } = exportSvg({ doc: makeDoc(far), view: { camera }, width: 400, height: 300 });
    // 400 × 300 px at 0.1× is 4000 × 3000 units around (500, 500).
    expect(text).toContain('width="400" height="300" viewBox="-1500 -1000 4000 3000"');
    expect(text).toContain('vector-effect="non-scaling-stroke"');
    expect(text).toContain(`r="${THEME.pointRadius / 0.1}"`);
    const plain = exportSvg({ doc: makeDoc(far), width: 400, height: 300 }).text;
    expect(plain).toContain('viewBox="0 0 400 300"');
  });
});
