import { describe, expect, it } from 'vitest';
import { exportShareLink } from '../../src/export/exportShareLink.js';
import { makeDoc } from '../../src/state/document.js';
import { decodeShare, SHARE_PREFIX } from '../../src/state/share.js';

const address = 'https://example.org/studio/?lang=zh';
const doc = makeDoc(
  [
    { x: 10.25, y: 20.5 },
    { x: 300, y: 40 },
    { x: 5, y: 600 },
  ],
  { tension: 0.8, grain: 33, closed: true, ends: 'reflect', alpha: 0.5 },
);

describe('exportShareLink', () => {
  it("is the page's address with the path in its hash, a link with no file name", () => {
    const link = exportShareLink({ doc, address });
    expect(link.mime).toBe('text/uri-list');
    expect(link).not.toHaveProperty('filename');
    expect(link.text.startsWith(address + SHARE_PREFIX)).toBe(true);
    expect(new URL(link.text).searchParams.get('lang')).toBe('zh');
  });

  it('decodes back to the same work', () => {
    const { hash } = new URL(exportShareLink({ doc, address }).text);
    expect(decodeShare(hash)).toEqual(doc);
  });

  it('rounds coordinates to 0.01 px', () => {
    const fine = makeDoc([
      { x: 1.23456, y: 7.891 },
      { x: 2, y: 3 },
    ]);
    const { hash } = new URL(exportShareLink({ doc: fine, address }).text);
    expect(decodeShare(hash)?.points[0]).toEqual({ x: 1.23, y: 7.89 });
  });
});
