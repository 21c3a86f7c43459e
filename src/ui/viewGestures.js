/** Wheel zoom: the factor per pixel of wheel delta (a notch of 100 px zooms by e^0.2 ≈ 1.22). */
const WHEEL_RATE = 0.002;
/** Trackpad pinch (Ctrl+wheel in Chrome and Firefox) sends small deltas: a faster rate. */
const PINCH_RATE = 0.01;
/** A wheel "line" in px (deltaMode 1), and a "page" (deltaMode 2) as a few lines. */
const LINE_PX = 16;
const PAGE_PX = 400;
/** One wheel event zooms by at most e^0.5 ≈ 1.65: a mouse notch with Ctrl held must not jump 2.7×. */
const MAX_STEP = 0.5;

/**
 * Moving the view with the habits people have: the wheel and a trackpad pinch zoom about the
 * pointer; a drag with the middle button, or with the primary button while the hand is on (H
 * held, or the hand button), pans; two fingers pinch and pan together. A gesture taken here
 * never edits: pointerTool asks `takes` before it acts on a press.
 * @param {HTMLCanvasElement} canvas
 * @param {object} deps
 * @param {import('./viewCamera.js').ViewCamera} deps.camera
 * @param {(e: {clientX: number, clientY: number}) => {x: number, y: number}} deps.toCanvas
 * @param {(on: boolean) => void} [deps.onHand] the hand was switched (for the cursor and the button)
 */
export function attachViewGestures(canvas, { camera, toCanvas, onHand = () => {} }) {
  /** Pointers panning the view: id → last canvas position. */
  const panning = new Map();
  /** Every touch on the canvas: id → last canvas position (two make a pinch). */
  const touches = new Map();
  /** @type {{ mid: {x: number, y: number}, distance: number } | null} */
  let pinch = null;
  let handHeld = false;
  let handLatched = false;
  const hand = () => handHeld || handLatched;

  canvas.addEventListener('wheel', (e) => onWheel(e, camera, toCanvas), { passive: false });

  canvas.addEventListener('pointerdown', (e) => {
    const p = toCanvas(e);
    if (e.pointerType === 'touch') {
      touches.set(e.pointerId, p);
      if (touches.size === 2) {
        // Two fingers: a pinch, which pans too; a one-finger hand pan gives way to it.
        pinch = pinchOf(touches);
        for (const id of touches.keys()) panning.delete(id);
        if (panning.size === 0) canvas.classList.remove('panning');
        return;
      }
    }
    if (pansView(e)) {
      e.preventDefault();
      panning.set(e.pointerId, p);
      canvas.classList.add('panning');
      try {
        canvas.setPointerCapture(e.pointerId);
      } catch {
        // the pointer is already gone: its up still ends the pan
      }
    }
  });

  canvas.addEventListener('pointermove', (e) => {
    const p = toCanvas(e);
    if (touches.has(e.pointerId)) {
      touches.set(e.pointerId, p);
      if (pinch && touches.size === 2) {
        const next = pinchOf(touches);
        // Pan with the fingers' midpoint, then zoom about it: the world under the fingers stays there.
        camera.panBy(next.mid.x - pinch.mid.x, next.mid.y - pinch.mid.y);
        if (pinch.distance > 0 && next.distance > 0) camera.zoomAt(next.mid, next.distance / pinch.distance);
        pinch = next;
      }
    }
    const last = panning.get(e.pointerId);
    if (last) {
      camera.panBy(p.x - last.x, p.y - last.y);
      panning.set(e.pointerId, p);
    }
  });

  /** A pointer went up or away: its pan ends, and a finger lifted ends the pinch. @param {PointerEvent} e */
  const end = (e) => {
    touches.delete(e.pointerId);
    if (touches.size < 2) pinch = null;
    endPan(e);
  };
  /** @param {PointerEvent} e */
  const endPan = (e) => {
    if (panning.delete(e.pointerId) && panning.size === 0) canvas.classList.remove('panning');
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  // Lost capture ends a pan but not a finger: the editor releases the first finger's capture
  // when the second lands, and the pinch goes on with both.
  canvas.addEventListener('lostpointercapture', endPan);
  // The middle button's auto-scroll and paste (Linux) would fight the pan.
  canvas.addEventListener('auxclick', (e) => {
    if (e.button === 1) e.preventDefault();
  });

  /** A press that pans: the middle button, or the primary one (a finger too) with the hand on. @param {PointerEvent} e */
  const pansView = (e) => e.button === 1 || (e.button === 0 && hand());

  return {
    /**
     * Whether a press belongs to the view (a pan, or a finger while two pinch), not to editing.
     * Read from the event and the hand alone, so the order of the canvas's listeners does not matter.
     * @param {PointerEvent} e
     */
    takes: (e) => pansView(e) || pinch !== null,
    /** Whether a pan or a pinch is under way. */
    busy: () => panning.size > 0 || pinch !== null,
    /** Whether the hand is on. */
    hand,
    /** The H key held down or let go. @param {boolean} down */
    holdHand(down) {
      if (down === handHeld) return;
      handHeld = down;
      onHand(hand());
    },
    /** The hand button: the hand stays on until pressed again. */
    toggleHand() {
      handLatched = !handLatched;
      onHand(hand());
    },
  };
}

/**
 * The wheel zooms about the pointer; Ctrl+wheel is a trackpad's pinch (or Ctrl and a wheel),
 * at a rate for its smaller deltas.
 * @param {WheelEvent} e @param {import('./viewCamera.js').ViewCamera} camera
 * @param {(e: {clientX: number, clientY: number}) => {x: number, y: number}} toCanvas
 */
function onWheel(e, camera, toCanvas) {
  e.preventDefault();
  const px = e.deltaMode === 1 ? LINE_PX : e.deltaMode === 2 ? PAGE_PX : 1;
  const delta = e.deltaY * px;
  if (delta === 0) return;
  const step = Math.max(-MAX_STEP, Math.min(MAX_STEP, -delta * (e.ctrlKey ? PINCH_RATE : WHEEL_RATE)));
  camera.zoomAt(toCanvas(e), Math.exp(step));
}

/** The two touches' midpoint and distance. @param {Map<number, {x: number, y: number}>} touches */
function pinchOf(touches) {
  const [a, b] = [...touches.values()];
  return { mid: { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 }, distance: Math.hypot(a.x - b.x, a.y - b.y) };
}
