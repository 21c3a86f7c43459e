import { describe, expect, it } from 'vitest';
import { exportJson } from '../../src/export/exportJson.js';
import { DEFAULT_VIEW, deserialize, FORMAT, makeDoc, VERSION } from '../../src/state/document.js';

const doc = makeDoc(
  [
    { x: 10.25, y: 20.5 },
    { x: 300, y: 40 },
    { x: 5, y: 600 },
  ],
  { tension: 0.3, grain: 12, closed: true, ends: 'reflect', alpha: 0.5 },
);
const view = { ...DEFAULT_VIEW, showSamples: true, drawMode: /** @type {const} */ ('polyline') };

describe('exportJson', () => {
  it('names a JSON file', () => {
    const file = exportJson({ doc, view });
    expect(file.filename).toBe('cardinal-path.json');
    expect(file.mime).toBe('application/json');
  });

  it('writes the saved form, format and version first, indented for a reader', () => {
    const { text } = exportJson({ doc, view });
    const value = JSON.parse(text);
    expect(value).toMatchObject({ format: FORMAT, version: VERSION, tension: 0.3, grain: 12, closed: true });
    expect(text.split('\n')[1]).toBe(`  "format": "${FORMAT}",`);
  });

  it('round-trips the work and its view through deserialize', () => {
    const back = deserialize(JSON.parse(exportJson({ doc, view }).text));
    expect(back.doc).toEqual(doc);
    expect(back.view).toEqual(view);
  });

  it('keeps coordinates exactly (no rounding, unlike the share link)', () => {
    const fine = makeDoc([
      { x: 0.123456789, y: 1e-7 },
      { x: 999999.5, y: -999999.25 },
    ]);
    expect(deserialize(JSON.parse(exportJson({ doc: fine, view }).text)).doc.points).toEqual(fine.points);
  });
});
