import { afterEach, describe, expect, it, vi } from 'vitest';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { createRecent } from '../../src/state/recent.js';
import { createStorage, META_KEY } from '../../src/state/storage.js';
import { createStore } from '../../src/state/store.js';
import { SAVE_INTERVAL, startAutosave } from '../../src/ui/autosave.js';

/** One localStorage shared by the "tabs" of a test, refusing more than `quota` characters in all. */
function memoryStorage(quota = Infinity) {
  const data = new Map();
  const used = () => [...data.values()].reduce((n, v) => n + v.length, 0);
  return {
    data,
    used,
    set quota(q) {
      quota = q;
    },
    getItem: (k) => (data.has(k) ? data.get(k) : null),
    setItem(k, v) {
      if (used() - (data.get(k)?.length ?? 0) + String(v).length > quota) throw new DOMException('full', 'QuotaExceededError');
      data.set(k, String(v));
    },
    removeItem: (k) => void data.delete(k),
  };
}

const TWO = [
  { x: 0, y: 0 },
  { x: 10, y: 10 },
];

/** A tab: its own store and autosave over the shared storage. */
function tab(mem, { failing = false, clock = { now: 1000 } } = {}) {
  const win = Object.assign(new EventTarget(), { setTimeout, clearTimeout });
  const page = Object.assign(new EventTarget(), { visibilityState: 'visible' });
  const store = createStore({ doc: makeDoc(TWO) });
  const recent = createRecent(
    () => /** @type {any} */ (mem),
    () => clock.now,
  );
  const real = createStorage(() => /** @type {any} */ (mem), { makeRoom: () => recent.dropOldest() });
  const storage = {
    load: real.load,
    meta: real.meta,
    save: vi.fn(failing ? () => ({ ok: false, reason: 'storage is full', code: 'storage.full' }) : real.save),
  };
  const events = { failures: [], adopted: [], conflicts: [] };
  const autosave = startAutosave({
    store,
    storage: /** @type {any} */ (storage),
    recent,
    win: /** @type {any} */ (win),
    page: /** @type {any} */ (page),
    extra: () => ({ lang: 'en' }),
    onFailure: (r) => events.failures.push(r),
    // As work.adopt does: the other tab's work, at this tab's own view.
    adopt: (d, v) => {
      events.adopted.push(d);
      store.actions.loadDoc(d);
      store.actions.setView({ ...v, camera: store.getState().view.camera });
    },
    onConflict: (c) => events.conflicts.push(c),
    now: () => clock.now,
  });
  const hide = () => {
    page.visibilityState = 'hidden';
    page.dispatchEvent(new Event('visibilitychange'));
    page.visibilityState = 'visible';
  };
  /** What the browser does in every other tab when one writes: a storage event. */
  const told = () => win.dispatchEvent(Object.assign(new Event('storage'), { key: META_KEY, newValue: mem.getItem(META_KEY) }));
  return { win, page, store, storage, recent, events, autosave, hide, told };
}

afterEach(() => vi.useRealTimers());

