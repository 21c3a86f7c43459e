import { serialize, validateView } from '../state/document.js';

/**
 * `window.cardinal`: a small scripting handle for the devtools console and the browser tests.
 * Reads are plain copies; writes go through the same validated, undoable actions as the UI.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {(name: string) => void} deps.loadExample
 * @param {() => Record<string, unknown>} [deps.extraState] more state to report (the car)
 */
export function createAutomation({ store, loadExample, extraState = () => ({}) }) {
  return Object.freeze({
    /** @returns {Record<string, unknown>} a plain, detached copy of the state */
    getState() {
      const { doc, view, selected } = store.getState();
      const { format, version, ...rest } = serialize(doc, view);
      return structuredClone({ ...rest, selected, canUndo: store.canUndo(), canRedo: store.canRedo(), ...extraState() });
    },
    /**
     * Applies a validated change as one undoable edit. Throws, changing nothing, when invalid.
     * @param {Record<string, unknown>} partial any of points, tension, grain, closed, ends, alpha, view
     */
    setState(partial) {
      if (!partial || typeof partial !== 'object') throw new TypeError('setState expects an object');
      const { view, ...docPart } = /** @type {Record<string, unknown>} */ (partial);
      if (Object.keys(docPart).length > 0) store.actions.loadDoc({ ...store.getState().doc, ...docPart });
      if (view && typeof view === 'object') store.actions.setView(validateView({ ...store.getState().view, ...view }));
    },
    /** @param {string} name road | loop | racetrack | zigzag */
    loadExample(name) {
      loadExample(name);
    },
    undo: () => store.actions.undo(),
    redo: () => store.actions.redo(),
  });
}
