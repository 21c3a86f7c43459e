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

  it('carries the points’ own τ, and refuses a damaged list of them', () => {
    const doc = makeDoc([
      { x: 1, y: 2, tension: 0.25 },
      { x: 3, y: 4 },
      { x: 5, y: 6, tension: 1 },
    ]);
    const hash = encodeShare(doc);
    expect(JSON.parse(atob(hash.slice(6).replace(/-/g, '+').replace(/_/g, '/'))).kt).toEqual([0, 0.25, 2, 1]);
    expect(decodeShare(hash)).toEqual(doc);
    const link = (extra) => '#path=' + btoa(JSON.stringify({ v: 2, p: [0, 0, 10, 10], ...extra }));
    for (const kt of [[0, 0.2, 0, 0.8], [5, 0.5], [-1, 0.5], [0.5, 0.5], [0, 0.5, 1], 'x']) {
      expect(() => decodeShare(link({ kt })), JSON.stringify(kt)).toThrow("the link's points are damaged");
    }
    expect(() => decodeShare(link({ kt: [1, 2] }))).toThrow('points[1].tension must be in [0, 1], got 2');
    expect(() => decodeShare(link({ kt: [1, null] }))).toThrow('points[1].tension must be a number');
    expect(() => decodeShare('#path=' + btoa(JSON.stringify({ v: 3, p: [] })))).toThrow('made by a newer version');
    expect(decodeShare(link({}))?.points).toEqual([
      { x: 0, y: 0 },
      { x: 10, y: 10 },
    ]);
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
