import { subscript } from '../render/drawGuides.js';
import { h } from './dom.js';

/** Typed positions are shown to this many decimals (a dragged point's x is rarely whole). */
const DIGITS = 2;

/**
 * The selected point's position as two numbers: Enter or leaving a field applies its value as one
 * undoable edit (PanelHandlers.setPosition checks it; a refused value springs back and the point
 * stays). Hidden while no point is selected.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {import('./controls.js').ControlRow} _row the panel row (its place in the section)
 * @param {import('./panel.js').PanelHandlers} on
 * @param {((state: import('../state/store.js').State) => void)[]} updaters
 */
export function positionField(t, _row, on, updaters) {
  let index = -1;
  const name = h('span', {});
  /** @param {'x' | 'y'} axis */
  const field = (axis) => {
    const input = h('input', { id: `ctl-point-${axis}`, type: 'number', step: 'any', class: 'number', 'data-position': axis });
    let rewrite = false;
    const apply = () => {
      rewrite = true;
      // Text the browser cannot read as a number reaches us as '': refused as no number.
      const value = input.value === '' || input.validity.badInput ? undefined : Number(input.value);
      on.setPosition(index, axis, value);
    };
    /** The point's coordinate as the field writes it (what Escape goes back to). */
    let shown = '';
    input.addEventListener('change', apply);
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') apply();
      // Escape takes the typing back: the field shows the point again, and leaving it changes nothing.
      if (e.key === 'Escape' && input.value !== shown) {
        input.value = shown;
        e.preventDefault();
      }
    });
    const update = (/** @type {import('../state/store.js').State} */ state) => {
      const value = state.doc.points[index][axis];
      const text = String(Math.round(value * 10 ** DIGITS) / 10 ** DIGITS);
      if ((rewrite || input.ownerDocument.activeElement !== input) && input.value !== text) input.value = text;
      shown = text;
      rewrite = false;
    };
    const label = h('label', { for: input.id, text: axis });
    return { element: h('span', { class: 'position-axis' }, [label, input]), input, update };
  };
  const x = field('x');
  const y = field('y');
  const box = h('div', { class: 'field position-field', 'data-position-field': '', hidden: true }, [
    h('div', { class: 'label-row' }, [name]),
    h('div', { class: 'row' }, [x.element, y.element]),
  ]);
  updaters.push((state) => {
    index = state.selected;
    if (box.hidden !== index < 0) box.hidden = index < 0;
    if (index < 0) return;
    const point = `p${subscript(index)}`;
    const text = t('point.position', { point });
    if (name.textContent !== text) {
      name.textContent = text;
      x.input.setAttribute('aria-label', t('point.axis', { point, axis: 'x' }));
      y.input.setAttribute('aria-label', t('point.axis', { point, axis: 'y' }));
    }
    x.update(state);
    y.update(state);
  });
  return box;
}
