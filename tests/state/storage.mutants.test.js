// Tests added after mutation testing (npm run mutate): every way storage may fail to be there,
// what `extra` and the save meta read as when they are damaged, and what a save reports.
import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, makeDoc, serialize } from '../../src/state/document.js';
import { createStorage, META_KEY, STORAGE_KEY, UNREADABLE_KEY } from '../../src/state/storage.js';

function memoryStorage(failWith) {
  const data = new Map();
  return {
    data,
    getItem: (k) => (data.has(k) ? data.get(k) : null),
    setItem: (k, v) => {
      if (failWith !== undefined) throw failWith;
      data.set(k, String(v));
    },
  };
}
const doc = makeDoc([
  { x: 1, y: 2 },
  { x: 5, y: 9 },
]);
/** @param {unknown} extra */
const saved = (extra) => JSON.stringify({ ...serialize(doc, DEFAULT_VIEW), extra });

describe('createStorage().load', () => {
  it('is empty without a storage, with a storage that throws on access, and with one that throws on read', () => {
    expect(createStorage(() => null).load()).toEqual({ status: 'empty' });
    expect(
      createStorage(() => {
        throw new DOMException('denied', 'SecurityError');
      }).load(),
    ).toEqual({ status: 'empty' });
    const unreadable = {
      getItem: () => {
        throw new Error('no');
      },
      setItem: () => {},
    };
    expect(createStorage(() => /** @type {any} */ (unreadable)).load()).toEqual({ status: 'empty' });
  });

  it('reads extra settings only when they are an object', () => {
    for (const [extra, expected] of [
      [{ lang: 'zh' }, { lang: 'zh' }],
      [null, {}],
      ['zh', {}],
      [7, {}],
      [undefined, {}],
    ]) {
      const s = memoryStorage();
      s.data.set(STORAGE_KEY, saved(extra));
      const result = createStorage(() => /** @type {any} */ (s)).load();
      expect(result.status).toBe('ok');
      expect(/** @type {any} */ (result).extra).toEqual(expected);
    }
  });

  it('keeps the first unreadable data aside, not a later one', () => {
    const s = memoryStorage();
    const storage = createStorage(() => /** @type {any} */ (s));
    s.data.set(STORAGE_KEY, '{broken');
    expect(storage.load()).toMatchObject({ status: 'corrupt', reason: 'not valid JSON' });
    s.data.set(STORAGE_KEY, '{"format":"other"}');
    expect(storage.load().status).toBe('corrupt');
    expect(s.data.get(UNREADABLE_KEY)).toBe('{broken');
  });
});

describe('createStorage().meta', () => {
  const none = { tab: '', revision: 0, at: 0 };
  /** @param {string | undefined} text */
  const metaOf = (text) => {
    const s = memoryStorage();
    if (text !== undefined) s.data.set(META_KEY, text);
    return createStorage(() => /** @type {any} */ (s)).meta();
  };

  it('reads a whole meta, with changedAt defaulting to the save time', () => {
    expect(metaOf(JSON.stringify({ tab: 'a', revision: 3, at: 100, changedAt: 90 }))).toEqual({
      tab: 'a',
      revision: 3,
      at: 100,
      changedAt: 90,
    });
    expect(metaOf(JSON.stringify({ tab: 'a', revision: 3, at: 100 }))).toEqual({
      tab: 'a',
      revision: 3,
      at: 100,
      changedAt: 100,
    });
  });

  it('reads a missing, unreadable or incomplete meta as unknown', () => {
    expect(metaOf(undefined)).toEqual(none);
    expect(metaOf('{nope')).toEqual(none);
    expect(metaOf('null')).toEqual(none);
    for (const bad of [
      { revision: 3, at: 100 },
      { tab: 7, revision: 3, at: 100 },
      { tab: 'a', revision: 1.5, at: 100 },
      { tab: 'a', at: 100 },
      { tab: 'a', revision: 3, at: 'now' },
      { tab: 'a', revision: 3 },
    ]) {
      expect(metaOf(JSON.stringify(bad))).toEqual(none);
    }
    expect(createStorage(() => null).meta()).toEqual(none);
  });
});

describe('createStorage().save', () => {
  it('writes the meta only when it is given one', () => {
    const s = memoryStorage();
    const storage = createStorage(() => /** @type {any} */ (s));
    expect(storage.save(doc, DEFAULT_VIEW)).toEqual({ ok: true });
    expect(s.data.has(META_KEY)).toBe(false);
    const meta = { tab: 't', revision: 1, at: 5 };
    expect(storage.save(doc, DEFAULT_VIEW, {}, meta)).toEqual({ ok: true });
    expect(JSON.parse(s.data.get(META_KEY))).toEqual(meta);
  });

  it('says which way it failed: unavailable, full, or refused (whatever was thrown)', () => {
    expect(createStorage(() => null).save(doc, DEFAULT_VIEW)).toMatchObject({ ok: false, code: 'storage.unavailable' });
    const full = memoryStorage(new DOMException('full', 'QuotaExceededError'));
    expect(createStorage(() => /** @type {any} */ (full)).save(doc, DEFAULT_VIEW)).toEqual({
      ok: false,
      reason: 'storage is full',
      code: 'storage.full',
    });
    for (const thrown of [new TypeError('no'), null, 'nope']) {
      const s = memoryStorage(thrown);
      expect(createStorage(() => /** @type {any} */ (s)).save(doc, DEFAULT_VIEW)).toEqual({
        ok: false,
        reason: 'storage refused the data',
        code: 'storage.refused',
      });
    }
  });
});
