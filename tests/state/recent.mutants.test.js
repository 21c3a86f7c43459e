// Tests added after mutation testing (npm run mutate): Recent with damaged stored entries, the
// refusals of get() by code and parameters, and dropOldest() on a storage that is nearly full.
import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, makeDoc, serialize } from '../../src/state/document.js';
import { createRecent, RECENT_KEY } from '../../src/state/recent.js';
import { valueOf } from '../../src/state/userError.js';

/** A Storage that refuses a value longer than `quota` characters; removeItem may throw. */
function memoryStorage(quota = Infinity, removeThrows = false) {
  const data = new Map();
  return {
    data,
    getItem: (k) => (data.has(k) ? data.get(k) : null),
    setItem(k, v) {
      if (String(v).length > quota) throw new DOMException('full', 'QuotaExceededError');
      data.set(k, String(v));
    },
    removeItem(k) {
      if (removeThrows) throw new Error('no');
      data.delete(k);
    },
  };
}
const doc = (x) => makeDoc([0, 1, 2].map((i) => ({ x: x + i, y: i })));
const entry = (x, extra = {}) => ({ savedAt: 1000 + x, reason: 'example', doc: serialize(doc(x), DEFAULT_VIEW), ...extra });
/** @param {any} s */
const stored = (s) => JSON.parse(s.data.get(RECENT_KEY));

describe('Recent with damaged stored data', () => {
  it('passes over entries that are not objects or have no document, and still takes new work', () => {
    const s = memoryStorage();
    s.data.set(RECENT_KEY, JSON.stringify([null, 5, 'x', { savedAt: 1, reason: 'x', doc: null }, entry(1)]));
    const recent = createRecent(
      () => /** @type {any} */ (s),
      () => 5000,
    );
    expect(recent.list().map((e) => e.doc.points[0].x)).toEqual([1]);
    expect(recent.push(doc(2), DEFAULT_VIEW, 'link')).toBe(true);
    expect(recent.list().map((e) => e.doc.points[0].x)).toEqual([2, 1]);
    // the non-objects are gone from storage; an object with a damaged document is kept as it was
    expect(stored(s).every((e) => e !== null && typeof e === 'object')).toBe(true);
  });

  it('reads a stored value that is not a list, or not JSON, as an empty list', () => {
    for (const text of ['{"a":1}', '"x"', 'not json']) {
      const s = memoryStorage();
      s.data.set(RECENT_KEY, text);
      expect(createRecent(() => /** @type {any} */ (s)).list()).toEqual([]);
      // and pushing onto it writes a list of the new entry alone
      expect(createRecent(() => /** @type {any} */ (s)).push(doc(3), DEFAULT_VIEW, 'import')).toBe(true);
      expect(stored(s)).toHaveLength(1);
    }
  });

  it('reads a missing reason as "" and a missing or bad time as 0', () => {
    const s = memoryStorage();
    s.data.set(RECENT_KEY, JSON.stringify([entry(1, { savedAt: 'soon', reason: undefined })]));
    expect(createRecent(() => /** @type {any} */ (s)).list()[0]).toMatchObject({ savedAt: 0, reason: '' });
  });
});

describe('Recent get()', () => {
  it('refuses when there is nothing, and an index outside the list, by code', () => {
    const s = memoryStorage();
    const recent = createRecent(() => /** @type {any} */ (s));
    expect(() => recent.get(0)).toThrow(expect.objectContaining({ code: 'recent.empty' }));
    recent.push(doc(1), DEFAULT_VIEW, 'example');
    recent.push(doc(2), DEFAULT_VIEW, 'example');
    for (const index of [-1, 2, 0.5]) {
      expect(() => recent.get(index)).toThrow(
        expect.objectContaining({ code: 'recent.badIndex', params: { max: 1, index: valueOf(index) } }),
      );
    }
    expect(recent.get(0).doc.points[0].x).toBe(2);
    expect(recent.get(1).doc.points[0].x).toBe(1);
  });
});

describe('Recent dropOldest()', () => {
  it('drops one entry, never all of them, when what is left does not fit', () => {
    // only an empty list "[]" would fit now
    const s = memoryStorage(2);
    s.data.set(RECENT_KEY, JSON.stringify([entry(1), entry(2)]));
    const recent = createRecent(() => /** @type {any} */ (s));
    expect(recent.dropOldest()).toBe(false);
    expect(stored(s)).toHaveLength(2);
  });

  it('removes the key for the last entry, and says so when the storage refuses', () => {
    const s = memoryStorage();
    s.data.set(RECENT_KEY, JSON.stringify([entry(1)]));
    expect(createRecent(() => /** @type {any} */ (s)).dropOldest()).toBe(true);
    expect(s.data.has(RECENT_KEY)).toBe(false);
    const stuck = memoryStorage(Infinity, true);
    stuck.data.set(RECENT_KEY, JSON.stringify([entry(1)]));
    expect(createRecent(() => /** @type {any} */ (stuck)).dropOldest()).toBe(false);
    expect(createRecent(() => /** @type {any} */ (memoryStorage())).dropOldest()).toBe(false);
  });
});
