import { describe, expect, it } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { decodeShare, encodeShare } from '../../src/state/share.js';

describe('share links', () => {
  it('round-trips a document through the URL hash', () => {
    const doc = makeDoc(
      [
        { x: 10.25, y: 20.5 },
        { x: 300, y: 40 },
        { x: 5, y: 600 },
      ],
      { tension: 0.8, grain: 33, closed: true, ends: 'reflect', alpha: 0.5 },
    );
    const hash = encodeShare(doc);
    expect(hash).toMatch(/^#path=[A-Za-z0-9_-]+$/);
    expect(decodeShare(hash)).toEqual(doc);
  });

  it('ignores other hashes and explains a damaged link', () => {
    expect(decodeShare('')).toBeNull();
    expect(decodeShare('#top')).toBeNull();
    expect(() => decodeShare('#path=%%%')).toThrow('the link is damaged');
    const tampered = '#path=' + btoa(JSON.stringify({ v: 1, p: [1, 2, 'x', 4], t: 0.5, g: 20, c: 0, e: 'd', a: 0 }));
    expect(() => decodeShare(tampered)).toThrow('points[1].x is not a finite number');
    const odd = '#path=' + btoa(JSON.stringify({ v: 1, p: [1, 2, 3] }));
    expect(() => decodeShare(odd)).toThrow("the link's points are damaged");
  });
});
