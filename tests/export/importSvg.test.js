// @vitest-environment jsdom
import { describe, expect, it } from 'vitest';
import { readSvgFile, svgShapes } from '../../src/export/importSvg.js';
import { pathPolyline } from '../../src/export/pathPolyline.js';

const svg = (body) => `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 300">${body}</svg>`;

/** The box round a path's polyline. */
function bounds(d) {
  const { xy } = pathPolyline(d, 0.5);
  const xs = xy.filter((_, i) => i % 2 === 0);
  const ys = xy.filter((_, i) => i % 2 === 1);
  return { minX: Math.min(...xs), minY: Math.min(...ys), maxX: Math.max(...xs), maxY: Math.max(...ys) };
}

describe('svgShapes', () => {
  it('lists every shape with an outline, in document order, named by id or element and place', () => {
    const shapes = svgShapes(
      svg(`<path id="road" d="M0 0 L 10 10"/><circle cx="50" cy="60" r="20"/><rect x="1" y="2" width="30" height="40"/>
        <ellipse cx="5" cy="5" rx="4" ry="2"/><line x1="0" y1="0" x2="9" y2="9"/><polyline points="0,0 10,0 10,10"/>
        <polygon points="0 0 5 0 5 5"/><circle cx="0" cy="0" r="3"/>`),
    );
    expect(shapes.map((s) => s.label)).toEqual([
      '#road',
      'circle 1',
      'rect 1',
      'ellipse 1',
      'line 1',
      'polyline 1',
      'polygon 1',
      'circle 2',
    ]);
    expect(shapes[0].d).toBe('M0 0 L 10 10');
    expect(bounds(shapes[1].d)).toEqual({ minX: 30, minY: expect.closeTo(40, 6), maxX: 70, maxY: expect.closeTo(80, 6) });
    expect(shapes[2].d).toBe('M1 2h30v40h-30Z');
    expect(shapes[5].d).toBe('M0 0L10 0L10 10');
    expect(shapes[6].d).toBe('M0 0L5 0L5 5Z');
  });

  it('applies the transforms of the shape and its groups, the outer last, as SVG does', () => {
    const [shape] = svgShapes(svg('<g transform="translate(100 0)"><path transform="scale(2)" d="M 10 10 L 20 10"/></g>'));
    // scale first (20..40), then the group's translate: 120..140. The other order would give 220..240.
    expect(bounds(shape.d)).toEqual({ minX: 120, minY: expect.closeTo(20, 9), maxX: 140, maxY: expect.closeTo(20, 9) });
  });

  it('applies each element’s transform apart (a malformed one spoils only its own), and keeps a path it cannot read as written', () => {
    const [shape] = svgShapes(svg('<g transform="translate(10"><path transform="scale(2)" d="M1 1L2 2"/></g>'));
    expect(bounds(shape.d)).toEqual({ minX: 2, minY: 2, maxX: 4, maxY: 4 });
    // The path's own error, at its own character, for the import to report.
    expect(svgShapes(svg('<path transform="scale(2)" d="M1 1L2 X"/>'))[0].d).toBe('M1 1L2 X');
  });

  it('reads SVG’s own elements only, and refuses a shape of infinite size', () => {
    const shapes = svgShapes(svg('<metadata><x:path xmlns:x="urn:other" d="M 9 9 L 8 8"/></metadata><path d="M 0 0 L 1 1"/>'));
    expect(shapes.map((s) => s.d)).toEqual(['M 0 0 L 1 1']);
    expect(() => svgShapes(svg('<circle cx="0" cy="0" r="1e400"/>'))).toThrow(
      expect.objectContaining({ code: 'import.farCoordinate' }),
    );
  });

  it('leaves out what is only referred to, and outlines that are empty', () => {
    const shapes = svgShapes(
      svg(`<defs><path d="M0 0 L 5 5"/></defs><clipPath><circle r="4"/></clipPath><path d=""/><circle r="0"/>
        <rect width="0" height="4"/><path d="M 1 1 L 2 2"/>`),
    );
    expect(shapes.map((s) => s.label)).toEqual(['path 1']);
  });

  it('refuses markup that is not SVG, and an SVG with nothing to import, each by its own code', () => {
    const code = (text) => {
      try {
        svgShapes(text);
      } catch (e) {
        return e.code;
      }
      return null;
    };
    expect(code('{"format": "cardinal-path-studio"}')).toBe('import.notSvg');
    expect(code('<html><body><path d="M0 0 L1 1"/></body></html>')).toBe('import.notSvg');
    expect(code('<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0 L1 1"></svg>')).toBe('import.notSvg');
    expect(code(svg('<text>hello</text>'))).toBe('import.noShape');
  });
});

describe('readSvgFile', () => {
  it('reads a file, and refuses one larger than the import limit before reading it', async () => {
    const file = new Blob([svg('<path d="M0 0 L 3 4"/>')], { type: 'image/svg+xml' });
    expect((await readSvgFile(file)).map((s) => s.d)).toEqual(['M0 0 L 3 4']);
    const huge = { size: 6 * 1024 * 1024, text: () => Promise.reject(new Error('must not be read')) };
    await expect(readSvgFile(/** @type {any} */ (huge))).rejects.toMatchObject({ code: 'file.tooLarge' });
  });
});
