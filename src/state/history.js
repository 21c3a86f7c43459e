/** Edits of one kind closer together than this (ms) merge into one undo step. */
export const MERGE_WINDOW = 1000;

/**
 * The undo history of documents: the steps behind and ahead, the gesture under way (a drag,
 * whose edits become one step), and the merging of bursts (slider drags, nudges). It holds
 * documents only; the store decides what they mean.
 * @template D
 * @param {() => number} now the clock, ms
 */
export function createHistory(now) {
  /** @type {D[]} */
  const past = [];
  /** @type {D[]} */
  const future = [];
  /** @type {D | null} the document when the current gesture began */
  let gestureStart = null;
  /** @type {{ key: string, time: number } | null} */
  let lastMerge = null;

  return {
    /**
     * Records that `current` is about to be replaced by an edit. Inside a gesture nothing is
     * recorded (the gesture's start is); an edit with the same merge key as the last one, within
     * MERGE_WINDOW, merges into its step.
     * @param {D} current @param {string} [mergeKey]
     */
    record(current, mergeKey) {
      if (gestureStart !== null) return;
      const t = now();
      const merging =
        mergeKey !== undefined && lastMerge?.key === mergeKey && t - lastMerge.time <= MERGE_WINDOW && past.length > 0;
      if (!merging) past.push(current);
      future.length = 0;
      lastMerge = mergeKey === undefined ? null : { key: mergeKey, time: t };
    },
    /** @param {D} current */
    begin(current) {
      if (gestureStart === null) gestureStart = current;
    },
    /** @returns {D | null} the document the gesture began with, or null outside one */
    cancel() {
      const start = gestureStart;
      gestureStart = null;
      return start;
    },
    /** Ends a gesture; one that changed nothing leaves no step. @param {D} current */
    end(current) {
      if (gestureStart === null) return;
      const start = gestureStart;
      gestureStart = null;
      if (start !== current) {
        past.push(start);
        future.length = 0;
        lastMerge = null;
      }
    },
    inGesture: () => gestureStart !== null,
    /** @returns {D | null} the document a gesture under way began with, null outside one */
    gestureStart: () => gestureStart,
    /** @param {D} current @returns {D | undefined} the document to go back to */
    undo(current) {
      const prev = past.pop();
      if (prev !== undefined) {
        future.push(current);
        lastMerge = null;
      }
      return prev;
    },
    /** @param {D} current @returns {D | undefined} the document to go forward to */
    redo(current) {
      const next = future.pop();
      if (next !== undefined) {
        past.push(current);
        lastMerge = null;
      }
      return next;
    },
    /** @param {D} current */
    canUndo: (current) => past.length > 0 || (gestureStart !== null && gestureStart !== current),
    canRedo: () => future.length > 0,
  };
}
