import { motionPage } from './exportCss.js';
import { snippet } from './exportGsap.js';
import { checkMotionOptions, motionPlan, num } from './motionPlan.js';

/** Where an exported page loads anime.js from: written at the top of the page, for the user to change. */
export const ANIME_URL = 'https://cdn.jsdelivr.net/npm/animejs@4.5.0/dist/bundles/anime.umd.min.js';

/**
 * The car's motion with anime.js v4: `svg.createMotionPath` on the path (translateX, translateY
 * and rotate from the browser's own measure of it), the timing as anime's `cubicBezier` or its
 * `linear(…)` stops; ping-pong alternates (the timing replayed backwards) and a second animation
 * turns the car (`#car` inside the follower) round for the way back. The page keeps the
 * animations as `window.cpsAnimations`, so a script can seek them.
 * @param {{ doc: import('../state/document.js').Doc }} work
 * @param {import('./exportCss.js').MotionOptions & { url?: string }} [options] url: where anime.js is
 * @returns {{ filename: string, mime: string, text: string }}
 */
export function exportAnime({ doc }, options = {}) {
  const { selector } = checkMotionOptions(options);
  const plan = motionPlan(doc, { loop: options.loop });
  const size = options.size ?? 48;
  const target = options.page ? '#follower' : selector;
  const script = animeScript(doc, plan, target, options.page ? '#cps-road' : `${target}-path`, options.page ? '#car' : '> *');
  if (!options.page) {
    const imports = ["import { animate, cubicBezier, linear, svg } from 'animejs';"];
    return { filename: 'cardinal-path.anime.js', mime: 'text/javascript', text: snippet(plan, target, imports, script) };
  }
  // The follower's centre at the stage's origin, so that anime's translate puts it on the path.
  const centre = `#follower { margin-left: ${num(-size / 2)}px; margin-top: ${num(-size / 4)}px; }\n#car { width: 100%; height: 100%; position: relative; }`;
  const page = motionPage(doc, plan, centre, options)
    .replace('<path d=', '<path id="cps-road" d=')
    .replace(/<div id="follower">([\s\S]*?)<\/div>\n<\/div>/, '<div id="follower"><div id="car">$1</div></div>\n</div>')
    .replace(
      '<meta charset="utf-8">',
      `<meta charset="utf-8">\n<!-- anime.js: change this address to load it from elsewhere -->\n<script src="${options.url ?? ANIME_URL}"></script>`,
    )
    .replace('</body>', `<script>\nconst { animate, cubicBezier, linear, svg } = anime;\n${script}\n</script>\n</body>`);
  return { filename: 'cardinal-path.anime.html', mime: 'text/html', text: page };
}

/**
 * @param {import('../state/document.js').Doc} doc @param {ReturnType<typeof motionPlan>} plan
 * @param {string} target @param {string} road
 * @param {string} turned what turns round on ping-pong's way back, inside the target (its child)
 */
function animeScript(doc, plan, target, road, turned) {
  const ms = num(plan.duration * 1000);
  const loop = plan.loop === 'once' ? 'false' : 'true';
  const lines = [
    `// Cardinal Path Studio: the car's motion with anime.js v4, one pass in ${num(plan.duration)} s, ${plan.loop}.`,
    // On a closed path an offset of one lap wraps anime's ±1 px look-ups round the join (clamped,
    // the heading at the join came from one side only).
    `const animations = [animate(${JSON.stringify(target)}, { ...svg.createMotionPath(${JSON.stringify(road)}${plan.closed ? ', 1' : ''}), duration: ${ms}, ease: ${ease(doc, plan)}, loop: ${loop}, alternate: ${plan.loop === 'pingpong'} })];`,
  ];
  if (plan.loop === 'pingpong') {
    lines.push(
      `// ${turned} turned round for the way back: createMotionPath faces the path, not the way travelled.`,
      `animations.push(animate(${JSON.stringify(`${target} ${turned}`)}, { rotate: { from: 0, to: 180 }, ease: (t) => (t < 0.5 ? 0 : 1), duration: ${num(2 * plan.duration * 1000)}, loop: true }));`,
    );
  }
  lines.push('window.cpsAnimations = animations;');
  return lines.join('\n');
}

/** anime.js's ease for the timing. @param {import('../state/document.js').Doc} doc @param {ReturnType<typeof motionPlan>} plan */
function ease(doc, plan) {
  if (doc.timing.kind === 'constant') return "'linear'";
  const { bezier } = plan;
  if (bezier) return `cubicBezier(${bezier.map(num).join(', ')})`;
  const { t, d } = plan.progress();
  const middle = Array.from(t, (x, i) => `'${num(d[i])} ${num(100 * x)}%'`).slice(1, -1);
  return `linear(${[num(d[0]), ...middle, num(d[d.length - 1])].join(', ')})`;
}
