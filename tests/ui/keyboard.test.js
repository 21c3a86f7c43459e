// @vitest-environment jsdom
import { describe, expect, it, vi } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';
import { attachKeyboard } from '../../src/ui/keyboard.js';

function setup() {
  document.body.replaceChildren();
  const canvas = document.createElement('canvas');
  const button = document.createElement('button');
  document.body.append(canvas, button);
  const store = createStore({
    doc: makeDoc([
      { x: 10, y: 10 },
      { x: 100, y: 80 },
    ]),
  });
  const togglePlay = vi.fn();
  const tools = { dragging: () => false, cancelDrag: vi.fn(), derived: /** @type {any} */ (() => ({})), togglePlay };
  attachKeyboard(canvas, store, vi.fn(), tools);
  /** @param {EventTarget} target @param {KeyboardEventInit} init */
  const press = (target, init) => {
    const e = new KeyboardEvent('keydown', { bubbles: true, cancelable: true, ...init });
    target.dispatchEvent(e);
    return e;
  };
  return { canvas, button, store, togglePlay, press };
}

describe('attachKeyboard: Space', () => {
  it('plays and pauses from the canvas and the page, and takes the key from the browser (no scroll)', () => {
    const { canvas, togglePlay, press } = setup();
    expect(press(canvas, { key: ' ' }).defaultPrevented).toBe(true);
    expect(press(document.body, { key: ' ' }).defaultPrevented).toBe(true);
    expect(togglePlay).toHaveBeenCalledTimes(2);
  });

  it('leaves Space to a button (and to fields), and ignores it with a modifier', () => {
    const { button, togglePlay, press } = setup();
    expect(press(button, { key: ' ' }).defaultPrevented).toBe(false);
    press(document.body, { key: ' ', ctrlKey: true });
    press(document.body, { key: ' ', altKey: true });
    expect(togglePlay).not.toHaveBeenCalled();
  });

  it('still leaves undo to Ctrl+Z and moves a selected point with the arrows', () => {
    const { canvas, store, press } = setup();
    store.actions.select(1);
    press(canvas, { key: 'ArrowRight', shiftKey: true });
    expect(store.getState().doc.points[1]).toEqual({ x: 110, y: 80 });
    press(document.body, { key: 'z', ctrlKey: true });
    expect(store.getState().doc.points[1]).toEqual({ x: 100, y: 80 });
  });
});

describe('attachKeyboard: the view keys by where the focus is', () => {
  /** A page of its own: the earlier tests' page listeners have no camera. @param {string} tag @param {string} [type] */
  const focused = (tag, type) => {
    const page = document.implementation.createHTMLDocument('keys');
    const canvas = page.createElement('canvas');
    const el = page.createElement(tag);
    if (type) /** @type {HTMLInputElement} */ (el).type = type;
    page.body.append(canvas, el);
    const store = createStore({
      doc: makeDoc([
        { x: 10, y: 10 },
        { x: 100, y: 80 },
      ]),
    });
    const holdHand = vi.fn();
    const zoomBy = vi.fn();
    const camera = /** @type {any} */ ({ zoomBy, resetZoom: vi.fn(), fit: vi.fn() });
    const tools = { dragging: () => false, cancelDrag: vi.fn(), derived: /** @type {any} */ (() => ({})), togglePlay: vi.fn() };
    attachKeyboard(canvas, store, vi.fn(), { ...tools, camera, gestures: { holdHand }, sketch: { toggle: vi.fn() } });
    for (const init of [{ key: 'h' }, { key: '+' }, { key: 'a', ctrlKey: true }]) {
      el.dispatchEvent(new KeyboardEvent('keydown', { bubbles: true, cancelable: true, ...init }));
    }
    return { hand: holdHand.mock.calls.length, zoom: zoomBy.mock.calls.length, all: store.getState().selection.length };
  };

  it('act on a checkbox, a slider or a button: after a click there, H still pans and + zooms', () => {
    for (const [tag, type] of [
      ['input', 'checkbox'],
      ['input', 'range'],
      ['button', undefined],
    ]) {
      expect(focused(tag, type), `${tag} ${type}`).toEqual({ hand: 1, zoom: 1, all: 2 });
    }
  });

  it('leave a text or number box, a list and a text area their own keys', () => {
    for (const [tag, type] of [
      ['input', 'text'],
      ['input', 'number'],
      ['select', undefined],
      ['textarea', undefined],
    ]) {
      expect(focused(tag, type), `${tag} ${type}`).toEqual({ hand: 0, zoom: 0, all: 0 });
    }
  });
});
