import { describe, expect, it } from 'vitest';
import { EXPORT_FORMATS, exportFormat, importFormat } from '../../src/export/formats.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { MESSAGES } from '../../src/ui/i18n.js';

/** What every export may read (see ExportContext). */
const context = {
  doc: makeDoc([
    { x: 10, y: 10 },
    { x: 100, y: 80 },
    { x: 200, y: 20 },
  ]),
  view: DEFAULT_VIEW,
  width: 400,
  height: 300,
  canvas: { toBlob: (/** @type {(b: Blob | null) => void} */ cb) => cb(new Blob(['png'], { type: 'image/png' })) },
  address: 'http://127.0.0.1/',
  car: { loop: 'pingpong', size: 48 },
};

describe('EXPORT_FORMATS', () => {
  it("is the File section's rows, in its order, each key once", () => {
    expect(EXPORT_FORMATS.map((r) => r.key)).toEqual([
      'export.json',
      'export.svg',
      'export.png',
      'export.css',
      'export.waapi',
      'export.smil',
      'export.gsap',
      'export.anime',
      'export.lottie',
      'export.csv',
      'export.frames',
      'code.d3',
      'code.three',
      'code.cardinal-spline-js',
      'import.json',
      'share',
    ]);
  });

  it.each(EXPORT_FORMATS.map((r) => [r.key, r]))('%s has its label in English and Chinese', (_, row) => {
    expect(MESSAGES.en).toHaveProperty([row.label]);
    expect(MESSAGES.zh).toHaveProperty([row.label]);
  });

  it.each(EXPORT_FORMATS.filter((r) => r.kind !== 'import').map((r) => [r.key, r]))(
    '%s makes a file with a type and contents from the context alone',
    async (_, row) => {
      expect(['download', 'copyLink', 'code']).toContain(row.kind);
      const file = await /** @type {import('../../src/export/formats.js').ExportRow} */ (row).run(context);
      expect(file?.mime).toMatch(/^[a-z]+\/[a-z+.-]+$/);
      expect(typeof file?.text === 'string' || file?.bytes instanceof Blob).toBe(true);
      if (row.kind === 'download') expect(file?.filename).toMatch(/^cardinal-path(\.\w+)+$/);
    },
  );

  it('finds rows by key: exports by exportFormat, imports by importFormat (the first by default)', () => {
    expect(exportFormat('export.svg')?.key).toBe('export.svg');
    // and exports by the name cardinal.exportAs takes
    expect(exportFormat('css')?.key).toBe('export.css');
    expect(exportFormat('json')?.key).toBe('export.json');
    expect(exportFormat('import.json')).toBeUndefined();
    expect(exportFormat('nothing')).toBeUndefined();
    expect(importFormat()?.key).toBe('import.json');
    expect(importFormat('import.json')?.inputId).toBe('import-file');
    expect(importFormat('export.json')).toBeUndefined();
  });
});
