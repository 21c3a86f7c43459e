import { describe, expect, it } from 'vitest';
import { sampleSpline } from '../../src/spline/index.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { makeGhosts, updateGhosts } from '../../src/state/ghosts.js';

const points = Array.from({ length: 12 }, (_, i) => ({ x: i * 50, y: ((i * 37) % 5) * 30 }));
const view = { ...DEFAULT_VIEW, compare: true, compareFamilies: true };

/** The ghosts' samples and sameness, for comparing two sets. */
const shape = (g) => ({
  ghosts: g.ghosts?.map((x) => [x.tension, Array.from(x.samples)]) ?? null,
  families: g.familyGhosts?.map((x) => [x.curve, x.same, Array.from(x.samples)]) ?? null,
});

describe('the compare ghosts', () => {
  it.each(['cardinal', 'kochanek-bartels', 'b-spline', 'natural'])(
    'under the %s, follow a move and a point’s own value segment by segment, equal to ghosts made anew',
    (curve) => {
      let doc = makeDoc(points, { curve });
      const ghosts = makeGhosts(doc, view, sampleSpline(doc.points, doc));
      for (const [change, point] of [
        [
          { kind: 'move', index: 5 },
          { x: 260, y: 140 },
        ],
        [
          { kind: 'knot', index: 5, key: 'tension' },
          { x: 260, y: 140, tension: 0.9 },
        ],
        [
          { kind: 'knot', index: 3, key: 'continuity' },
          { ...points[3], continuity: -1 },
        ],
        [
          { kind: 'move', index: 0 },
          { x: -20, y: 10 },
        ],
      ]) {
        const next = doc.points.map((p, i) => (i === change.index ? { ...p, ...point } : p));
        doc = makeDoc(next, { curve });
        const samples = sampleSpline(doc.points, doc);
        updateGhosts(ghosts, doc, /** @type {any} */ (change), samples);
        expect(shape(ghosts)).toEqual(shape(makeGhosts(doc, view, samples)));
      }
    },
  );

  it('draws τ’s ghosts only for the families τ enters, and marks a family ghost that is this curve', () => {
    const doc = makeDoc(points, { curve: 'b-spline' });
    expect(makeGhosts(doc, view, sampleSpline(points, doc)).ghosts).toBeNull();
    const kb = makeDoc(points, { curve: 'kochanek-bartels' });
    const g = makeGhosts(kb, view, sampleSpline(points, kb));
    expect(g.ghosts?.map((x) => x.tension)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(g.familyGhosts?.map((x) => [x.curve, x.same])).toEqual([
      ['cardinal', 'kochanek-bartels'],
      ['b-spline', null],
      ['natural', null],
    ]);
  });
});
