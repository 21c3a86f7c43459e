/**
 * The elements of index.html that the app attaches to, each found once by its id.
 * @param {Document} page
 */
export function pageElements(page) {
  const byId = (/** @type {string} */ id) => /** @type {HTMLElement} */ (page.getElementById(id));
  return {
    canvas: /** @type {HTMLCanvasElement} */ (byId('stage')),
    /** the canvas's text for screen readers (its aria-describedby) */
    description: byId('stage-description'),
    firstHint: byId('first-hint'),
    /** the phone's Controls button */
    panelToggle: /** @type {HTMLButtonElement} */ (byId('panel-toggle')),
    panel: byId('panel'),
    /** the status line, a live region */
    status: byId('status'),
  };
}
