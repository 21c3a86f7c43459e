import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { createRecent, RECENT_KEY, RECENT_MAX } from '../../src/state/recent.js';

/** A Storage that refuses values longer than `quota` characters in all. */
function memoryStorage(quota = Infinity) {
  const data = new Map();
  const used = () => [...data.values()].reduce((n, v) => n + v.length, 0);
  return {
    data,
    getItem: (k) => (data.has(k) ? data.get(k) : null),
    setItem(k, v) {
      const old = data.get(k)?.length ?? 0;
      if (used() - old + String(v).length > quota) throw new DOMException('full', 'QuotaExceededError');
      data.set(k, String(v));
    },
    removeItem: (k) => void data.delete(k),
  };
}

const doc = (x, n = 3) => makeDoc(Array.from({ length: n }, (_, i) => ({ x: x + i, y: i })));

describe('recent', () => {
  it('keeps the last RECENT_MAX works, newest first, and drops the oldest', () => {
    let now = 0;
    const mem = /** @type {any} */ (memoryStorage());
    const recent = createRecent(
      () => mem,
      () => ++now,
    );
    for (let i = 0; i < RECENT_MAX + 3; i++) expect(recent.push(doc(i), DEFAULT_VIEW, 'clear')).toBe(true);
    const list = recent.list();
    expect(list).toHaveLength(RECENT_MAX);
    expect(list.map((e) => e.doc.points[0].x)).toEqual([12, 11, 10, 9, 8, 7, 6, 5, 4, 3]);
    expect(list[0]).toMatchObject({ savedAt: 13, reason: 'clear' });
  });

  it('keeps no empty work, and the same work once: an equal older entry moves to the top', () => {
    const mem = /** @type {any} */ (memoryStorage());
    const recent = createRecent(() => mem);
    expect(recent.push(makeDoc([]), DEFAULT_VIEW, 'clear')).toBe(false);
    recent.push(doc(1), DEFAULT_VIEW, 'clear');
    recent.push(doc(2), DEFAULT_VIEW, 'clear');
    recent.push(doc(1), { ...DEFAULT_VIEW, showSamples: true }, 'example');
    expect(recent.list().map((e) => [e.doc.points[0].x, e.reason])).toEqual([
      [1, 'example'],
      [2, 'clear'],
    ]);
  });

  it('get() leaves the entry in the list (an undone reopening loses nothing); a bad index throws', () => {
    const mem = /** @type {any} */ (memoryStorage());
    const recent = createRecent(() => mem);
    expect(() => recent.get(0)).toThrow('there is no recent work to open');
    recent.push(doc(1), DEFAULT_VIEW, 'clear');
    recent.push(doc(2), DEFAULT_VIEW, 'link');
    expect(() => recent.get(2)).toThrow('recent index must be an integer in [0, 1], got 2');
    expect(recent.get(1).doc).toEqual(doc(1));
    expect(recent.list()).toHaveLength(2);
  });

  it('an entry too large for the storage is refused and the list stays as it was', () => {
    const mem = memoryStorage(2500);
    const recent = createRecent(() => /** @type {any} */ (mem));
    recent.push(doc(1), DEFAULT_VIEW, 'clear');
    recent.push(doc(2), DEFAULT_VIEW, 'clear');
    expect(recent.push(doc(3, 200), DEFAULT_VIEW, 'clear')).toBe(false);
    expect(recent.list().map((e) => e.doc.points[0].x)).toEqual([2, 1]);
  });

  it('dropOldest() makes room, one entry at a time', () => {
    const mem = /** @type {any} */ (memoryStorage());
    const recent = createRecent(() => mem);
    recent.push(doc(1), DEFAULT_VIEW, 'clear');
    recent.push(doc(2), DEFAULT_VIEW, 'clear');
    expect(recent.dropOldest()).toBe(true);
    expect(recent.list().map((e) => e.doc.points[0].x)).toEqual([2]);
    expect(recent.dropOldest()).toBe(true);
    expect(recent.dropOldest()).toBe(false);
    expect(mem.getItem(RECENT_KEY)).toBeNull();
  });

  it('drops the oldest entries until the list fits the storage', () => {
    const mem = memoryStorage(3000);
    const recent = createRecent(() => /** @type {any} */ (mem));
    for (let i = 0; i < RECENT_MAX; i++) recent.push(doc(i * 100, 10), DEFAULT_VIEW, 'clear');
    const list = recent.list();
    expect(list.length).toBeGreaterThan(1);
    expect(list.length).toBeLessThan(RECENT_MAX);
    expect(list[0].doc.points[0].x).toBe(900);
    expect(mem.getItem(RECENT_KEY).length).toBeLessThanOrEqual(3000);
  });

  it('passes over damaged entries and disabled storage', () => {
    const mem = memoryStorage();
    mem.setItem(RECENT_KEY, JSON.stringify([{ savedAt: 1, doc: { format: 'other' } }, 7, null]));
    expect(createRecent(() => /** @type {any} */ (mem)).list()).toEqual([]);
    mem.setItem(RECENT_KEY, '{oops');
    expect(createRecent(() => /** @type {any} */ (mem)).list()).toEqual([]);
    const disabled = createRecent(() => {
      throw new Error('denied');
    });
    expect(disabled.list()).toEqual([]);
    expect(disabled.push(doc(1), DEFAULT_VIEW, 'clear')).toBe(false);
  });
});
