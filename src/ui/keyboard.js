/**
 * Keyboard editing. On the canvas: Tab / Shift+Tab walk the points (and let focus leave after
 * the last one, so the page stays navigable), arrows nudge 1 px (Shift: 10 px) as one undo
 * step per burst, Delete / Backspace remove, Escape deselects. Anywhere: Ctrl/Cmd+Z undo,
 * Ctrl/Cmd+Shift+Z or Ctrl+Y redo.
 * @param {HTMLCanvasElement} canvas
 * @param {import('../state/store.js').Store} store
 * @param {(message: string) => void} notify
 */
export function attachKeyboard(canvas, store, notify) {
  const { actions } = store;

  canvas.addEventListener('keydown', (e) => {
    const { doc, selected } = store.getState();
    const n = doc.points.length;
    if (e.key === 'Tab' && n > 0) {
      const next = selected < 0 ? (e.shiftKey ? n - 1 : 0) : selected + (e.shiftKey ? -1 : 1);
      if (next >= 0 && next < n) {
        e.preventDefault();
        actions.select(next);
      } else {
        actions.select(-1);
      }
      return;
    }
    if (e.key === 'Escape') {
      actions.select(-1);
      return;
    }
    if (selected < 0) return;
    if (e.key === 'Delete' || e.key === 'Backspace') {
      e.preventDefault();
      actions.deletePoint(selected);
      return;
    }
    const step = e.shiftKey ? 10 : 1;
    const delta = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] }[e.key];
    if (delta) {
      e.preventDefault();
      const p = doc.points[selected];
      try {
        actions.movePoint(selected, p.x + delta[0], p.y + delta[1], `nudge:${selected}`);
      } catch (err) {
        notify(/** @type {Error} */ (err).message);
      }
    }
  });

  document.addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const target = /** @type {HTMLElement | null} */ (e.target);
    if (
      target &&
      (target.tagName === 'TEXTAREA' || (target.tagName === 'INPUT' && /** @type {HTMLInputElement} */ (target).type === 'text'))
    )
      return;
    const key = e.key.toLowerCase();
    if (key === 'z' && !e.shiftKey) {
      e.preventDefault();
      actions.undo();
    } else if ((key === 'z' && e.shiftKey) || (key === 'y' && e.ctrlKey)) {
      e.preventDefault();
      actions.redo();
    }
  });
}
