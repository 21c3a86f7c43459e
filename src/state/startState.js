import { createCar } from '../car/carState.js';
import { validateView } from './document.js';
import { checkTiming, DEFAULT_TIMING } from './timingSettings.js';
import { decodeShare, SHARE_PREFIX } from './share.js';

/**
 * What the editor opens with: the autosaved work, or else the example. A share link in the URL
 * is returned apart, as `incoming`: the caller opens it as an undoable edit over the saved
 * work (which goes to Recent), so that opening a link never destroys anything. With nothing
 * saved, the link's path is the start itself. A damaged link or corrupt saved data is passed
 * over with a message, never thrown.
 * @param {object} input
 * @param {string} input.hash location.hash
 * @param {ReturnType<ReturnType<typeof import('./storage.js').createStorage>['load']>} input.saved
 * @param {() => import('./document.js').Doc} input.example the example document, made on demand
 * @param {(key: string, vars?: Record<string, string | number>) => string} input.t
 * @param {(error: unknown) => string} [input.explain] an error in the page's language (its English message by default)
 * @returns {{ doc: import('./document.js').Doc, view: import('./document.js').View,
 *   car: import('../car/carState.js').Car, message: string, incoming: import('./document.js').Doc | null,
 *   fromLink: boolean }} fromLink: the URL carried a share link (read or not)
 */
export function startState({ hash, saved, example, t, explain = (e) => String(/** @type {Error} */ (e)?.message ?? e) }) {
  let doc = null;
  let incoming = null;
  let message = '';
  try {
    incoming = decodeShare(hash);
  } catch (e) {
    message = t('status.badLink', { reason: explain(e) });
  }
  if (saved.status === 'ok') {
    doc = saved.doc;
    if (!incoming) message ||= t('status.restored');
  } else if (incoming) {
    doc = incoming;
    incoming = null;
    message = t('work.link');
  }
  if (saved.status === 'corrupt') {
    const reason = saved.error ? explain(saved.error) : saved.reason;
    const corrupt = t(doc ? 'status.corruptKept' : 'status.corrupt', { reason });
    message = doc ? `${message} — ${corrupt}` : corrupt;
  }
  let car = createCar();
  if (saved.status === 'ok' && saved.extra.car && typeof saved.extra.car === 'object') {
    try {
      car = createCar(/** @type {Record<string, unknown>} */ (saved.extra.car));
    } catch {
      // a bad saved car setting falls back to the defaults; the curve is what matters
    }
  }
  // Before version 5 the speed was a setting of the car, not of the work: an autosave of then
  // keeps its speed as the timing's.
  if (doc && doc.timing === DEFAULT_TIMING && saved.status === 'ok') doc = withSavedSpeed(doc, saved.extra.car);
  return {
    doc: doc ?? example(),
    view: saved.status === 'ok' ? saved.view : validateView(null),
    car,
    message,
    incoming,
    fromLink: hash.startsWith(SHARE_PREFIX),
  };
}

/**
 * @param {import('./document.js').Doc} doc a document without timing of its own
 * @param {unknown} car the autosave's car settings
 */
function withSavedSpeed(doc, car) {
  const speed = car && typeof car === 'object' ? /** @type {Record<string, unknown>} */ (car).speed : undefined;
  if (speed === undefined) return doc;
  try {
    return Object.freeze({ ...doc, timing: checkTiming({ speed }) });
  } catch {
    return doc; // a bad saved speed falls back to the default, as a bad car setting does
  }
}
