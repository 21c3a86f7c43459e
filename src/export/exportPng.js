/**
 * The canvas as a PNG file: what is on screen, at the canvas's backing-store resolution (CSS
 * size × devicePixelRatio), guides and car included. The canvas is passed in; this file never
 * looks one up.
 * @param {{ canvas: { toBlob: (callback: (blob: Blob | null) => void, type?: string) => void } }} work
 * @returns {Promise<import('./formats.js').ExportFile | null>} null when the canvas gives no image (0 × 0)
 */
export function exportPng({ canvas }) {
  return new Promise((resolve) => {
    canvas.toBlob(
      (blob) => resolve(blob ? { filename: 'cardinal-path.png', mime: 'image/png', bytes: blob } : null),
      'image/png',
    );
  });
}
