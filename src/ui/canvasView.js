/**
 * Keeps a canvas's backing store at its container's CSS size × devicePixelRatio, redrawing on
 * resize and on DPR change (zoom, another monitor), and converts pointer events to canvas CSS
 * px. The size is read from the container, never from the canvas itself: a canvas sized by
 * its own box keeps its old aspect ratio when the window gets shorter.
 * @param {HTMLCanvasElement} canvas
 * @param {() => void} redraw called after every size change
 */
export function createCanvasView(canvas, redraw) {
  const view = {
    /** CSS px of the canvas's layout box: the coordinate space of the points. */
    width: 0,
    height: 0,
    dpr: 1,
    /**
     * Canvas CSS px under a pointer event: relative to the box on screen, rescaled when CSS
     * transforms make the box on screen differ from the layout size. Scroll is in the rect.
     * @param {{ clientX: number, clientY: number }} e
     */
    toCanvas(e) {
      const rect = canvas.getBoundingClientRect();
      const sx = rect.width > 0 ? view.width / rect.width : 1;
      const sy = rect.height > 0 ? view.height / rect.height : 1;
      return { x: (e.clientX - rect.left) * sx, y: (e.clientY - rect.top) * sy };
    },
    /** Sets the context's transform so that drawing is in CSS px. @param {CanvasRenderingContext2D} ctx */
    prepare(ctx) {
      ctx.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    },
    measure,
  };

  const container = canvas.parentElement ?? canvas;
  function measure() {
    const dpr = window.devicePixelRatio || 1;
    const width = container.clientWidth;
    const height = container.clientHeight;
    const w = Math.max(1, Math.round(width * dpr));
    const hgt = Math.max(1, Math.round(height * dpr));
    view.width = width;
    view.height = height;
    view.dpr = dpr;
    if (canvas.width !== w || canvas.height !== hgt) {
      canvas.width = w;
      canvas.height = hgt;
    }
    redraw();
  }

  /** @type {MediaQueryList | null} */
  let dprQuery = null;
  function watchDpr() {
    dprQuery?.removeEventListener('change', onDprChange);
    dprQuery = window.matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    dprQuery.addEventListener('change', onDprChange);
  }
  function onDprChange() {
    watchDpr();
    measure();
  }

  new ResizeObserver(measure).observe(container);
  watchDpr();
  measure();
  return view;
}
