/**
 * The car as inline SVG for an exported page, front towards +x, its centre at the middle of its
 * box: a body, a windscreen and four wheels, in the app's colours. Numbers only.
 * @param {number} length px, > 0 (the height is half of it)
 * @returns {string}
 */
export function carMarkup(length) {
  const w = String(length);
  const h = String(length / 2);
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 96 48" aria-hidden="true">` +
    '<rect x="10" y="3" width="16" height="7" rx="2" fill="#111827"/><rect x="64" y="3" width="16" height="7" rx="2" fill="#111827"/>' +
    '<rect x="10" y="38" width="16" height="7" rx="2" fill="#111827"/><rect x="64" y="38" width="16" height="7" rx="2" fill="#111827"/>' +
    '<path d="M6 12 Q6 7 12 7 L72 7 Q92 8 93 24 Q92 40 72 41 L12 41 Q6 41 6 36 Z" fill="#e11d48" stroke="#7f1d1d" stroke-width="2"/>' +
    '<path d="M58 12 L70 12 Q80 24 70 36 L58 36 Q64 24 58 12 Z" fill="#bfdbfe"/></svg>'
  );
}
