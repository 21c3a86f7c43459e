/**
 * What the editor accepts of the work as a whole, stated once: the UI shows these numbers and
 * the validators enforce them. They keep every frame drawable (samples = points × grain) and
 * every coordinate far from where doubles lose pixels. An option's own range is in its row of
 * the option table (src/spline/curveOptions.js).
 */
export const LIMITS = Object.freeze({
  maxPoints: 20000,
  maxSamples: 1000000,
  maxCoordinate: 1e6,
  maxImportBytes: 5 * 1024 * 1024,
  // Longest share-link data read, in characters: far above the 20 000-point limit's ~400 kB.
  maxLinkChars: 4 * 1024 * 1024,
});
