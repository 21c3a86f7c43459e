/** How long the samples stay on screen after the grain last changed, ms. */
export const GRAIN_PREVIEW_MS = 1500;

/**
 * The grain slider's effect made visible: after each change the samples are shown for
 * GRAIN_PREVIEW_MS, then a frame is asked for to take them away.
 * @param {Window} win
 * @param {() => void} requestFrame
 */
export function createGrainPreview(win, requestFrame) {
  let until = 0;
  return {
    start() {
      until = performance.now() + GRAIN_PREVIEW_MS;
      win.setTimeout(requestFrame, GRAIN_PREVIEW_MS + 20);
    },
    /** @returns {boolean} whether the samples are to be shown now */
    active: () => performance.now() < until,
  };
}
