import { carMarkup } from './carMarkup.js';
import { checkMotionOptions, curveBounds, motionPlan, num } from './motionPlan.js';

/**
 * The car's motion as an SVG file that plays by itself (SMIL): `<animateMotion>` along the path
 * (`<mpath>`), `rotate="auto"`, and the timing as keyTimes/keyPoints — `calcMode="spline"` with
 * the easing's own cubic Bézier where SMIL can say it (its control values within [0, 1]), else
 * `calcMode="linear"` stops within 0.25 px. (SMIL's default, `paced`, would ignore keyTimes.)
 * Ping-pong is one animation over both passes, the way back the timing reversed, and an
 * `<animateTransform>` that turns the car round for it.
 * @param {{ doc: import('../state/document.js').Doc }} work
 * @param {import('./exportCss.js').MotionOptions} [options] loop, size and responsive; a page and a
 *   selector mean nothing here
 * @returns {{ filename: string, mime: string, text: string }}
 */
export function exportSmil({ doc }, options = {}) {
  checkMotionOptions(options);
  const plan = motionPlan(doc, { loop: options.loop });
  const size = options.size ?? 48;
  // An SVG clips to its viewBox: it holds the whole curve and the car on it.
  const b = curveBounds(plan, size, doc.points);
  const { pad } = b;
  const box = [b.minX - pad, b.minY - pad, b.maxX - b.minX + 2 * pad, b.maxY - b.minY + 2 * pad].map(num);
  const motion = plan.duration > 0 ? animation(doc, plan) : { move: '', turn: '' };
  const still = plan.duration > 0 ? '' : ` transform="translate(${num(doc.points[0]?.x ?? 0)} ${num(doc.points[0]?.y ?? 0)})"`;
  // Responsive: as wide as its container, its height from the viewBox's proportions.
  const extent = options.responsive ? `width="100%" data-world-width="${box[2]}"` : `width="${box[2]}" height="${box[3]}"`;
  const text = `<svg xmlns="http://www.w3.org/2000/svg" ${extent} viewBox="${box.join(' ')}">
<title>Cardinal Path Studio: motion, one pass in ${num(plan.duration)} s, ${plan.loop}</title>
<path id="cps-road" d="${plan.d || 'M0,0'}" fill="none" stroke="#1d4ed8" stroke-width="3"/>
<g id="follower"${still}>
<g id="car"><g transform="translate(${num(-size / 2)} ${num(-size / 4)})">${carMarkup(size)}</g>${motion.turn}</g>
${motion.move}
</g>
</svg>
`;
  return { filename: 'cardinal-path.smil.svg', mime: 'image/svg+xml', text };
}

/**
 * The `<animateMotion>` (and, for ping-pong, the turn) of a plan.
 * @param {import('../state/document.js').Doc} doc @param {ReturnType<typeof motionPlan>} plan
 */
function animation(doc, plan) {
  const pingpong = plan.loop === 'pingpong';
  const dur = `${num(plan.duration * (pingpong ? 2 : 1))}s`;
  const repeat = plan.loop === 'once' ? 'fill="freeze"' : 'repeatCount="indefinite"';
  const keys = keyFrames(doc, plan);
  const move = `<animateMotion dur="${dur}" begin="0s" ${repeat} rotate="auto" calcMode="${keys.calcMode}" keyTimes="${keys.times}" keyPoints="${keys.points}"${keys.splines ? ` keySplines="${keys.splines}"` : ''}><mpath href="#cps-road"/></animateMotion>`;
  const turn = pingpong
    ? `<animateTransform attributeName="transform" type="rotate" values="0;180" keyTimes="0;0.5" calcMode="discrete" dur="${dur}" begin="0s" repeatCount="indefinite"/>`
    : '';
  return { move, turn };
}

/**
 * keyTimes, keyPoints and keySplines of the whole animation: one pass, or for ping-pong the
 * pass and the pass backwards (each stop mirrored in time and distance, a spline reversed).
 * @param {import('../state/document.js').Doc} doc @param {ReturnType<typeof motionPlan>} plan
 */
function keyFrames(doc, plan) {
  const { bezier } = plan;
  const pingpong = plan.loop === 'pingpong';
  if (bezier && bezier.every((v) => v >= 0 && v <= 1)) {
    const [x1, y1, x2, y2] = bezier;
    const out = [x1, y1, x2, y2].map(num).join(' ');
    const back = [1 - x2, 1 - y2, 1 - x1, 1 - y1].map(num).join(' ');
    return pingpong
      ? { calcMode: 'spline', times: '0;0.5;1', points: '0;1;0', splines: `${out};${back}` }
      : { calcMode: 'spline', times: '0;1', points: '0;1', splines: out };
  }
  const { t, d } = plan.progress();
  let times = Array.from(t);
  let points = Array.from(d);
  if (pingpong) {
    times = [
      ...times.map((x) => x / 2),
      ...times
        .slice(0, -1)
        .reverse()
        .map((x) => 1 - x / 2),
    ];
    points = [...points, ...points.slice(0, -1).reverse()];
  }
  return { calcMode: 'linear', times: times.map(num).join(';'), points: points.map(num).join(';'), splines: '' };
}
