import { describe, expect, it } from 'vitest';
import { buildSpline, sampleSpline } from '../../src/spline/index.js';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';
import { liveDerived } from '../../src/ui/liveDerived.js';

const points = Array.from({ length: 12 }, (_, i) => ({ x: i * 40, y: (i % 3) * 50 }));

describe('liveDerived', () => {
  it('updates locally for a run of moves, or a run of one point’s τ, and rebuilds for a mix', () => {
    const store = createStore({ doc: makeDoc(points) });
    const derived = liveDerived(store);
    const agrees = (d) => {
      const { doc } = store.getState();
      expect(d.samples).toEqual(sampleSpline(doc.points, doc));
      expect(d.spline.coeffs).toEqual(buildSpline(doc.points, doc).coeffs);
      return d;
    };
    agrees(derived());
    store.actions.setPointOption(5, 'tension', 0.7);
    store.actions.setPointOption(5, 'tension', 0.9);
    expect(agrees(derived()).changed).toEqual([4, 5]);
    store.actions.movePoint(5, 300, 10);
    expect(agrees(derived()).changed).toEqual([3, 4, 5, 6]);
    // A move, then the same point's τ, before one frame: derive cannot update from the last change alone.
    store.actions.movePoint(5, 310, 20);
    store.actions.setPointOption(5, 'tension', 0.1);
    expect(agrees(derived()).changed).toBeNull();
    store.actions.setPointOption(2, 'tension', 0.3);
    store.actions.setPointOption(7, 'tension', 0.3);
    expect(agrees(derived()).changed).toBeNull();
  });
});
