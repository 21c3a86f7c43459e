/**
 * The canvas's text for screen readers: how many points, and the settings that shape the curve.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {import('../state/document.js').Doc} doc
 * @returns {string}
 */
export function describeCanvas(t, doc) {
  return t(doc.points.length === 1 ? 'canvas.alt.one' : 'canvas.alt', {
    points: doc.points.length,
    tension: doc.tension.toFixed(2),
    grain: doc.grain,
    closed: doc.closed ? t('canvas.closedWord') : t('canvas.open'),
    ends: t(`ends.${doc.ends}`),
    alpha: t(`alpha.${doc.alpha}`),
  });
}
