import { createCar } from '../car/carState.js';
import { validateView } from './document.js';
import { decodeShare } from './share.js';

/**
 * What the editor opens with, in order: a share link in the URL, the autosaved work, the
 * example. A damaged link or corrupt saved data is passed over with a message, never thrown.
 * @param {object} input
 * @param {string} input.hash location.hash
 * @param {ReturnType<ReturnType<typeof import('./storage.js').createStorage>['load']>} input.saved
 * @param {() => import('./document.js').Doc} input.example the example document, made on demand
 * @param {(key: string, vars?: Record<string, string | number>) => string} input.t
 * @returns {{ doc: import('./document.js').Doc, view: import('./document.js').View,
 *   car: import('../car/carState.js').Car, message: string }}
 */
export function startState({ hash, saved, example, t }) {
  let doc = null;
  let message = '';
  try {
    doc = decodeShare(hash);
    if (doc) message = t('status.shared');
  } catch (e) {
    message = t('status.badLink', { reason: /** @type {Error} */ (e).message });
  }
  if (!doc && saved.status === 'ok') {
    doc = saved.doc;
    message ||= t('status.restored');
  }
  if (!doc && saved.status === 'corrupt') message = t('status.corrupt', { reason: saved.reason });
  let car = createCar();
  if (saved.status === 'ok' && saved.extra.car && typeof saved.extra.car === 'object') {
    try {
      car = createCar(/** @type {Record<string, unknown>} */ (saved.extra.car));
    } catch {
      // a bad saved car setting falls back to the defaults; the curve is what matters
    }
  }
  return { doc: doc ?? example(), view: saved.status === 'ok' ? saved.view : validateView(null), car, message };
}
