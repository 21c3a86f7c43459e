import { describe, expect, it } from 'vitest';
import { exportPng } from '../../src/export/exportPng.js';

/** A canvas that records what it was asked for and gives `blob`. @param {Blob | null} blob */
function fakeCanvas(blob) {
  const asked = [];
  return {
    asked,
    toBlob(/** @type {(b: Blob | null) => void} */ callback, /** @type {string} */ type) {
      asked.push(type);
      setTimeout(() => callback(blob), 0);
    },
  };
}

describe('exportPng', () => {
  it("asks the canvas for a PNG and names the canvas's bytes", async () => {
    const bytes = new Blob([new Uint8Array([0x89, 0x50, 0x4e, 0x47])], { type: 'image/png' });
    const canvas = fakeCanvas(bytes);
    const file = await exportPng({ canvas });
    expect(canvas.asked).toEqual(['image/png']);
    expect(file).toEqual({ filename: 'cardinal-path.png', mime: 'image/png', bytes });
  });

  it('makes no file when the canvas gives no image (a 0 × 0 canvas)', async () => {
    expect(await exportPng({ canvas: fakeCanvas(null) })).toBeNull();
  });
});
