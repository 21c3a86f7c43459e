// Tests added after mutation testing (npm run mutate): share links are a format that lives in
// other people's bookmarks, so the compact form is written out here by hand: version checks,
// the short codes, the points' own values, rounding, URL-safe base64, and the length limit.
import { describe, expect, it } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { LIMITS } from '../../src/state/limits.js';
import { decodeShare, encodeShare, SHARE_PREFIX } from '../../src/state/share.js';

/** A hash from a compact object, base64url as the app writes it. @param {unknown} compact */
const link = (compact) => SHARE_PREFIX + btoa(JSON.stringify(compact)).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
/** @param {() => unknown} fn */
function codeOf(fn) {
  try {
    fn();
  } catch (e) {
    return /** @type {any} */ (e).code;
  }
  return 'no error';
}
/** Already on the 0.01 grid that links round to. @param {number} v */
const cents = (v) => Math.round(v * 100) / 100;
const v1 = { v: 1, p: [0, 0, 100, 50, 200, 0], t: 0.5, g: 20, c: 0, e: 'd', a: 0 };

describe('decodeShare', () => {
  it('reads version 1 and version 2 links', () => {
    expect(decodeShare(link(v1))).toMatchObject({ tension: 0.5, grain: 20, closed: false, ends: 'duplicate', alpha: 0 });
    const doc = decodeShare(link({ ...v1, v: 2, f: 'cardinal', kt: [1, 0.25] }));
    expect(doc?.curve).toBe('cardinal');
    expect(doc?.points[1]).toEqual({ x: 100, y: 50, tension: 0.25 });
    expect(doc?.points[0]).toEqual({ x: 0, y: 0 });
  });

  it('refuses a newer link as newer, and any other version as another one', () => {
    expect(codeOf(() => decodeShare(link({ ...v1, v: 5 })))).toBe('link.newerVersion');
    for (const v of [0, '1', null, undefined]) expect(codeOf(() => decodeShare(link({ ...v1, v })))).toBe('link.otherVersion');
    expect(codeOf(() => decodeShare(link(null)))).toBe('link.otherVersion');
    expect(codeOf(() => decodeShare(link([1, 2])))).toBe('link.otherVersion');
  });

  it('maps the short codes both ways: c 1/0, e r/d', () => {
    expect(decodeShare(link({ ...v1, c: 1, e: 'r' }))).toMatchObject({ closed: true, ends: 'reflect' });
    expect(decodeShare(link({ ...v1, c: 0, e: 'd' }))).toMatchObject({ closed: false, ends: 'duplicate' });
    // an unknown code is not passed through as some other value: it is refused as the option's
    expect(codeOf(() => decodeShare(link({ ...v1, e: 'x' })))).toBe('option.notOneOf');
  });

  it("refuses damaged points' own values: odd list, unknown or repeated point, bad value", () => {
    const v2 = { ...v1, v: 2, f: 'cardinal' };
    for (const kt of [[1], [5, 0.2], [1.5, 0.2], [-1, 0.2], ['1', 0.2], [1, 0.2, 1, 0.3], 'x']) {
      expect(codeOf(() => decodeShare(link({ ...v2, kt })))).toBe('link.badPoints');
    }
    expect(codeOf(() => decodeShare(link({ ...v2, kt: [1, 2] })))).toBe('number.outOfRange');
  });

  it('refuses a link longer than maxLinkChars before reading it, and reads one that long', () => {
    const long = 'A'.repeat(LIMITS.maxLinkChars);
    expect(codeOf(() => decodeShare(SHARE_PREFIX + long + 'A'))).toBe('link.tooLong');
    // exactly the limit is read: it is damaged (zeros are not JSON), not too long
    expect(codeOf(() => decodeShare(SHARE_PREFIX + long))).toBe('link.damaged');
  });
});

describe('encodeShare', () => {
  it('rounds coordinates to 0.01', () => {
    const doc = makeDoc([
      { x: 10.256, y: -3.333 },
      { x: 0.004, y: 99.995 },
    ]);
    expect(decodeShare(encodeShare(doc))?.points).toEqual([
      { x: 10.26, y: -3.33 },
      { x: 0, y: 100 },
    ]);
  });

  it('writes URL-safe base64 without padding, which decodeShare reads back', () => {
    for (let i = 0; i < 40; i++) {
      const doc = makeDoc(
        [
          [i * 3.17, 250 - i * 7.31],
          [999.99 - i, i * i * 0.37],
          [63.63 + i, 255.25],
        ].map(([x, y]) => ({ x: cents(x), y: cents(y) })),
      );
      const hash = encodeShare(doc);
      expect(hash.slice(SHARE_PREFIX.length)).toMatch(/^[A-Za-z0-9_-]+$/);
      expect(decodeShare(hash)).toEqual(doc);
    }
  });

  it('decodes base64url in full, - and _ included (a field it does not know is ignored)', () => {
    // "???" is "Pz8/" in base64: the link carries "_", which must be read back as "/"
    const hash = link({ ...v1, note: '???>>>' });
    expect(hash).toMatch(/[-_]/);
    expect(decodeShare(hash)?.points).toHaveLength(3);
  });
});
