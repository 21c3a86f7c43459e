import { createDeriver } from '../state/derive.js';

/**
 * The derived data of a store's current state, computed when something asks for it. Between
 * two asks it remembers what changed: a run of moves of one point lets derive() update only
 * the segments that point influences; anything else makes it rebuild.
 * @param {import('../state/store.js').Store} store
 * @returns {() => import('../state/derive.js').Derived}
 */
export function liveDerived(store) {
  const deriver = createDeriver();
  /** @type {import('../state/store.js').Change | null} */
  let pending = null;
  store.subscribe((_, change) => {
    if (change.kind !== 'move' && change.kind !== 'doc') return;
    const sameMove = pending?.kind === 'move' && change.kind === 'move' && pending.index === change.index;
    pending = pending === null || sameMove ? change : { kind: 'doc' };
  });
  return () => {
    const result = deriver(store.getState(), pending ?? undefined);
    pending = null;
    return result;
  };
}
