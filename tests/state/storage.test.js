import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { createStorage, STORAGE_KEY, UNREADABLE_KEY } from '../../src/state/storage.js';

function memoryStorage() {
  const data = new Map();
  return {
    data,
    getItem: (k) => (data.has(k) ? data.get(k) : null),
    setItem: (k, v) => void data.set(k, String(v)),
  };
}

describe('storage', () => {
  const doc = makeDoc(
    [
      { x: 1, y: 2 },
      { x: 5, y: 9 },
    ],
    { grain: 7 },
  );

  it('saves and restores the work with extra settings', () => {
    const mem = memoryStorage();
    const storage = createStorage(() => /** @type {any} */ (mem));
    expect(storage.load()).toEqual({ status: 'empty' });
    expect(storage.save(doc, DEFAULT_VIEW, { lang: 'zh' })).toEqual({ ok: true });
    expect(storage.load()).toEqual({ status: 'ok', doc, view: DEFAULT_VIEW, extra: { lang: 'zh' } });
  });

  it('reports corrupt or foreign data instead of loading it', () => {
    const mem = memoryStorage();
    const storage = createStorage(() => /** @type {any} */ (mem));
    mem.data.set(STORAGE_KEY, '{not json');
    expect(storage.load()).toMatchObject({ status: 'corrupt', reason: 'not valid JSON', error: { code: 'file.notJson' } });
    mem.data.set(STORAGE_KEY, JSON.stringify({ format: 'cardinal-path-studio', version: 99 }));
    expect(storage.load()).toMatchObject({ status: 'corrupt', reason: expect.stringContaining('unsupported version 99') });
  });

  it('keeps unreadable saved data aside before anything can save over it', () => {
    const mem = memoryStorage();
    const storage = createStorage(() => /** @type {any} */ (mem));
    mem.data.set(STORAGE_KEY, '{"format":"cardinal-path-studio","version":7}');
    expect(storage.load().status).toBe('corrupt');
    storage.save(doc, DEFAULT_VIEW);
    expect(mem.getItem(UNREADABLE_KEY)).toBe('{"format":"cardinal-path-studio","version":7}');
  });

  it('when the storage is full it asks for room (Recent gives way) and tries again', () => {
    let room = 2;
    let refusals = 0;
    const storage = createStorage(
      () =>
        /** @type {any} */ ({
          getItem: () => null,
          setItem: () => {
            if (room > 0) {
              refusals++;
              throw Object.assign(new Error('full'), { name: 'QuotaExceededError' });
            }
          },
        }),
      { makeRoom: () => room-- > 0 },
    );
    expect(storage.save(doc, DEFAULT_VIEW)).toEqual({ ok: true });
    expect(refusals).toBe(2);
  });

  it('survives a full or disabled storage', () => {
    const full = createStorage(
      () =>
        /** @type {any} */ ({
          getItem: () => null,
          setItem: () => {
            throw Object.assign(new Error('full'), { name: 'QuotaExceededError' });
          },
        }),
    );
    expect(full.save(doc, DEFAULT_VIEW)).toEqual({ ok: false, reason: 'storage is full', code: 'storage.full' });
    const disabled = createStorage(() => {
      throw new Error('SecurityError');
    });
    expect(disabled.load()).toEqual({ status: 'empty' });
    expect(disabled.save(doc, DEFAULT_VIEW)).toEqual({
      ok: false,
      reason: 'storage is not available',
      code: 'storage.unavailable',
    });
  });
});