describe('autosave', () => {
  it('saves every change, at most once per interval, and not the car moving', () => {
    vi.useFakeTimers();
    const { store, storage } = tab(memoryStorage());
    for (let i = 0; i < 10; i++) store.actions.movePoint(1, 10 + i, 10);
    expect(storage.save).not.toHaveBeenCalled();
    vi.advanceTimersByTime(SAVE_INTERVAL);
    expect(storage.save).toHaveBeenCalledTimes(1);
    expect(storage.save.mock.calls[0][0].points[1]).toEqual({ x: 19, y: 10 });
    expect(storage.save.mock.calls[0][2]).toEqual({ lang: 'en' });
    store.actions.play();
    store.actions.scrubCar(0.5);
    vi.advanceTimersByTime(SAVE_INTERVAL);
    expect(storage.save).toHaveBeenCalledTimes(1);
  });

  it('saves at once when the page is hidden or left, but only what changed since the last save', () => {
    vi.useFakeTimers();
    const { win, store, storage, hide } = tab(memoryStorage());
    hide();
    win.dispatchEvent(new Event('pagehide'));
    expect(storage.save).not.toHaveBeenCalled();
    store.actions.addPoint(5, 5);
    hide();
    expect(storage.save).toHaveBeenCalledTimes(1);
    win.dispatchEvent(new Event('pagehide'));
    expect(storage.save).toHaveBeenCalledTimes(1);
    store.actions.addPoint(6, 6);
    win.dispatchEvent(new Event('pagehide'));
    expect(storage.save).toHaveBeenCalledTimes(2);
  });

  it('every save carries the tab and a revision one past the last one stored', () => {
    vi.useFakeTimers();
    const mem = memoryStorage();
    const a = tab(mem);
    a.store.actions.addPoint(5, 5);
    a.hide();
    const first = JSON.parse(mem.getItem(META_KEY));
    expect(first).toEqual({ tab: a.autosave.tab, revision: 1, at: 1000, changedAt: 1000 });
    a.store.actions.addPoint(6, 6);
    a.hide();
    expect(JSON.parse(mem.getItem(META_KEY)).revision).toBe(2);
  });

  it('a stale tab never writes over another tab that saved after it', () => {
    vi.useFakeTimers();
    const mem = memoryStorage();
    const a = tab(mem);
    const b = tab(mem);
    b.store.actions.setOption('tension', 0.9);
    b.hide();
    a.hide();
    a.win.dispatchEvent(new Event('pagehide'));
    expect(JSON.parse(mem.getItem('cardinal-path-studio')).tension).toBe(0.9);
    expect(a.storage.save).not.toHaveBeenCalled();
  });

  it('when both tabs changed, the later edit is the current work, the other is kept in Recent, and both tabs show the current one', () => {
    vi.useFakeTimers();
    const mem = memoryStorage();
    const clock = { now: 1000 };
    const a = tab(mem, { clock });
    const b = tab(mem, { clock });
    b.store.actions.setOption('tension', 0.9);
    clock.now = 2000;
    b.hide();
    // a changed after b saved: a's is newer, b's goes to Recent.
    clock.now = 3000;
    a.store.actions.setOption('tension', 0.1);
    a.hide();
    expect(JSON.parse(mem.getItem('cardinal-path-studio')).tension).toBe(0.1);
    expect(a.recent.list().map((e) => e.doc.tension)).toEqual([0.9]);
    expect(a.events.conflicts).toEqual(['theirsKept']);
    // b edited before a did, but saves after: a's edit is the later, so b's goes to Recent and a's stays.
    clock.now = 3500;
    b.store.actions.setOption('grain', 7);
    clock.now = 4000;
    a.store.actions.setOption('tension', 0.2);
    a.hide();
    b.hide();
    const stored = JSON.parse(mem.getItem('cardinal-path-studio'));
    expect(stored).toMatchObject({ tension: 0.2, grain: 20 });
    expect(b.events.conflicts).toEqual(['mineKept']);
    expect(b.recent.list()[0].doc).toMatchObject({ tension: 0.9, grain: 7 });
    // b now shows the current work (what a reload would restore), and its next edit builds on it.
    expect(b.store.getState().doc).toMatchObject({ tension: 0.2, grain: 20 });
    clock.now = 5000;
    b.store.actions.setOption('grain', 8);
    b.hide();
    expect(JSON.parse(mem.getItem('cardinal-path-studio'))).toMatchObject({ tension: 0.2, grain: 8 });
    expect(b.events.conflicts).toEqual(['mineKept']);
  });

  it('a pan or a zoom is saved, but never counts against another tab’s edit', () => {
    vi.useFakeTimers();
    const mem = memoryStorage();
    const clock = { now: 1000 };
    const a = tab(mem, { clock });
    const b = tab(mem, { clock });
    a.store.actions.setOption('tension', 0.3);
    a.hide();
    // b only pans, after a's edit: a's edit stays the current work; no conflict, nothing to Recent.
    clock.now = 2000;
    b.store.actions.setCamera({ x: 5, y: 6, zoom: 2 });
    b.hide();
    expect(JSON.parse(mem.getItem('cardinal-path-studio')).tension).toBe(0.3);
    expect(b.events.conflicts).toEqual([]);
    expect(b.recent.list()).toEqual([]);
    expect(b.store.getState().doc.tension).toBe(0.3);
    expect(b.store.getState().view.camera).toEqual({ x: 5, y: 6, zoom: 2 });
    // A tab that only panned still follows another tab's save.
    b.store.actions.setCamera({ x: 7, y: 6, zoom: 2 });
    a.store.actions.setOption('tension', 0.4);
    a.hide();
    b.told();
    expect(b.store.getState().doc.tension).toBe(0.4);
    // With nothing else to save, its own pan is saved.
    clock.now = 3000;
    b.store.actions.setCamera({ x: 9, y: 6, zoom: 2 });
    b.hide();
    expect(JSON.parse(mem.getItem('cardinal-path-studio'))).toMatchObject({
      tension: 0.4,
      view: { camera: { x: 9, y: 6, zoom: 2 } },
    });
    expect(a.events.conflicts).toEqual([]);
  });

  it('reports a failing save once, and saveNow says the work is not saved', () => {
    vi.useFakeTimers();
    const { store, events, autosave } = tab(memoryStorage(), { failing: true });
    store.actions.addPoint(1, 1);
    vi.advanceTimersByTime(SAVE_INTERVAL);
    store.actions.addPoint(2, 2);
    vi.advanceTimersByTime(SAVE_INTERVAL);
    expect(events.failures).toEqual(['storage.full']);
    expect(autosave.saveNow()).toBe(false);
  });

  it('a tab with nothing unsaved follows another tab’s save, without saving it back', () => {
    vi.useFakeTimers();
    const mem = memoryStorage();
    const a = tab(mem);
    const b = tab(mem);
    b.store.actions.setOption('tension', 0.9);
    b.hide();
    a.told();
    expect(a.store.getState().doc.tension).toBe(0.9);
    expect(a.events.adopted).toHaveLength(1);
    vi.advanceTimersByTime(SAVE_INTERVAL * 2);
    a.hide();
    expect(a.storage.save).not.toHaveBeenCalled();
    // Its next edit builds on the adopted work: no conflict, nothing pushed to Recent.
    a.store.actions.setOption('grain', 5);
    a.hide();
    expect(a.events.conflicts).toEqual([]);
    expect(JSON.parse(mem.getItem('cardinal-path-studio'))).toMatchObject({ tension: 0.9, grain: 5 });
    expect(a.recent.list()).toEqual([]);
  });

  it('the current work is saved even when Recent filled the storage: Recent gives way, oldest first', () => {
    vi.useFakeTimers();
    const mem = memoryStorage();
    const a = tab(mem);
    for (let i = 0; i < 5; i++) {
      a.recent.push(makeDoc(Array.from({ length: 20 }, (_, j) => ({ x: i * 100 + j, y: j }))), DEFAULT_VIEW, 'clear');
    }
    // Room for about one more Recent entry: not for the 60-point work.
    mem.quota = mem.used() + 1000;
    const before = a.recent.list().length;
    a.store.actions.loadDoc(makeDoc(Array.from({ length: 60 }, (_, j) => ({ x: j + 0.123456, y: 2 * j + 0.654321 }))));
    a.hide();
    expect(JSON.parse(mem.getItem('cardinal-path-studio')).points).toHaveLength(60);
    const after = a.recent.list();
    expect(after.length).toBeLessThan(before);
    expect(after.length).toBeGreaterThan(0);
    // the newest entries are the ones kept
    expect(after[0].doc.points[0].x).toBe(400);
  });
});
