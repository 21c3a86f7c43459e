import { UserError } from './userError.js';
import { validateDoc } from './document.js';

/** Longest share-link data read, in characters: far above the 20 000-point limit's ~400 kB. */
const MAX_LINK_CHARS = 4 * 1024 * 1024;

/** The URL hash prefix of a share link: #path=<base64url of a compact JSON>. */
export const SHARE_PREFIX = '#path=';

/**
 * The document as a URL hash. Coordinates are rounded to 0.01 px, far below what the eye sees.
 * @param {import('./document.js').Doc} doc
 * @returns {string} '#path=…'
 */
export function encodeShare(doc) {
  const compact = {
    v: 1,
    p: doc.points.flatMap((q) => [round(q.x), round(q.y)]),
    t: doc.tension,
    g: doc.grain,
    c: doc.closed ? 1 : 0,
    e: doc.ends === 'reflect' ? 'r' : 'd',
    a: doc.alpha,
  };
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
  if (data.length > MAX_LINK_CHARS) throw new UserError('link.tooLong', {}, 'the link is too long');
  let value;
  try {
    value = JSON.parse(fromBase64url(data));
  } catch {
    throw new UserError('link.damaged', {}, 'the link is damaged (not valid data)');
  }
  if (!value || typeof value !== 'object' || value.v !== 1) {
    throw new UserError('link.otherVersion', {}, 'the link is from another version');
  }
  if (!Array.isArray(value.p) || value.p.length % 2 !== 0)
    throw new UserError('link.badPoints', {}, "the link's points are damaged");
  const points = [];
  for (let i = 0; i < value.p.length; i += 2) points.push({ x: value.p[i], y: value.p[i + 1] });
  return validateDoc({
    points,
    tension: value.t,
    grain: value.g,
    closed: value.c === 1,
    ends: value.e === 'r' ? 'reflect' : value.e === 'd' ? 'duplicate' : value.e,
    alpha: value.a,
  });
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
