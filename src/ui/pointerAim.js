import { HIT_RADIUS, hitPoint, nearestOnCurve } from './hitTest.js';

/**
 * What a press on the canvas aims at and does: grab a point (or the selection it belongs to),
 * insert into a segment, or append. Pure of the DOM: world units in, store actions out.
 *
 * @typedef {{ kind: 'point', index: number } | { kind: 'insert', near: NonNullable<ReturnType<typeof nearestOnCurve>> } | { kind: 'append' }} Aim
 * @typedef {{ index: number, grab: { dx: number, dy: number }, group: boolean }} Pressed the point
 *   the drag moves, where the pointer holds it (world units), and whether the whole selection moves with it
 */

/**
 * The hit radius of a kind of pointer in world units: the same on screen at every zoom.
 * @param {string} pointerType mouse | pen | touch @param {{ current: () => { zoom: number } }} camera
 */
export function worldRadius(pointerType, camera) {
  return (HIT_RADIUS[/** @type {'mouse' | 'pen' | 'touch'} */ (pointerType)] ?? HIT_RADIUS.mouse) / camera.current().zoom;
}

/**
 * What a press at p would do. The same radius decides the hover highlight, so what is
 * highlighted is what a click does.
 * @param {import('../state/store.js').Store} store
 * @param {() => import('../state/derive.js').Derived} derived
 * @param {{x: number, y: number}} p world units @param {number} radius world units
 * @returns {Aim}
 */
export function target(store, derived, p, radius) {
  const { doc, selected } = store.getState();
  const hit = hitPoint(doc.points, p.x, p.y, radius, selected);
  if (hit >= 0) return { kind: 'point', index: hit };
  const near = nearestOnCurve(derived(), p.x, p.y);
  if (near && near.distance <= radius) return { kind: 'insert', near };
  return { kind: 'append' };
}

/**
 * Begins a press's gesture and does what it aims at; a refused edit ends the gesture and says why.
 * @param {import('../state/store.js').Store} store @param {Aim} aim
 * @param {{x: number, y: number}} p world units
 * @param {{ toggle: boolean, notify: (error: unknown) => void, place: (p: {x: number, y: number}) => {x: number, y: number} }} how
 *   toggle: Shift is held (a point joins or leaves the selection); place: where an appended point goes (snapping)
 * @returns {Pressed | null}
 */
export function begin(store, aim, p, { toggle, notify, place }) {
  try {
    store.actions.beginGesture();
    return press(store, aim, aim.kind === 'append' ? place(p) : p, toggle);
  } catch (err) {
    store.actions.endGesture();
    notify(err);
    return null;
  }
}

/**
 * Does what a press aims at, inside the gesture already begun: selects (Shift: toggles), inserts
 * or appends. A press on a point of a selection of several keeps the selection: the drag moves it all.
 * @param {import('../state/store.js').Store} store @param {Aim} aim @param {{x: number, y: number}} p
 * @param {boolean} toggle
 * @returns {Pressed}
 */
function press(store, aim, p, toggle) {
  const { actions } = store;
  if (aim.kind === 'point') {
    const q = store.getState().doc.points[aim.index];
    const grab = { dx: q.x - p.x, dy: q.y - p.y };
    const { selection } = store.getState();
    if (toggle) actions.toggleSelect(aim.index);
    else if (!(selection.length > 1 && selection.includes(aim.index))) actions.select(aim.index);
    const now = store.getState().selection;
    return { index: aim.index, grab, group: now.length > 1 && now.includes(aim.index) };
  }
  if (aim.kind === 'insert') {
    const q = insertedAt(store.getState().doc, aim.near);
    actions.insertPoint(aim.near.segment + 1, q.x, q.y);
    return { index: aim.near.segment + 1, grab: { dx: q.x - p.x, dy: q.y - p.y }, group: false };
  }
  actions.addPoint(p.x, p.y);
  return { index: store.getState().doc.points.length - 1, grab: { dx: 0, dy: 0 }, group: false };
}

/**
 * Where a point inserted at a place on the curve goes: there, for a family through its points;
 * for the B-spline, which passes near them, where its new joint (p_k + 4q + p_{k+1})/6 lands on
 * that place, q = (6c − p_k − p_{k+1})/4.
 * @param {import('../state/document.js').Doc} doc
 * @param {{ segment: number, x: number, y: number }} near the place, world units
 * @returns {{ x: number, y: number }}
 */
export function insertedAt(doc, near) {
  if (doc.curve !== 'b-spline') return { x: near.x, y: near.y };
  const a = doc.points[near.segment];
  const b = doc.points[(near.segment + 1) % doc.points.length];
  return { x: (6 * near.x - a.x - b.x) / 4, y: (6 * near.y - a.y - b.y) / 4 };
}
