import { CURVE_OPTIONS } from '../spline/index.js';
import { POINT_OPTIONS, validateDoc } from './document.js';
import { DEFAULT_TIMING, TIMING_SETTINGS } from './timingSettings.js';
import { LIMITS } from './limits.js';
import { UserError } from './userError.js';

/** The URL hash prefix of a share link: #path=<base64url of a compact JSON>. */
export const SHARE_PREFIX = '#path=';

/**
 * The compact form's version. 1: points and the five Cardinal options. 2: the curve family
 * (`f`) and the points' own values (`k` + the option's share key: `kt` = [index, τ, index, τ, …]).
 * 3: the timing (`m`: the settings that differ from the defaults, under their own names) and
 * the points' own speeds (`kv`). 4: Kochanek–Bartels' continuity and bias (`cn`, `bs`, and
 * the points' own, `kcn`, `kbs`); older links have neither and open with both 0. All are read;
 * a link from a newer app is refused as such.
 */
const LINK_VERSION = 4;

/**
 * The document as a URL hash. Coordinates are rounded to 0.01 px, far below what the eye sees.
 * Every option of the table (curveOptions.js) travels under its short `share` key.
 * @param {import('./document.js').Doc} doc
 * @returns {string} '#path=…'
 */
export function encodeShare(doc) {
  /** @type {Record<string, unknown>} */
  const compact = { v: LINK_VERSION, p: doc.points.flatMap((q) => [round(q.x), round(q.y)]) };
  for (const row of CURVE_OPTIONS) {
    const value = /** @type {Record<string, unknown>} */ (doc)[row.key];
    compact[row.share] = row.type === 'boolean' ? (value ? 1 : 0) : (row.shareCodes?.[String(value)] ?? value);
  }
  for (const row of POINT_OPTIONS) {
    const own = doc.points.flatMap((q, i) => {
      const v = /** @type {Record<string, unknown>} */ (q)[row.key];
      return v === undefined ? [] : [i, v];
    });
    if (own.length > 0) compact[`k${row.share}`] = own;
  }
  const own = /** @type {Record<string, unknown>} */ (doc.timing);
  const defaults = /** @type {Record<string, unknown>} */ (DEFAULT_TIMING);
  const timing = Object.fromEntries(
    TIMING_SETTINGS.filter((r) => own[r.key] !== defaults[r.key]).map((r) => [r.key, own[r.key]]),
  );
  if (Object.keys(timing).length > 0) compact.m = timing;
  return SHARE_PREFIX + base64url(JSON.stringify(compact));
}

/**
 * Reads a share link's hash back into a validated document.
 * @param {string} hash location.hash
 * @returns {import('./document.js').Doc | null} null when the hash is not a share link
 * @throws {Error} when it is one but cannot be read: the message says why
 */
export function decodeShare(hash) {
  if (!hash.startsWith(SHARE_PREFIX)) return null;
  const data = hash.slice(SHARE_PREFIX.length);
  if (data.length > LIMITS.maxLinkChars) throw new UserError('link.tooLong', {}, 'the link is too long');
  let value;
  try {
    value = JSON.parse(fromBase64url(data));
  } catch {
    throw new UserError('link.damaged', {}, 'the link is damaged (not valid data)');
  }
  if (value && typeof value === 'object' && typeof value.v === 'number' && value.v > LINK_VERSION) {
    throw new UserError('link.newerVersion', {}, 'the link was made by a newer version of the app');
  }
  if (!value || typeof value !== 'object' || ![1, 2, 3, 4].includes(value.v)) {
    throw new UserError('link.otherVersion', {}, 'the link is from another version');
  }
  if (!Array.isArray(value.p) || value.p.length % 2 !== 0)
    throw new UserError('link.badPoints', {}, "the link's points are damaged");
  /** @type {Record<string, unknown>[]} */
  const points = [];
  for (let i = 0; i < value.p.length; i += 2) points.push({ x: value.p[i], y: value.p[i + 1] });
  for (const row of POINT_OPTIONS) readOwn(value[`k${row.share}`], row.key, points);
  /** @type {Record<string, unknown>} */
  const doc = { points };
  if (value.m !== undefined) doc.timing = value.m;
  for (const row of CURVE_OPTIONS) {
    const v = value[row.share];
    const code = row.shareCodes && Object.entries(row.shareCodes).find(([, c]) => c === v);
    doc[row.key] = row.type === 'boolean' ? v === 1 : code ? code[0] : v;
  }
  return validateDoc(doc);
}

/**
 * Puts a link's [index, value, …] list onto its points; validateDoc then checks the values.
 * @param {unknown} list @param {string} key @param {Record<string, unknown>[]} points
 */
function readOwn(list, key, points) {
  if (list === undefined) return;
  if (!Array.isArray(list) || list.length % 2 !== 0) throw new UserError('link.badPoints', {}, "the link's points are damaged");
  const seen = new Set();
  for (let j = 0; j < list.length; j += 2) {
    const point = Number.isInteger(list[j]) ? points[list[j]] : undefined;
    // A point named twice is as damaged as one that does not exist: neither value can be trusted.
    if (!point || seen.has(list[j])) throw new UserError('link.badPoints', {}, "the link's points are damaged");
    seen.add(list[j]);
    point[key] = list[j + 1];
  }
}

/** @param {number} v */
const round = (v) => Math.round(v * 100) / 100;

/** @param {string} text ASCII (JSON of numbers and short strings) */
function base64url(text) {
  return btoa(text).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** @param {string} data */
function fromBase64url(data) {
  return atob(data.replace(/-/g, '+').replace(/_/g, '/'));
}
