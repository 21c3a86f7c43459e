import { carMarkup } from './carMarkup.js';
import { checkMotionOptions, curveBounds, motionPlan, num } from './motionPlan.js';

/**
 * @typedef {object} MotionOptions what an animation export is asked for
 * @property {boolean} [page] a whole HTML page (the path drawn, the car moving on it) instead of a snippet
 * @property {string} [selector] the element a snippet moves ('.car' by default); a page moves `#follower`
 * @property {'once' | 'loop' | 'pingpong'} [loop] what happens at the end (the car's setting)
 * @property {number} [size] the car's length, px (its height is half), for a page
 * @property {boolean} [responsive] a page whose stage scales to its container's width (else its
 *   CSS px are world units)
 */

/**
 * The car's motion as CSS: `offset-path` on the exact Bézier path, `@keyframes` on
 * `offset-distance` with the timing as the easing (linear, the CSS easing itself, or linear()
 * stops for the speeds per point and the physical limits), `offset-rotate: auto` so it faces its
 * way. Ping-pong alternates, which replays the timing backwards as the app does; a second
 * animation turns the car round for the way back, which `alternate` alone would drive in reverse.
 * @param {{ doc: import('../state/document.js').Doc }} work
 * @param {MotionOptions} [options]
 * @returns {{ filename: string, mime: string, text: string }}
 */
export function exportCss({ doc }, options = {}) {
  const { selector } = checkMotionOptions(options);
  const plan = motionPlan(doc, { loop: options.loop });
  if (!options.page) {
    return { filename: 'cardinal-path.css', mime: 'text/css', text: motionCss(plan, selector) };
  }
  return {
    filename: 'cardinal-path.html',
    mime: 'text/html',
    text: motionPage(doc, plan, motionCss(plan, '#follower'), options),
  };
}

/**
 * @param {ReturnType<typeof motionPlan>} plan
 * @param {string} selector
 */
export function motionCss(plan, selector) {
  const T = `${num(plan.duration)}s`;
  const moves = plan.duration > 0;
  const iterations = plan.loop === 'once' ? '1 normal forwards' : plan.loop === 'loop' ? 'infinite normal' : 'infinite alternate';
  const animations = [`cps-move ${T} ${plan.easing} 0s ${iterations}`];
  if (plan.loop === 'pingpong') animations.push(`cps-turn ${num(2 * plan.duration)}s step-end 0s infinite`);
  return [
    `/* Cardinal Path Studio: the car's motion, one pass in ${T}, ${plan.loop}. Coordinates are px of the`,
    ` * element's containing block; the element's centre follows the path and faces its way. */`,
    `${selector} {`,
    `  offset-path: path('${plan.d || 'M0,0'}');`,
    '  offset-anchor: 50% 50%;',
    '  offset-rotate: auto;',
    '  offset-distance: 0%;',
    moves ? `  animation: ${animations.join(', ')};` : '',
    '}',
    '@keyframes cps-move {',
    '  from { offset-distance: 0%; }',
    '  to { offset-distance: 100%; }',
    '}',
    plan.loop === 'pingpong'
      ? '@keyframes cps-turn {\n  0% { offset-rotate: auto; }\n  50%, 100% { offset-rotate: reverse; }\n}'
      : '',
  ]
    .filter(Boolean)
    .join('\n');
}

/**
 * A page that plays the motion from `file://`: the stage's CSS px are world units (or, with
 * `responsive`, scaled to the container's width), the path drawn on it, the car (`#follower`,
 * its centre on the path) moving.
 * @param {import('../state/document.js').Doc} doc @param {ReturnType<typeof motionPlan>} plan
 * @param {string} css the motion's rules for #follower @param {MotionOptions} options
 */
export function motionPage(doc, plan, css, options) {
  const size = options.size ?? 48;
  // The whole curve (its Bézier hull: a natural spline swings well past its points) and the car.
  const b = curveBounds(plan, size, doc.points);
  const pad = b.pad;
  // The stage's origin is the world's: shifted in so that a path at negative coordinates shows.
  const left = pad - Math.min(0, b.minX);
  const top = pad - Math.min(0, b.minY);
  const width = Math.max(0, b.maxX) + pad;
  const height = Math.max(0, b.maxY) + pad;
  const fit = scaleToFit(options.responsive === true, left + width, top + height);
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>Cardinal Path Studio: motion</title>
<style>
body { margin: 0; background: #fbfaf7; }
${fit.css}#stage { position: relative; left: ${num(left)}px; top: ${num(top)}px; width: ${num(width)}px; height: ${num(height)}px; }
#stage > svg.road { position: absolute; left: 0; top: 0; overflow: visible; }
#follower { position: absolute; left: 0; top: 0; width: ${num(size)}px; height: ${num(size / 2)}px; line-height: 0; }
${css}
</style>
</head>
<body>
${fit.open}<div id="stage">
<svg class="road" width="1" height="1" aria-hidden="true"><path d="${plan.d}" fill="none" stroke="#1d4ed8" stroke-width="3"/></svg>
<div id="follower">${carMarkup(size)}</div>
</div>
${fit.close}</body>
</html>
`;
}

/**
 * A responsive page's frame: the world (w × h px, the stage inside it) scaled to the width of
 * its container by a few lines of script that follow the container's size; nothing otherwise.
 * @param {boolean} responsive @param {number} w @param {number} h world px
 */
function scaleToFit(responsive, w, h) {
  if (!responsive) return { css: '', open: '', close: '' };
  return {
    css: `#fit { width: 100%; overflow: hidden; }\n#world { width: ${num(w)}px; height: ${num(h)}px; transform-origin: 0 0; }\n`,
    open: `<div id="fit"><div id="world" data-world-width="${num(w)}">\n`,
    close: `</div></div>
<script>
// The world (${num(w)} × ${num(h)} px) scaled to the width of its container, whenever that changes
// (in a block of its own: a page's other scripts keep their names).
{
  const fit = document.getElementById('fit');
  const world = document.getElementById('world');
  const scale = () => {
    const k = fit.clientWidth / ${num(w)};
    world.style.transform = 'scale(' + k + ')';
    fit.style.height = ${num(h)} * k + 'px';
  };
  scale();
  new ResizeObserver(scale).observe(fit);
}
</script>
`,
  };
}
