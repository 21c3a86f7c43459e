/**
 * Long paths are stroked and filled in pieces of this many segments. Skia's cost for one huge,
 * self-crossing path grows faster than its length (measured in headless Chromium: 10 000
 * Béziers stroke twice as fast in pieces of 500); with round caps and joins the pieces meet
 * invisibly.
 */
export const CHUNK = 256;
