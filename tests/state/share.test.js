import { describe, expect, it } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { DEFAULT_TIMING } from '../../src/state/timingSettings.js';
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
    expect(() => decodeShare('#path=' + btoa(JSON.stringify({ v: 5, p: [] })))).toThrow('made by a newer version');
    expect(decodeShare(link({}))?.points).toEqual([
      { x: 0, y: 0 },
      { x: 10, y: 10 },
    ]);
  });

  it('carries the timing (what differs from the defaults) and the points’ own speeds (version 3)', () => {
    const doc = makeDoc(
      [
        { x: 1, y: 2, speed: 80 },
        { x: 3, y: 4 },
        { x: 5, y: 6, speed: 900, tension: 0.5 },
      ],
      { timing: { ...DEFAULT_TIMING, kind: 'eased', easing: 'cubic-bezier(0.3, -0.4, 0.6, 1.5)' } },
    );
    const hash = encodeShare(doc);
    const compact = JSON.parse(atob(hash.slice(6).replace(/-/g, '+').replace(/_/g, '/')));
    expect(compact.v).toBe(4);
    expect(compact.m).toEqual({ kind: 'eased', easing: 'cubic-bezier(0.3, -0.4, 0.6, 1.5)' });
    expect(compact.kv).toEqual([0, 80, 2, 900]);
    expect(decodeShare(hash)).toEqual(doc);
    // The defaults travel as nothing at all, and a link without timing opens at them.
    expect(JSON.parse(atob(encodeShare(makeDoc([{ x: 0, y: 0 }])).slice(6))).m).toBeUndefined();
    const link = (extra) => '#path=' + btoa(JSON.stringify({ v: 3, p: [0, 0, 10, 10], ...extra }));
    expect(decodeShare(link({}))?.timing).toBe(DEFAULT_TIMING);
    expect(() => decodeShare(link({ m: { duration: -1 } }))).toThrow('timing.duration must be in [0.1, 600], got -1');
    expect(() => decodeShare(link({ kv: [1, 0] }))).toThrow('points[1].speed must be in [10, 1000], got 0');
  });

  it('carries Kochanek–Bartels’ continuity and bias, the curve’s and the points’ own (version 4)', () => {
    const doc = makeDoc(
      [
        { x: 1, y: 2, continuity: -1 },
        { x: 3, y: 4, bias: 0.25, tension: 0.1 },
        { x: 5, y: 6 },
      ],
      { curve: 'kochanek-bartels', continuity: 0.3, bias: -0.5 },
    );
    const hash = encodeShare(doc);
    const compact = JSON.parse(atob(hash.slice(6).replace(/-/g, '+').replace(/_/g, '/')));
    expect([compact.f, compact.cn, compact.bs, compact.kcn, compact.kbs]).toEqual([
      'kochanek-bartels',
      0.3,
      -0.5,
      [0, -1],
      [1, 0.25],
    ]);
    expect(decodeShare(hash)).toEqual(doc);
    // A version 3 link has neither: both 0.
    const old = decodeShare('#path=' + btoa(JSON.stringify({ v: 3, p: [0, 0, 10, 10], f: 'cardinal', t: 0.2 })));
    expect([old?.continuity, old?.bias]).toEqual([0, 0]);
    const bad = '#path=' + btoa(JSON.stringify({ v: 4, p: [0, 0, 10, 10], kcn: [1, -1.5] }));
    expect(() => decodeShare(bad)).toThrow('points[1].continuity must be in [-1, 1], got -1.5');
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
