import { createDeriver } from '../state/derive.js';

/**
 * The derived data of a store's current state, computed when something asks for it. Between
 * two asks it remembers what changed: a run of moves of one point, or a run of changes of one
 * point's own value (a slider drag of its τ), lets derive() update only the segments that
 * point influences; anything else between two asks makes it rebuild.
 * @param {import('../state/store.js').Store} store
 * @returns {() => import('../state/derive.js').Derived}
 */
export function liveDerived(store) {
  const deriver = createDeriver();
  /** @type {import('../state/store.js').Change | null} */
  let pending = null;
  store.subscribe((_, change) => {
    if (change.kind !== 'move' && change.kind !== 'knot' && change.kind !== 'doc' && change.kind !== 'timing') return;
    pending = pending === null || sameRun(pending, change) ? change : { kind: 'doc' };
  });
  return () => {
    const result = deriver(store.getState(), pending ?? undefined);
    pending = null;
    return result;
  };
}

/**
 * Whether two changes are one run that derive() can still update locally from the first.
 * @param {import('../state/store.js').Change} a @param {import('../state/store.js').Change} b
 */
function sameRun(a, b) {
  if (a.kind === 'move' && b.kind === 'move') return a.index === b.index;
  if (a.kind === 'knot' && b.kind === 'knot') return a.index === b.index && a.key === b.key;
  if (a.kind === 'timing' && b.kind === 'timing') return true;
  return false;
}
