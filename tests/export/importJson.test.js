import { describe, expect, it } from 'vitest';
import { exportJson } from '../../src/export/exportJson.js';
import { importJson } from '../../src/export/importJson.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';

const doc = makeDoc(
  [
    { x: 1, y: 2 },
    { x: 30, y: 40 },
  ],
  { tension: 0.15, grain: 7 },
);
const view = { ...DEFAULT_VIEW, showTangents: true };

describe('importJson', () => {
  it('reads back what exportJson wrote', async () => {
    const back = await importJson(new Blob([exportJson({ doc, view }).text]));
    expect(back.doc).toEqual(doc);
    expect(back.view).toEqual(view);
  });

  it('refuses a PNG, not-JSON and a bad field with messages that say which', async () => {
    const png = new Blob([new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a])]);
    await expect(importJson(png)).rejects.toThrow('this is a PNG image, not a JSON file');
    await expect(importJson(new Blob(['{"points": [']))).rejects.toThrow('the file is not valid JSON');
    const bad = JSON.parse(exportJson({ doc, view }).text);
    bad.points[1].y = 'abc';
    await expect(importJson(new Blob([JSON.stringify(bad)]))).rejects.toThrow('points[1].y is not a finite number (got "abc")');
  });
});
