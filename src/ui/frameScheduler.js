/**
 * One animation frame at a time: any number of requests before a frame make one draw.
 * @param {Window} win
 * @param {() => void} draw
 * @returns {{ request: () => void, now: () => void }} now: draws at once what a frame was
 *   requested for (the car's step is shown in the frame it is taken in)
 */
export function createFrameScheduler(win, draw) {
  let id = 0;
  const run = () => {
    id = 0;
    draw();
  };
  return {
    request() {
      if (!id) id = win.requestAnimationFrame(run);
    },
    now() {
      if (!id) return;
      win.cancelAnimationFrame(id);
      run();
    },
  };
}
