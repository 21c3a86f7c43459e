/**
 * The canvas's description for screen readers, kept current: written only when its text
 * changes (it is checked every frame, and a DOM write costs a layout).
 * @param {HTMLElement} element the description the canvas points to (aria-describedby)
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 */
export function createCanvasDescription(element, t) {
  return {
    /** @param {import('../state/document.js').Doc} doc */
    update(doc) {
      const text = canvasDescriptionText(t, doc);
      if (element.textContent !== text) element.textContent = text;
    },
  };
}

/**
 * The canvas's text for screen readers: the family, how many points, and the settings that shape the curve.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {import('../state/document.js').Doc} doc
 * @returns {string}
 */
export function canvasDescriptionText(t, doc) {
  const family = t(`curve.${doc.curve}`);
  return t(doc.points.length === 1 ? 'canvas.alt.one' : 'canvas.alt', {
    family: family.charAt(0).toUpperCase() + family.slice(1),
    points: doc.points.length,
    tension: doc.tension.toFixed(2),
    grain: doc.grain,
    closed: doc.closed ? t('canvas.closedWord') : t('canvas.open'),
    ends: t(`ends.${doc.ends}`),
    alpha: t(`alpha.${doc.alpha}`),
  });
}
