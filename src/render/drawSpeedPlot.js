/**
 * The live plot of the car's actual speed (px/s, vertical) against its position along the
 * path (0 … 1, horizontal), with the set speed as a dashed line: flat by arc length, jagged
 * in the lab's mode.
 * @param {CanvasRenderingContext2D} ctx
 * @param {import('../car/speedTrace.js').SpeedTrace} trace
 * @param {{ width: number, height: number, setSpeed: number, label: string }} frame CSS px
 */
export function drawSpeedPlot(ctx, trace, frame) {
  const { width, height, setSpeed } = frame;
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, width, height);
  let top = setSpeed * 2;
  trace.forEach((_, v) => {
    if (v > top) top = v;
  });
  top = niceCeil(top);
  const pad = 4;
  const x = (/** @type {number} */ f) => pad + f * (width - 2 * pad);
  const y = (/** @type {number} */ v) => height - pad - (v / top) * (height - 2 * pad - 12);
  ctx.strokeStyle = '#9ca3af';
  ctx.setLineDash([4, 3]);
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(pad, y(setSpeed));
  ctx.lineTo(width - pad, y(setSpeed));
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = '#0f766e';
  trace.forEach((f, v) => ctx.fillRect(x(f) - 1, y(v) - 1, 2, 2));
  ctx.fillStyle = '#374151';
  ctx.font = '11px system-ui, "Noto Sans CJK SC", sans-serif';
  ctx.textBaseline = 'top';
  ctx.fillText(`${frame.label} (0 – ${top} px/s)`, pad, 2);
}

/** @param {number} v */
function niceCeil(v) {
  const p = 10 ** Math.floor(Math.log10(Math.max(v, 1)));
  for (const m of [1, 2, 5, 10]) if (m * p >= v) return m * p;
  return 10 * p;
}
