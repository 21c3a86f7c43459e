import { describe, expect, it, vi } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { STORAGE_KEY } from '../../src/state/storage.js';
import { createStore } from '../../src/state/store.js';
import { SAVE_INTERVAL, startAutosave } from '../../src/ui/autosave.js';

function setup(save = () => ({ ok: true })) {
  vi.useFakeTimers();
  const win = Object.assign(new EventTarget(), { setTimeout, clearTimeout });
  const doc = Object.assign(new EventTarget(), { visibilityState: 'visible' });
  const store = createStore({
    doc: makeDoc([
      { x: 0, y: 0 },
      { x: 10, y: 10 },
    ]),
  });
  const storage = { save: vi.fn(save), load: vi.fn() };
  const events = { failures: [], otherTab: 0 };
  startAutosave({
    store,
    storage: /** @type {any} */ (storage),
    win: /** @type {any} */ (win),
    doc: /** @type {any} */ (doc),
    extra: () => ({ lang: 'en' }),
    onFailure: (r) => events.failures.push(r),
    onOtherTab: () => events.otherTab++,
  });
  return { win, doc, store, storage, events };
}

describe('autosave', () => {
  it('saves every change, at most once per interval, and not the car moving', () => {
    const { store, storage } = setup();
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
    vi.useRealTimers();
  });

  it('saves at once when the page is hidden or left', () => {
    const { win, doc, store, storage } = setup();
    store.actions.addPoint(5, 5);
    doc.visibilityState = 'hidden';
    doc.dispatchEvent(new Event('visibilitychange'));
    expect(storage.save).toHaveBeenCalledTimes(1);
    win.dispatchEvent(new Event('pagehide'));
    expect(storage.save).toHaveBeenCalledTimes(2);
    vi.useRealTimers();
  });

  it('reports a failing save once, and another tab writing over this one', () => {
    const { win, store, events } = setup(() => ({ ok: false, reason: 'storage is full' }));
    store.actions.addPoint(1, 1);
    vi.advanceTimersByTime(SAVE_INTERVAL);
    store.actions.addPoint(2, 2);
    vi.advanceTimersByTime(SAVE_INTERVAL);
    expect(events.failures).toEqual(['storage is full']);
    win.dispatchEvent(Object.assign(new Event('storage'), { key: STORAGE_KEY, newValue: '{}' }));
    win.dispatchEvent(Object.assign(new Event('storage'), { key: 'other', newValue: '{}' }));
    expect(events.otherTab).toBe(1);
    vi.useRealTimers();
  });
});
